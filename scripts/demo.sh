#!/usr/bin/env bash
# The main job on the shipped defaults: validate the shipped quadruped's dynamics and
# derivatives against MuJoCo and finite differences (1000 random states).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh
./build/apps/dwmpc model info configs/robots/quadruped.urdf
echo
./build/apps/dwmpc model check configs/robots/quadruped.urdf --samples 1000
