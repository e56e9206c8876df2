#!/usr/bin/env python3
"""What calling the MPC from Python costs: one tick through dwmpc.Mpc.step against the same
tick in C++.

Both measures run the same ticks: a fresh MPC of the scenario, its first plan at rest at
the standing pose, then TICKS ticks with that pose at rest as the measured state while the
gait moves on; REPETITIONS such runs.

1. Per tick, in one process: the wall time of mpc.step seen from Python against the time
   the same call spent in C++ (last_tick["tick_seconds"]: the tick and its command, timed
   inside the binding). Their ratio is the binding's overhead on exactly that tick, free of
   the machine's drift; reported as the median over repetitions of sum(Python)/sum(C++).
2. Across processes: Google Benchmark's BM_MpcTick (bench_mpc_tick, the median over as many
   repetitions) against a plain Python loop's mean tick (the median over as many
   repetitions), in rounds of C++, Python, Python, C++.
   On a shared virtual machine the speed drifts between processes by tens of percent, so
   this one checks that the two loops do the same work, not the last percent.

    PYTHONPATH=build/python python3 bench/python_tick_overhead.py --bench build/bench/bench_mpc_tick
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import dwmpc

SCENARIOS = {"trot": "quadruped_trot_push.toml", "arm": "quadruped_arm_spiral.toml"}
TICKS = 300  # as bench_mpc_tick's kTicks
REPETITIONS = 3


def python_ticks(scenario):
    """Per repetition: (the mean tick seen from Python [ms], sum(Python) / sum(C++), the median
    per-tick difference [us])."""
    out = []
    for _ in range(REPETITIONS):
        mpc = dwmpc.Mpc(scenario)
        q, v = mpc.nominal_q, np.zeros(mpc.model.nv)
        period = mpc.period
        seen, inside = [], []
        for k in range(1, TICKS + 1):
            start = time.perf_counter()
            mpc.step(k * period, q, v)
            seen.append(time.perf_counter() - start)
            inside.append(mpc.last_tick["tick_seconds"])
        seen, inside = np.array(seen), np.array(inside)
        out.append((1e3 * seen.mean(), seen.sum() / inside.sum(), 1e6 * np.median(seen - inside)))
    return out


def python_loop_ms(scenario):
    """The mean tick [ms] of a plain Python loop (nothing read back), median over repetitions."""
    means = []
    for _ in range(REPETITIONS):
        mpc = dwmpc.Mpc(scenario)
        q, v = mpc.nominal_q, np.zeros(mpc.model.nv)
        period = mpc.period
        start = time.perf_counter()
        for k in range(1, TICKS + 1):
            mpc.step(k * period, q, v)
        means.append(1e3 * (time.perf_counter() - start) / TICKS)
    return statistics.median(means)


def cpp_tick_ms(bench, name):
    with tempfile.NamedTemporaryFile(suffix=".json") as out:
        subprocess.run([bench, f"--benchmark_filter=BM_MpcTick/{name}/", f"--benchmark_repetitions={REPETITIONS}",
                        "--benchmark_report_aggregates_only=true", f"--benchmark_out={out.name}",
                        "--benchmark_out_format=json"], capture_output=True, text=True, check=True)
        with open(out.name) as f:
            results = json.load(f)
    for b in results["benchmarks"]:
        if b.get("aggregate_name") == "median":
            return b["real_time"]  # milliseconds (the benchmark's unit)
    raise RuntimeError(f"{bench}: no median for BM_MpcTick/{name}")


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--bench", default="build/bench/bench_mpc_tick", help="the C++ benchmark program")
    parser.add_argument("--configs", default="configs", help="the configs directory")
    parser.add_argument("--rounds", type=int, default=6, help="rounds of C++, Python, Python, C++ (default 6)")
    args = parser.parse_args()
    paths = {name: os.path.join(args.configs, "scenarios", file) for name, file in SCENARIOS.items()}

    print("1. per tick, one process: the step seen from Python against its time in C++")
    print("scenario  Python ms/tick  Python/C++ (median, range)  overhead us/tick")
    for name, path in paths.items():
        runs = python_ticks(path)
        ratios = [r[1] for r in runs]
        print(f"{name:8}  {statistics.median(r[0] for r in runs):14.3f}  "
              f"{statistics.median(ratios):.4f} ({min(ratios):.4f}-{max(ratios):.4f})      "
              f"{statistics.median(r[2] for r in runs):10.1f}", flush=True)

    print("\n2. across processes: BM_MpcTick against the Python loop, alternated")
    print("scenario  round  C++ ms/tick  Python ms/tick  Python/C++")
    ratios = {name: [] for name in SCENARIOS}
    for r in range(1, args.rounds + 1):
        for name, path in paths.items():
            cpp = [cpp_tick_ms(args.bench, name)]
            py = [python_loop_ms(path) for _ in range(2)]
            cpp.append(cpp_tick_ms(args.bench, name))
            ratio = sum(py) / sum(cpp)
            ratios[name].append(ratio)
            print(f"{name:8}  {r:5}  {statistics.mean(cpp):11.3f}  {statistics.mean(py):14.3f}  {ratio:10.3f}",
                  flush=True)
    for name, values in ratios.items():
        print(f"{name}: median over {len(values)} rounds {statistics.median(values):.3f} "
              f"(range {min(values):.3f}-{max(values):.3f})")


if __name__ == "__main__":
    sys.exit(main())
