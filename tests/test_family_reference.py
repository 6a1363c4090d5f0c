"""The NumPy model of any machine of the family (tests/reference/family.py).

(1) On the paper's machine, described from the parameter set by ``paper_machine_dict``, it
agrees with the other references (the bodies and energies of tests/reference/bodies.py, the
joints, Jacobian, gravity, forces and deformation at rest of tests/reference/statics.py) and with
the kernels of ``Manipulator.paper_case`` (inverse kinematics, Jacobian, mass matrix,
generalized forces, deformation) at random valid states of the paper's workspace, on Table 1 and
on the asymmetric parameter set. (2) On machines the kernels do not describe (a fourth strut on
the base off B, a strut with offsets at both ends) it is consistent with itself: power balance
along a motion, M symmetric positive definite and the quadratic form of T, Q affine in pddot
with slope M, an absent strut leaves the paper's machine, the mirror image of a machine gives
the mirrored numbers, the forces balance Q with the least norm and one active strut meets its
compatibility exactly.
"""

import numpy as np
import pytest
from reference import bodies, family, statics
from reference.parameter_sets import SETS
from reference.strategies import states

import pkmflex as pf

# changed parameter sets and far poses draw consistency and validity warnings, not under test
pytestmark = pytest.mark.filterwarnings("ignore::pkmflex.PkmflexWarning")

TABLE_1 = pf.Parameters.paper()
CASES = ("none", "one", "two")
ALL = ("q1", "q2", "l1", "l2", "l3")
PARAMS = pytest.mark.parametrize("par", SETS.values(), ids=SETS.keys())


def rel(a, b):
    """max |a - b| relative to max |b|."""
    return np.max(np.abs(a - b)) / np.max(np.abs(b))


def per_sample(a, b):
    """max over samples of |a - b| relative to that sample's max |b|."""
    return np.max(np.abs(a - b) / np.max(np.abs(b), axis=-1, keepdims=True))


def strut(anchor, at, platform, l_upper=1.0, l_lower=0.5, m_upper=60.0, m_lower=20.0, **kw):
    out = dict(anchor=anchor, at=at, platform=platform, l_upper=l_upper, l_lower=l_lower)
    out.update(m_upper=m_upper, m_lower=m_lower)
    out["I_upper"] = kw.get("I_upper", m_upper * l_upper**2 / 4 * 1.2)
    out["I_lower"] = kw.get("I_lower", m_lower * l_lower**2 / 4 * 1.7)
    return out


def four_struts():
    """The paper's machine with a fourth strut on the base at (0.3, 2.4), attached to the
    platform at (0.1, 0.2)."""
    m = family.paper_machine_dict(TABLE_1)
    m["struts"].append(strut("base", (0.3, 2.4), (0.1, 0.2), 1.1, 0.6, 55.0, 25.0))
    return m


def asymmetric_strut():
    """The paper's machine with strut 2 moved off both its joints: on slider 2 at (-0.08, 0.31),
    on the platform at (0.07, 0.18), with parts of its own."""
    m = family.paper_machine_dict(TABLE_1)
    m["struts"][1] = strut("slider2", (-0.08, 0.31), (0.07, 0.18), 0.9, 0.45, 52.0, 17.0)
    return m


def mirrored(machine):
    """The mirror image about X = 0: left and right swapped, every offset's x negated."""
    c = dict(machine["common"])
    for a, b in (("L1", "L2"), ("m11", "m12"), ("m21", "m22"), ("I21", "I22")):
        c[a], c[b] = c[b], c[a]
    swap = {"slider1": "slider2", "slider2": "slider1", "base": "base"}
    struts = []
    for s in machine["struts"]:
        t = dict(s)
        t["anchor"] = swap[s["anchor"]]
        t["at"] = (-s["at"][0], s["at"][1])
        t["platform"] = (-s["platform"][0], s["platform"][1])
        struts.append(t)
    return {"common": c, "struts": struts}


MIRROR = np.array([-1.0, 1.0, -1.0])


