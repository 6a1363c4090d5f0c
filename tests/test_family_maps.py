"""Workspace maps of the family's machines (issue: the family, part 2) against point calls of
the core API: the joint coordinates, the minimum-norm forces and d_alpha at every pose, and the
maximum payload from the forces at two loads, solved by hand (every limit is linear in Fx)."""

import numpy as np
import pytest

import pkmflex as pf
from pkmflex.model.machines import Machine, Strut

FOUR = Machine.build(
    [
        Strut("slider1"),
        Strut("slider2"),
        Strut("base", at=(0.0, 3.0), l_upper=2.0, l_lower=1.0),
        Strut("base", at=(0.3, 2.4), platform=(0.1, 0.2), l_upper=1.5, l_lower=1.0),
    ],
    name="four",
)


def _payload_by_hand(robot, p, d_alpha_allow, tau_max, direction):
    """Largest |Fx| along ``direction`` at A with every active limit kept: d_alpha and tau are
    affine in Fx, so each limit bounds Fx by (limit - value) / slope; the least bound binds."""
    zero = np.zeros(3)
    unit = np.array([direction, 0.0, 0.0])
    t0, t1 = (robot.actuator_forces(p, zero, zero, f_ext=f) for f in (zero, unit))
    d0, d1 = (robot.deformation(p, zero, zero, f_ext=f).d_alpha for f in (zero, unit))
    bounds = []
    for value, slope, limit in [(d0, d1 - d0, d_alpha_allow)] + [
        (t0[j], t1[j] - t0[j], tau_max) for j in np.flatnonzero(robot.active)
    ]:
        if slope > 0:
            bounds.append((limit - value) / slope)
        elif slope < 0:
            bounds.append((-limit - value) / slope)
    return min(bounds)


def test_a_map_of_a_four_strut_machine_is_the_point_calls_of_the_core_api():
    robot = pf.Manipulator(machine=FOUR)
    x, y = np.linspace(-0.3, 0.3, 5), np.linspace(0.35, 0.9, 4)
    m = pf.workspace_map(robot, x, y, alpha=0.1)
    assert m.tau.shape == (6, 4, 5) and m.joints == robot.joints
    checked = 0
    for r, yy in enumerate(y):
        for c, xx in enumerate(x):
            if not m.model_valid[r, c]:
                continue
            p = np.array([xx, yy, 0.1])
            np.testing.assert_allclose(m.q[:, r, c], robot.inverse_kinematics(p).q, rtol=1e-13)
            tau = robot.actuator_forces(p, np.zeros(3), np.zeros(3))
            np.testing.assert_allclose(m.tau[:, r, c], tau, rtol=1e-9, atol=1e-9)
            d = robot.deformation(p, np.zeros(3), np.zeros(3)).d_alpha
            assert abs(m.d_alpha[r, c] - d) <= 1e-12 * abs(d) + 1e-18
            for field, sign in (("max_payload", 1), ("max_payload_minus_x", -1)):
                want = _payload_by_hand(robot, p, m.d_alpha_allow, m.tau_max[0], sign)
                assert getattr(m, field)[r, c] == pytest.approx(want, rel=1e-8)
            checked += 1
    assert checked >= 15
    table = m.columns()
    assert "tau_l4 [N]" in table and "l4 [m]" in table


def test_a_maps_extras_on_a_family_machine_are_its_point_calls():
    """The distributions' fields against ``actuator_forces(distribution=...)`` and Eq. 49 at
    those forces by ``deformation``; the stiffness fields against the eigenvalues of
    ``compliance`` taken apart by hand."""
    springs = {**FOUR.common, "k_slider": 1e8, "k_link": 3e8}
    robot = pf.Manipulator(machine=Machine.build(FOUR.struts, name="four", **springs))
    x, y = np.array([-0.1, 0.05, 0.2]), np.array([0.5, 0.7])
    m = pf.workspace_map(
        robot,
        x,
        y,
        alpha=0.05,
        tau_max=4000.0,
        distributions=("min-max-force", "weighted"),
        stiffness=True,
    )
    zero = np.zeros(3)
    checked = 0
    for r, yy in enumerate(y):
        for c, xx in enumerate(x):
            if not m.model_valid[r, c]:
                continue
            p = np.array([xx, yy, 0.05])
            for name, key in (("min-max-force", "min_max_force"), ("weighted", "weighted")):
                want = robot.actuator_forces(p, zero, zero, distribution=name, tau_max=4000.0)
                np.testing.assert_allclose(m.extra[f"tau_{key}"][:, r, c], want, atol=1e-6)
                d = robot.deformation(p, zero, zero, distribution=name, tau_max=4000.0).d_alpha
                assert m.extra[f"d_alpha_{key}"][r, c] == pytest.approx(d, rel=1e-9, abs=1e-15)
            ratio = np.max(np.abs(m.extra["tau_min_max_force"][:, r, c])) / 4000.0
            assert m.extra["force_ratio"][r, c] == pytest.approx(ratio, rel=1e-9)
            C = robot.compliance(p) * np.outer([1, 1, robot.params.l0], [1, 1, robot.params.l0])
            k = np.sort(1.0 / np.linalg.eigvalsh(C))
            np.testing.assert_allclose(m.extra["k_principal"][:, r, c], k, rtol=1e-9)
            checked += 1
    assert checked >= 4
    with pytest.raises(ValueError, match="stiffness= takes True for machine 'four'"):
        pf.workspace_map(pf.Manipulator(machine=FOUR), x, y, stiffness=pf.Parameters.paper())


