"""Deformation (Eqs. 44-49) against a plain NumPy evaluation written from MODEL.md.

The accelerations of the centres of the strut parts come from finite differences of the body
positions of ``bodies.py`` (MODEL.md geometry only) along a smooth trajectory; U comes from a
finite difference of the strut lengths in alpha. Every constant (gravity included) comes from the
parameter set; every test runs on Table 1 and on the asymmetric set.
"""

import numpy as np
import pytest
from reference.bodies import body_frames
from reference.parameter_sets import SETS

import pkmflex as pf
from pkmflex import random_states

PARAMS = pytest.mark.parametrize("base", SETS.values(), ids=SETS.keys())
# changed parameter sets draw consistency warnings, which are not under test here
pytestmark = pytest.mark.filterwarnings("ignore::pkmflex.PkmflexWarning")


def smooth_path(t):
    """A smooth motion through the workspace: p(t) (N, 3) and its two derivatives."""
    amp = np.array([0.3, 0.2, 0.4])
    w = np.array([2.1, 3.3, 2.7])
    ph = np.array([0.2, 1.1, -0.4])
    mid = np.array([0.0, 0.5, 0.0])
    arg = np.outer(t, w) + ph
    return mid + amp * np.sin(arg), amp * w * np.cos(arg), -amp * w**2 * np.sin(arg)


def strut_geometry(par, p):
    """Strut lengths l_i and unit vectors s_i (B to E_i), from MODEL.md: (N, 3), (N, 3, 2)."""
    x, y, a = p[:, 0], p[:, 1], p[:, 2]
    B = np.column_stack([x - par.l0 * np.sin(a), y + par.l0 * np.cos(a)])
    E = []
    for c, L in ((-par.d / 2, par.L1), (par.d / 2, par.L2)):
        q = y + np.sqrt(L**2 - (x - c) ** 2)
        E.append(np.column_stack([np.full_like(x, c), q + par.h]))
    E.append(np.column_stack([np.zeros_like(x), np.full_like(x, par.H)]))
    d = np.stack([e - B for e in E], axis=1)
    length = np.linalg.norm(d, axis=2)
    return length, d / length[..., None]


def centre_accelerations(par, t, h=1e-3):
    """Accelerations (N, 3, 2) of the upper and lower part centres, 4th-order differences."""
    weights = {-2: -1 / 12, -1: 4 / 3, 0: -5 / 2, 1: 4 / 3, 2: -1 / 12}
    up = np.zeros((t.size, 3, 2))
    lo = np.zeros((t.size, 3, 2))
    for k, w in weights.items():
        f = body_frames(par, smooth_path(t + k * h)[0])
        for i in (1, 2, 3):
            up[:, i - 1] += w * np.column_stack(f[f"upper{i}"][:2])
            lo[:, i - 1] += w * np.column_stack(f[f"lower{i}"][:2])
    return up / h**2, lo / h**2


def reference_deformation(par, robot, p, a_up, a_lo, tau, h=1e-6):
    """Eqs. 45, 48, 44 and 49 in plain NumPy: u, u_joint (N, 3), U (N, 3), d_alpha (N,)."""
    EA = par.E0 * par.SA
    G = np.array([0.0, -par.g])
    l, s = strut_geometry(par, p)
    shift = np.array([0.0, 0.0, h])
    U = (strut_geometry(par, p + shift)[0] - strut_geometry(par, p - shift)[0]) / (2 * h)
    u = np.zeros((p.shape[0], 3))
    uj = np.zeros((p.shape[0], 3))
    for i in range(3):
        if f"l{i + 1}" not in robot.actuators:
            continue  # absent strut: no deformation
        m3, m4 = getattr(par, f"m3{i + 1}"), getattr(par, f"m4{i + 1}")
        li1, li2 = getattr(par, f"l{i + 1}1"), getattr(par, f"l{i + 1}2")
        f_up = m3 * np.einsum("nk,nk->n", s[:, i], G - a_up[:, i])
        f_lo = m4 * np.einsum("nk,nk->n", s[:, i], G - a_lo[:, i])
        u[:, i] = -tau[:, 2 + i] * l[:, i] / EA - f_up * li1 / (2 * EA) + f_lo * li2 / (2 * EA)
        uj[:, i] = -(f_up + f_lo) / par.k
    act = np.array([f"l{i}" in robot.actuators for i in (1, 2, 3)], dtype=float)
    d_alpha = (act * U * (u + uj)).sum(axis=1) / (act * U**2).sum(axis=1)
    return u, uj, U, d_alpha


