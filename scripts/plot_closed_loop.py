#!/usr/bin/python3
"""The paper's closed-loop figures from a `dwmpc suite` run: solve-time histograms
(relative frequencies) distributed against centralised, the consensus residual over time,
the residual along the horizon (rms per node), and phase plots (q against dq per joint;
centralised dashed, distributed solid) of the first seed. Uses Debian's python3-matplotlib.

usage: plot_closed_loop.py OUT_DIR   (reads ticks.csv, residual_by_node.csv, log_distributed.csv,
                                      log_centralised.csv)
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COLORS = {"distributed": "tab:blue", "centralised": "tab:orange"}


def read(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def finite(x):
    try:
        v = float(x)
    except ValueError:
        return None
    return v if math.isfinite(v) else None


def save(fig, ax, path, xlabel, ylabel):
    """Labels, a legend and the PNG of a one-axes figure."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)


def main(out):
    ticks = read(os.path.join(out, "ticks.csv"))
    labels = [m for m in ("distributed", "centralised") if any(t["mpc"] == m for t in ticks)]

    fig, ax = plt.subplots(figsize=(6, 3.6))
    for m in labels:
        vals = [v for v in (finite(t["slowest_ms"]) for t in ticks if t["mpc"] == m) if v is not None]
        if vals:
            ax.hist(vals, bins=40, weights=[1.0 / len(vals)] * len(vals), alpha=0.6, color=COLORS[m],
                    label="%s (median %.2f ms)" % (m, sorted(vals)[len(vals) // 2]))
    save(fig, ax, os.path.join(out, "solve_time_histogram.png"), "solve time per MPC tick (slowest subsystem) [ms]", "relative frequency")

    fig, ax = plt.subplots(figsize=(6, 3.6))
    rows = [t for t in ticks if t["mpc"] == "distributed"]
    by_time = {}
    for t in rows:
        v = finite(t["residual"])
        if v is not None and v > 0:
            by_time.setdefault(float(t["time"]), []).append(v)
    times = sorted(by_time)
    if times:
        med = [sorted(by_time[t])[len(by_time[t]) // 2] for t in times]
        lo = [sorted(by_time[t])[int(0.1 * (len(by_time[t]) - 1))] for t in times]
        hi = [sorted(by_time[t])[int(0.9 * (len(by_time[t]) - 1))] for t in times]
        ax.fill_between(times, lo, hi, color="tab:blue", alpha=0.3, label="10-90 % over seeds")
        ax.plot(times, med, color="tab:blue", label="median")
        ax.set_yscale("log")
    save(fig, ax, os.path.join(out, "residual_over_time.png"), "time [s]", "$||r||_2$ (distributed MPC)")

    # Where along the horizon the subsystems disagree: rms over all ticks and seeds of each
    # node's residual (the newest nodes have had the fewest ADMM iterations).
    by_node_path = os.path.join(out, "residual_by_node.csv")
    if os.path.exists(by_node_path):
        by_node = read(by_node_path)
        fig, ax = plt.subplots(figsize=(6, 3.6))
        for m in sorted({r["mpc"] for r in by_node}):
            pts = [(finite(r["time_ahead"]), finite(r["rms_residual"])) for r in by_node if r["mpc"] == m]
            pts = [(t, v) for t, v in pts if t is not None and v is not None and v > 0]
            if pts:
                ax.plot([t for t, _ in pts], [v for _, v in pts], "o-", ms=3, color=COLORS.get(m, "tab:blue"),
                        label=m)
        ax.set_yscale("log")
        save(fig, ax, os.path.join(out, "residual_along_horizon.png"), "node's time ahead of the tick [s]", "rms $||r_k||_2$ over ticks and seeds")

    logs = {}
    for m in labels:
        path = os.path.join(out, "log_%s.csv" % m)
        if os.path.exists(path):
            logs[m] = read(path)
    if logs:
        joints = [k[2:] for k in next(iter(logs.values()))[0] if k.startswith("q_")]
        cols = 3
        rows_n = (len(joints) + cols - 1) // cols
        fig, axes = plt.subplots(rows_n, cols, figsize=(3.2 * cols, 2.4 * rows_n), squeeze=False)
        for i, j in enumerate(joints):
            ax = axes[i // cols][i % cols]
            for m, log in logs.items():
                ax.plot([float(r["q_" + j]) for r in log], [float(r["dq_" + j]) for r in log],
                        "--" if m == "centralised" else "-", color=COLORS[m], lw=0.7, label=m)
            ax.set_title(j, fontsize=8)
            ax.tick_params(labelsize=6)
        for i in range(len(joints), rows_n * cols):
            axes[i // cols][i % cols].axis("off")
        axes[0][0].legend(fontsize=6)
        fig.supxlabel("q [rad]")
        fig.supylabel("dq [rad/s]")
        fig.tight_layout()
        fig.savefig(os.path.join(out, "phase_plots.png"), dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
