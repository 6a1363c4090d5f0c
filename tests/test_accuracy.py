"""Numerical robustness and accuracy of the kernels.

Accuracy: the generalized force Q and the minimum-norm forces tau of the float64 kernels against
the Lagrange derivation (derive/reference/lagrange.py) and a closed-form Jacobian, both evaluated with
mpmath at 40 digits, at 50 poses across the workspace (30 inside, 20 within 1e-2 .. 1e-11 m of
the reach limit of a link). The errors are norm-wise per sample,
``max_k |Q_k - Q*_k| / max_k |Q*_k|``; ``pytest -s`` prints the worst.

Robustness: towards the workspace boundary and towards a singular pose every result stays
finite or the pose is refused; nothing overflows to inf silently.
"""
import mpmath as mp
import numpy as np
import pytest

import pkmflex as pf

PAR = pf.Parameters.paper()
CASES = ("none", "one", "two")
#: |x| < X_EDGE: both links reach (|x -+ d/2| < L)
X_EDGE = PAR.L1 - PAR.d / 2
EPS = np.finfo(float).eps


def _poses():
    rng = np.random.default_rng(60)
    robot = pf.Manipulator.paper_case("two")
    inside = []
    while len(inside) < 30:
        p = np.array([rng.uniform(-0.5, 0.5), rng.uniform(-0.5, 1.6), rng.uniform(-1.0, 1.0)])
        if robot.check_poses(p).valid.all():
            inside.append(p)
    edge = []
    for k in range(2, 12):
        for side in (-1.0, 1.0):
            edge.append([side * (X_EDGE - 10.0 ** -k), rng.uniform(0.0, 1.2), rng.uniform(-0.5, 0.5)])
    return np.array(inside), np.array(edge)


INSIDE, EDGE = _poses()
POSES = np.vstack([INSIDE, EDGE])
RNG = np.random.default_rng(61)
PDOT = RNG.normal(0.0, 1.0, POSES.shape)
PDDOT = RNG.normal(0.0, 8.0, POSES.shape)
F_EXT = RNG.normal(0.0, 1000.0, POSES.shape)


@pytest.fixture(scope="module")
def reference(lagrange):
    """mpmath functions Q*(p, pd, pdd, theta) (Lagrange) and J*(p, theta) (closed form)."""
    import sympy as sp

    from derive.reference import lagrange as lg
    from derive.model.symbols import ACCEL, P, PARAMETERS, POSE, RATE

    Q, _, _, _ = lg.lagrange_model()            # cached by the session's `lagrange` fixture
    args = list(POSE) + list(RATE) + list(ACCEL) + list(PARAMETERS)
    fQ = sp.lambdify(args, list(Q), modules="mpmath", cse=True)
    # joint coordinates from MODEL.md's geometry, written out here independently
    x, y, a = POSE
    l0, h, H, d = P["l0"], P["h"], P["H"], P["d"]
    q1 = y + sp.sqrt(P["L1"] ** 2 - (x + d / 2) ** 2)
    q2 = y + sp.sqrt(P["L2"] ** 2 - (x - d / 2) ** 2)
    bx, by = x - l0 * sp.sin(a), y + l0 * sp.cos(a)
    q = sp.Matrix([q1, q2, sp.sqrt((-d / 2 - bx) ** 2 + (q1 + h - by) ** 2),
                   sp.sqrt((d / 2 - bx) ** 2 + (q2 + h - by) ** 2),
                   sp.sqrt(bx ** 2 + (H - by) ** 2)])
    fJ = sp.lambdify(list(POSE) + list(PARAMETERS), q.jacobian(sp.Matrix(POSE)), modules="mpmath")
    return fQ, fJ


def _mp(v):
    return [mp.mpf(float(t)) for t in v]


def _reference_forces(reference, robot, p, pd, pdd, f):
    """(Q*, tau*) at 40 digits for one sample; the inputs are the kernels' float64 values."""
    fQ, fJ = reference
    th = _mp(robot.theta)
    Q = mp.matrix(fQ(*_mp(p), *_mp(pd), *_mp(pdd), *th))
    J = mp.matrix(fJ(*_mp(p), *th))
    rows = [i for i in range(5) if robot.active[i] > 0]
    Ja = mp.matrix([[J[i, j] for j in range(3)] for i in rows])
    lam = mp.lu_solve(Ja.T * Ja, Q - mp.matrix(_mp(f)))
    tau_a = Ja * lam
    tau = [mp.mpf(0)] * 5
    for k, i in enumerate(rows):
        tau[i] = tau_a[k]
    return np.array([float(v) for v in Q]), np.array([float(v) for v in tau])


