#!/usr/bin/env bash
# The main job on the shipped defaults: validate the shipped quadruped's dynamics and
# derivatives against MuJoCo and finite differences (1000 random states), then solve the
# paper's trot problem (N = 50, dt = 0.01 s, 0.3 m/s) with the sqp backend.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh
./build/apps/dwmpc model info configs/robots/quadruped.urdf
echo
./build/apps/dwmpc model check configs/robots/quadruped.urdf --samples 1000
echo
./build/apps/dwmpc solve --problem configs/problems/quadruped_trot.toml
