"""The exact force distributions for any redundancy (``pkmflex.forces.general``).

Random well-posed problems for every r = n_a - 3 from 0 to 5: J_a (n_a, 3) at random, N from
its SVD, ``tau_mn = J_a (J_a^T J_a)^-1 rhs``. The optimal values are compared with
``scipy.optimize.linprog`` (HiGHS) in the forces themselves (``J_a^T tau = rhs``, no null
space; ``tests/reference/distribution_reference.py``), the 2-norm tie-breaks with a brute-force
enumeration of the active sets over the optimal face (least-norm point of every subset of tight
limits, the feasible one of least norm), and for r <= 2 everything with the enumeration solvers
of ``pkmflex.forces.exact`` (and ``exact_payload``) on the machine's five joints.
"""

import itertools

import numpy as np
import pytest
from reference import distribution_reference as ref
from scipy.optimize import linprog

from pkmflex.forces import exact, exact_payload, general

#: Relative tolerance of the optimal values against HiGHS, and of the tie-breaks.
RTOL_VALUE = 1e-9
RTOL_TIE = 1e-7
S = 40  # samples per problem set


def problem(r, n=S, seed=0):
    """Random (J (n, k, 3), rhs (n, 3), tau_mn, N, lim (k,), a0 (n,), b (n, k)), k = r + 3."""
    rng = np.random.default_rng(100 * r + seed)
    k = r + 3
    J = rng.normal(size=(n, k, 3))
    # spread of the loads: some samples infeasible, some far inside the limits
    rhs = rng.normal(size=(n, 3)) * 3000.0 * (1.0 + 0.4 * r) * rng.uniform(0.2, 2.0, (n, 1))
    lim = rng.uniform(2000.0, 6000.0, k)
    b = rng.normal(size=(n, k)) * 1e-8
    a0 = rng.normal(size=n) * 10.0 ** rng.uniform(-6.0, -3.5, n)
    return (J, rhs, *family(J, rhs), lim, a0, b)


def family(J, rhs):
    """tau_mn (n, k) and N (n, k, r) from J (n, k, 3) by its SVD."""
    tau_mn = np.einsum("nij,nj->ni", J @ np.linalg.inv(np.swapaxes(J, 1, 2) @ J), rhs)
    U = np.linalg.svd(J)[0]
    return tau_mn, np.ascontiguousarray(U[:, :, 3:])


def rel(a, b):
    """Largest |a - b| / max(1, |b|) over the samples (0 for none), inf == inf."""
    a, b = np.atleast_2d(a.T).T, np.atleast_2d(b.T).T
    same = (a == b) | (np.isnan(a) & np.isnan(b))
    with np.errstate(invalid="ignore"):
        d = np.where(same, 0.0, np.abs(a - b) / np.maximum(1.0, np.abs(b)))
    return d.max(initial=0.0)


def least_norm_on_face(G, al, bound, eq=None, rtol=1e-9):
    """Brute force: the least |lam| (n, r) with |al_j + G_j lam| <= bound_j (and, given
    ``eq = (c (n, r), e (n,))``, c . lam = e), by enumerating every set of tight limits (with
    their signs) of up to r - (1 if eq) rows: the least-norm point of each set's affine set,
    kept if feasible to ``rtol`` (relative to the bound), the least norm wins."""
    n, k, r = G.shape
    best = np.full(n, np.inf)
    out = np.full((n, r), np.nan)
    q = 0 if eq is None else 1
    for size in range(0, r - q + 1):
        signs = np.array(list(itertools.product((-1.0, 1.0), repeat=size))).reshape(2**size, size)
        for rows in itertools.combinations(range(k), size):
            rows = list(rows)
            A = G[:, rows, :]
            c = signs[None] * bound[:, None, rows] - al[:, None, rows]  # (n, 2^size, size)
            if eq is not None:
                A = np.concatenate([A, eq[0][:, None, :]], axis=1)
                e = np.broadcast_to(eq[1][:, None, None], c.shape[:2] + (1,))
                c = np.concatenate([c, e], axis=2)
            if A.shape[1] == 0:
                lam = np.zeros((n, 1, r))
            else:
                lam = np.einsum("nij,nsj->nsi", np.linalg.pinv(A, rcond=1e-12), c)
            viol = np.abs(al[:, None] + np.einsum("nkr,nsr->nsk", G, lam))
            ok = (viol <= bound[:, None] * (1 + rtol)).all(axis=2)
            if eq is not None:
                res = np.abs(np.einsum("nr,nsr->ns", eq[0], lam) - eq[1][:, None])
                ok &= res <= rtol * (np.abs(eq[1]) + np.abs(eq[0]).sum(axis=1) * 1e4)[:, None]
            nrm = np.where(ok, (lam * lam).sum(axis=2), np.inf)
            j = nrm.argmin(axis=1)
            m = nrm[np.arange(n), j]
            better = m < best
            best[better] = m[better]
            out[better] = lam[better, j[better]]
    return out


