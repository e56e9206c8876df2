#!/usr/bin/env python3
"""Run a scenario's closed loop from Python, as `dwmpc sim` does, and plot the base
velocity against the command; optionally a picture of the last state, rendered headless.

    PYTHONPATH=build/python python3 examples/python/closed_loop.py \\
        configs/scenarios/quadruped_trot_push.toml --duration 2 --out trot_loop.png

The loop is the command line's: MuJoCo at its step, an MPC tick at the scenario's rate,
the plan played between ticks, the joint PD law of dwmpc.joint_torques and the seeded
pushes. With the same --seed its states equal `dwmpc sim`'s log.csv bit for bit.
"""
import argparse
import sys

import numpy as np

import dwmpc


def run_closed_loop(mpc, duration, seed=1, progress=False):
    """The closed loop of mpc over duration [s]: a dict of per-step arrays (t, q, v, tau)
    and per-tick records (tick_t, residual, failed), and why it ended early (or None)."""
    sim = mpc.simulator()
    kp, kd = mpc.joint_gains(sim)
    pushes = mpc.pushes(duration, seed)
    h = sim.timestep
    every = max(1, round(mpc.period / h))
    steps = round(duration / h)
    nominal_height = mpc.nominal_q[2]
    out = {"t": [], "q": [], "v": [], "tau": [], "tick_t": [], "residual": [], "failed": [], "ended": None}
    for i in range(steps):
        t = i * h
        q, v = sim.state()
        if not (np.isfinite(q).all() and np.isfinite(v).all()):
            out["ended"] = f"the simulated state is not finite at {t:.3f} s"
            break
        if i % every == 0 and i > 0:  # the first plan was made before the clock ran
            command = mpc.step(t, q, v)
            tick = mpc.last_tick
            out["tick_t"].append(t)
            out["residual"].append(tick["residual"])
            out["failed"].append(tick["failed"])
            if progress and len(out["tick_t"]) % 50 == 0:
                print(f"  {t:6.2f} s  residual {tick['residual']:.2e}  {tick['status']}", file=sys.stderr)
        else:
            command = mpc.command_at(t)
        tau = dwmpc.joint_torques(kp, kd, command, q, v)
        sim.set_joint_torques(tau)
        sim.set_trunk_force(pushes.at(t))
        diverged = sim.step()
        out["t"].append(t)
        out["q"].append(q)
        out["v"].append(v)
        out["tau"].append(sim.applied_joint_torques())
        if diverged:
            out["ended"] = f"MuJoCo diverged at {t:.3f} s: {diverged}"
            break
        if q[2] < 0.5 * nominal_height:
            out["ended"] = f"fell at {t:.3f} s: trunk below half its standing height"
            break
    for key in ("t", "q", "v", "tau", "tick_t", "residual", "failed"):
        out[key] = np.array(out[key])
    out["simulator"] = sim
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("scenario", help="a scenario file (configs/scenarios/*.toml)")
    parser.add_argument("--split", default=None, help="a split file instead of the scenario's "
                        "(configs/splits/centralized.toml: the centralised MPC)")
    parser.add_argument("--duration", type=float, default=None, help="simulated seconds (default: the scenario's)")
    parser.add_argument("--seed", type=int, default=1, help="the pushes' seed, as dwmpc sim --seed (default 1)")
    parser.add_argument("--out", default="closed_loop.png", help="the velocity figure (default closed_loop.png)")
    parser.add_argument("--picture", default=None, help="a PNG of the last state, rendered headless")
    args = parser.parse_args()

    mpc = dwmpc.Mpc(args.scenario, args.split)
    duration = args.duration if args.duration is not None else mpc.duration
    print(f"{mpc.scenario}: {len(mpc.subsystems)} subsystem(s) {', '.join(mpc.subsystems)}, "
          f"{duration:g} s, seed {args.seed}", file=sys.stderr)
    run = run_closed_loop(mpc, duration, args.seed, progress=True)
    t, v = run["t"], run["v"]
    after = t >= min(1.0, t[-1])
    command = mpc.commanded_velocity
    print(f"{'ended early: ' + run['ended'] if run['ended'] else 'ran to the end'}; "
          f"{len(run['tick_t'])} ticks, {int(run['failed'].sum())} failed; "
          f"residual median {np.median(run['residual']):.2e}; "
          f"forward velocity {v[after, 0].mean():.3f} m/s (command {command[0]:.3f})")

    import matplotlib
    matplotlib.use("Agg")  # headless: write files
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(8, 4))
    ax.plot(t, v[:, 0], label="vx [m/s]", linewidth=0.8)
    ax.plot(t, v[:, 1], label="vy [m/s]", linewidth=0.8)
    ax.axhline(command[0], color="k", linestyle="--", linewidth=0.8, label="commanded vx")
    pushes = mpc.pushes(duration, args.seed).pushes
    for p in pushes:
        if p.begin < t[-1]:
            ax.axvspan(p.begin, p.end, color="tab:red", alpha=0.2)
    ax.set_xlim(0.0, t[-1])
    ax.set_xlabel("time [s]")
    ax.set_ylabel("base velocity [m/s]")
    ax.set_title(f"{mpc.scenario.split('/')[-1]}: {', '.join(mpc.subsystems)} (pushes shaded)")
    ax.legend(fontsize="small")
    fig.tight_layout()
    fig.savefig(args.out, dpi=120)
    print(f"wrote {args.out}")
    if args.picture:
        image = dwmpc.Renderer(run["simulator"], 640, 480).render()  # (480, 640, 3) uint8
        plt.imsave(args.picture, image)
        print(f"wrote {args.picture}")


if __name__ == "__main__":
    main()
