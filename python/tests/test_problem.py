"""Problems and solvers from Python: the same solve as `dwmpc solve`, backends compared,
the GIL released while solving, and bad files raising the C++ messages."""
import gc
import json
import subprocess
import threading

import numpy as np
import pytest

import dwmpc


def test_solve_equals_the_command_line(configs, cli):
    path = str(configs / "problems" / "quadruped_stand.toml")
    stats, w = dwmpc.Solver(dwmpc.Problem.from_toml(path)).solve()
    ran = subprocess.run([cli, "solve", "--problem", path, "--json"], capture_output=True, text=True, check=True)
    expected = json.loads(ran.stdout)
    assert stats["status"] == expected["status"] == "converged"
    assert stats["iterations"] == expected["iterations"]
    assert stats["cost"] == pytest.approx(expected["cost"], rel=1e-10)  # the JSON's 11 digits
    assert stats["cost_history"][-1] == pytest.approx(stats["cost"], rel=1e-12)
    # Every iterate: its cost to the JSON's 11 digits, its violation to its 4.
    assert len(stats["cost_history"]) == len(expected["cost_history"]) == stats["iterations"] + 1
    for got, want in zip(stats["cost_history"], expected["cost_history"]):
        assert float(f"{got:.10e}") == want
    for got, want in zip(stats["violation_history"], expected["violation_history"]):
        assert float(f"{got:.3e}") == want
    assert w.q.shape == (11, 19) and w.tau.shape == (10, 12) and w.forces.shape == (10, 12)


def test_the_same_solve_twice_gives_the_same_iterates(configs):
    problem = dwmpc.Problem.from_toml(str(configs / "problems" / "quadruped_stand.toml"))
    _, a = dwmpc.Solver(problem).solve()
    _, b = dwmpc.Solver(problem).solve()
    assert np.array_equal(a.q, b.q) and np.array_equal(a.tau, b.tau)


def test_backends_agree_on_the_optimum(configs):
    problem = dwmpc.Problem.from_toml(str(configs / "problems" / "quadruped_stand.toml"))
    names = [name for name, _ in dwmpc.backends()]
    assert {"sqp", "ipopt"} <= set(names), names
    sqp, _ = dwmpc.Solver(problem, "sqp").solve()
    ipopt, _ = dwmpc.Solver(problem, "ipopt").solve()
    assert sqp["status"] == ipopt["status"] == "converged"
    assert sqp["cost"] == pytest.approx(ipopt["cost"], rel=1e-6)


def test_rti_step_from_a_given_start(configs):
    problem = dwmpc.Problem.from_toml(str(configs / "problems" / "quadruped_trot.toml"))
    start = problem.initial_guess
    start.q = start.q + 1e-3  # a shifted start is taken as given
    stats, w = dwmpc.Solver(problem).rti_step(start)
    assert stats["status"] == "step taken" and stats["iterations"] == 1
    assert not np.array_equal(w.q, start.q)
    with pytest.raises(ValueError, match=r"q: expected an array of shape \(51, 19\)"):
        start.q = np.zeros((3, 3))


def test_solves_release_the_gil(configs):
    problem = dwmpc.Problem.from_toml(str(configs / "problems" / "quadruped_trot.toml"))
    solver = dwmpc.Solver(problem)
    ticks = []
    done = threading.Event()

    def count():
        while not done.is_set():
            ticks.append(1)
            done.wait(0.001)

    t = threading.Thread(target=count)
    t.start()
    stats, _ = solver.solve()
    done.set()
    t.join()
    # A solve of about a tenth of a second held the GIL if the counter could not run in it.
    assert stats["total_seconds"] > 0.02
    assert len(ticks) >= 5, (len(ticks), stats["total_seconds"])


