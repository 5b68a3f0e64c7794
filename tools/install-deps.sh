#!/usr/bin/env bash
# Installs every build and test dependency of amtcal: the Debian 12 packages, then the Python
# test tools Debian lacks (tools/python-requirements.txt, pinned, from PyPI) into the project
# virtual environment .venv/. Idempotent: packages already present are skipped and the
# environment is rebuilt only when the requirements file changed, so a second run is a no-op.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git python3 python3-venv python3-matplotlib
  libeigen3-dev libsundials-dev libnlopt-cxx-dev
  liblcm-dev liblcm-bin liblcm-java libglib2.0-dev default-jre-headless
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev zlib1g-dev
  linux-libc-dev can-utils iproute2
  gcc-arm-none-eabi libnewlib-arm-none-eabi libstdc++-arm-none-eabi-newlib binutils-arm-none-eabi
  g++-arm-linux-gnueabihf qemu-user
  clang clang-tidy clang-format cppcheck valgrind libclang-rt-14-dev file
  openmpi-bin libopenmpi-dev
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
    missing+=("$p")
  fi
done

if [ "${#missing[@]}" -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} Debian packages present"
else
  echo "install-deps: installing ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
  echo "install-deps: Debian packages done"
fi

# The project virtual environment, from Debian's python3 (not whatever python3 is first on PATH).
root="$(cd "$(dirname "$0")/.." && pwd)"
venv="$root/.venv"
requirements="$root/tools/python-requirements.txt"
stamp="$venv/requirements.sha256"
wanted="$(sha256sum "$requirements" | cut -d' ' -f1)"
if [ -x "$venv/bin/python3" ] && [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$wanted" ]; then
  echo "install-deps: Python environment .venv up to date"
  exit 0
fi
echo "install-deps: creating the Python environment .venv from $requirements"
rm -rf "$venv"
/usr/bin/python3 -m venv "$venv"
"$venv/bin/pip" install --quiet --disable-pip-version-check --require-virtualenv -r "$requirements"
echo "$wanted" >"$stamp"
echo "install-deps: Python environment done"