def smooth_path(t):
    """A smooth motion through the paper's workspace: p(t) (N, 3) and its two derivatives."""
    amp = np.array([0.3, 0.2, 0.4])
    w = np.array([2.1, 3.3, 2.7])
    ph = np.array([0.2, 1.1, -0.4])
    arg = np.outer(t, w) + ph
    return (
        np.array([0.0, 0.5, 0.0]) + amp * np.sin(arg),
        amp * w * np.cos(arg),
        -amp * w**2 * np.sin(arg),
    )


@pytest.fixture(scope="module")
def paper_states():
    return states(pf.Manipulator.paper_case("two", TABLE_1), 20240, 100)


# -- (1) the paper's machine ---------------------------------------------------------------------
def test_the_paper_machine_description():
    m = family.paper_machine_dict(TABLE_1)
    assert family.joint_names(m) == ALL
    assert [s["anchor"] for s in m["struts"]] == ["slider1", "slider2", "base"]
    assert [s["at"] for s in m["struts"]] == [(0.0, 0.25), (0.0, 0.25), (0.0, 3.0)]
    assert all(s["platform"] == (0.0, 0.25) for s in m["struts"])
    assert m["struts"][2]["I_upper"] == TABLE_1.I33 and m["struts"][1]["m_lower"] == TABLE_1.m42
    with pytest.raises(ValueError, match="actuators"):
        family.mass_matrix(m, ("q1", "q2", "l4"), np.zeros((1, 3)))


@PARAMS
def test_bodies_and_energies_match_bodies_py(par, paper_states):
    p, pd, _ = paper_states
    m = family.paper_machine_dict(par)
    ours, theirs = family.body_frames(m, p, ALL), bodies.body_frames(par, p)
    assert set(ours) == set(theirs) == set(bodies.present_bodies(ALL))
    for name, (cx, cy, ang, mass, Ic) in ours.items():
        rx, ry, rang, rmass, rIc = theirs[name]
        np.testing.assert_allclose(
            np.column_stack([cx, cy, ang]), np.column_stack([rx, ry, rang]), rtol=0, atol=1e-13
        )
        assert mass == pytest.approx(rmass, rel=1e-15) and Ic == pytest.approx(rIc, rel=1e-13)
    for case in CASES:
        act = pf.PAPER_CASES[case]
        assert set(family.body_frames(m, p, act)) == set(bodies.present_bodies(act))
        total, kinetic = bodies.state_energy(par, act, p, pd)
        T = family.kinetic_energy(m, act, p, pd)
        V = family.potential_energy(m, act, p)
        assert rel(T, kinetic) < 1e-10
        assert rel(T + V, total) < 1e-11


@PARAMS
def test_statics_match_statics_py(par, paper_states):
    p, _, _ = paper_states
    m = family.paper_machine_dict(par)
    q, beta, phi = family.joints(m, p)
    q_ref, s_ref, cb_ref = statics.geometry(par, p)
    np.testing.assert_allclose(q, q_ref, rtol=0, atol=1e-13)
    np.testing.assert_allclose(np.cos(beta), cb_ref, rtol=0, atol=1e-13)
    np.testing.assert_allclose(np.stack([-np.sin(phi), np.cos(phi)], -1), s_ref, rtol=0, atol=1e-13)
    np.testing.assert_allclose(family.jacobian(m, p), statics.jacobian(par, p), rtol=0, atol=1e-8)
    zero = np.zeros_like(p)
    wrench = (1500.0, -800.0, 120.0)
    for case in CASES:
        act = pf.PAPER_CASES[case]
        G = family.generalized_force(m, act, p, zero, zero)
        assert per_sample(G, statics.gravity(par, act, p)) < 1e-9
        tau = family.minimum_norm_forces(m, act, p, zero, zero, wrench)
        tau_ref = statics.forces(par, act, p, wrench)
        assert rel(tau, tau_ref) < 1e-6  # statics.py: a two-point Jacobian, h = 1e-6
        d_alpha = family.deformation(m, act, p, zero, zero, tau_ref)[0]
        assert rel(d_alpha, statics.deformation(par, act, p, tau_ref)) < 1e-6  # its U as well