@PARAMS
@pytest.mark.parametrize("case", ["none", "one", "two"])
@pytest.mark.parametrize("k", [None, 3.0e6])
def test_u_and_d_alpha_against_numpy_eqs_45_to_49(base, case, k):
    par = base if k is None else base.replace(k=k)
    robot = pf.Manipulator.paper_case(case, par)
    t = np.linspace(0.0, 2.5, 41)
    p, pd, pdd = smooth_path(t)
    f_ext = np.column_stack(
        [np.linspace(-3e3, 3e3, t.size), np.full(t.size, 500.0), np.full(t.size, -200.0)]
    )
    d = robot.deformation(p, pd, pdd, f_ext)
    tau = robot.actuator_forces(p, pd, pdd, f_ext)
    assert d.tau == pytest.approx(tau, rel=1e-12, abs=1e-9)
    a_up, a_lo = centre_accelerations(par, t)
    u, uj, U, da = reference_deformation(par, robot, p, a_up, a_lo, tau)
    scale_u = np.abs(u).max()
    scale_j = np.abs(uj).max()
    assert np.abs(d.u - u).max() <= 1e-7 * scale_u
    assert np.abs(d.u_joint - uj).max() <= 1e-7 * scale_j
    assert np.abs(d.U - U).max() <= 1e-8
    assert np.abs(d.d_alpha - da).max() <= 1e-7 * np.abs(da).max()


@PARAMS
def test_U_is_the_change_of_strut_length_with_alpha_at_fixed_A(base):
    robot = pf.Manipulator.paper_case("two", base)
    p, pd, pdd = random_states(30, seed=11, robot=robot)
    h = 1e-6
    shift = np.array([0.0, 0.0, h])
    l_plus = robot.inverse_kinematics(p + shift).q[:, 2:]
    l_minus = robot.inverse_kinematics(p - shift).q[:, 2:]
    dl = (l_plus - l_minus) / (2 * h)
    U = robot.deformation(p, pd, pdd).U
    assert np.abs(U - dl).max() < 1e-8
    # and it does not depend on which struts are active
    assert robot.deformation(p, pd, pdd).U == pytest.approx(
        pf.Manipulator.paper_case("none", base).deformation(p, pd, pdd).U, abs=1e-14
    )


@PARAMS
@pytest.mark.parametrize("case", ["none", "one", "two"])
def test_tau_and_d_alpha_are_affine_in_f_ext(base, case):
    robot = pf.Manipulator.paper_case(case, base)
    p, pd, pdd = random_states(25, seed=5, robot=robot)
    rng = np.random.default_rng(7)
    f1 = rng.normal(0.0, [2e3, 2e3, 300.0], (25, 3))
    f2 = rng.normal(0.0, [2e3, 2e3, 300.0], (25, 3))
    c1, c2 = 0.7, -1.9
    d0 = robot.deformation(p, pd, pdd)
    d1 = robot.deformation(p, pd, pdd, f1)
    d2 = robot.deformation(p, pd, pdd, f2)
    d12 = robot.deformation(p, pd, pdd, c1 * f1 + c2 * f2)
    for name in ("tau", "d_alpha", "u", "u_joint"):
        a0, a1, a2, a12 = (getattr(d, name) for d in (d0, d1, d2, d12))
        pred = a0 + c1 * (a1 - a0) + c2 * (a2 - a0)
        scale = max(np.abs(a).max() for a in (a0, a1, a2, a12))
        assert np.abs(a12 - pred).max() <= 1e-11 * scale, name


@PARAMS
def test_non_redundant_machine_deformation_ignores_a_force_at_A(base):
    # In {q1, q2, l2} the alpha row of J_a^T tau_a = Q - Q_ext involves only l2 (the sliders do
    # not depend on alpha), so a force at A reaches neither tau_l2 nor d_alpha (MODEL.md).
    robot = pf.Manipulator.paper_case("none", base)
    p, pd, pdd = random_states(20, seed=9, robot=robot)
    f = np.column_stack([np.full(20, 5e3), np.full(20, -3e3), np.zeros(20)])
    d0, d1 = robot.deformation(p, pd, pdd), robot.deformation(p, pd, pdd, f)
    assert d1.tau[:, 3] == pytest.approx(d0.tau[:, 3], rel=1e-10, abs=1e-9)
    assert d1.d_alpha == pytest.approx(d0.d_alpha, rel=1e-10, abs=1e-18)
    assert np.abs(d1.tau[:, :2] - d0.tau[:, :2]).max() > 100.0  # the sliders carry it
