"""The model's dynamics from Python: against MuJoCo, against finite differences, against
each other, and bad input raising the C++ messages."""
import numpy as np
import pytest

import dwmpc

ROBOTS = ["quadruped", "quadruped_arm"]


def load(configs, name):
    return dwmpc.RobotModel.from_urdf(str(configs / "robots" / f"{name}.urdf"))


@pytest.mark.parametrize("name", ROBOTS)
def test_dimensions_and_names(configs, name):
    m = load(configs, name)
    assert m.floating_base
    assert m.nq == m.nv + 1 == 7 + m.nj
    assert len(m.joint_names) == m.nj
    assert m.lower_limits.shape == (m.nj,) and np.all(m.lower_limits < m.upper_limits)
    assert m.velocity_limits.shape == (m.nj,) and np.all(m.velocity_limits > 0)
    assert m.total_mass > 1.0
    assert m.joint_index(m.joint_names[-1]) == m.nj - 1


@pytest.mark.parametrize("name", ROBOTS)
def test_mass_matrix_equals_mujocos(configs, name):
    m = load(configs, name)
    sim = dwmpc.Simulator(m, str(configs / "robots" / f"{name}.xml"))
    for seed in range(1, 6):
        q = m.random_configuration(seed)
        v = np.zeros(m.nv)
        sim.set_state(q, v)
        ours, theirs = m.crba(q), sim.mass_matrix()
        # The simulated model adds the motors' armature on the joint diagonal.
        off_diagonal = ~np.eye(m.nv, dtype=bool)
        assert np.max(np.abs(ours - theirs)[off_diagonal]) <= 1e-12 * np.max(np.abs(theirs))
        assert np.max(np.abs(ours[:6, :6] - theirs[:6, :6])) <= 1e-12 * np.max(np.abs(theirs))


@pytest.mark.parametrize("name", ROBOTS)
def test_model_check_passes(configs, name):
    r = dwmpc.check_model(str(configs / "robots" / f"{name}.urdf"), samples=20)
    assert r["passed"], r
    assert r["samples"] == 20
    for key in ("mass_matrix", "bias", "jacobian", "kinematics"):
        assert r[key] <= 1e-12, (key, r[key])


def test_inverse_and_forward_dynamics_agree(configs):
    m = load(configs, "quadruped")
    rng = np.random.default_rng(3)
    feet = ["FL_foot", "RR_foot"]
    for seed in range(1, 6):
        q = m.random_configuration(seed)
        v = rng.normal(size=m.nv)
        tau = rng.normal(size=m.nj) * 5
        forces = rng.normal(size=6) * 20
        a = m.forward_dynamics(q, v, tau, feet, forces)
        generalised = m.rnea(q, v, a, feet, forces)
        assert np.max(np.abs(generalised[:6])) < 1e-9
        assert np.max(np.abs(generalised[6:] - tau)) < 1e-9
        # rnea = M a + b without contacts.
        np.testing.assert_allclose(m.rnea(q, v, a), m.crba(q) @ a + m.bias(q, v), atol=1e-9)


def test_frame_jacobian_matches_finite_differences(configs):
    m = load(configs, "quadruped_arm")
    q = m.random_configuration(7)
    h = 1e-6
    J = m.frame_jacobian(q, "FL_foot")
    assert J.shape == (6, m.nv)
    for i in range(m.nv):
        d = np.zeros(m.nv)
        d[i] = h
        p_plus = m.frame_placement(m.integrate(q, d), "FL_foot")[:3, 3]
        p_minus = m.frame_placement(m.integrate(q, -d), "FL_foot")[:3, 3]
        np.testing.assert_allclose((p_plus - p_minus) / (2 * h), J[:3, i], atol=1e-7)


def test_step_derivatives_match_finite_differences(configs):
    m = load(configs, "quadruped")
    feet = ["FL_foot", "FR_foot", "RL_foot", "RR_foot"]
    rng = np.random.default_rng(5)
    q, v = m.random_configuration(2), rng.normal(size=m.nv)
    tau, forces = rng.normal(size=m.nj), rng.normal(size=12) * 10
    out = m.step(q, v, tau, forces, 0.01, feet)
    assert out["Fx"].shape == (2 * m.nv, 2 * m.nv) and out["Fu"].shape == (2 * m.nv, m.nj + 12)
    h = 1e-6

    def next_state(dq, dv, dtau, dforces):
        s = m.step(m.integrate(q, dq), v + dv, tau + dtau, forces + dforces, 0.01, feet, derivatives=False)
        return np.concatenate([m.difference(out["q_next"], s["q_next"]), s["v_next"]])

    for i in range(m.nj):
        e = np.zeros(m.nj)
        e[i] = h
        z = np.zeros(m.nv)
        column = (next_state(z, z, e, np.zeros(12)) - next_state(z, z, -e, np.zeros(12))) / (2 * h)
        np.testing.assert_allclose(column, out["Fu"][:, i], atol=1e-6)
    for i in range(m.nv):
        e = np.zeros(m.nv)
        e[i] = h
        z = np.zeros(m.nv)
        column = (next_state(z, e, np.zeros(m.nj), np.zeros(12)) - next_state(z, -e, np.zeros(m.nj), np.zeros(12))) / (2 * h)
        np.testing.assert_allclose(column, out["Fx"][:, m.nv + i], atol=1e-6)


def test_bad_input_raises_the_cpp_messages(configs, tmp_path):
    m = load(configs, "quadruped")
    with pytest.raises(ValueError, match=r"q: expected 19 entries"):
        m.crba(np.zeros(3))
    with pytest.raises(dwmpc.ModelError, match="no_such_frame"):
        m.frame_placement(m.neutral(), "no_such_frame")
    with pytest.raises(ValueError, match="forces: expected 6 entries"):
        m.rnea(m.neutral(), np.zeros(m.nv), np.zeros(m.nv), ["FL_foot", "FR_foot"], np.zeros(5))
    broken = tmp_path / "broken.urdf"
    broken.write_text("<robot name='x'><link name='a'/><joint name='j' type='revolute'><parent link='a'/></joint></robot>")
    with pytest.raises(dwmpc.ModelError, match="broken.urdf"):
        dwmpc.RobotModel.from_urdf(str(broken))
    with pytest.raises(ValueError, match="base: expected"):
        dwmpc.RobotModel.from_urdf(str(configs / "robots" / "quadruped.urdf"), base="wobbly")
    with pytest.raises(dwmpc.ModelError, match="missing.xml"):
        dwmpc.Simulator(m, str(tmp_path / "missing.xml"))
