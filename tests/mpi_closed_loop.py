#!/usr/bin/env python3
"""The closed loop over MPI (dwmpc sim --transport mpi under mpirun --oversubscribe).

Usage: mpi_closed_loop.py CASE DWMPC SOURCE_DIR WORK_DIR, CASE one of
  identical    the quadruped-with-arm run, one process per subsystem, gives the states of
               the threaded run for the same seed to the last digit
  prices       front/back with exchanged sensitivities over two processes, the same
  rank_dies    a process killed mid-run: the others stop, naming the subsystem they waited for
  misuse       more processes than subsystems, or mpirun without --transport mpi: refused
Exits 1 with what differed.
"""
import csv
import os
import shutil
import subprocess
import sys
import time

case, dwmpc, source, work = sys.argv[1:5]
os.makedirs(work, exist_ok=True)
env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
MPIRUN = ["mpirun", "--oversubscribe"]


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def run(args, timeout=600):
    start = time.monotonic()
    p = subprocess.run(args, env=env, capture_output=True, text=True, timeout=timeout)
    print("$ " + " ".join(args) + f"  (rc {p.returncode}, {time.monotonic() - start:.1f} s)")
    return p


def sim(scenario, out, duration, processes=None, extra=()):
    args = [dwmpc, "sim", "--scenario", scenario, "--duration", str(duration), "--seed", "3", "--out", out]
    if processes:
        args = MPIRUN + ["-np", str(processes)] + args + ["--transport", "mpi"]
    return run(args + list(extra))


def states(log):
    """Every column of log.csv but the timings, per row."""
    with open(log) as f:
        rows = list(csv.reader(f))
    keep = [i for i, name in enumerate(rows[0]) if "ms" not in name]
    return [rows[0][i] for i in keep], [[r[i] for i in keep] for r in rows[1:]]


def same_states(scenario, duration, processes, label):
    threaded, over_mpi = os.path.join(work, label + "_threads"), os.path.join(work, label + "_mpi")
    for d in (threaded, over_mpi):
        shutil.rmtree(d, ignore_errors=True)
    a = sim(scenario, threaded, duration)
    b = sim(scenario, over_mpi, duration, processes)
    if a.returncode != 0 or b.returncode != 0:
        fail(f"a run failed:\n{a.stdout}{a.stderr}\n{b.stdout}{b.stderr}")
    if f"mpi, {processes} processes" not in b.stdout:
        fail("the MPI run's summary does not name its transport:\n" + b.stdout)
    header, rows_a = states(os.path.join(threaded, "log.csv"))
    _, rows_b = states(os.path.join(over_mpi, "log.csv"))
    if len(rows_a) != len(rows_b) or len(rows_a) < 100:
        fail(f"{len(rows_a)} rows threaded, {len(rows_b)} over MPI")
    for step, (ra, rb) in enumerate(zip(rows_a, rows_b)):
        for name, x, y in zip(header, ra, rb):
            if x != y:
                fail(f"physics step {step}: {name} is {x} threaded and {y} over MPI")
    print(f"{len(rows_a)} physics steps x {len(header)} columns identical")


if case == "identical":
    same_states(os.path.join(source, "configs/scenarios/quadruped_arm_spiral.toml"), 0.6, 3, "arm")
elif case == "prices":
    # The shipped trot scenario with the split's exchanged sensitivities (its own file's paths
    # made absolute so that it can live in the work directory).
    scenario_dir = os.path.join(source, "configs/scenarios")
    with open(os.path.join(scenario_dir, "quadruped_trot_push.toml")) as f:
        text = f.read()
    if "exchange_sensitivities = false" not in text:
        fail("the trot scenario no longer sets exchange_sensitivities = false: update this test")
    text = text.replace("exchange_sensitivities = false", "exchange_sensitivities = true")
    text = text.replace('"../', '"' + os.path.dirname(scenario_dir) + "/")
    scenario = os.path.join(work, "trot_with_prices.toml")
    with open(scenario, "w") as f:
        f.write(text)
    same_states(scenario, 0.5, 2, "prices")
elif case == "rank_dies":
    out = os.path.join(work, "rank_dies")
    p = sim(os.path.join(source, "configs/scenarios/quadruped_arm_spiral.toml"), out, 1.0, 3,
            ["--fault", "hind:kill@10"])
    text = p.stdout + p.stderr
    print(text)
    if p.returncode == 0:
        fail("the job succeeded with a process killed")
    for expected in ("MPC tick 10 at t = 0.1", "rank 0 (arm)", "waiting for subsystem 'hind' (rank 2)",
                     "rank 1 (front)"):
        if expected not in text:
            fail(f"the output does not say '{expected}'")
elif case == "misuse":
    scenario = os.path.join(source, "configs/scenarios/quadruped_trot_push.toml")
    central = os.path.join(source, "configs/splits/centralized.toml")
    p = sim(scenario, os.path.join(work, "misuse"), 0.2, 2, ["--split", central])
    if p.returncode == 0 or "2 processes for a split of 1 subsystem (whole_body)" not in p.stdout + p.stderr:
        fail("two processes for one subsystem were not refused as expected:\n" + p.stdout + p.stderr)
    p = run(MPIRUN + ["-np", "2", dwmpc, "sim", "--scenario", scenario, "--duration", "0.2", "--out",
                      os.path.join(work, "misuse")])
    if p.returncode == 0 or "add --transport mpi" not in p.stdout + p.stderr:
        fail("mpirun without --transport mpi was not refused:\n" + p.stdout + p.stderr)
else:
    fail("unknown case " + case)
print("PASS")
