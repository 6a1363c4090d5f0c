"""Machines of the family (MODEL.md, "A family of machines"): a fourth strut on the frame,
struts off B, asymmetric parts, six struts, one strut.

Every number is checked against the independent NumPy model of tests/reference/family.py
(written from the geometry alone, its derivatives by finite differences and Lagrange's
equations), against linear programs solved by SciPy, or against the paper's own kernels.
"""

import re

import numpy as np
import pytest
from reference import family as ref
from scipy.optimize import linprog

import pkmflex as pf
from pkmflex.cli import main
from pkmflex.engine import kernels
from pkmflex.model.errors import MachineError
from pkmflex.model.machines import Machine, Strut, paper_machine
from pkmflex.robot.manipulator import family_theta
from pkmflex.stiffness import equilibrium

FOUR = Machine.build(
    [
        Strut("slider1"),
        Strut("slider2"),
        Strut("base", at=(0.0, 3.0)),
        Strut("base", at=(0.3, 2.4), platform=(0.1, 0.2), l_upper=1.2, l_lower=0.8, m_upper=30.0),
    ],
    name="four",
)
#: Struts off B on both sliders (one anchor offset from D_i too), asymmetric parts, other
#: common parameters.
SIX = Machine.build(
    [
        Strut("slider1", at=(0.05, 0.3), platform=(0.1, 0.25), l_upper=0.9, m_upper=45.0),
        Strut("slider1", at=(0.1, 0.5), platform=(-0.1, 0.1)),
        Strut("slider2", I_lower=2.0),
        Strut("slider2", at=(-0.1, 0.4), platform=(0.15, 0.2)),
        Strut("base", at=(0.0, 3.0)),
        Strut("base", at=(-0.4, 2.5), platform=(0.05, 0.3), m_lower=12.0),
    ],
    name="six",
    L1=1.15,
    d=1.1,
)
MACHINES = {"four": FOUR, "six": SIX}


def plain(machine):
    """The machine as the reference model's plain description."""
    parts = ("l_upper", "l_lower", "m_upper", "m_lower", "I_upper", "I_lower")
    struts = [
        {"anchor": s.anchor, "at": s.at, "platform": s.platform} | {k: getattr(s, k) for k in parts}
        for s in machine.struts
    ]
    return {"common": dict(machine.common), "struts": struts}


def states(n, seed):
    rng = np.random.default_rng(seed)
    p = np.column_stack(
        [rng.uniform(-0.35, 0.35, n), rng.uniform(0.3, 0.5, n), rng.uniform(-0.3, 0.3, n)]
    )
    return p, rng.normal(0.0, 0.5, (n, 3)), rng.normal(0.0, 3.0, (n, 3))


def rel(a, b):
    return np.abs(np.asarray(a) - b).max() / np.abs(b).max()


@pytest.mark.parametrize("name", sorted(MACHINES))
def test_kinematics_dynamics_and_deformation_match_the_independent_body_model(name):
    machine = MACHINES[name]
    robot = pf.Manipulator(machine=machine)
    assert robot.actuators == machine.joints and not robot.is_paper_layout
    md, act = plain(machine), robot.actuators
    p, pd, pdd = states(40, 7)
    q, beta, phi = ref.joints(md, p)
    ik = robot.inverse_kinematics(p)
    np.testing.assert_allclose(ik.q, q, rtol=0, atol=1e-13)
    np.testing.assert_allclose(ik.phi, phi, rtol=0, atol=1e-13)
    assert rel(robot.jacobian(p), ref.jacobian(md, p, order=6)) < 1e-9
    M = robot.mass_matrix(p)
    assert rel(M, ref.mass_matrix(md, act, p)) < 1e-9
    Q = robot.generalized_forces(p, pd, pdd)
    assert rel(Q, ref.generalized_force(md, act, p, pd, pdd)) < 1e-7
    # Q = M pddot + C + G, each from its own kernel
    CG = robot.bias_forces(p, pd) + robot.gravity_forces(p)
    assert rel(np.einsum("nij,nj->ni", M, pdd) + CG, Q) < 1e-12
    f_ext = np.array([300.0, -150.0, 40.0])
    tau = robot.actuator_forces(p, pd, pdd, f_ext)
    assert rel(tau, ref.minimum_norm_forces(md, act, p, pd, pdd, f_ext)) < 1e-7
    d = robot.deformation(p, pd, pdd, f_ext)
    r_da, r_u, r_uj, r_U = ref.deformation(md, act, p, pd, pdd, d.tau)
    assert rel(d.d_alpha, r_da) < 1e-7
    assert rel(d.u, r_u) < 1e-7 and rel(d.u_joint, r_uj) < 1e-7 and rel(d.U, r_U) < 1e-8
    # forward dynamics inverts the inverse dynamics
    np.testing.assert_allclose(robot.forward_dynamics(p, pd, tau, f_ext), pdd, atol=1e-9)