def _rel(a, ref):
    return np.max(np.abs(a - ref)) / np.max(np.abs(ref))


@pytest.fixture(scope="module")
def errors(reference):
    """Norm-wise relative errors of Q and tau per case and pose, and cond(J_a) per pose."""
    out = {}
    with mp.workdps(40):
        for case in CASES:
            robot = pf.Manipulator.paper_case(case)
            Q = robot.generalized_forces(POSES, PDOT, PDDOT)
            tau = robot.actuator_forces(POSES, PDOT, PDDOT, f_ext=F_EXT)
            eQ, et = [], []
            for n in range(len(POSES)):
                Qr, tr = _reference_forces(reference, robot, POSES[n], PDOT[n], PDDOT[n], F_EXT[n])
                eQ.append(_rel(Q[n], Qr))
                et.append(_rel(tau[n], tr))
            Ja = robot.jacobian(POSES)[:, robot.active > 0]
            out[case] = np.array(eQ), np.array(et), np.linalg.cond(Ja)
    return out


def _worst(errors, which):
    worst = max(((errs[which][n], case, n) for case, errs in errors.items()
                 for n in range(len(POSES))), key=lambda t: t[0])
    e, case, n = worst
    return e, f"case {case}, p = ({', '.join(f'{v:.12g}' for v in POSES[n])})"


def _table(errors):
    """Print the worst errors inside and per distance from the reach limit."""
    delta = X_EDGE - np.abs(EDGE[:, 0])
    print("distance to reach limit (m) | worst rel. error Q | worst rel. error tau")
    rows = [("inside", slice(0, len(INSIDE)))]
    rows += [(f"{dl:.0e}", len(INSIDE) + np.flatnonzero(np.isclose(delta, dl, rtol=1e-3, atol=0.0)))
             for dl in sorted(set(np.round(delta, 14)), reverse=True)]
    for label, idx in rows:
        eq = max(errs[0][idx].max() for errs in errors.values())
        et = max(errs[1][idx].max() for errs in errors.values())
        print(f"{label:>27} | {eq:18.2e} | {et:.2e}")


def test_generalized_force_accuracy(errors, record_property):
    e, where = _worst(errors, 0)
    print(f"\nworst relative error of Q: {e:.3g} at {where}")
    _table(errors)
    record_property("worst_rel_error_Q", e)
    for case, (eQ, _, _) in errors.items():
        inside = eQ[: len(INSIDE)]
        assert inside.max() < 2e-14, (case, inside.max())
        # towards the reach limit the terms grow like 1/cos(beta)^3 and cancel: the error may
        # grow like eps / cos(beta)^2, with cos(beta) ~ sqrt(2 delta / L)
        delta = X_EDGE - np.abs(EDGE[:, 0])
        cos_beta = np.sqrt(2.0 * delta / PAR.L1)
        assert np.all(eQ[len(INSIDE):] < 100 * EPS / cos_beta ** 2), (case, eQ[len(INSIDE):])


def test_actuator_force_accuracy(errors, record_property):
    e, where = _worst(errors, 1)
    print(f"\nworst relative error of tau: {e:.3g} at {where}")
    record_property("worst_rel_error_tau", e)
    for case, (eQ, et, cond) in errors.items():
        # backward-stable distribution: error up to about cond(J_a)^2 eps on top of Q's
        bound = 100 * EPS * cond ** 2 + 10 * eQ
        assert np.all(et < bound), (case, (et / bound).max())
        assert et[: len(INSIDE)].max() < 2e-14, case


