"""The examples in examples/python run on the shipped files and say what they found."""
import os
import subprocess
import sys

from conftest import CONFIGS, SOURCE

EXAMPLES = SOURCE / "examples" / "python"


def run(script, *args):
    ran = subprocess.run([sys.executable, str(EXAMPLES / script), *map(str, args)], capture_output=True, text=True,
                         env=dict(os.environ, MPLBACKEND="Agg"))
    assert ran.returncode == 0, ran.stdout + ran.stderr
    return ran.stdout


def test_validate_robot():
    out = run("validate_robot.py", CONFIGS / "robots" / "quadruped_arm.urdf", "--samples", "5")
    assert out.strip().endswith("passed") and "mass_matrix" in out


def test_solve_and_plot(tmp_path):
    figure = tmp_path / "trot.png"
    out = run("solve_and_plot.py", CONFIGS / "problems" / "quadruped_stand.toml", "--out", figure)
    assert out.startswith("converged") and figure.stat().st_size > 10_000


def test_compare_backends():
    out = run("compare_backends.py", CONFIGS / "problems" / "quadruped_stand.toml", "sqp", "ipopt")
    rows = [line.split() for line in out.splitlines()[1:3]]
    assert [r[0] for r in rows] == ["sqp", "ipopt"] and all(r[1] == "converged" for r in rows), out


def test_closed_loop(tmp_path):
    figure, picture = tmp_path / "loop.png", tmp_path / "last.png"
    out = run("closed_loop.py", CONFIGS / "scenarios" / "quadruped_trot_push.toml", "--duration", "0.5",
              "--out", figure, "--picture", picture)
    assert out.startswith("ran to the end; 49 ticks, 0 failed"), out
    assert figure.stat().st_size > 10_000 and picture.stat().st_size > 10_000