@PARAMS
def test_kinematics_match_the_kernels(par, paper_states):
    robot = pf.Manipulator.paper_case("two", par)
    p, _, _ = states(robot, 31, 200)
    m = family.paper_machine_dict(par)
    q, beta, phi = family.joints(m, p)
    ik = robot.inverse_kinematics(p)
    for ours, theirs in ((q, ik.q), (beta, ik.beta), (phi, ik.phi)):
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-13)
    np.testing.assert_allclose(family.jacobian(m, p), robot.jacobian(p), rtol=0, atol=1e-8)
    J6 = family.jacobian(m, p, h=5e-4, order=6)
    assert rel(J6, robot.jacobian(p)) < 1e-10


@PARAMS
@pytest.mark.parametrize("case", CASES)
def test_dynamics_and_deformation_match_the_kernels(par, case):
    robot = pf.Manipulator.paper_case(case, par)
    p, pd, pdd = states(robot, 32, 200)
    m = family.paper_machine_dict(par)
    act = robot.actuators
    assert rel(family.mass_matrix(m, act, p), robot.mass_matrix(p)) < 1e-9
    Q = family.generalized_force(m, act, p, pd, pdd)
    assert per_sample(Q, robot.generalized_forces(p, pd, pdd)) < 1e-8
    f_ext = np.column_stack(
        [np.linspace(-3e3, 3e3, len(p)), np.full(len(p), 500.0), np.full(len(p), -200.0)]
    )
    d = robot.deformation(p, pd, pdd, f_ext)
    tau = family.minimum_norm_forces(m, act, p, pd, pdd, f_ext)
    assert rel(tau, d.tau) < 2e-8
    d_alpha, u, u_joint, U = family.deformation(m, act, p, pd, pdd, d.tau)
    np.testing.assert_allclose(U, d.U, rtol=0, atol=1e-9)
    assert rel(d_alpha, d.d_alpha) < 2e-8
    assert rel(u, d.u) < 1e-8
    assert rel(u_joint, d.u_joint) < 1e-8
    assert np.all(u[:, [f"l{j}" not in act for j in (1, 2, 3)]] == 0.0)


# -- (2) machines beyond the paper's -------------------------------------------------------------
MACHINES = {
    "four struts": (four_struts, [ALL + ("l4",), ("q1", "q2", "l4"), ("q2", "l1", "l3", "l4")]),
    "asymmetric strut": (asymmetric_strut, [ALL, ("q1", "q2", "l2"), ("q1", "l2", "l3")]),
}
FAMILY = pytest.mark.parametrize(
    "machine, act",
    [(build(), act) for build, sets in MACHINES.values() for act in sets],
    ids=[f"{name}-{'.'.join(act)}" for name, (_, sets) in MACHINES.items() for act in sets],
)


def test_an_offset_strut_has_the_geometry_of_its_description():
    m = asymmetric_strut()
    p = np.array([[0.13, 0.42, 0.31]])
    x, y, a = p[0]
    q, _, phi = family.joints(m, p)
    D2y = y + np.sqrt(TABLE_1.L2**2 - (x - TABLE_1.d / 2) ** 2)
    E = np.array([TABLE_1.d / 2 - 0.08, D2y + 0.31])
    B = np.array([x + 0.07 * np.cos(a) - 0.18 * np.sin(a), y + 0.07 * np.sin(a) + 0.18 * np.cos(a)])
    assert q[0, 3] == pytest.approx(np.linalg.norm(E - B), rel=1e-14)
    assert np.allclose(
        q[0, 3] * np.array([-np.sin(phi[0, 1]), np.cos(phi[0, 1])]), E - B, atol=1e-14
    )
    # the offsets matter: the paper's machine gives other numbers
    p, pd, pdd = smooth_path(np.linspace(0.0, 2.0, 9))
    paper = family.paper_machine_dict(TABLE_1)
    assert (
        rel(
            family.generalized_force(m, ALL, p, pd, pdd),
            family.generalized_force(paper, ALL, p, pd, pdd),
        )
        > 1e-3
    )