def test_an_absent_strut_is_no_body_and_the_machine_without_it_gives_the_same_numbers():
    three = pf.Manipulator.paper_case("two")  # the paper's kernels
    four = pf.Manipulator(machine=FOUR, actuators=("q1", "q2", "l1", "l2", "l3"))
    p, pd, pdd = states(30, 3)
    assert rel(four.generalized_forces(p, pd, pdd), three.generalized_forces(p, pd, pdd)) < 1e-12
    assert rel(four.mass_matrix(p), three.mass_matrix(p)) < 1e-12
    tau4, tau3 = four.actuator_forces(p, pd, pdd), three.actuator_forces(p, pd, pdd)
    assert np.all(tau4[:, 5] == 0.0) and rel(tau4[:, :5], tau3) < 1e-11
    d4, d3 = four.deformation(p, pd, pdd), three.deformation(p, pd, pdd)
    assert rel(d4.d_alpha, d3.d_alpha) < 1e-10 and np.all(d4.u[:, 3] == 0.0)
    # its length and Jacobian row are still reported
    q = ref.joints(plain(FOUR), p)[0]
    np.testing.assert_allclose(four.inverse_kinematics(p).q[:, 5], q[:, 5], atol=1e-13)


def test_the_family_kernels_on_the_paper_layout_reproduce_the_paper_kernels():
    ks = kernels.family(3)
    theta = paper_machine().vector(ks.description.PARAMETERS)
    p, pd, pdd = (np.ascontiguousarray(a.T) for a in states(50, 11))
    fext = np.zeros_like(p)
    w = np.ones(5)
    got = ks.empty_outputs("deformation_chain", p.shape[1])
    ks.deformation_chain(p, pd, pdd, fext, theta, w, *got)
    want = kernels.empty_outputs("deformation_chain", p.shape[1])
    kernels.deformation_chain(p, pd, pdd, fext, pf.Parameters.paper().to_vector(), w, *want)
    for g, e in zip(got, want):
        assert rel(g, e) < 1e-12


def test_the_paper_machine_file_runs_on_the_paper_kernels_bit_for_bit(tmp_path):
    path = tmp_path / "paper.toml"
    path.write_text(paper_machine().to_toml())
    robot = pf.Manipulator.from_file(path)
    paper = pf.Manipulator.paper_case("two")
    assert robot.is_paper_layout and robot.params == pf.Parameters.paper()
    p, pd, pdd = states(20, 5)
    np.testing.assert_array_equal(
        robot.actuator_forces(p, pd, pdd), paper.actuator_forces(p, pd, pdd)
    )
    one = pf.Manipulator.from_file(path, actuators=("q1", "q2", "l1", "l2"))
    np.testing.assert_array_equal(
        one.deformation(p, pd, pdd).d_alpha,
        pf.Manipulator.paper_case("one").deformation(p, pd, pdd).d_alpha,
    )


def _balancing(robot, p, pd, pdd):
    """J_a (3 x n_a per sample) and Q of the states, from the robot's own kernels."""
    return robot.jacobian(p)[:, robot.active > 0], robot.generalized_forces(p, pd, pdd)


def test_min_max_force_attains_the_linear_programs_optimum_with_five_redundant_actuators():
    robot = pf.Manipulator(machine=SIX)
    p, pd, pdd = states(8, 21)
    lim = np.array([8e3, 9e3, 7e3, 6e3, 5e3, 6e3, 7e3, 8e3])
    tau = robot.actuator_forces(p, pd, pdd, distribution="min-max-force", tau_max=lim)
    J, Q = _balancing(robot, p, pd, pdd)
    for i in range(len(p)):
        n = lim.size
        # variables (tau / lim, s) (scaled: HiGHS's tolerances are absolute):
        # min s, -s <= tau_j / lim_j <= s, J^T tau = Q
        A_ub = np.block([[np.eye(n), -np.ones((n, 1))], [-np.eye(n), -np.ones((n, 1))]])
        scale = np.abs(Q[i]).max()
        res = linprog(
            np.r_[np.zeros(n), 1.0],
            A_ub=A_ub,
            b_ub=np.zeros(2 * n),
            A_eq=np.c_[J[i].T * lim / scale, np.zeros(3)],
            b_eq=Q[i] / scale,
            bounds=[(None, None)] * (n + 1),
        )
        assert res.status == 0
        assert abs(np.max(np.abs(tau[i]) / lim) - res.x[-1]) < 1e-9
        np.testing.assert_allclose(J[i].T @ tau[i], Q[i], rtol=0, atol=1e-8 * np.abs(Q[i]).max())


