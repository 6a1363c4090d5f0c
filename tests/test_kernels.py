"""The emitted kernels against the unoptimized derivation, and their building blocks."""
import math

import numpy as np
import pytest

import pkmflex as pf
from pkmflex import random_states
from pkmflex import kernels
from pkmflex.generated import chain as chain_module

sp = pytest.importorskip("sympy")
from derive import model                                      # noqa: E402
from derive.model.symbols import ACCEL, ACTIVE, PARAMETERS, POSE, RATE, TAU, WRENCH  # noqa: E402


def _values(p, pd, pdd, f, w, theta):
    vals = {}
    for syms, arr in ((POSE, p), (RATE, pd), (ACCEL, pdd), (WRENCH, f)):
        vals.update(zip(syms, arr.T))
    vals.update(zip(ACTIVE, w))
    vals.update(zip(PARAMETERS, theta))
    return vals


@pytest.mark.parametrize("case", ("none", "one", "two"))
def test_full_chain_equals_unoptimized_derivation(case):
    """CSE, the printer, the polynomial sin/cos and the loop change nothing beyond 1e-12."""
    robot = pf.Manipulator.paper_case(case)
    p, pd, pdd = random_states(300, seed=40)
    f = np.random.default_rng(41).normal(0, 1000, (300, 3))
    c = model.build_chain()
    outs = list(c.tau) + [c.deform["d_alpha"]] + c.deform["u"] + c.deform["u_joint"] + c.deform["U"]
    ref = c.prog.evaluate(outs, _values(p, pd, pdd, f, robot.active, robot.theta))
    ref = np.array([np.broadcast_to(r, (300,)) for r in ref])
    n = p.shape[0]
    args = [np.ascontiguousarray(a.T) for a in (p, pd, pdd, f)] + [robot.theta, robot.active]
    tau, da, cond = np.empty((5, n)), np.empty((1, n)), np.empty((1, n))
    kernels.full_chain(*args, tau, da, cond)
    u, uJ, U = np.empty((3, n)), np.empty((3, n)), np.empty((3, n))
    tau2, da2, cond2 = np.empty((5, n)), np.empty((1, n)), np.empty((1, n))
    kernels.deformation_chain(*args, tau2, u, uJ, U, da2, cond2)
    scale = np.abs(ref).max(axis=1, keepdims=True) + 1e-300
    assert np.max(np.abs(np.vstack([tau, da]) - ref[:6]) / scale[:6]) < 1e-12
    assert np.max(np.abs(np.vstack([tau2, da2, u, uJ, U]) - ref) / scale) < 1e-12


def test_generalized_force_and_deformation_kernels_equal_unoptimized_derivation():
    m = model.build()
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd = random_states(300, seed=42)
    tau = np.random.default_rng(43).normal(0, 3000, (300, 5))
    vals = _values(p, pd, pdd, np.zeros_like(p), robot.active, robot.theta)
    vals.update(zip(TAU, tau.T))
    outs = list(m.Q) + m.deform["u"] + m.deform["u_joint"] + [m.deform["d_alpha"]]
    ref = np.array([np.broadcast_to(r, (300,)) for r in m.prog.evaluate(outs, vals)])
    P, Pd, Pdd, T = (np.ascontiguousarray(a.T) for a in (p, pd, pdd, tau))
    Q = np.empty((3, 300))
    kernels.generalized_forces(P, Pd, Pdd, robot.theta, Q)
    u, uJ, U, da = np.empty((3, 300)), np.empty((3, 300)), np.empty((3, 300)), np.empty((1, 300))
    kernels.deformation_kernel(P, Pd, Pdd, T, robot.theta, robot.active, u, uJ, U, da)
    got = np.vstack([Q, u, uJ, da])
    scale = np.abs(ref).max(axis=1, keepdims=True)
    assert np.max(np.abs(got - ref) / scale) < 1e-12


@pytest.mark.parametrize("limit", [0.8, 4.0, 1e2, 1e5])
def test_polynomial_sin_cos_match_the_c_library(limit):
    x = np.random.default_rng(44).uniform(-limit, limit, 20000)
    x = np.concatenate([x, [0.0, -0.0, math.pi / 4, math.pi / 2, -math.pi, 3 * math.pi / 4]])
    s = np.array([chain_module._sin(v) for v in x])
    c = np.array([chain_module._cos(v) for v in x])
    assert np.max(np.abs(s - np.sin(x))) <= 2.3e-16
    assert np.max(np.abs(c - np.cos(x))) <= 2.3e-16


def test_kernels_carry_their_equation_numbers():
    from pathlib import Path
    gen = Path(chain_module.__file__).parent
    dyn = (gen / "dynamics.py").read_text()
    for eq in ("Eq. 1", "Eq. 12", "Eq. 26", "Eq. 30", "Eqs. 36-37", "Eq. 43"):
        assert f"# {eq}\n" in dyn
    assert "# Eq. 15\n" in (gen / "kinematics.py").read_text()
    assert "# Eq. 49" in (gen / "deformation.py").read_text()
