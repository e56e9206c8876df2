#!/usr/bin/env bash
# Installs the Debian 12 packages dwmpc builds with (as root), then configures and builds
# it in ./build. Sourced by demo.sh and test.sh.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."

packages=(
  build-essential cmake pkg-config python3
  libeigen3-dev liburdfdom-dev libtinyxml-dev libconsole-bridge-dev
  libmujoco-dev libqhull-dev libspdlog-dev libtomlplusplus-dev libcli11-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libsuitesparse-dev libopenblas-dev coinor-libipopt-dev libnlopt-dev python3-matplotlib
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libpng-dev ffmpeg
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "==> installing: ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

echo "==> building dwmpc in ./build"
mkdir -p build
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${DWMPC_CMAKE_ARGS:-} > build/setup.log 2>&1 || { cat build/setup.log; exit 1; }
cmake --build build -j"$(nproc)" >> build/setup.log 2>&1 || { tail -50 build/setup.log; exit 1; }