def test_min_deformation_attains_the_least_deformation_of_the_reference_model():
    robot = pf.Manipulator(machine=FOUR)
    md, act = plain(FOUR), robot.actuators
    p, pd, pdd = states(6, 4)
    lim = np.full(6, 1e4)
    tau = robot.actuator_forces(p, pd, pdd, distribution="min-deformation", tau_max=lim)
    J, Q = _balancing(robot, p, pd, pdd)
    step = 1e3
    for i in range(len(p)):
        args = (md, act, p[i : i + 1], pd[i : i + 1], pdd[i : i + 1])
        a0 = ref.deformation(*args, np.zeros((1, 6)))[0][0]
        b = np.array(
            [
                (ref.deformation(*args, step * np.eye(6)[j : j + 1])[0][0] - a0) / step
                for j in range(6)
            ]
        )
        # variables (tau / lim, t / d), d = sum_j |b_j| lim_j (scaled: HiGHS's tolerances are
        # absolute): min t, -t <= a0 + b tau <= t, |tau| <= lim, J^T tau = Q
        d, scale = np.abs(b) @ lim, np.abs(Q[i]).max()
        A_ub = np.array([np.r_[b * lim / d, -1.0], np.r_[-b * lim / d, -1.0]])
        res = linprog(
            np.r_[np.zeros(6), 1.0],
            A_ub=A_ub,
            b_ub=[-a0 / d, a0 / d],
            A_eq=np.c_[J[i].T * lim / scale, np.zeros(3)],
            b_eq=Q[i] / scale,
            bounds=[(-1.0, 1.0)] * 6 + [(None, None)],
        )
        assert res.status == 0
        got = abs(ref.deformation(*args, tau[i : i + 1])[0][0])
        assert abs(got - res.x[-1] * d) <= 1e-8 * d
        assert np.all(np.abs(tau[i]) <= lim * (1 + 1e-12))


def test_the_weighted_distribution_is_the_weighted_least_norm_solution():
    robot = pf.Manipulator(machine=FOUR)
    p, pd, pdd = states(10, 8)
    wts = np.array([1.0, 2.0, 0.5, 3.0, 1.5, 0.7])
    tau = robot.actuator_forces(p, pd, pdd, distribution="weighted", weights=wts)
    J, Q = _balancing(robot, p, pd, pdd)
    for i in range(len(p)):
        Winv = np.diag(1.0 / wts)
        want = Winv @ J[i] @ np.linalg.solve(J[i].T @ Winv @ J[i], Q[i])
        assert rel(tau[i], want) < 1e-10


def test_a_machine_file_with_one_strut_loads_and_runs(tmp_path):
    path = tmp_path / "one.toml"
    path.write_text(
        "[machine]\nL1 = 1.15\n[[strut]]\nanchor = 'slider1'\nat = [0.0, 0.25]\n"
        "platform = [0.0, 0.25]\nl_upper = 1.0\nl_lower = 0.5\nm_upper = 60.0\n"
        "m_lower = 20.0\nI_upper = 7.2\nI_lower = 4.27\n"
    )
    robot = pf.Manipulator.from_file(path)
    assert robot.actuators == ("q1", "q2", "l1") and robot.machine.name == "one"
    p, pd, pdd = states(10, 2)
    md = plain(robot.machine)
    assert (
        rel(
            robot.generalized_forces(p, pd, pdd),
            ref.generalized_force(md, robot.actuators, p, pd, pdd),
        )
        < 1e-7
    )


