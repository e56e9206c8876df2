#!/usr/bin/env python3
"""Validate a robot's URDF from Python: its dimensions, and our dynamics against MuJoCo's
and the step derivatives against finite differences (what `dwmpc model check` does).

    PYTHONPATH=build/python python3 examples/python/validate_robot.py configs/robots/quadruped.urdf
"""
import argparse
import sys

import dwmpc


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("urdf", help="the robot's URDF")
    parser.add_argument("--samples", type=int, default=100, help="random states to compare at (default 100)")
    args = parser.parse_args()
    model = dwmpc.RobotModel.from_urdf(args.urdf)
    print(model)
    print(f"  mass {model.total_mass:.3f} kg, joints: {', '.join(model.joint_names)}")
    r = dwmpc.check_model(args.urdf, samples=args.samples)
    for key in ("mass_matrix", "bias", "jacobian", "kinematics"):
        print(f"  {key:12s} worst relative error against MuJoCo {r[key]:.2e} (bound {r['dynamics_bound']:.0e})")
    for key in ("step_dx", "step_du"):
        print(f"  {key:12s} worst relative error against differences {r[key]:.2e} (bound {r['derivative_bound']:.0e})")
    print("passed" if r["passed"] else "FAILED")
    return 0 if r["passed"] else 1


if __name__ == "__main__":
    sys.exit(main())