def lam_of(tau, tau_mn, N):
    return np.einsum("njr,nj->nr", N, tau - tau_mn)


def payload_lp(J, rhs, unit, a0, a_fx, b, lim, allow):
    """max F over J_a^T tau = rhs - F unit, |tau_j| <= lim_j,
    |a0 + F a_fx + b . tau| <= allow (linprog, scaled), 0 where F = 0 is infeasible."""
    n, k = b.shape
    out = np.empty(n)
    opts = {"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10}
    for i in range(n):
        fs = lim.max()
        bs = np.r_[b[i] * lim, a_fx[i] * fs] / allow
        A_ub = np.array([bs, -bs])
        b_ub = np.array([1.0 - a0[i] / allow, 1.0 + a0[i] / allow])
        A_eq = np.c_[(J[i] * lim[:, None]).T, unit[i] * fs]
        kw = dict(A_ub=A_ub, b_ub=b_ub, A_eq=A_eq, b_eq=rhs[i], method="highs-ds", options=opts)
        c = np.r_[np.zeros(k), -1.0]
        if linprog(c, bounds=[(-1.0, 1.0)] * k + [(0.0, 0.0)], **kw).status == 2:
            out[i] = 0.0
            continue
        res = linprog(c, bounds=[(-1.0, 1.0)] * k + [(0.0, None)], **kw)
        out[i] = {0: res.x[-1] * fs if res.status == 0 else np.nan, 3: np.inf}.get(res.status, 0.0)
    return out


# -- the least ratio ---------------------------------------------------------------------------
@pytest.mark.parametrize("r", range(6))
def test_min_max_force_against_linprog_and_the_tie_break(r):
    J, rhs, tau_mn, N, lim, _, _ = problem(r)
    tau, s, status = general.min_max_force(tau_mn, N, lim)
    s_ref, _ = ref.least_ratio(J, rhs, lim)
    assert rel(s, s_ref) < RTOL_VALUE
    np.testing.assert_array_equal(status, np.where(s_ref > 1.0, 1, 0))
    # the forces balance and reach s
    np.testing.assert_allclose(np.einsum("nkj,nk->nj", J, tau), rhs, rtol=0, atol=1e-8 * lim.max())
    assert np.abs((np.abs(tau) / lim).max(axis=1) - s).max() < 1e-14
    if r:
        want = least_norm_on_face(N / lim[:, None], tau_mn / lim, np.outer(s, np.ones(r + 3)))
        got = lam_of(tau, tau_mn, N)
        assert rel(got / lim.max(), want / lim.max()) < RTOL_TIE
        assert ((got * got).sum(axis=1) <= (want * want).sum(axis=1) * (1 + 1e-9) + 1e-9).all()


# -- the least deformation ---------------------------------------------------------------------
@pytest.mark.parametrize("r", range(6))
def test_min_deformation_against_linprog_and_the_tie_break(r):
    J, rhs, tau_mn, N, lim, a0, b = problem(r)
    tau, status = general.min_deformation(tau_mn, N, a0, b, lim)
    value, _, feasible = ref.least_deformation(J, rhs, a0, b, lim)
    np.testing.assert_array_equal(status, np.where(feasible, 0, 1))
    assert feasible.sum() > S // 4 and (~feasible).sum() > 0
    d = a0 + (b * tau).sum(axis=1)
    scale = np.abs(b) @ lim
    assert (np.abs(np.abs(d[feasible]) - value[feasible]) / scale[feasible]).max() < RTOL_VALUE
    assert (np.abs(tau[feasible]) / lim).max() <= 1.0 + 1e-12
    # infeasible samples: the forces of the least max ratio
    t_mm, _, _ = general.min_max_force(tau_mn, N, lim)
    np.testing.assert_array_equal(tau[~feasible], t_mm[~feasible])
    if r:
        reach = np.abs(d) < 1e-12 * scale  # d_alpha = 0 reached: a face of minimizers
        assert reach.sum() >= 3
        ok = feasible
        c = np.einsum("njr,nj->nr", N, b)
        e = d - a0 - (b * tau_mn).sum(axis=1)
        want = least_norm_on_face(
            N[ok] / lim[:, None], tau_mn[ok] / lim, np.ones((ok.sum(), r + 3)), (c[ok], e[ok])
        )
        got = lam_of(tau, tau_mn, N)[ok]
        assert rel(got / lim.max(), want / lim.max()) < RTOL_TIE


# -- the optimal payload -----------------------------------------------------------------------
@pytest.mark.parametrize("r", range(6))
def test_optimal_payload_against_linprog(r):
    n = 24
    J, rhs, tau_mn, N, lim, a0, b = problem(r, n=n, seed=1)
    # lighter loads (most samples within the limits), a stiffer d_alpha (its limit binds)
    rhs, tau_mn, b = rhs * 0.5, tau_mn * 0.5, b * 5.0
    rng = np.random.default_rng(r)
    unit = np.zeros((n, 3))
    unit[:, 0] = 1.0
    unit[:, 1:] = rng.normal(size=(n, 2))  # a force at a lever: Fy and Mz with Fx
    t_fx = -np.einsum("nij,nj->ni", J @ np.linalg.inv(np.swapaxes(J, 1, 2) @ J), unit)
    allow = 3e-4
    # without a slope of a0: the repository's reference
    fx, tau, binding, status = general.optimal_payload(
        tau_mn, t_fx, N, a0, np.zeros(n), b, lim, allow
    )
    want = ref.largest_payload(J, rhs, a0, b, lim, allow, unit)
    assert rel(fx, want) < RTOL_VALUE
    over = want == 0.0
    assert (~over).sum() > n // 3
    np.testing.assert_array_equal(status, np.where(over, 1, 0))
    assert (binding[~over] > 0).all() and (binding & 1).sum() >= 3
    # the forces at fx: balancing the payload, within both limits, the binding ones at them
    ok = ~over
    F = fx[ok, None] * unit[ok]
    np.testing.assert_allclose(
        np.einsum("nkj,nk->nj", J[ok], tau[ok]), rhs[ok] - F, rtol=0, atol=1e-7 * lim.max()
    )
    ratio = np.abs(tau[ok]) / lim
    dr = np.abs(a0[ok] + (b[ok] * tau[ok]).sum(axis=1)) / allow
    assert ratio.max() <= 1 + 1e-9 and dr.max() <= 1 + 1e-9
    bits = (binding[ok, None] >> np.arange(r + 4)) & 1 > 0
    at = np.c_[dr, ratio]
    assert np.abs(at[bits] - 1.0).max() < 1e-9
    # with a slope of a0
    a_fx = rng.normal(size=n) * 1e-8
    fx2, _, _, _ = general.optimal_payload(tau_mn, t_fx, N, a0, a_fx, b, lim, allow)
    assert rel(fx2, payload_lp(J, rhs, unit, a0, a_fx, b, lim, allow)) < RTOL_VALUE
    assert rel(fx2, fx) > 1e-6  # the slope matters


def test_payload_unbounded_and_exceeded():
    J, rhs, tau_mn, N, lim, a0, b = problem(2, n=6, seed=2)
    zero = np.zeros((6, 5))
    fx, tau, binding, status = general.optimal_payload(
        tau_mn * 0.01, zero, N, a0 * 0.01, np.zeros(6), b, lim, 1.0
    )
    assert np.isinf(fx).all() and (binding == 0).all() and (status == 0).all()
    assert np.isnan(tau).all()
    # beyond a limit without payload (here |d_alpha| > allow whatever lam: b = 0)
    big = np.full(6, 1e-3)
    fx, tau, binding, status = general.optimal_payload(
        tau_mn * 0.01, -tau_mn, N, big, np.zeros(6), b * 0, lim, 1e-4
    )
    assert (fx == 0.0).all() and (status == 1).all() and (binding == 1).all()
    np.testing.assert_allclose(tau, tau_mn * 0.01, atol=1e-9)


# -- degenerate problems -----------------------------------------------------------------------
@pytest.mark.parametrize("r", [1, 3, 5])
def test_degenerate_problems(r):
    J, rhs, tau_mn, N, lim, a0, b = problem(r, n=24, seed=3)
    k = r + 3
    # b = 0: d_alpha = a0 whatever the forces; the least-norm force within the limits
    tau, status = general.min_deformation(tau_mn, N, a0, 0.0 * b, lim)
    inside = (np.abs(tau_mn) / lim).max(axis=1) <= 1.0
    s_ref, _ = ref.least_ratio(J, rhs, lim)
    np.testing.assert_array_equal(status, np.where(s_ref > 1.0, 1, 0))
    np.testing.assert_allclose(tau[inside], tau_mn[inside], rtol=0, atol=1e-12 * lim.max())
    ok = (status == 0) & ~inside
    want = least_norm_on_face(N[ok] / lim[:, None], tau_mn[ok] / lim, np.ones((ok.sum(), k)))
    assert rel(lam_of(tau, tau_mn, N)[ok] / lim.max(), want / lim.max()) < RTOL_TIE
    # limits so large that none binds: d_alpha = 0 at the least-norm point of c . lam = -d
    huge = np.full(k, 1e12)
    tau, status = general.min_deformation(tau_mn, N, a0, b, huge)
    assert (status == 0).all()
    c = np.einsum("njr,nj->nr", N, b)
    d0 = a0 + (b * tau_mn).sum(axis=1)
    lam = -d0[:, None] * c / (c * c).sum(axis=1, keepdims=True)
    np.testing.assert_allclose(lam_of(tau, tau_mn, N), lam, rtol=1e-9, atol=1e-9)
    assert np.abs(a0 + (b * tau).sum(axis=1)).max() < 1e-16
    tau, s, status = general.min_max_force(tau_mn, N, huge)
    # (the same limit for all: s* scales with it; HiGHS is asked at a moderate one)
    s_ref = ref.least_ratio(J, rhs, np.full(k, 1e4))[0] * 1e-8
    assert (np.abs(s - s_ref) / s_ref).max() < RTOL_VALUE


@pytest.mark.parametrize("r", [1, 2, 4])
def test_parallel_and_fixed_actuators(r):
    """Two actuators with the same row of J_a and the same limit (parallel limits, a segment of
    minimizers), and one actuator whose force the balance fixes (its row of N is zero)."""
    rng = np.random.default_rng(7 + r)
    k = r + 3
    n = 24
    J = rng.normal(size=(n, k, 3))
    J[:, 1] = J[:, 0]
    J[:, :, 2] = 0.0
    J[:, -1] = [0.0, 0.0, 1.0]  # the last actuator alone balances the third component
    rhs = rng.normal(size=(n, 3)) * 2500.0
    lim = rng.uniform(2000.0, 6000.0, k)
    lim[1] = lim[0]
    tau_mn, N = family(J, rhs)
    assert np.abs(N[:, -1]).max() < 1e-14
    b = rng.normal(size=(n, k)) * 1e-8
    a0 = rng.normal(size=n) * 1e-4
    tau, s, status = general.min_max_force(tau_mn, N, lim)
    assert (status != 2).all()
    assert rel(s, ref.least_ratio(J, rhs, lim)[0]) < RTOL_VALUE
    want = least_norm_on_face(N / lim[:, None], tau_mn / lim, np.outer(s, np.ones(k)))
    assert rel(lam_of(tau, tau_mn, N) / lim.max(), want / lim.max()) < RTOL_TIE
    tau, status = general.min_deformation(tau_mn, N, a0, b, lim)
    value, _, feasible = ref.least_deformation(J, rhs, a0, b, lim)
    np.testing.assert_array_equal(status, np.where(feasible, 0, 1))
    d = a0 + (b * tau).sum(axis=1)
    scale = np.abs(b) @ lim
    assert (np.abs(np.abs(d) - value)[feasible] / scale[feasible]).max() < RTOL_VALUE
    unit = np.c_[np.ones(n), rng.normal(size=(n, 2))]
    t_fx = family(J, -unit)[0]
    a_fx = rng.normal(size=n) * 1e-8
    fx, _, _, status = general.optimal_payload(tau_mn * 0.3, t_fx, N, a0, a_fx, b, lim, 5e-4)
    want = payload_lp(J, rhs * 0.3, unit, a0, a_fx, b, lim, 5e-4)
    assert rel(fx, want) < RTOL_VALUE and (status != 2).all() and (fx > 0).sum() > n // 2


def test_tau_mn_need_not_be_orthogonal_to_the_basis():
    """Any particular solution gives the same family, so the same forces."""
    _, _, tau_mn, N, lim, a0, b = problem(3, seed=4)
    shift = tau_mn + np.einsum("njr,nr->nj", N, np.random.default_rng(0).normal(size=(S, 3)) * 1e3)
    for f in (
        lambda t: general.min_max_force(t, N, lim)[0],
        lambda t: general.min_deformation(t, N, a0, b, lim)[0],
    ):
        np.testing.assert_allclose(f(shift), f(tau_mn), rtol=0, atol=1e-9 * lim.max())


# -- against the solvers for r <= 2 (pkmflex.forces.exact) ---------------------------------------
ACTIVE = {0: [1, 1, 1, 0, 0], 1: [1, 1, 1, 1, 0], 2: [1, 1, 1, 1, 1]}


def machine_problem(r, n=200):
    """A problem on the machine's five joints (two sliders, three struts; b zero on the sliders)
    in both layouts: exact.py's (joints, samples) and this module's (samples, active)."""
    act = np.array(ACTIVE[r], dtype=np.float64)
    on = act > 0
    J, rhs, tau_mn, N, _, a0, b = problem(r, n=n, seed=5)
    b[:, :2] = 0.0
    lim5 = np.array([9000.0, 8500.0, 3500.0, 4000.0, 3000.0])
    t5 = np.zeros((n, 5))
    t5[:, on] = tau_mn
    N5 = np.zeros((n, 5, r))
    N5[:, on] = N
    P = np.einsum("nir,njr->nij", N5, N5)
    iu = np.triu_indices(5)
    b5 = np.zeros((n, 5))
    b5[:, on] = b
    soa = {
        "tau": np.ascontiguousarray(t5.T),
        "P": np.ascontiguousarray(P[:, iu[0], iu[1]].T),
        "a0": np.ascontiguousarray(a0[None]),
        "b": np.ascontiguousarray(b5[:, 2:].T),
        "act": act,
        "lim": lim5,
    }
    return J, rhs, tau_mn, N, lim5[on], a0, b, soa, on


@pytest.mark.parametrize("r", [0, 1, 2])
def test_agrees_with_the_enumeration_solvers(r):
    J, rhs, tau_mn, N, lim, a0, b, soa, on = machine_problem(r)
    n = tau_mn.shape[0]
    for strategy in (exact.MIN_MAX_FORCE, exact.MIN_DEFORMATION):
        out = np.empty((5, n)), np.empty((1, n)), np.empty((1, n))
        exact.distribute(
            soa["tau"], soa["P"], soa["a0"], soa["b"], soa["act"], soa["lim"],
            soa["lim"] ** -2, strategy, *out,
        )  # fmt: skip
        want = out[0].T[:, on]
        if strategy == exact.MIN_MAX_FORCE:
            tau, s, status = general.min_max_force(tau_mn, N, lim)
            assert rel(s, out[2][0]) < RTOL_VALUE
        else:
            tau, status = general.min_deformation(tau_mn, N, a0, b, lim)
        over = status == 1
        np.testing.assert_array_equal(over, out[2][0] > 1.0)
        assert 0 < over.sum() < 0.75 * n
        # (exact.py's min-deformation leaves other forces at its infeasible samples)
        done = ~over if strategy == exact.MIN_DEFORMATION else slice(None)
        assert rel(tau[done] / lim.max(), want[done] / lim.max()) < RTOL_TIE
    # the optimal payload, its binding limits by joint
    rng = np.random.default_rng(r)
    unit = np.c_[np.ones(n), rng.normal(size=(n, 2))]
    t_fx = -np.einsum("nij,nj->ni", J @ np.linalg.inv(np.swapaxes(J, 1, 2) @ J), unit)
    tau1 = soa["tau"].copy()
    tau1[on] += t_fx.T
    allow = 2e-4
    f_ref, m_ref = np.empty(n), np.empty(n, dtype=np.int64)
    exact_payload.payload(
        soa["tau"], tau1, soa["P"], soa["a0"], soa["b"], soa["act"], soa["lim"], allow,
        exact_payload.OPTIMAL, f_ref, m_ref,
    )  # fmt: skip
    fx, _, binding, status = general.optimal_payload(
        tau_mn, t_fx, N, a0, np.zeros(n), b, lim, allow
    )
    assert rel(fx, f_ref) < RTOL_VALUE
    joint = np.flatnonzero(on)
    by_joint = np.zeros(n, dtype=np.int64)
    for j, jj in enumerate(joint):
        by_joint |= ((binding >> (1 + j)) & 1) << (1 + jj)
    by_joint |= binding & 1
    inside = (status == 0) & (fx > 0)
    assert inside.sum() > n // 4
    np.testing.assert_array_equal(by_joint[inside], m_ref[inside])


# -- the basis, the checks ---------------------------------------------------------------------
@pytest.mark.parametrize("r", range(6))
def test_null_basis_from_the_projector(r):
    _, _, _, N, _, _, _ = problem(r, n=5)
    P = np.einsum("nir,njr->nij", N, N)
    got = general.null_basis(P, r)
    assert got.shape == N.shape
    np.testing.assert_allclose(np.einsum("nir,njr->nij", got, got), P, atol=1e-14)
    eye = np.broadcast_to(np.eye(r), (5, r, r))
    np.testing.assert_allclose(np.einsum("nir,nis->nrs", got, got), eye, atol=1e-14)
    assert general.null_basis(P[0], r).shape == (r + 3, r)


def test_null_basis_refuses_what_is_no_projector_of_rank_r():
    _, _, _, N, _, _, _ = problem(2, n=3)
    P = np.einsum("nir,njr->nij", N, N)
    with pytest.raises(ValueError, match="not a projector of rank 3"):
        general.null_basis(P, 3)
    bad = P.copy()
    bad[2, 0, 1] += 1e-3
    with pytest.raises(ValueError, match="sample 2 is not symmetric"):
        general.null_basis(bad, 2)
    with pytest.raises(ValueError, match="r must be an integer"):
        general.null_basis(P, 2.0)


def test_inputs_are_checked():
    _, _, tau_mn, N, lim, a0, b = problem(2, n=4)
    with pytest.raises(ValueError, match=r"N\[1\] is not orthonormal"):
        M = N.copy()
        M[1] *= 2.0
        general.min_max_force(tau_mn, M, lim)
    with pytest.raises(ValueError, match="N must be"):
        general.min_max_force(tau_mn, N[:, :, :1], lim)
    with pytest.raises(ValueError, match="tau_max must be > 0"):
        general.min_max_force(tau_mn, N, -lim)
    t = tau_mn.copy()
    t[3, 1] = np.nan
    with pytest.raises(ValueError, match="tau_mn is not finite at sample 3"):
        general.min_deformation(t, N, a0, b, lim)
    with pytest.raises(ValueError, match="b has the shape"):
        general.min_deformation(tau_mn, N, a0, b[:, :2], lim)
    with pytest.raises(ValueError, match="between 3 and 8"):
        general.min_max_force(np.zeros((2, 9)), np.zeros((2, 9, 6)), 1.0)
    with pytest.raises(ValueError, match="allow must be > 0"):
        general.optimal_payload(tau_mn, tau_mn, N, a0, a0, b, lim, 0.0)
