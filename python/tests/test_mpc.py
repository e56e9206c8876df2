"""The MPC of a scenario from Python: a closed loop written in Python follows `dwmpc sim`
bit for bit, the consensus report and plans read back, bad input raises the C++ messages,
and the headless renderer gives NumPy images."""
import csv
import pydoc
import subprocess
import sys
import threading
import time

import numpy as np
import pytest

import dwmpc
from conftest import CONFIGS, SOURCE

sys.path.insert(0, str(SOURCE / "examples" / "python"))
from closed_loop import run_closed_loop  # noqa: E402  the example's loop is the one tested

SCENARIOS = CONFIGS / "scenarios"


def logged_states(path):
    """(q, v) per physics step from a `dwmpc sim` log.csv, in dwmpc's order."""
    with open(path) as f:
        rows = list(csv.reader(f))
    header = rows[0]
    nj = sum(1 for c in header if c.startswith("q_"))
    data = np.array([[float(x) for x in row[:14 + 2 * nj]] for row in rows[1:]])
    q = np.hstack([data[:, 1:8], data[:, 14:14 + nj]])
    v = np.hstack([data[:, 8:14], data[:, 14 + nj:14 + 2 * nj]])
    return q, v


@pytest.mark.parametrize("scenario,split,duration", [
    ("quadruped_trot_push.toml", None, 1.7),                             # two subsystems, a push
    ("quadruped_arm_spiral.toml", None, 0.6),                            # three, an end-effector path
    ("quadruped_trot_push.toml", CONFIGS / "splits" / "centralized.toml", 0.6),  # the centralised MPC
])
def test_a_loop_in_python_follows_dwmpc_sim(cli, tmp_path, scenario, split, duration):
    seed = 3
    mpc = dwmpc.Mpc(str(SCENARIOS / scenario), None if split is None else str(split))
    run = run_closed_loop(mpc, duration, seed)
    assert run["ended"] is None, run["ended"]
    args = [cli, "sim", "--scenario", str(SCENARIOS / scenario), "--duration", str(duration), "--seed", str(seed),
            "--out", str(tmp_path)]
    if split is not None:
        args += ["--split", str(split)]
    subprocess.run(args, capture_output=True, text=True, check=True)
    q, v = logged_states(tmp_path / "log.csv")
    assert run["q"].shape == q.shape and run["v"].shape == v.shape
    if scenario == "quadruped_trot_push.toml" and split is None:  # the pushes are part of what is compared
        assert any(p.begin < duration for p in mpc.pushes(duration, seed).pushes)
    # The log carries the state to the last bit: equal, not close.
    assert np.array_equal(run["q"], q), np.abs(run["q"] - q).max()
    assert np.array_equal(run["v"], v), np.abs(run["v"] - v).max()
    assert len(run["tick_t"]) == round(duration * 1 / mpc.period) - 1 and not run["failed"].any()


def test_the_joint_law_is_the_pd_of_the_command():
    rng = np.random.default_rng(1)
    kp, kd, tau_ff, q_des, dq_des = (rng.normal(size=12) for _ in range(5))
    q, v = rng.normal(size=19), rng.normal(size=18)
    tau = dwmpc.joint_torques(kp, kd, (tau_ff, q_des, dq_des), q, v)
    np.testing.assert_allclose(tau, tau_ff + kp * (q_des - q[7:]) + kd * (dq_des - v[6:]), rtol=1e-14, atol=1e-14)
    with pytest.raises(ValueError, match=r"kd: expected 12 entries \(one gain per moving joint\), got 3"):
        dwmpc.joint_torques(kp, kd[:3], (tau_ff, q_des, dq_des), q, v)