# -- robustness ---------------------------------------------------------------------------------
@pytest.mark.parametrize("case", CASES)
def test_towards_the_reach_limit_results_stay_finite_or_are_refused(case):
    robot = pf.Manipulator.paper_case(case)
    x = X_EDGE - np.array([10.0 ** -k for k in range(1, 17)] + [0.0])
    x = np.concatenate([x, np.nextafter(X_EDGE, 0.0)[None]])
    p = np.column_stack([x, np.full_like(x, 0.4), np.zeros_like(x)])
    pd, pdd = np.tile([0.5, 0.1, 0.2], (len(x), 1)), np.tile([2.0, 1.0, -1.0], (len(x), 1))
    rep = robot.check_poses(p)
    for name, args in (("jacobian", (p,)), ("inverse_kinematics", (p,)), ("mass_matrix", (p,)),
                       ("gravity_forces", (p,)), ("bias_forces", (p, pd)),
                       ("generalized_forces", (p, pd, pdd)), ("actuator_forces", (p, pd, pdd)),
                       ("deformation", (p, pd, pdd))):
        m = getattr(robot, name)(*args, on_invalid="mask")
        value = m.value
        outs = [np.asarray(v) for v in vars(value).values()] if hasattr(value, "__dict__") else [value]
        for a in outs:
            # valid samples are finite, refused ones NaN: never inf, never a silent NaN
            assert np.isfinite(a[m.valid]).all(), name
            assert np.isnan(a[~m.valid]).all(), name
        # x = X_EDGE exactly is out of reach (|x - c1| = L1); everything closer is computed,
        # except where J_a is inverted and cond(J_a) > cond_max
        assert not m.valid[-2] and m.report.reasons[-2] == "unreachable"
        if name in ("actuator_forces", "deformation"):
            np.testing.assert_array_equal(m.valid, rep.valid)
        else:
            np.testing.assert_array_equal(m.valid, rep.valid | (rep.reasons == "singular"))
            assert m.valid[:14].all(), name     # down to 1e-14 m from the limit


def _singular_alpha(robot, x, y):
    """alpha at which strut 2 is parallel to the platform (J_a singular for case "none")."""
    lo, hi = -1.2, 0.0
    f = lambda a: np.sin(robot.inverse_kinematics([x, y, a]).phi[1] - a)  # noqa: E731
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def test_towards_a_singular_pose_forces_grow_then_the_pose_is_refused():
    robot = pf.Manipulator.paper_case("none")
    a0 = _singular_alpha(robot, 0.1, 0.4)
    offsets = np.array([10.0 ** -k for k in range(1, 17)] + [0.0])
    p = np.column_stack([np.full(offsets.size, 0.1), np.full(offsets.size, 0.4), a0 + offsets])
    zero = np.zeros_like(p)
    m = robot.actuator_forces(p, zero, zero, on_invalid="mask")
    Ja = robot.jacobian(p)[:, robot.active > 0]
    cond = np.linalg.cond(Ja)
    # refused exactly where cond(J_a) > cond_max, computed (and finite) everywhere else
    np.testing.assert_array_equal(m.valid, cond <= robot.cond_max)
    assert set(m.counts) <= {"singular"} and m.counts["singular"] >= 1
    tau = np.abs(m.value[m.valid]).max(axis=1)
    assert np.isfinite(tau).all()
    # the forces grow like cond(J_a) as the pose approaches the singularity
    assert np.all(np.diff(tau) > 0) and tau[-1] > 1e3 * tau[0]
    with pytest.raises(pf.InvalidSampleError, match="singular active Jacobian"):
        robot.actuator_forces(p, zero, zero)


@pytest.mark.parametrize("case", CASES)
def test_kernel_condition_estimate_bounds_the_exact_condition(case):
    """The singularity check may only miss nothing: the kernel's estimate is >= cond2(J_a)."""
    from pkmflex import kernels
    robot = pf.Manipulator.paper_case(case)
    a0 = _singular_alpha(pf.Manipulator.paper_case("none"), 0.1, 0.4)
    p = np.vstack([POSES, [[0.1, 0.4, a0 + 10.0 ** -k] for k in range(2, 12)]])
    P = np.ascontiguousarray(p.T)
    n = P.shape[1]
    tau, da, cond = np.empty((5, n)), np.empty((1, n)), np.empty((1, n))
    kernels.full_chain(P, np.zeros_like(P), np.zeros_like(P), np.zeros_like(P), robot.theta,
                       robot.active, tau, da, cond)
    exact = np.linalg.cond(robot.jacobian(p)[:, robot.active > 0])
    est = np.sqrt(cond[0])
    assert np.all(est >= exact * (1 - 1e-6)), (est / exact).min()
    # and not loose: condF(N) <= 3 cond2(N) for 3x3 N = J_a^T J_a, so est <= sqrt(3) cond2(J_a)
    ok = exact < 1e6
    assert np.all(est[ok] <= exact[ok] * np.sqrt(3.0) * (1 + 1e-6))
