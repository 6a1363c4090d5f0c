"""The emitted kernels against the unoptimized derivation, and their building blocks.

An emitter check, not an independent truth: the reference is the same derivation the kernels
are printed from, evaluated without CSE, the printer or the loop (the independent checks of
the derivation itself are the Lagrange, finite-difference and energy tests).
"""

import math

import numpy as np
import pytest
from pkmflex.generated import chain as chain_module
from reference.parameter_sets import SETS

import pkmflex as pf
from derive import model
from derive.model.symbols import ACCEL, ACTIVE, PARAMETERS, POSE, RATE, TAU, WRENCH
from pkmflex import random_states
from pkmflex.engine import kernels, layout, poses


def _values(p, pd, pdd, f, w, theta):
    vals = {}
    for syms, arr in ((POSE, p), (RATE, pd), (ACCEL, pdd), (WRENCH, f)):
        vals.update(zip(syms, arr.T))
    vals.update(zip(ACTIVE, w))
    vals.update(zip(PARAMETERS, theta))
    return vals


@pytest.mark.parametrize("par", SETS.values(), ids=SETS.keys())
@pytest.mark.parametrize("case", ("none", "one", "two"))
def test_full_chain_equals_unoptimized_derivation(case, par):
    """CSE, the printer, the polynomial sin/cos and the loop change nothing beyond 1e-12."""
    robot = pf.Manipulator.paper_case(case, par)
    p, pd, pdd = random_states(300, seed=40, robot=robot)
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


@pytest.mark.parametrize("par", SETS.values(), ids=SETS.keys())
def test_generalized_force_and_deformation_kernels_equal_unoptimized_derivation(par):
    m = model.build()
    robot = pf.Manipulator.paper_case("two", par)
    p, pd, pdd = random_states(300, seed=42, robot=robot)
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


def test_named_quantities_carry_their_description():
    """Every named definition in a kernel's loop ends with what it is (and its unit)."""
    import re
    from pathlib import Path

    gen = Path(chain_module.__file__).parent
    dyn = (gen / "dynamics.py").read_text()
    assert re.search(r"^        aB_x = .*  # acceleration of B \(m/s\^2\)$", dyn, re.M)
    assert re.search(
        r"^        Q_alpha_g = .*  # generalized force on alpha \(N m\), at pdot = 0, "
        r"pddot = 0$",
        dyn,
        re.M,
    )
    for name in ("chain.py", "deformation.py", "dynamics.py", "kinematics.py"):
        for body in (gen / name).read_text().split("    for i in prange(")[1:]:
            for line in body.splitlines()[1:]:
                m = re.match(r"        (\w+) = (.*)$", line)
                if (
                    m
                    and not re.fullmatch(r"t\d+", m[1])
                    and not re.match(r"\w+(\[\d, i\]|\[i\]\.f\d)$", m[2])
                ):
                    assert re.search(r"\S  # \S", line), (name, line)


@pytest.mark.parametrize("case", ("one", "two"))
def test_checked_row_kernels_write_the_same_values_as_the_column_kernels(case):
    """The ``_checked`` twins the API calls read and write rows (record views): the same values
    as the column kernels, bit for bit (-0.0 written as 0.0), on valid states and on states
    with unreachable poses and non-finite values, where both write NaN alike."""
    robot = pf.Manipulator.paper_case(case)
    p, pd, pdd = random_states(500, seed=45, robot=robot)
    p[::37] = [5.0, 0.1, 0.0]  # unreachable: NaN
    pd[3::41, 1] = np.inf
    f = np.random.default_rng(46).normal(0, 1000, (500, 3))
    n = p.shape[0]
    cols = [np.ascontiguousarray(a.T) for a in (p, pd, pdd, f)]
    lim = poses.limits(robot.params, poses.ALPHA_MAX, poses.STRUT_MIN, True, None)
    R = layout.records
    for column_k, row_k, widths, k_in, extra in (
        (kernels.full_chain, kernels.full_chain_checked, (5, 1, 1), 4, [robot.active]),
        (
            kernels.deformation_chain,
            kernels.deformation_chain_checked,
            (5, 3, 3, 3, 1, 1),
            4,
            [robot.active],
        ),
        (kernels.generalized_forces, kernels.generalized_forces_checked, (3,), 3, []),
    ):
        a = [np.empty((k, n)) for k in widths]
        b = [np.empty((n, k)) for k in widths]
        with np.errstate(all="ignore"):
            column_k(*cols[:k_in], robot.theta, *extra, *a)
            row_k(*(R(x) for x in (p, pd, pdd, f)[:k_in]), robot.theta, *extra, lim,
                  *map(R, b), np.empty(n, np.int8))  # fmt: skip
        for x, y in zip(a, b):
            np.testing.assert_array_equal(x.T, y)
            assert not np.signbit(y[y == 0.0]).any()
        assert np.isnan(b[0][::37]).all()


@pytest.mark.skipif(
    __import__("platform").machine() not in ("x86_64", "AMD64"), reason="x86 machine code"
)
@pytest.mark.parametrize(
    "name, widths, uses_w",
    [
        ("generalized_forces_checked", (3,), False),
        ("deformation_chain_checked", (5, 3, 3, 3, 1, 1), True),
    ],
)
def test_row_kernels_are_vectorized_across_samples_without_gathers(name, widths, uses_w):
    """The API's row kernels must stay vectorized: their record loads and stores done with
    shuffles, not gathers, and the body on packed (ymm or zmm) registers. A 2-D store, a flat
    index or a signed computed index among them turns the loop scalar or gathered (see
    ``derive/codegen/backends/numba/kernel_module.py``), which no result shows; the machine
    code does. The code must not be interleaved either (the vectorized body copied four times
    over, which a reduction in the loop caused, and slower). Compiled afresh (cached code cannot
    be inspected)."""
    import re

    import numba

    robot = pf.Manipulator.paper_case("two")
    n = 64
    R = layout.records
    lim = poses.limits(robot.params, poses.ALPHA_MAX, poses.STRUT_MIN, True, None)
    k = getattr(kernels, name)
    fresh = numba.njit(parallel=True, error_model="numpy")(k.py_func)
    inputs = len(k.py_func.__code__.co_varnames[: k.py_func.__code__.co_argcount]) - len(widths)
    inputs -= 4 if uses_w else 3  # theta, [w], lim, out_code
    args = [R(np.zeros((n, 3)))] * inputs + [robot.theta] + ([robot.active] if uses_w else [])
    args += [lim] + [R(np.empty((n, w))) for w in widths] + [np.empty(n, np.int8)]
    fresh(*args)
    asm = fresh.inspect_asm(fresh.signatures[0])
    packed = len(
        re.findall(r"^\s+v(?:add|sub|mul|div|fn?m(?:add|sub)\d*)pd\s+.*%[yz]mm", asm, re.M)
    )
    assert packed > 300, packed
    # nor interleaved several times over (a reduction in the loop does that: 4x the code)
    plain = len(re.findall(r"^\s+v(?:add|sub|mul|div|fn?m(?:add|sub)\d*)pd\s", asm, re.M))
    assert plain < 1500, plain
    assert not re.search(r"^\s+v(?:gather|scatter)", asm, re.M)