def test_bad_machines_and_calls_are_refused_with_one_line(tmp_path):
    path = tmp_path / "m.toml"
    path.write_text(FOUR.to_toml())
    with pytest.raises(
        MachineError, match=r"m\.toml: no actuator 'l5'; the machine has q1, q2, l1, l2, l3, l4"
    ):
        pf.Manipulator.from_file(path, actuators=("q1", "q2", "l5"))
    with pytest.raises(ValueError, match="give params or machine, not both"):
        pf.Manipulator(pf.Parameters.paper(), machine=FOUR)
    robot = pf.Manipulator.from_file(path)
    with pytest.raises(ValueError, match=r"infinite along the rigid chain\(s\) q1, q2"):
        robot.stiffness([0.0, 0.4, 0.0])
    with pytest.raises(pf.InvalidSampleError, match="unreachable"):
        robot.jacobian([5.0, 0.4, 0.0])


def _rows_by_differences(machine, p, h=1e-6):
    """Elongation rows (m_all, 5) of drives, links and struts at pose ``p`` by central
    differences of the element lengths of the reference geometry (commanded q and l fixed)."""
    md = plain(machine)
    q0 = ref.joints(md, p[None])[0][0]
    c = {1: -machine.common["d"] / 2, 2: machine.common["d"] / 2}

    def lengths(z):
        x, y, a = p + z[:3]
        s = z[3:]
        A = np.array([x, y])
        out = [s[0], s[1]]
        for i in (1, 2):
            out.append(np.hypot(c[i] - x, q0[i - 1] + s[i - 1] - y))
        for st in machine.struts:
            bx, by = st.platform
            B = A + np.array([np.cos(a) * bx - np.sin(a) * by, np.sin(a) * bx + np.cos(a) * by])
            if st.anchor == "base":
                E = np.array(st.at)
            else:
                i = int(st.anchor[-1])
                E = np.array([c[i] + st.at[0], q0[i - 1] + s[i - 1] + st.at[1]])
            out.append(np.hypot(*(E - B)))
        return np.array(out)

    return np.array([(lengths(h * e) - lengths(-h * e)) / (2 * h) for e in np.eye(5)]).T


@pytest.mark.parametrize("name", ["four", "six"])
def test_the_stiffness_model_of_a_family_machine_against_element_rows_by_differences(name):
    machine = Machine.build(MACHINES[name].struts, name=name, k_slider=1.0e8, k_link=2.7e8, k=5e7)
    acts = machine.joints[:2] + machine.joints[3:]  # strut 1 absent
    robot = pf.Manipulator(machine=machine, actuators=acts)
    p, pd, pdd = states(5, 9)
    f_ext = np.array([500.0, -300.0, 80.0])
    C = robot.compliance(p)
    K = robot.stiffness(p)
    d = robot.deflection(p, pd, pdd, f_ext)
    g = f_ext - robot.generalized_forces(p, pd, pdd)
    present = np.r_[True, True, True, True, False, [True] * (machine.n_struts - 1)]
    EA, k = machine.common["E0"] * machine.common["SA"], machine.common["k"]
    lengths = robot.inverse_kinematics(p).q[:, 2:]
    for i in range(len(p)):
        A = _rows_by_differences(machine, p[i])[present]
        comp = np.r_[[1e-8] * 2, [1 / 2.7e8] * 2, lengths[i, 1:] / EA + 1 / k]
        H = A.T @ (A / comp[:, None])  # stiffness in z = (dp, s)
        Kz = H[:3, :3] - H[:3, 3:] @ np.linalg.solve(H[3:, 3:], H[3:, :3])  # sliders out
        assert rel(K[i], Kz) < 1e-7 and rel(C[i], np.linalg.inv(Kz)) < 1e-7
        np.testing.assert_allclose(K[i] @ C[i], np.eye(3), atol=1e-9)
        np.testing.assert_allclose(C[i], C[i].T, rtol=0, atol=1e-12 * np.abs(C[i]).max())
        np.testing.assert_allclose(d.dp[i], C[i] @ g[i], rtol=1e-10, atol=0)
        # the platform balances: the elements' tensions (tau = -tension) carry the load
        z = np.linalg.solve(H, np.r_[g[i], 0.0, 0.0])
        tension = (A @ z) / comp
        strut_tau = -tension[4:]
        assert rel(d.tau[i, 3:], strut_tau) < 1e-7 and d.tau[i, 2] == 0.0
        assert rel(d.slider_deviation[i], z[3:]) < 1e-7


