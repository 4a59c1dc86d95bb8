#!/usr/bin/env bash
# Installs the Debian packages this project needs (idempotent: skips what is present).
# Usage: scripts/install-deps.sh [host|cross|fuzz|all]   (default: host)
set -euo pipefail
set_name=${1:-host}

host_pkgs=(build-essential cmake ninja-build pkg-config git
           libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
           coinor-libipopt-dev libcli11-dev nlohmann-json3-dev libtomlplusplus-dev
           libchipmunk-dev python3 python3-sympy python3-matplotlib valgrind parallel)
cross_pkgs=(gcc-arm-none-eabi picolibc-arm-none-eabi libnewlib-arm-none-eabi
            libstdc++-arm-none-eabi-newlib qemu-system-arm qemu-user g++-aarch64-linux-gnu)

fuzz_pkgs=(clang)

case "$set_name" in
  host)  wanted=("${host_pkgs[@]}") ;;
  cross) wanted=("${cross_pkgs[@]}") ;;
  fuzz)  wanted=("${host_pkgs[@]}" "${fuzz_pkgs[@]}") ;;
  all)   wanted=("${host_pkgs[@]}" "${cross_pkgs[@]}" "${fuzz_pkgs[@]}") ;;
  *) echo "install-deps: unknown set '$set_name' (host|cross|fuzz|all)" >&2; exit 2 ;;
esac

missing=()
for p in "${wanted[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
echo "install-deps: installing ${missing[*]}" >&2
"${sudo_cmd[@]}" apt-get update -qq >&2
DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
