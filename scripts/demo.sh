#!/usr/bin/env bash
# The main job on the shipped defaults: validate the shipped quadruped's dynamics and
# derivatives against MuJoCo and finite differences (1000 random states), solve the
# paper's trot problem (N = 50, dt = 0.01 s, 0.3 m/s) centralised and split front/back,
# study the consensus residual over 20 randomized starts (out/study_fb), then the closed-loop
# demo: 5 s of trot at 0.3 m/s under random pushes in MuJoCo with the distributed front/back
# MPC (out/sim, with headless snapshots of the scene), and a two-seed suite against the centralised MPC with the paper's figures
# (out/suite: summary.md, solve-time histograms, residual over time and along the horizon,
# phase plots); last, one report of the study, the run with its snapshots and the suite
# (out/report/report.md).
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
source scripts/setup.sh
./build/apps/dwmpc model info configs/robots/quadruped.urdf
echo
./build/apps/dwmpc model check configs/robots/quadruped.urdf --samples 1000
echo
./build/apps/dwmpc solve --problem configs/problems/quadruped_trot.toml
echo
./build/apps/dwmpc solve --problem configs/problems/quadruped_trot.toml \
  --split configs/splits/quadruped_front_back.toml --from-centralized --compare-centralized
echo
./build/apps/dwmpc study convergence --problem configs/problems/quadruped_trot.toml \
  --split configs/splits/quadruped_front_back.toml --runs 20 --out out/study_fb
echo
./build/apps/dwmpc sim --scenario configs/scenarios/quadruped_trot_push.toml --snapshots 0.5,2.5,4.5 --out out/sim
echo
./build/apps/dwmpc suite --scenario configs/scenarios/quadruped_trot_push.toml \
  --baseline configs/splits/centralized.toml --runs 2 --out out/suite
cat out/suite/summary.md
echo
./build/apps/dwmpc report out/study_fb out/sim out/suite --out out/report
