#!/usr/bin/python3
"""Plots of a `dwmpc compare` run: time per backend, and cost and violation against
iteration. Uses Debian's python3-matplotlib.

usage: plot_suite.py OUT_DIR   (reads OUT_DIR/results.csv and OUT_DIR/history.csv)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    with open(os.path.join(out, "results.csv")) as f:
        results = list(csv.DictReader(f))
    with open(os.path.join(out, "history.csv")) as f:
        history = list(csv.DictReader(f))
    problems = sorted({r["problem"] for r in results}, key=[r["problem"] for r in results].index)

    fig, axes = plt.subplots(1, len(problems), figsize=(4.5 * len(problems), 3.6), squeeze=False)
    for ax, prob in zip(axes[0], problems):
        rows = [r for r in results if r["problem"] == prob]
        names = [r["backend"] for r in rows]
        times = [float(r["total_s"]) for r in rows]
        colors = ["tab:green" if r["status"] == "converged" else "tab:red" for r in rows]
        ax.bar(names, times, color=colors)
        ax.set_yscale("log")
        ax.set_title(prob, fontsize=9)
        ax.set_ylabel("total solve time [s]")
        for i, r in enumerate(rows):
            ax.text(i, times[i], r["status"], ha="center", va="bottom", fontsize=7)
    fig.suptitle("time per backend (green: converged, red: not)")
    fig.tight_layout(rect=(0, 0, 1, 0.93))
    fig.savefig(os.path.join(out, "time_per_backend.png"), dpi=120)

    for key, label, name in (("cost", "cost", "cost_vs_iteration.png"),
                             ("violation", "max constraint violation", "violation_vs_iteration.png")):
        fig, axes = plt.subplots(1, len(problems), figsize=(4.5 * len(problems), 3.6), squeeze=False)
        for ax, prob in zip(axes[0], problems):
            for backend in sorted({h["backend"] for h in history if h["problem"] == prob}):
                pts = [h for h in history if h["problem"] == prob and h["backend"] == backend]
                xs = [int(h["iteration"]) for h in pts]
                ys = [max(float(h[key]), 1e-16) for h in pts]
                ax.plot(xs, ys, label=backend)
            ax.set_yscale("log")
            ax.set_xlabel("iteration (nlopt: function evaluation)")
            ax.set_ylabel(label)
            ax.set_title(prob, fontsize=9)
            ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(os.path.join(out, name), dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
