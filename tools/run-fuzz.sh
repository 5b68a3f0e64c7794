#!/usr/bin/env bash
# Fuzzes the TCU's byte-level inputs (CAN frames -> E2E check -> unpacking -> shift
# management; the signal codec's bit walker) and the MDF4 reader (calib/src/formats) with
# libFuzzer for a bounded time: the CAN target `seconds`, the MDF4 target at most 5 s of it
# (seeded from tests/fuzz/corpus/fuzz_mdf4: small MDF4 files, base64 so the tree holds no binary).
# Usage: tools/run-fuzz.sh [seconds]   (default 30). Exits non-zero on a crash or a
# violated invariant; the crashing input is left in build-fuzz/ (crash-*).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds="${1:-30}"
if ! [[ "$seconds" =~ ^[1-9][0-9]*$ ]] || [ $# -gt 1 ]; then
  echo "run-fuzz: usage: tools/run-fuzz.sh [seconds] (a positive whole number, default 30); got '$*'" >&2
  exit 2
fi
if ! command -v clang++ >/dev/null; then
  echo "run-fuzz: clang++ not found (Debian: clang)" >&2
  exit 2
fi
# libFuzzer and the sanitizer runtimes (Debian: libclang-rt-<version>-dev).
probe="$(mktemp -d)"
trap 'rm -rf "$probe"' EXIT
printf '#include <cstddef>\n#include <cstdint>\nextern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }\n' >"$probe/p.cpp"
if ! clang++ -fsanitize=fuzzer,address,undefined "$probe/p.cpp" -o "$probe/p" 2>/dev/null; then
  major="$(clang++ -dumpversion | cut -d. -f1)"
  echo "run-fuzz: libFuzzer runtime missing; install libclang-rt-${major}-dev (tools/install-deps.sh does)" >&2
  exit 2
fi
cmake -S . -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DAMTCAL_TCU_ONLY=ON -DAMTCAL_BUILD_BENCHMARKS=OFF \
  -DAMTCAL_BUILD_FUZZ=ON >/dev/null
cmake --build build-fuzz --target fuzz_can_rx fuzz_mdf4
mkdir -p build-fuzz/corpus/fuzz_can_rx build-fuzz/corpus/fuzz_mdf4 build-fuzz/seeds/fuzz_mdf4
for seed in tests/fuzz/corpus/fuzz_mdf4/*.b64; do
  base64 -d "$seed" >"build-fuzz/seeds/fuzz_mdf4/$(basename "$seed" .b64)"
done
mdf4_seconds=$((seconds < 5 ? seconds : 5))
cd build-fuzz
./bin/fuzz_can_rx -max_total_time="$seconds" -print_final_stats=1 corpus/fuzz_can_rx
./bin/fuzz_mdf4 -max_total_time="$mdf4_seconds" -rss_limit_mb=1024 -print_final_stats=1 corpus/fuzz_mdf4 seeds/fuzz_mdf4
echo "run-fuzz: no crash in ${seconds} s (CAN) and ${mdf4_seconds} s (MDF4)"