def test_the_stiffness_model_on_the_paper_layout_reproduces_the_paper_closed_form():
    par = pf.Parameters.paper().replace(k_slider=1.01e8, k_link=2.74e8)
    machine = Machine.from_parameters(par)
    ks = kernels.family(3)
    p, pd, pdd = (np.ascontiguousarray(a.T) for a in states(20, 13))
    fext = np.ascontiguousarray(np.tile([[300.0], [-100.0], [50.0]], (1, 20)))
    for case in ("none", "one", "two"):
        paper = pf.Manipulator.paper_case(case, par)
        theta = family_theta(machine, ks.description, paper.active)
        C, J = np.empty((9, 20)), np.empty((15, 20))
        equilibrium.compliance_chain(ks, p, theta, paper.active, C, J)
        assert rel(C.T.reshape(-1, 3, 3), paper.compliance(p.T)) < 1e-12
        out = [np.empty((3, 20)), np.empty((5, 20)), np.empty((2, 20)), np.empty((2, 20)), J]
        equilibrium.deflection_chain(ks, p, pd, pdd, fext, theta, paper.active, *out)
        d = paper.deflection(p.T, pd.T, pdd.T, fext.T)
        for got, want in zip(out, (d.dp, d.tau, d.link_force, d.slider_deviation)):
            assert rel(got.T, want) < 1e-11


def test_a_simulation_of_a_six_strut_machine_and_its_optimal_payload_against_linprog():
    robot = pf.Manipulator(machine=SIX)
    traj = pf.paper_trajectory(41)
    res = pf.simulate(robot, traj)
    md, act = plain(SIX), robot.actuators
    assert res.tau.shape == (41, 8) and res.u.shape == (41, 6)
    assert "tau_l6 [N]" in res.columns() and "uJ6 [m]" in res.columns()
    assert rel(res.tau, ref.minimum_norm_forces(md, act, traj.p, traj.pdot, traj.pddot)) < 1e-7
    allow, lim = 1e-5, np.full(8, 1e4)
    pay = res.max_payload(d_alpha_allow=allow, tau_max=lim, distribution="optimal")
    J, Q = _balancing(robot, traj.p, traj.pdot, traj.pddot)
    step = 1e3
    for i in range(0, 41, 8):
        args = (md, act, traj.p[i : i + 1], traj.pdot[i : i + 1], traj.pddot[i : i + 1])
        a0 = ref.deformation(*args, np.zeros((1, 8)))[0][0]
        b = np.array(
            [
                (ref.deformation(*args, step * np.eye(8)[j : j + 1])[0][0] - a0) / step
                for j in range(8)
            ]
        )
        # variables (tau / L, Fx / L), L = 10 kN, the d_alpha rows in units of allow (scaled:
        # HiGHS's tolerances are absolute): max Fx, J^T tau = Q - Fx e_x, |tau| <= lim,
        # |a0 + b tau| <= allow
        L, scale = lim[0], np.abs(Q[i]).max()
        res_lp = linprog(
            np.r_[np.zeros(8), -1.0],
            A_ub=np.array([np.r_[b * L / allow, 0.0], np.r_[-b * L / allow, 0.0]]),
            b_ub=[1.0 - a0 / allow, 1.0 + a0 / allow],
            A_eq=np.c_[J[i].T * L / scale, [L / scale, 0.0, 0.0]],
            b_eq=Q[i] / scale,
            bounds=[(-v / L, v / L) for v in lim] + [(0, None)],
        )
        assert res_lp.status == 0
        assert abs(pay.fx_max[i] - res_lp.x[-1] * L) <= 1e-7 * res_lp.x[-1] * L
        assert pay.binding[i] != "none"
    with pytest.raises(ValueError, match="'min-max-force' is computed for the paper's machine"):
        res.max_payload(distribution="min-max-force")