def test_bad_files_and_options_raise_the_cpp_messages(configs, tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text((configs / "problems" / "quadruped_stand.toml").read_text().replace("[robot]", "[robot]\nwobble = 1", 1))
    with pytest.raises(dwmpc.ConfigError, match=r"bad.toml.*wobble"):
        dwmpc.Problem.from_toml(str(bad))
    problem = dwmpc.Problem.from_toml(str(configs / "problems" / "quadruped_stand.toml"))
    with pytest.raises(dwmpc.PluginError, match="no_such_backend"):
        dwmpc.Solver(problem, "no_such_backend")
    with pytest.raises(dwmpc.ConfigError, match="options"):
        dwmpc.Solver(problem, "sqp", {"no_such_option": 1})
    with pytest.raises(TypeError, match=r"options\[\"max_iterations\"\]"):
        dwmpc.Solver(problem, "sqp", {"max_iterations": [1]})



def test_a_problems_model_outlives_the_problem(configs):
    mjcf = str(configs / "robots" / "quadruped.xml")
    problem = dwmpc.Problem.from_toml(str(configs / "problems" / "quadruped_stand.toml"))
    model, sim = problem.model, dwmpc.Simulator(problem.model, mjcf)
    q = problem.initial_guess.q[0]
    del problem
    gc.collect()
    reference = dwmpc.RobotModel.from_urdf(str(configs / "robots" / "quadruped.urdf"))
    np.testing.assert_array_equal(model.crba(q), reference.crba(q))
    del model
    gc.collect()
    sim.set_state(q, np.zeros(18))  # sized by the model the simulator keeps
    twin = dwmpc.Simulator(reference, mjcf)
    twin.set_state(q, np.zeros(18))
    np.testing.assert_array_equal(sim.mass_matrix(), twin.mass_matrix())


def test_a_problem_from_a_dict_is_the_problem_of_its_file(configs):
    import tomllib
    path = configs / "problems" / "quadruped_stand.toml"
    with open(path, "rb") as f:
        tables = tomllib.load(f)
    from_dict = dwmpc.Problem.from_dict(tables, base_dir=str(path.parent))
    a, wa = dwmpc.Solver(from_dict).solve()
    b, wb = dwmpc.Solver(dwmpc.Problem.from_toml(str(path))).solve()
    assert a["iterations"] == b["iterations"] and a["cost"] == b["cost"] and np.array_equal(wa.q, wb.q)
    tables["horizon"]["nodes"] = -3
    with pytest.raises(dwmpc.ConfigError, match=r"<problem dict>: horizon.nodes"):
        dwmpc.Problem.from_dict(tables, base_dir=str(path.parent))
    tables["horizon"]["nodes"] = object()
    with pytest.raises(TypeError, match=r"horizon.nodes: expected a bool, int, float, str, list or dict, got object"):
        dwmpc.Problem.from_dict(tables, base_dir=str(path.parent))


def test_a_distributed_solve_equals_the_command_line(configs, cli):
    problem_path = configs / "problems" / "quadruped_trot.toml"
    split_path = configs / "splits" / "quadruped_front_back.toml"
    solver = dwmpc.DistributedSolver(dwmpc.Problem.from_toml(str(problem_path)), str(split_path))
    assert solver.subsystems == ["front", "hind"] and solver.backends == ["sqp", "sqp"]
    report, w = solver.solve()
    ran = subprocess.run([cli, "solve", "--problem", str(problem_path), "--split", str(split_path), "--json"],
                         capture_output=True, text=True, check=True)
    expected = json.loads(ran.stdout)
    assert report["status"] == expected["status"] and report["iterations"] == expected["iterations"]
    # Every ADMM iterate's residual, to the JSON's five digits.
    assert len(report["residual_history"]) == len(expected["residual_history"]) == report["iterations"]
    for got, want in zip(report["residual_history"], expected["residual_history"]):
        assert float(f"{got:.4e}") == want
    assert w.q.shape == (51, 19) and 0 < np.abs(solver.local_plan(1).v[:, :6] - w.v[:, :6]).max()
    with pytest.raises(IndexError):
        solver.local_plan(5)


def test_a_split_from_a_dict_and_its_errors(configs):
    problem = dwmpc.Problem.from_toml(str(configs / "problems" / "quadruped_trot.toml"))
    one = {"subsystems": {"whole_body": {"joint_prefixes": [""], "contacts": "all", "backend": "sqp"}}}
    report, _ = dwmpc.DistributedSolver(problem, one).iterate()
    assert report["iterations"] == 1 and not report["failed"]
    one["subsystems"]["whole_body"]["backend"] = "no_such_backend"
    with pytest.raises(dwmpc.PluginError, match=r"no_such_backend"):
        dwmpc.DistributedSolver(problem, one)
    with pytest.raises(dwmpc.ConfigError, match=r"<split dict>: subsystems: expected at least one"):
        dwmpc.DistributedSolver(problem, {"subsystems": {}})
