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
  libsuitesparse-dev coinor-libipopt-dev libnlopt-dev python3-matplotlib
  pybind11-dev python3-dev python3-numpy python3-pytest
  openmpi-bin libopenmpi-dev
  libegl-dev libgl-dev libegl-mesa0 libgl1-mesa-dri libpng-dev ffmpeg
  # The BLAS variant Debian installs by default, named so that every machine builds what a
  # fresh one does (the OpenMP variant would bring a libgomp that hides plugin-unload bugs).
  libopenblas-dev libopenblas0-pthread libopenblas-pthread-dev
)
source scripts/install_packages.sh
install_packages "${packages[@]}"
# A machine that also has the OpenMP variant may have chosen it: use the pthread one.
for lib in libblas.so.3 liblapack.so.3; do
  alt=/usr/lib/x86_64-linux-gnu/openblas-pthread/$lib
  current=$(update-alternatives --query "$lib-x86_64-linux-gnu" 2>/dev/null | sed -n 's/^Value: //p')
  if [[ -e $alt && -n $current && $current != "$alt" ]]; then
    echo "==> $lib: the pthread OpenBLAS instead of $current"
    update-alternatives --set "$lib-x86_64-linux-gnu" "$alt" >/dev/null
  fi
done

echo "==> building dwmpc in ./build"
mkdir -p build
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release ${DWMPC_CMAKE_ARGS:-} > build/setup.log 2>&1 || { cat build/setup.log; exit 1; }
cmake --build build -j"$(nproc)" >> build/setup.log 2>&1 || { tail -50 build/setup.log; exit 1; }
