#!/usr/bin/env python3
"""Solve a problem file from Python and plot its trajectory: base height and forward
velocity, and the joint torques, over the horizon.

    PYTHONPATH=build/python python3 examples/python/solve_and_plot.py configs/problems/quadruped_trot.toml --out trot.png
"""
import argparse
import sys

import matplotlib

matplotlib.use("Agg")  # headless: write a file
import matplotlib.pyplot as plt
import numpy as np

import dwmpc


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("problem", help="a problem file (configs/problems/*.toml)")
    parser.add_argument("--backend", default=None, help="backend name (default: the problem's)")
    parser.add_argument("--out", default="trajectory.png", help="the figure (default trajectory.png)")
    args = parser.parse_args()
    problem = dwmpc.Problem.from_toml(args.problem)
    stats, w = dwmpc.Solver(problem, args.backend).solve()
    print(f"{stats['status']} after {stats['iterations']} iterations, cost {stats['cost']:.6g}, "
          f"violation {stats['violation']:.1e}, {stats['total_seconds']:.3f} s")
    t = np.concatenate([[0.0], np.cumsum(problem.dt)])
    fig, (ax_base, ax_tau) = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    ax_base.plot(t, w.q[:, 2], label="base height [m]")
    ax_base.plot(t, w.v[:, 0], label="forward velocity [m/s]")
    ax_base.legend()
    ax_base.set_title(f"{args.problem}: {stats['status']}, {stats['iterations']} iterations")
    names = problem.model.joint_names
    for j in range(w.tau.shape[1]):
        ax_tau.step(t[:-1], w.tau[:, j], where="post", label=names[j], linewidth=0.8)
    ax_tau.set_xlabel("time along the horizon [s]")
    ax_tau.set_ylabel("torque [Nm]")
    ax_tau.legend(ncol=4, fontsize="x-small")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"figure: {args.out}")
    return 1 if stats["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
