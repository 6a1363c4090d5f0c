"""Numerical robustness and accuracy of the kernels.

Accuracy: the generalized force Q and the minimum-norm forces tau of the float64 kernels against
the Lagrange derivation (derive/reference/lagrange.py) and a closed-form Jacobian, both evaluated
with mpmath at 40 digits, at 50 poses across the workspace (30 inside, 20 within 1e-2 .. 1e-11 m
of the reach limit of a link), on Table 1 and on the asymmetric parameter set. The references take
the parameter set by field name and the actuators (never ``robot.theta``). The errors are
norm-wise per sample, ``max_k |Q_k - Q*_k| / max_k |Q*_k|``; ``pytest -s`` prints the worst.

Robustness: towards the workspace boundary and towards a singular pose every result stays
finite or the pose is refused; nothing overflows to inf silently.
"""

import mpmath as mp
import numpy as np
import pytest
from reference.parameter_sets import SETS

import pkmflex as pf

PAR = pf.Parameters.paper()
CASES = ("none", "one", "two")
PARAMS = pytest.mark.parametrize("par", SETS.values(), ids=SETS.keys())
EPS = np.finfo(float).eps


def reach(par):
    """(low, high): both links reach for low < x < high (|x - c_i| < L_i, c = -+ d/2)."""
    return par.d / 2 - par.L2, par.L1 - par.d / 2


def _poses(par):
    """30 poses inside, 20 near the reach limits: (inside, edge, distance, link at its limit)."""
    rng = np.random.default_rng(60)
    robot = pf.Manipulator.paper_case("two", par)
    lo, hi = reach(par)
    inside = []
    while len(inside) < 30:
        p = np.array(
            [rng.uniform(lo + 0.06, hi - 0.06), rng.uniform(-0.5, 1.6), rng.uniform(-1.0, 1.0)]
        )
        if robot.check_poses(p).valid.all():
            inside.append(p)
    edge, delta, link = [], [], []
    for k in range(2, 12):
        for side in (-1.0, 1.0):
            x = hi - 10.0**-k if side > 0 else lo + 10.0**-k
            edge.append([x, rng.uniform(0.0, 1.2), rng.uniform(-0.5, 0.5)])
            delta.append(10.0**-k)
            link.append(1 if side > 0 else 2)  # x -> c1 + L1: link 1; x -> c2 - L2: link 2
    return np.array(inside), np.array(edge), np.array(delta), np.array(link)


class Study:
    """The poses and random rates, accelerations and wrenches of one parameter set."""

    def __init__(self, par):
        self.par = par
        self.inside, self.edge, self.delta, self.link = _poses(par)
        self.poses = np.vstack([self.inside, self.edge])
        rng = np.random.default_rng(61)
        self.pdot = rng.normal(0.0, 1.0, self.poses.shape)
        self.pddot = rng.normal(0.0, 8.0, self.poses.shape)
        self.f_ext = rng.normal(0.0, 1000.0, self.poses.shape)
        self.n_inside = len(self.inside)


@pytest.fixture(scope="module")
def closed_form_jacobian():
    """mpmath J*(p, params) of joint coordinates written out here from MODEL.md's geometry."""
    import sympy as sp

    from derive.reference.placement import POSE
    from derive.reference.placement import par as P

    x, y, a = POSE
    l0, h, H, d = P("l0"), P("h"), P("H"), P("d")
    q1 = y + sp.sqrt(P("L1") ** 2 - (x + d / 2) ** 2)
    q2 = y + sp.sqrt(P("L2") ** 2 - (x - d / 2) ** 2)
    bx, by = x - l0 * sp.sin(a), y + l0 * sp.cos(a)
    q = sp.Matrix(
        [
            q1,
            q2,
            sp.sqrt((-d / 2 - bx) ** 2 + (q1 + h - by) ** 2),
            sp.sqrt((d / 2 - bx) ** 2 + (q2 + h - by) ** 2),
            sp.sqrt(bx**2 + (H - by) ** 2),
        ]
    )
    return _MpCompiled(list(q.jacobian(sp.Matrix(POSE))))


class _MpCompiled:
    """Expressions evaluated one sample at a time with mpmath (parameters by name)."""

    def __init__(self, exprs):
        import sympy as sp

        from derive.reference.placement import ACCEL, POSE, RATE, par

        free = set().union(*(sp.sympify(e).free_symbols for e in exprs))
        self.names = sorted(s.name for s in free if s not in POSE + RATE + ACCEL)
        args = list(POSE + RATE + ACCEL) + [par(n) for n in self.names]
        self.f = sp.lambdify(args, exprs, modules="mpmath", cse=True)

    def __call__(self, params, p, pd=(0, 0, 0), pdd=(0, 0, 0)):
        vals = params.as_dict()
        return self.f(*_mp(p), *_mp(pd), *_mp(pdd), *_mp([vals[n] for n in self.names]))


