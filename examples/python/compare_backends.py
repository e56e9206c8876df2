#!/usr/bin/env python3
"""Compare backends on one problem: status, iterations, cost, violation and time, each
solve from the same standing guess.

    PYTHONPATH=build/python python3 examples/python/compare_backends.py configs/problems/quadruped_stand.toml sqp ipopt
"""
import argparse
import sys

import dwmpc


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("problem", help="a problem file (configs/problems/*.toml)")
    parser.add_argument("backends", nargs="+", help=f"backend names (found: {', '.join(n for n, _ in dwmpc.backends())})")
    args = parser.parse_args()
    problem = dwmpc.Problem.from_toml(args.problem)
    print(f"{'backend':8s} {'status':18s} {'iterations':>10s} {'cost':>16s} {'violation':>10s} {'time [s]':>9s}")
    costs = {}
    for name in args.backends:
        stats, _ = dwmpc.Solver(problem, name).solve()
        costs[name] = stats["cost"]
        print(f"{name:8s} {stats['status']:18s} {stats['iterations']:10d} {stats['cost']:16.10g} "
              f"{stats['violation']:10.1e} {stats['total_seconds']:9.3f}")
    first = args.backends[0]
    for name in args.backends[1:]:
        print(f"relative cost difference {name} - {first}: {(costs[name] - costs[first]) / abs(costs[first]):.1e}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