def test_ticks_report_the_consensus_and_the_plans():
    mpc = dwmpc.Mpc(str(SCENARIOS / "quadruped_trot_push.toml"))
    assert mpc.subsystems == ["front", "hind"] and mpc.period == pytest.approx(0.01)
    assert mpc.last_tick is None
    assert mpc.start_report["iterations"] == 30 and len(mpc.start_report["residual_history"]) == 30
    q, v = mpc.nominal_q, np.zeros(mpc.model.nv)
    tau_ff, q_des, dq_des = mpc.step(0.01, q, v)
    assert tau_ff.shape == q_des.shape == dq_des.shape == (12,)
    tick = mpc.last_tick
    assert tick["status"] == "iteration taken" and not tick["failed"]
    assert set(tick["subsystem_seconds"]) == {"front", "hind"}
    # The node residuals' squares sum to the residual's (ConsensusIteration).
    assert np.sqrt(np.sum(np.square(tick["node_residual"]))) == pytest.approx(tick["residual"], rel=1e-9)
    plan, front = mpc.plan, mpc.local_plan(0)
    assert plan.q.shape == front.q.shape == (51, 19)
    # The subsystems' own plans of the base twist differ from the consensus by the residual.
    assert 0 < np.abs(front.v[:, :6] - plan.v[:, :6]).max() < 1.0
    assert np.array_equal(mpc.command_at(0.01)[0], tau_ff)
    with pytest.raises(IndexError, match=r"subsystem 2: expected 0..1"):
        mpc.local_plan(2)


def test_ticks_release_the_gil():
    mpc = dwmpc.Mpc(str(SCENARIOS / "quadruped_trot_push.toml"))
    q, v = mpc.nominal_q, np.zeros(mpc.model.nv)
    stamps, done = [], threading.Event()

    def count():  # a Python thread runs only while no other thread holds the GIL
        while not done.is_set():
            stamps.append(time.perf_counter())
            done.wait(0.0005)

    counter = threading.Thread(target=count)
    counter.start()
    steps = []
    for k in range(1, 41):
        begin = time.perf_counter()
        mpc.step(k * mpc.period, q, v)
        steps.append((begin, time.perf_counter()))
    done.set()
    counter.join()
    # With the GIL held through a step's solve a stamp could fall inside a step only on its
    # way in or out of C++ (two at most); released, one per half millisecond of the solve.
    inside = sum(1 for t in stamps for begin, end in steps if begin < t < end)
    seconds = sum(end - begin for begin, end in steps)
    assert seconds >= 0.002 * len(steps), "ticks too short to tell a released GIL from a held one"
    assert inside >= 2.5 * len(steps), (inside, len(stamps), seconds)


def test_a_simulator_from_the_mpc_outlives_it():
    mpc = dwmpc.Mpc(str(SCENARIOS / "quadruped_trot_push.toml"))
    model = mpc.model
    sim = mpc.simulator()
    del mpc
    sim.step(5)
    q, _ = sim.state()
    assert q.shape == (model.nq,) and np.isfinite(q).all() and len(model.joint_names) == 12


def scenario_copy(tmp_path, name, extra=""):
    """A scenario file in tmp_path with its paths made absolute, and `extra` appended."""
    text = (SCENARIOS / name).read_text()
    for key in ("problem", "split", "mjcf"):
        lines = text.splitlines()
        for i, line in enumerate(lines):
            if line.startswith(key + " = "):
                relative = line.split('"')[1]
                lines[i] = f'{key} = "{(SCENARIOS / relative).resolve()}"'
        text = "\n".join(lines) + "\n"
    path = tmp_path / name
    path.write_text(text + extra)
    return path


