#!/usr/bin/env bash
# Fuzzes the readers of untrusted input with libFuzzer for a bounded time: the TCU's byte-level
# inputs (CAN frames -> E2E check -> unpacking -> shift management; the signal codec's bit
# walker) and the host readers (TOML configs and scenarios, calibration, map and trace CSV, MDF4).
# The seconds are shared out evenly between the targets (at least 1 s each); each starts from
# its seed corpus tests/fuzz/corpus/<target>/ (MDF4 seeds as base64, so the tree holds no binary)
# and what earlier runs found (build-fuzz/corpus/).
# Usage: tools/run-fuzz.sh [seconds]   (default 30). Exits non-zero on a crash or a
# violated invariant; the crashing input is left in build-fuzz/ (crash-*). docs/TESTING.md.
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
targets=(fuzz_can_rx fuzz_config_toml fuzz_calibration_csv fuzz_map_csv fuzz_trace_csv fuzz_mdf4)
cmake --build build-fuzz --target "${targets[@]}"
per_target=$((seconds / ${#targets[@]}))
[ "$per_target" -ge 1 ] || per_target=1
seeds="$PWD/tests/fuzz/corpus"
mkdir -p build-fuzz/seeds/fuzz_mdf4
for seed in "$seeds"/fuzz_mdf4/*.b64; do
  base64 -d "$seed" >"build-fuzz/seeds/fuzz_mdf4/$(basename "$seed" .b64)"
done
cd build-fuzz
for t in "${targets[@]}"; do
  mkdir -p "corpus/$t"
  dirs=("corpus/$t")
  if [ "$t" = fuzz_mdf4 ]; then
    dirs+=(seeds/fuzz_mdf4)
  elif [ -d "$seeds/$t" ]; then
    dirs+=("$seeds/$t")
  fi
  echo "run-fuzz: $t for ${per_target} s"
  "./bin/$t" -max_total_time="$per_target" -rss_limit_mb=1024 -print_final_stats=1 "${dirs[@]}"
done
echo "run-fuzz: no crash in ${per_target} s each for ${#targets[@]} targets"
