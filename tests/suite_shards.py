#!/usr/bin/env python3
"""A suite in shards gives the suite of one process; so does a push study over MPI.

Usage: suite_shards.py DWMPC SOURCE_DIR WORK_DIR
Runs a short suite in one process, as two shards merged with --merge, and as two MPI
processes (--shard mpi); runs.csv, ticks.csv, residual_by_node.csv and run 0's logs must
agree in every column but the timings (which differ between any two executions). Then the
merge's refusals: a missing shard, a shard of another suite, a shard cut short.
"""
import csv
import os
import shutil
import subprocess
import sys

dwmpc, source, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
TIMING = {"median_slowest_ms", "median_wall_ms", "deadline_misses", "on_time", "slowest_ms", "wall_ms"}
SUITE = ["--scenario", os.path.join(source, "configs/scenarios/quadruped_trot_push.toml"), "--baseline",
         os.path.join(source, "configs/splits/centralized.toml"), "--runs", "3", "--duration", "0.4",
         "--no-plots"]


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(args, expect_ok=True):
    p = subprocess.run(args, env=env, capture_output=True, text=True, timeout=900)
    print("$ " + " ".join(args) + f"  (rc {p.returncode})")
    if expect_ok and p.returncode != 0:
        fail(p.stdout + p.stderr)
    return p


def table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    keep = [i for i, name in enumerate(rows[0])
            if name not in TIMING and not name.endswith("_ms") and "_ms_" not in name]
    return [[r[i] for i in keep] for r in rows]


def out(name):
    return os.path.join(work, name)


run([dwmpc, "suite"] + SUITE + ["--out", out("one")])
run([dwmpc, "suite"] + SUITE + ["--shard", "0/2", "--out", out("a")])
run([dwmpc, "suite"] + SUITE + ["--shard", "1/2", "--out", out("b")])
shard0, shard1 = out("a/shard_0_of_2.runs"), out("b/shard_1_of_2.runs")
run([dwmpc, "suite", "--merge", shard0, shard1, "--out", out("merged"), "--no-plots"])
run(["mpirun", "--oversubscribe", "-np", "2", dwmpc, "suite"] + SUITE + ["--shard", "mpi", "--out", out("mpi")])

for name in ("runs.csv", "ticks.csv", "residual_by_node.csv", "log_distributed.csv", "log_centralised.csv"):
    reference = table(os.path.join(out("one"), name))
    if len(reference) < 4:
        fail(f"{name} of the single run has {len(reference)} rows")
    for other in ("merged", "mpi"):
        if table(os.path.join(out(other), name)) != reference:
            fail(f"{other}/{name} differs from the single process's")
    print(f"{name}: {len(reference)} rows agree")

# Refusals, each naming what is wrong.
p = run([dwmpc, "suite", "--merge", shard0, "--out", out("refused")], expect_ok=False)
if p.returncode == 0 or "shard 1 of 2 is missing" not in p.stdout + p.stderr:
    fail("a missing shard was not refused:\n" + p.stdout + p.stderr)
other_suite = out("other.runs")
with open(shard1) as f, open(other_suite, "w") as g:
    g.write(f.read().replace("\nruns 3\n", "\nruns 4\n", 1))
p = run([dwmpc, "suite", "--merge", shard0, other_suite, "--out", out("refused")], expect_ok=False)
if p.returncode == 0 or "is from another suite" not in p.stdout + p.stderr:
    fail("a shard of another suite was not refused:\n" + p.stdout + p.stderr)
cut = out("cut.runs")
with open(shard1) as f, open(cut, "w") as g:
    g.write(f.read()[:-200])
p = run([dwmpc, "suite", "--merge", shard0, cut, "--out", out("refused")], expect_ok=False)
if p.returncode == 0 or "cut short" not in p.stdout + p.stderr:
    fail("a shard cut short was not refused:\n" + p.stdout + p.stderr)

# The push study's bisections over three MPI processes (four bisections: one process takes two).
study = ["study", "pushes", "--scenario", os.path.join(source, "configs/scenarios/quadruped_trot_push.toml"),
         "--baseline", os.path.join(source, "configs/splits/centralized.toml"), "--seeds", "1", "--directions",
         "2", "--steps", "1", "--max-velocity-change", "2", "--after", "1", "--no-plots"]
run([dwmpc] + study + ["--out", out("pushes_one")])
run(["mpirun", "--oversubscribe", "-np", "3", dwmpc] + study + ["--shard", "mpi", "--out", out("pushes_mpi")])
for name in ("pushes.csv", "runs.csv", "summary.md"):
    with open(os.path.join(out("pushes_one"), name)) as f, open(os.path.join(out("pushes_mpi"), name)) as g:
        one, over_mpi = f.read(), g.read()
    if one != over_mpi or one.count("\n") < 3:
        fail(f"study pushes: {name} over MPI differs from one process's:\n{one}\n---\n{over_mpi}")
    print(f"study pushes {name}: identical")
print("PASS")