@FAMILY
def test_power_balance_along_a_motion(machine, act):
    """Q . pdot = d(T + V)/dt: the power the platform coordinates deliver is the rate of the
    energy of the bodies present (energy differenced in time, sixth order)."""
    t = np.linspace(0.0, 2.5, 31)
    p, pd, pdd = smooth_path(t)
    Q = family.generalized_force(machine, act, p, pd, pdd)
    h = 1e-3
    offsets, weights = np.array([-3, -2, -1, 1, 2, 3]), np.array([-1, 9, -45, 45, -9, 1]) / 60.0

    def energy(t):
        p, pd, _ = smooth_path(t)
        return family.kinetic_energy(machine, act, p, pd) + family.potential_energy(machine, act, p)

    dE = sum(w * energy(t + k * h) for k, w in zip(offsets, weights)) / h
    power = np.einsum("nk,nk->n", Q, pd)
    assert np.abs(power - dE).max() < 1e-8 * np.abs(power).max()


@FAMILY
def test_mass_matrix_symmetric_positive_definite(machine, act, paper_states):
    p, pd, _ = paper_states
    M = family.mass_matrix(machine, act, p)
    assert np.array_equal(M, np.swapaxes(M, -1, -2))
    assert np.linalg.eigvalsh(M).min() > 0.0
    # T is the quadratic form of M at any rate, not only at the unit rates it was polarized on
    T = family.kinetic_energy(machine, act, p, pd)
    np.testing.assert_allclose(0.5 * np.einsum("ni,nij,nj->n", pd, M, pd), T, rtol=1e-10)


@FAMILY
def test_Q_is_affine_in_pddot_with_slope_M(machine, act, paper_states):
    p, pd, pdd = paper_states
    M = family.mass_matrix(machine, act, p)
    Q1 = family.generalized_force(machine, act, p, pd, pdd)
    Q0 = family.generalized_force(machine, act, p, pd, np.zeros_like(pdd))
    Mp = np.einsum("nij,nj->ni", M, pdd)
    assert per_sample(Q1 - Q0, Mp) < 1e-12
    # the rest is gravity plus a part quadratic in the rates
    G = family.generalized_force(machine, act, p, np.zeros_like(pd), np.zeros_like(pdd))
    Q3 = family.generalized_force(machine, act, p, 3.0 * pd, np.zeros_like(pdd))
    assert per_sample(Q3 - G, 9.0 * (Q0 - G)) < 1e-8  # to the differences' round-off


@FAMILY
def test_forces_balance_with_the_least_norm(machine, act, paper_states):
    p, pd, pdd = paper_states
    f_ext = np.array([1200.0, -300.0, 80.0])
    tau = family.minimum_norm_forces(machine, act, p, pd, pdd, f_ext)
    rows = [family.joint_names(machine).index(a) for a in act]
    inactive = np.setdiff1d(np.arange(tau.shape[1]), rows)
    assert np.all(tau[:, inactive] == 0.0)
    Ja = family.jacobian(machine, p, h=family.H_JACOBIAN_FORCES, order=6)[:, rows, :]
    Q = family.generalized_force(machine, act, p, pd, pdd)
    assert per_sample(np.einsum("nji,nj->ni", Ja, tau[:, rows]), Q - f_ext) < 1e-10
    # least norm: tau_a lies in the range of J_a (orthogonal to every balancing change)
    coeff = np.linalg.lstsq(Ja[0], tau[0, rows], rcond=None)[0]
    np.testing.assert_allclose(
        Ja[0] @ coeff, tau[0, rows], rtol=0, atol=1e-9 * np.abs(tau[0]).max()
    )


