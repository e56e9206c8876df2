#!/usr/bin/python3
"""The paper's residual figure from a `dwmpc study convergence` run: mean and one-sigma
band of the consensus residual ||r||_2 against ADMM iteration, log scale. Uses Debian's
python3-matplotlib.

usage: plot_convergence.py OUT_DIR   (reads OUT_DIR/summary.csv and residuals.csv)
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    with open(os.path.join(out, "summary.csv")) as f:
        rows = list(csv.DictReader(f))
    with open(os.path.join(out, "residuals.csv")) as f:
        per_run = list(csv.DictReader(f))
    it = [int(r["iteration"]) for r in rows]
    mean = [float(r["mean"]) for r in rows]
    std = [float(r["std"]) for r in rows]
    lo = [max(m - s, min(float(r["min"]), m) * 0.5, 1e-12) for m, s, r in zip(mean, std, rows)]
    hi = [m + s for m, s in zip(mean, std)]
    fig, ax = plt.subplots(figsize=(5.5, 3.8))
    runs = sorted({r["run"] for r in per_run}, key=int)
    for run in runs[:100]:
        pts = [(int(r["iteration"]), float(r["residual"])) for r in per_run if r["run"] == run]
        ax.plot([p[0] for p in pts], [p[1] for p in pts], color="0.8", lw=0.5, zorder=1)
    ax.fill_between(it, lo, hi, color="tab:blue", alpha=0.3, label="mean $\\pm$ one std", zorder=2)
    ax.plot(it, mean, color="tab:blue", lw=2, label="mean over %d runs" % len(runs), zorder=3)
    ax.set_yscale("log")
    ax.set_xlabel("ADMM iteration")
    ax.set_ylabel("$||r||_2$")
    ax.set_title(os.path.basename(os.path.abspath(out)), fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "residual_convergence.png"), dpi=130)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
