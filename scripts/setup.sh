#!/usr/bin/env bash
# Installs the Debian 12 packages kingen needs (only those missing) and builds it in build/ (or in
# $KINGEN_BUILD_DIR).
set -euo pipefail
cd "$(dirname "$0")/.."

packages=(g++ cmake ninja-build pkg-config libginac-dev libyaml-cpp-dev libfmt-dev libeigen3-dev
          libcli11-dev catch2 liborocos-kdl-dev liburdfdom-dev libsleef-dev libxsimd-dev libmujoco-dev
          strace clang libclang-rt-14-dev chromium python3 pybind11-dev python3-dev python3-numpy
          python3-pytest)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "kingen setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${missing[@]}" >/dev/null
fi

build=${KINGEN_BUILD_DIR:-build}
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" --parallel "$(nproc)" "$@"