def test_an_absent_strut_leaves_the_paper_machine(paper_states):
    p, pd, pdd = paper_states
    four, paper = four_struts(), family.paper_machine_dict(TABLE_1)
    np.testing.assert_array_equal(family.joints(four, p)[0][:, :5], family.joints(paper, p)[0])
    for case in CASES:
        act = pf.PAPER_CASES[case]
        Q4 = family.generalized_force(four, act, p, pd, pdd)
        assert np.array_equal(Q4, family.generalized_force(paper, act, p, pd, pdd))
        tau = family.minimum_norm_forces(four, act, p, pd, pdd)
        assert np.all(tau[:, 5] == 0.0)
        d4 = family.deformation(four, act, p, pd, pdd, tau)
        d3 = family.deformation(paper, act, p, pd, pdd, tau[:, :5])
        assert np.array_equal(d4[0], d3[0]) and np.all(d4[1][:, 3] == 0.0)
    # present, the fourth strut changes the dynamics well beyond the tolerances
    Q = family.generalized_force(four, ALL + ("l4",), p, pd, pdd)
    assert rel(Q, family.generalized_force(paper, ALL, p, pd, pdd)) > 1e-3


@pytest.mark.parametrize("build", [four_struts, asymmetric_strut], ids=["four", "asymmetric"])
def test_the_mirror_image_gives_the_mirrored_numbers(build, paper_states):
    p, pd, pdd = paper_states
    m = build()
    act = tuple(family.joint_names(m))
    mirror_act = tuple({"q1": "q2", "q2": "q1"}.get(a, a) for a in act)
    q = family.joints(m, p)[0]
    qm = family.joints(mirrored(m), p * MIRROR)[0]
    np.testing.assert_allclose(qm, q[:, [1, 0] + list(range(2, q.shape[1]))], rtol=0, atol=1e-13)
    Q = family.generalized_force(m, act, p, pd, pdd)
    Qm = family.generalized_force(mirrored(m), mirror_act, p * MIRROR, pd * MIRROR, pdd * MIRROR)
    assert per_sample(Qm * MIRROR, Q) < 1e-8
    tau = family.minimum_norm_forces(m, act, p, pd, pdd)
    d = family.deformation(m, act, p, pd, pdd, tau)
    tau_m = tau[:, [1, 0] + list(range(2, tau.shape[1]))]
    dm = family.deformation(mirrored(m), mirror_act, p * MIRROR, pd * MIRROR, pdd * MIRROR, tau_m)
    assert rel(-dm[0], d[0]) < 1e-8  # a rotation is mirrored to its opposite
    assert rel(dm[1], d[1]) < 1e-8 and rel(-dm[3], d[3]) < 1e-9
    # the machine is not its own mirror image
    assert per_sample(family.generalized_force(mirrored(m), act, p, pd, pdd), Q) > 1e-3


@pytest.mark.parametrize("build", [four_struts, asymmetric_strut], ids=["four", "asymmetric"])
def test_one_active_strut_meets_its_compatibility(build, paper_states):
    p, pd, pdd = paper_states
    m = build()
    j = len(m["struts"]) - 1 if build is four_struts else 1  # the new strut
    act = ("q1", "q2", f"l{j + 1}")
    tau = family.minimum_norm_forces(m, act, p, pd, pdd)
    d_alpha, u, u_joint, U = family.deformation(m, act, p, pd, pdd, tau)
    np.testing.assert_allclose(u[:, j] + u_joint[:, j], U[:, j] * d_alpha, rtol=1e-12, atol=0)
    others = np.delete(np.arange(u.shape[1]), j)
    assert np.all(u[:, others] == 0.0) and np.all(u_joint[:, others] == 0.0)
    # U is d l / d alpha at fixed A
    h = 1e-6
    e = np.array([0.0, 0.0, h])
    dl = (family.joints(m, p + e)[0] - family.joints(m, p - e)[0])[:, 2:] / (2 * h)
    np.testing.assert_allclose(U, dl, rtol=0, atol=1e-8)