def test_the_drawing_of_a_machine_with_a_strut_off_b_puts_every_joint_where_the_kinematics_does():
    """Truth: the machine's own numbers by hand (E_j: its anchor point, on a slider h above
    D_j; B_j = A + R(alpha) b_j) and the inverse kinematics' strut lengths."""
    pytest.importorskip("matplotlib")
    robot = pf.Manipulator(machine=FOUR)
    p = np.array([0.05, 0.5, 0.12])
    drawing = pf.plots.draw(robot, p)
    par = robot.params
    x, y, a = p
    R = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]])
    A = np.array([x, y])
    q = robot.inverse_kinematics(p).q
    E = {
        1: np.array([-par.d / 2, q[0] + par.h]),
        2: np.array([par.d / 2, q[1] + par.h]),
        3: np.array([0.0, 3.0]),
        4: np.array([0.3, 2.4]),
    }
    b = {1: (0.0, par.l0), 2: (0.0, par.l0), 3: (0.0, par.l0), 4: (0.1, 0.2)}
    parts = {1: (par.l11, par.l12), 2: (par.l21, par.l22), 3: (2.0, 1.0), 4: (1.5, 1.0)}
    for j in (1, 2, 3, 4):
        B = A + R @ np.array(b[j])
        assert np.linalg.norm(E[j] - B) == pytest.approx(q[1 + j], rel=1e-13)
        s = (E[j] - B) / q[1 + j]
        upper = np.column_stack(drawing.upper[j].get_data())
        lower = np.column_stack(drawing.lower[j].get_data())
        np.testing.assert_allclose(upper, [E[j], E[j] - parts[j][0] * s], atol=1e-12)
        np.testing.assert_allclose(lower, [B, B + parts[j][1] * s], atol=1e-12)
    star = np.column_stack(drawing.platform.get_data())
    assert star.shape == (5, 2) and np.isnan(star[2]).all()  # A-B1, then A-B4
    np.testing.assert_allclose(star[[0, 3]], [A, A], atol=1e-15)
    np.testing.assert_allclose(star[[1, 4]], [A + R @ np.array(b[1]), A + R @ np.array(b[4])])
    assert set(drawing.pivots) == {"A", "D1", "D2", "E1", "E2", "E3", "E4", "B1", "B4"}


# -- the command line ----------------------------------------------------------------------------
def _four_file(tmp_path):
    path = tmp_path / "four.toml"
    path.write_text(FOUR.to_toml())
    return path


def test_simulate_with_a_machine_file_prints_what_the_python_api_computes(tmp_path, capsys):
    from pkmflex.cli import main
    from pkmflex.model.study import STUDY
    from pkmflex.motion.trajectory import line_trajectory

    path = _four_file(tmp_path)
    assert main(["simulate", "--machine", str(path), "-n", "201"]) == 0
    out = capsys.readouterr().out
    robot = pf.Manipulator.from_file(path)
    res = pf.simulate(robot, line_trajectory(STUDY.start, STUDY.end, n=201))
    for j, name in enumerate(robot.joints):
        assert f"max |tau_{name}| = {np.max(np.abs(res.tau[:, j])):.6g} N" in out, name
    assert f"max |d_alpha| = {np.max(np.abs(res.d_alpha)):.6g} rad" in out


@pytest.mark.parametrize(
    "extra, match",
    [
        (["--case", "one"], "drop --case"),
        (["--params", "p.toml"], "drop --params"),
        (["--k", "1e9"], "drop --k"),
        (["--actuators", "q1,q2,l5"], "l5"),
    ],
)
def test_a_machine_file_with_a_conflicting_option_is_one_line_and_status_2(
    tmp_path, capsys, monkeypatch, extra, match
):
    from pkmflex.cli import main

    path = _four_file(tmp_path)
    monkeypatch.chdir(tmp_path)
    before = sorted(p.name for p in tmp_path.iterdir())
    assert main(["simulate", "--machine", str(path), "--out", "x.csv", *extra]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("pkmflex: error:") and match in err[0], err
    assert sorted(p.name for p in tmp_path.iterdir()) == before


@pytest.mark.parametrize("n", [1, 3, 4, 6])
def test_the_machine_template_of_n_struts_loads_as_a_machine_of_n_struts(tmp_path, capsys, n):
    """Truth: the machine file reader on the printed text; three struts are the paper's own
    layout (its kernels)."""
    from pkmflex.cli import main

    assert main(["params", "--template", "--struts", str(n)]) == 0
    path = tmp_path / "t.toml"
    path.write_text(capsys.readouterr().out)
    machine = pf.load_machine(path)
    assert machine.n_struts == n and machine.joints == ("q1", "q2") + tuple(
        f"l{j}" for j in range(1, n + 1)
    )
    assert machine.is_paper_layout == (n == 3)
    robot = pf.Manipulator(machine=machine)
    robot.inverse_kinematics([0.0, 0.5, 0.0])  # a pose of the paper's workspace