def test_the_telescopic_and_column_checks_and_the_validity_warning_on_a_family_machine():
    robot = pf.Manipulator(machine=FOUR, check_struts=True, check_columns=True)
    p = np.array([[0.0, 0.4, 0.0]])
    report = robot.check_poses(p)
    lengths = ref.joints(plain(FOUR), p)[0][0, 2:]
    spans = [(max(s.l_upper, s.l_lower), s.l_upper + s.l_lower) for s in FOUR.struts]
    outside = [k for k, (lo, hi) in enumerate(spans) if not lo <= lengths[k] <= hi]
    assert outside  # strut 3 (1.0 m + 0.5 m) spans at most 1.5 m of its 2.6 m
    assert report.reasons[0] == "strut out of telescopic range"
    with pytest.raises(
        pf.InvalidSampleError, match=rf"strut out of telescopic range: l{outside[0] + 1} = "
    ):
        robot.jacobian(p)
    high = pf.Manipulator(machine=FOUR, check_columns=True)
    assert high.check_poses([[0.0, 2.5, 0.0]]).reasons[0] == "slider off column"
    soft = pf.Manipulator(machine=Machine.build(FOUR.struts, E0=2e6, k=1e4))
    with pytest.warns(pf.ValidityWarning, match="small-deformation limit"):
        soft.deformation(p, np.zeros(3), np.zeros(3))


STRUT = '[[strut]]\nanchor = "slider1"\n'


