#!/usr/bin/python3
"""Polar plot of a `dwmpc study pushes` run: per direction, the largest push every seed
survived, one curve per MPC. Uses Debian's python3-matplotlib.

usage: plot_pushes.py OUT_DIR   (reads OUT_DIR/pushes.csv, writes OUT_DIR/pushes_polar.png)
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main(out):
    with open(os.path.join(out, "pushes.csv")) as f:
        rows = list(csv.DictReader(f))
    mpcs = sorted({r["mpc"] for r in rows}, key=[r["mpc"] for r in rows].index)
    fig = plt.figure(figsize=(5.5, 5.5))
    ax = fig.add_subplot(projection="polar")
    for mpc in mpcs:
        mine = sorted((r for r in rows if r["mpc"] == mpc), key=lambda r: float(r["direction_deg"]))
        angles = [math.radians(float(r["direction_deg"])) for r in mine]
        impulse = [float(r["survived_impulse"]) for r in mine]
        ax.plot(angles + angles[:1], impulse + impulse[:1], marker="o", label=mpc)
    ax.set_title("Largest push survived by every seed [N s]\n(direction in the world, 0 deg: the trot's heading)")
    ax.legend(loc="lower left", bbox_to_anchor=(-0.1, -0.12))
    fig.tight_layout()
    fig.savefig(os.path.join(out, "pushes_polar.png"), dpi=120)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