@pytest.fixture(scope="module")
def lagrange_mp(lagrange):
    """mpmath Q*(params, p, pd, pdd) of the Lagrange derivation, per set of struts present."""
    from derive.reference import lagrange as lg

    cache = {}

    def get(actuators):
        struts = lg.present_struts(actuators)
        if struts not in cache:
            cache[struts] = _MpCompiled(list(lg.lagrange_model(struts)[0]))
        return cache[struts]

    return get


def _mp(v):
    return [mp.mpf(float(t)) for t in v]


def _reference_forces(Qf, Jf, robot, p, pd, pdd, f):
    """(Q*, tau*) at 40 digits for one sample; the inputs are the kernels' float64 values."""
    Q = mp.matrix(Qf(robot.params, p, pd, pdd))
    J = mp.matrix(5, 3)
    for k, v in enumerate(Jf(robot.params, p)):
        J[k // 3, k % 3] = v
    rows = [i for i, j in enumerate(pf.robot.manipulator.JOINTS) if j in robot.actuators]
    Ja = mp.matrix([[J[i, j] for j in range(3)] for i in rows])
    lam = mp.lu_solve(Ja.T * Ja, Q - mp.matrix(_mp(f)))
    tau_a = Ja * lam
    tau = [mp.mpf(0)] * 5
    for k, i in enumerate(rows):
        tau[i] = tau_a[k]
    return np.array([float(v) for v in Q]), np.array([float(v) for v in tau])


def _rel(a, ref):
    return np.max(np.abs(a - ref)) / np.max(np.abs(ref))


@pytest.fixture(scope="module", params=list(SETS), ids=list(SETS))
def errors(request, lagrange_mp, closed_form_jacobian):
    """(study, {case: (rel. error of Q, of tau, cond(J_a)) per pose}) for one parameter set."""
    st = Study(SETS[request.param])
    out = {}
    with mp.workdps(40):
        for case in CASES:
            robot = pf.Manipulator.paper_case(case, st.par)
            Q = robot.generalized_forces(st.poses, st.pdot, st.pddot)
            tau = robot.actuator_forces(st.poses, st.pdot, st.pddot, f_ext=st.f_ext)
            Qf = lagrange_mp(robot.actuators)
            eQ, et = [], []
            for n in range(len(st.poses)):
                Qr, tr = _reference_forces(
                    Qf,
                    closed_form_jacobian,
                    robot,
                    st.poses[n],
                    st.pdot[n],
                    st.pddot[n],
                    st.f_ext[n],
                )
                eQ.append(_rel(Q[n], Qr))
                et.append(_rel(tau[n], tr))
            Ja = robot.jacobian(st.poses)[:, robot.active > 0]
            out[case] = np.array(eQ), np.array(et), np.linalg.cond(Ja)
    return st, out


def _worst(st, errors, which):
    worst = max(
        ((errs[which][n], case, n) for case, errs in errors.items() for n in range(len(st.poses))),
        key=lambda t: t[0],
    )
    e, case, n = worst
    return e, f"case {case}, p = ({', '.join(f'{v:.12g}' for v in st.poses[n])})"


def _table(st, errors):
    """Print the worst errors inside and per distance from the reach limit."""
    print("distance to reach limit (m) | worst rel. error Q | worst rel. error tau")
    rows = [("inside", slice(0, st.n_inside))]
    rows += [
        (f"{dl:.0e}", st.n_inside + np.flatnonzero(st.delta == dl))
        for dl in sorted(set(st.delta), reverse=True)
    ]
    for label, idx in rows:
        eq = max(errs[0][idx].max() for errs in errors.values())
        et = max(errs[1][idx].max() for errs in errors.values())
        print(f"{label:>27} | {eq:18.2e} | {et:.2e}")


def test_generalized_force_accuracy(errors, record_property):
    st, errs = errors
    e, where = _worst(st, errs, 0)
    print(f"\nworst relative error of Q: {e:.3g} at {where}")
    _table(st, errs)
    record_property("worst_rel_error_Q", e)
    L = np.where(st.link == 1, st.par.L1, st.par.L2)
    for case, (eQ, _, _) in errs.items():
        inside = eQ[: st.n_inside]
        assert inside.max() < 2e-14, (case, inside.max())
        # towards the reach limit the terms grow like 1/cos(beta)^3 and cancel: the error may
        # grow like eps / cos(beta)^2, with cos(beta) ~ sqrt(2 delta / L)
        cos_beta = np.sqrt(2.0 * st.delta / L)
        assert np.all(eQ[st.n_inside :] < 100 * EPS / cos_beta**2), (case, eQ[st.n_inside :])


def test_actuator_force_accuracy(errors, record_property):
    st, errs = errors
    e, where = _worst(st, errs, 1)
    print(f"\nworst relative error of tau: {e:.3g} at {where}")
    record_property("worst_rel_error_tau", e)
    for case, (eQ, et, cond) in errs.items():
        # backward-stable distribution: error up to about cond(J_a)^2 eps on top of Q's
        bound = 100 * EPS * cond**2 + 10 * eQ
        assert np.all(et < bound), (case, (et / bound).max())
        assert et[: st.n_inside].max() < 2e-14, case


# -- robustness ---------------------------------------------------------------------------------
@PARAMS
@pytest.mark.parametrize("case", CASES)
def test_towards_the_reach_limit_results_stay_finite_or_are_refused(par, case):
    robot = pf.Manipulator.paper_case(case, par)
    edge = reach(par)[1]
    x = edge - np.array([10.0**-k for k in range(1, 17)] + [0.0])
    x = np.concatenate([x, np.nextafter(edge, 0.0)[None]])
    p = np.column_stack([x, np.full_like(x, 0.4), np.zeros_like(x)])
    pd, pdd = np.tile([0.5, 0.1, 0.2], (len(x), 1)), np.tile([2.0, 1.0, -1.0], (len(x), 1))
    rep = robot.check_poses(p)
    for name, args in (
        ("jacobian", (p,)),
        ("inverse_kinematics", (p,)),
        ("mass_matrix", (p,)),
        ("gravity_forces", (p,)),
        ("bias_forces", (p, pd)),
        ("generalized_forces", (p, pd, pdd)),
        ("actuator_forces", (p, pd, pdd)),
        ("deformation", (p, pd, pdd)),
    ):
        m = getattr(robot, name)(*args, on_invalid="mask")
        value = m.value
        outs = (
            [np.asarray(v) for v in vars(value).values()] if hasattr(value, "__dict__") else [value]
        )
        for a in outs:
            # valid samples are finite, refused ones NaN: never inf, never a silent NaN
            assert np.isfinite(a[m.valid]).all(), name
            assert np.isnan(a[~m.valid]).all(), name
        # x = c1 + L1 exactly is out of reach (|x - c1| = L1); everything closer is computed,
        # except where J_a is inverted and cond(J_a) > cond_max
        assert not m.valid[-2] and m.report.reasons[-2] == "unreachable"
        if name in ("actuator_forces", "deformation"):
            np.testing.assert_array_equal(m.valid, rep.valid)
        else:
            np.testing.assert_array_equal(m.valid, rep.valid | (rep.reasons == "singular"))
            assert m.valid[:14].all(), name  # down to 1e-14 m from the limit


def _singular_alpha(robot, x, y):
    """alpha at which strut 2 is parallel to the platform (J_a singular for case "none")."""
    lo, hi = -1.2, 0.0
    f = lambda a: np.sin(robot.inverse_kinematics([x, y, a]).phi[1] - a)  # noqa: E731
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(lo) * f(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


@PARAMS
def test_towards_a_singular_pose_forces_grow_then_the_pose_is_refused(par):
    robot = pf.Manipulator.paper_case("none", par)
    a0 = _singular_alpha(robot, 0.1, 0.4)
    offsets = np.array([10.0**-k for k in range(1, 17)] + [0.0])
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


@PARAMS
@pytest.mark.parametrize("case", CASES)
def test_kernel_condition_estimate_bounds_the_exact_condition(par, case):
    """The singularity check may only miss nothing: the kernel's estimate is >= cond2(J_a)."""
    from pkmflex.engine import kernels

    robot = pf.Manipulator.paper_case(case, par)
    a0 = _singular_alpha(pf.Manipulator.paper_case("none", par), 0.1, 0.4)
    p = np.vstack([Study(par).poses, [[0.1, 0.4, a0 + 10.0**-k] for k in range(2, 12)]])
    P = np.ascontiguousarray(p.T)
    n = P.shape[1]
    tau, da, cond = np.empty((5, n)), np.empty((1, n)), np.empty((1, n))
    kernels.full_chain(
        P,
        np.zeros_like(P),
        np.zeros_like(P),
        np.zeros_like(P),
        robot.theta,
        robot.active,
        tau,
        da,
        cond,
    )
    exact = np.linalg.cond(robot.jacobian(p)[:, robot.active > 0])
    est = np.sqrt(cond[0])
    assert np.all(est >= exact * (1 - 1e-6)), (est / exact).min()
    # and not loose: condF(N) <= 3 cond2(N) for 3x3 N = J_a^T J_a, so est <= sqrt(3) cond2(J_a)
    ok = exact < 1e6
    assert np.all(est[ok] <= exact[ok] * np.sqrt(3.0) * (1 + 1e-6))