@pytest.mark.parametrize(
    "text, message",
    [
        ("[machine]\nL3 = 1.0\n" + STRUT, r"\[machine\]: unknown key 'L3'"),
        ('[[strut]]\nanchor = "slider3"\n', r"strut 1: unknown anchor 'slider3'; choose among"),
        ("[machine]\nL1 = 1.15\n", r"no struts; a machine has 1 to 6"),
        (STRUT * 7, r"7 struts; a machine has at most 6"),
        (STRUT + "l_upper = 0.0\n", r"strut 1: l_upper = 0.0 m: zero length"),
        (STRUT + STRUT, r"strut 2 coincides with strut 1: the machine is singular"),
        ('[[strut]]\nanchor = "base"\n', r"strut 1: a strut on the base needs its fixed point"),
        (STRUT + "l_uper = 1.0\n", r"strut 1: unknown key 'l_uper'; did you mean 'l_upper'\?"),
    ],
)
def test_check_machine_refuses_a_bad_file_with_one_line_and_status_2(
    tmp_path, monkeypatch, capsys, text, message
):
    path = tmp_path / "bad.toml"
    path.write_text(text)
    monkeypatch.chdir(tmp_path)
    assert main(["check-machine", str(path)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith(f"pkmflex: error: {path}: ")
    assert re.search(message, err[0]), err[0]
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.toml"]  # nothing written


def test_check_machine_reports_the_machine_at_a_pose(tmp_path, capsys):
    path = tmp_path / "four.toml"
    path.write_text(FOUR.to_toml())
    assert main(["check-machine", str(path), "--actuators", "q1,q2,l7"]) == 2
    assert "no actuator 'l7'; the machine has q1, q2, l1, l2, l3, l4" in capsys.readouterr().err
    # the pose is valid once the telescopic ranges hold: parts long enough for every strut
    long = Machine.build(
        [
            Strut(s.anchor, s.at, s.platform, l_upper=1.5, l_lower=1.0) if s.anchor == "base" else s
            for s in FOUR.struts
        ],
        name="long",
    )
    path.write_text(long.to_toml())
    assert main(["check-machine", str(path), "--pose", "0.1,0.4,0"]) == 0
    out = capsys.readouterr().out
    q = ref.joints(plain(long), np.array([[0.1, 0.4, 0.0]]))[0][0]
    assert "4 strut(s), 4-strut kernels" in out and f"l4 = {q[5]:.4g} m" in out


def test_a_strut_count_whose_kernels_are_not_cached_says_so_in_one_line(capsys):
    kernels.family.cache_clear()
    ks = kernels.family(2)
    err = capsys.readouterr().err
    todo = ks.uncompiled()
    if todo:  # a fresh cache: the note names the count
        assert err == (
            f"pkmflex: note: {len(todo)} kernel(s) of the machines with 2 strut(s) are not in "
            "Numba's cache yet: each compiles when first called, once (cached for later runs)\n"
        )
    else:
        assert err == ""
    assert kernels.family(2) is ks and capsys.readouterr().err == ""  # once per process


def test_min_deformation_is_infeasible_exactly_where_min_max_force_exceeds_the_limits():
    robot = pf.Manipulator(machine=SIX)
    box = {"x": (-0.4, 0.4), "y": (0.2, 0.8), "alpha": (-0.5, 0.5), "pddot_scale": 8.0}
    p, pd, pdd = pf.random_states(300, np.random.default_rng(2024), robot=robot, **box)
    lim = 6e3
    kw = dict(tau_max=lim, on_invalid="mask")
    s = np.abs(robot.actuator_forces(p, pd, pdd, distribution="min-max-force", **kw).value)
    s = s.max(axis=1) / lim  # NaN where infeasible
    least = robot.actuator_forces(p, pd, pdd, distribution="min-deformation", **kw)
    feasible = least.report.valid
    assert np.isnan(s).sum() > 5 and feasible.sum() > 100  # both kinds occur
    np.testing.assert_array_equal(feasible, ~np.isnan(s))
    assert np.all(np.abs(least.value[feasible]) <= lim * (1 + 4 * np.finfo(float).eps))
    assert np.sum(np.isclose(np.abs(least.value[feasible]), lim, rtol=1e-12)) > 50  # on limits


@pytest.mark.parametrize("which", ["paper-two", "four", "six"])
def test_forward_kinematics_inverts_the_inverse_kinematics(which):
    robot = (
        pf.Manipulator.paper_case("two")
        if which == "paper-two"
        else pf.Manipulator(machine=MACHINES[which])
    )
    p, _, _ = states(100, 17)
    q = ref.joints(plain(robot.machine), p)[0]  # the independent model's joint coordinates
    np.testing.assert_allclose(robot.forward_kinematics(q), p, rtol=0, atol=1e-12)
    np.testing.assert_allclose(robot.forward_kinematics(q[0]), p[0], rtol=0, atol=1e-12)
    q[5, -1] += 1e-3  # a redundant strut that disagrees with the others
    with pytest.raises(ValueError, match="q at sample 5 .* belongs to no pose of the model"):
        robot.forward_kinematics(q)


def test_forward_kinematics_of_a_non_redundant_set_has_two_roots_and_takes_the_nearest():
    robot = pf.Manipulator.paper_case("none")
    p, _, _ = states(100, 19)
    q = robot.inverse_kinematics(p).q
    # the root nearest the true angle is the pose itself
    near = np.array([robot.forward_kinematics(q[i], alpha0=p[i, 2]) for i in range(len(p))])
    np.testing.assert_allclose(near, p, rtol=0, atol=1e-12)
    # from alpha0 = 0, another root at some samples: a pose with the same coordinates
    other = robot.forward_kinematics(q)
    assert np.any(np.abs(other[:, 2] - p[:, 2]) > 1e-3)
    np.testing.assert_allclose(
        robot.inverse_kinematics(other).q[:, [0, 1, 3]], q[:, [0, 1, 3]], atol=1e-12
    )
    np.testing.assert_array_equal(
        other[:, :2].round(12), p[:, :2].round(12)
    )  # A is fixed by q1, q2
    with pytest.raises(ValueError, match="needs both sliders actuated"):
        pf.Manipulator(actuators=("q1", "l1", "l2", "l3")).forward_kinematics(q)
    with pytest.raises(ValueError, match=r"q must be \(5,\) or \(N, 5\)"):
        robot.forward_kinematics(q[:, :3])


def test_motion_of_a_family_machine_energy_tracking_and_the_time_scale():
    robot = pf.Manipulator(machine=FOUR)
    md = plain(FOUR)
    # without forces nothing holds the sliders: the machine falls, T + V of the bodies present
    # (the independent model's) is conserved
    t = np.linspace(0.0, 0.2, 21)
    free = pf.integrate(robot, t, np.array([0.0, 0.4, 0.0]), np.zeros(3), np.zeros(6))
    E = ref.kinetic_energy(md, robot.actuators, free.p, free.pdot)
    E = E + ref.potential_energy(md, robot.actuators, free.p)
    assert free.completed and np.abs(E - E[0]).max() < 1e-9 * np.abs(E).max()
    assert free.p[-1, 1] < 0.4 - 0.1  # it fell
    # the computed-torque law on the model itself tracks exactly while no limit bites
    traj = pf.paper_trajectory(201)
    tracked = pf.track(robot, traj, kp=400.0, kd=40.0)
    assert tracked.saturation_onset is None and tracked.max_error_position < 1e-9
    # at the largest time scale the binding actuator's force reaches its limit
    s, binding, t_bind = pf.time_scale_limit(robot, traj)
    fast = pf.simulate(robot, pf.tracking.scaled(traj, s))
    j = robot.joints.index(binding)
    assert abs(np.abs(fast.tau[:, j]).max() - 1e4) < 1e-6 * 1e4
    assert np.abs(fast.tau).max() <= 1e4 * (1 + 1e-9)
