#!/usr/bin/python3
"""How the split's advantage grows with the robot: per MPC tick, the centralised MPC against
the distributed one (its slowest subsystem's CPU time and the tick's wall clock) for the
quadruped, the quadruped with an arm and the humanoid, each a short closed-loop run of
`dwmpc sim` with the same horizon (50 nodes of 0.01 s), two linearisations per tick and a tick
per node (100 Hz); the centralised and distributed runs alternate, `--repeats` times, so that
the machine's drift falls on both. Uses Debian's python3-matplotlib.

usage: scaling_study.py --dwmpc build/apps/dwmpc --talos DIR [--duration 2] [--repeats 2] --out OUT
  DIR: `dwmpc robot init` of ../shared/reference/robots/talos_reduced_box.urdf (walk_push.toml:
  nodes = 50, dt = 0.01 there). Writes OUT/scaling.csv and OUT/scaling.png.
"""
import argparse
import csv
import json
import os
import re
import statistics
import subprocess
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def cases(source, talos):
    c = os.path.join(source, "configs")
    return [
        # robot, degrees of freedom, subsystems of the scenario's split, scenario, centralised split
        ("quadruped", 18, 2, f"{c}/scenarios/quadruped_trot_push.toml", f"{c}/splits/centralized.toml"),
        ("quadruped + arm", 24, 3, f"{c}/scenarios/quadruped_arm_spiral.toml", f"{c}/splits/centralized.toml"),
        ("humanoid (Talos)", 38, 3, f"{talos}/walk_push.toml", f"{talos}/split_centralized.toml"),
    ]


def twoIterations(scenario, out):
    """A copy of the scenario in out with two linearisations per tick at 100 Hz (the arm spiral
    ships one; the humanoid's files three at 50 Hz) and its paths made absolute."""
    folder = os.path.dirname(os.path.abspath(scenario))
    text = open(scenario).read()
    text = re.sub(r'^(problem|split|mjcf)\s*=\s*"([^"]+)"',
                  lambda m: f'{m.group(1)} = "{os.path.join(folder, m.group(2))}"', text, flags=re.M)
    text = re.sub(r"^(iterations_per_tick|mpc_rate)\s*=.*$", "", text, flags=re.M)
    text = text.replace("[scenario]\n", "[scenario]\niterations_per_tick = 2\nmpc_rate = 100.0\n", 1)
    path = os.path.join(out, os.path.basename(scenario))
    with open(path, "w") as f:
        f.write(text)
    return path


def run(dwmpc, scenario, split, duration, out):
    cmd = [dwmpc, "sim", "--scenario", scenario, "--duration", str(duration), "--json", "--out", out]
    if split:
        cmd += ["--split", split]
    done = subprocess.run(cmd, capture_output=True, text=True)
    if done.returncode != 0:
        sys.exit(f"failed ({done.returncode}): {' '.join(cmd)}\n{done.stderr[-2000:]}")
    return json.loads(done.stdout)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--dwmpc", required=True)
    ap.add_argument("--talos", required=True, help="robot init folder of Talos (walk_push.toml)")
    ap.add_argument("--duration", type=float, default=2.0)
    ap.add_argument("--repeats", type=int, default=2)
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    source = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    os.makedirs(a.out, exist_ok=True)
    rows = []
    for robot, dof, subsystems, shipped, central in cases(source, a.talos):
        scenario = twoIterations(shipped, a.out)
        measured = {"distributed": [], "centralised": []}
        for r in range(a.repeats):
            for mpc, s in (("distributed", None), ("centralised", central)):
                j = run(a.dwmpc, scenario, s, a.duration, os.path.join(a.out, f"run_{len(rows)}_{mpc}_{r}"))
                measured[mpc].append((j["solve_ms"]["median"], j["wall_ms_median"]))
                print(f"{robot:18s} {mpc:12s} repeat {r + 1}: slowest {j['solve_ms']['median']:.2f} ms, "
                      f"wall {j['wall_ms_median']:.2f} ms, failed ticks {j['failed_ticks']}", flush=True)
        d_slow = statistics.median(m[0] for m in measured["distributed"])
        d_wall = statistics.median(m[1] for m in measured["distributed"])
        c_slow = statistics.median(m[0] for m in measured["centralised"])
        rows.append({"robot": robot, "dof": dof, "subsystems": subsystems, "centralised_ms": c_slow, "distributed_slowest_ms": d_slow,
                     "distributed_wall_ms": d_wall, "speedup_slowest": c_slow / d_slow,
                     "speedup_wall": c_slow / d_wall})
    with open(os.path.join(a.out, "scaling.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    fig, (left, right) = plt.subplots(1, 2, figsize=(10, 4))
    dof = [r["dof"] for r in rows]
    left.plot(dof, [r["centralised_ms"] for r in rows], "o-", label="centralised")
    left.plot(dof, [r["distributed_slowest_ms"] for r in rows], "s-", label="distributed, slowest subsystem")
    left.plot(dof, [r["distributed_wall_ms"] for r in rows], "^--", label="distributed, wall (2 cores)")
    for r in rows:
        left.annotate(r["robot"], (r["dof"], r["centralised_ms"]), textcoords="offset points", xytext=(4, 4))
    left.set_xlabel("degrees of freedom")
    left.set_ylabel("MPC tick, median [ms]")
    left.set_yscale("log")
    left.legend()
    left.grid(True, which="both", alpha=0.3)
    names = [f"{r['robot']}\n{r['subsystems']} subsystems" for r in rows]
    right.bar(names, [r["speedup_slowest"] for r in rows], label="slowest subsystem")
    right.plot(names, [r["speedup_wall"] for r in rows], "k^", label="wall")
    right.set_ylabel("centralised / distributed")
    right.legend()
    right.grid(True, axis="y", alpha=0.3)
    fig.suptitle("Per MPC tick: 50 nodes of 0.01 s, two linearisations")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "scaling.png"), dpi=120)
    print(f"wrote {a.out}/scaling.csv, scaling.png")


if __name__ == "__main__":
    main()