def test_bad_input_raises_the_cpp_messages(tmp_path):
    bad = scenario_copy(tmp_path, "quadruped_trot_push.toml").read_text().replace("mpc_rate = 100.0", "mpc_rate = -1")
    (tmp_path / "bad.toml").write_text(bad)
    with pytest.raises(dwmpc.ConfigError, match=r"bad.toml.*mpc_rate"):
        dwmpc.Mpc(str(tmp_path / "bad.toml"))
    with pytest.raises(dwmpc.ConfigError, match=r"no_such_split.toml"):
        dwmpc.Mpc(str(SCENARIOS / "quadruped_trot_push.toml"), split=str(tmp_path / "no_such_split.toml"))
    mpc = dwmpc.Mpc(str(SCENARIOS / "quadruped_trot_push.toml"))
    with pytest.raises(ValueError, match=r"q: expected 19 entries \(configuration\), got 7"):
        mpc.step(0.01, np.zeros(7), np.zeros(18))
    with pytest.raises(ValueError, match=r"duration: expected > 0 s"):
        mpc.pushes(-1.0)
    mpc.step(0.02, mpc.nominal_q, np.zeros(18))
    with pytest.raises(ValueError, match=r"t: expected a finite time at or after the last tick \(0.020000 s\)"):
        mpc.step(0.01, mpc.nominal_q, np.zeros(18))
    with pytest.raises(ValueError, match=r"t: expected a finite time"):
        mpc.command_at(float("nan"))
    # A non-finite measurement is a failed tick, not an exception: the loop goes on.
    q = mpc.nominal_q.copy()
    q[0] = np.nan
    mpc.step(0.03, q, np.zeros(18))
    assert mpc.last_tick["failed"] and "numerical error" in mpc.last_tick["failure"]
    command = mpc.step(0.04, mpc.nominal_q, np.zeros(18))
    assert not mpc.last_tick["failed"] and all(np.isfinite(c).all() for c in command)


def test_unstable_gains_are_refused_with_the_joint_named(tmp_path):
    # kd 50 on a shank of a few grams of reflected inertia: h kd / I >> 2 at the 1 ms step.
    path = scenario_copy(tmp_path, "quadruped_trot_push.toml").read_text().replace(
        "damping_ratio = 1.5", "damping_ratio = 1.5\nkd = { FL_calf_joint = 50.0 }")
    (tmp_path / "unstable.toml").write_text(path)
    mpc = dwmpc.Mpc(str(tmp_path / "unstable.toml"))
    with pytest.raises(dwmpc.ConfigError, match=r"unstable.toml: low_level: .*FL_calf_joint"):
        mpc.joint_gains(mpc.simulator())


def test_renders_are_numpy_images():
    mpc = dwmpc.Mpc(str(SCENARIOS / "quadruped_trot_push.toml"))
    sim = mpc.simulator()
    renderer = dwmpc.Renderer(sim, 96, 64)
    standing = renderer.render()
    assert standing.shape == (64, 96, 3) and standing.dtype == np.uint8
    assert standing.std() > 5  # a scene, not a blank frame
    q, v = sim.state()
    q[2] += 0.2  # lifted: the camera follows the trunk, the floor moves in the picture
    sim.set_state(q, v)
    assert np.abs(renderer.render().astype(int) - standing).mean() > 1
    with pytest.raises(ValueError, match=r"width, height: expected 1..8192 pixels"):
        dwmpc.Renderer(sim, 0, 10)


def test_help_shows_the_loop():
    text = pydoc.render_doc(dwmpc.Mpc, renderer=pydoc.plaintext)
    for words in ("mpc.step(t, q, v)", "command_at", "joint_gains", "last_tick", "pushes", "simulator"):
        assert words in text, words


def test_scenario_and_split_from_dicts_tick_as_their_files():
    import tomllib
    with open(SCENARIOS / "quadruped_trot_push.toml", "rb") as f:
        scenario = tomllib.load(f)
    with open(CONFIGS / "splits" / "centralized.toml", "rb") as f:
        split = tomllib.load(f)
    from_dicts = dwmpc.Mpc(scenario, split, base_dir=str(SCENARIOS))
    from_files = dwmpc.Mpc(SCENARIOS / "quadruped_trot_push.toml", CONFIGS / "splits" / "centralized.toml")
    assert from_dicts.subsystems == from_files.subsystems == ["whole_body"]
    q, v = from_files.nominal_q, np.zeros(from_files.model.nv)
    for a, b in zip(from_dicts.step(0.01, q, v), from_files.step(0.01, q, v)):
        assert np.array_equal(a, b)
    scenario["scenario"]["mpc_rate"] = "fast"
    with pytest.raises(dwmpc.ConfigError, match=r"<scenario dict>: scenario.mpc_rate"):
        dwmpc.Mpc(scenario, base_dir=str(SCENARIOS))
    with pytest.raises(TypeError, match=r"scenario: expected a file path or a dict, got int"):
        dwmpc.Mpc(3)
