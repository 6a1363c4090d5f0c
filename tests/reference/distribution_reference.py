"""Independent references for the force distributions, in the actuator forces themselves.

Nothing here uses the null-space basis, the projector or the coefficients the kernels emit:
the balancing condition comes from ``robot.jacobian`` and ``robot.generalized_forces``, the
deformation as a function of tau from the Eq. 49 kernel evaluated at given forces
(``pkmflex.engine.kernels.deformation_kernel``, affine in tau, so two evaluations per actuator
give its
coefficients), the linear programs are solved by ``scipy.optimize.linprog`` (HiGHS, dual
simplex, so the solution is a vertex) and the 2-norm tie-breaks by an explicit enumeration of
the Karush-Kuhn-Tucker active sets of the convex QP, vectorized over samples.
"""

from itertools import combinations

import numpy as np
from scipy.optimize import linprog

from pkmflex.engine import kernels


def problem(robot, p, pd, pdd, f_ext):
    """Per sample: J_a (n, k, 3), rhs Q - Q_ext (n, 3), a0 (n,), b (n, k) of the active set."""
    act = robot.active > 0
    J = robot.jacobian(p)[:, act, :]
    rhs = robot.generalized_forces(p, pd, pdd) - f_ext
    a0, b = deformation_affine(robot, p, pd, pdd)
    return J, rhs, a0, b[:, act]


def d_alpha_of(robot, p, pd, pdd, tau):
    """d_alpha (n,) at given forces tau (n, 5), from the Eq. 49 kernel."""
    n = p.shape[0]
    soa = [np.ascontiguousarray(a.T) for a in (p, pd, pdd, tau)]
    u, uj, U, d = np.empty((3, n)), np.empty((3, n)), np.empty((3, n)), np.empty((1, n))
    kernels.deformation_kernel(*soa, robot.theta, robot.active, u, uj, U, d)
    return d[0]


def deformation_affine(robot, p, pd, pdd, step=1.0e4):
    """a0 (n,) and b (n, 5) of d_alpha = a0 + b . tau, from evaluations at given forces."""
    n = p.shape[0]
    zero = np.zeros((n, 5))
    a0 = d_alpha_of(robot, p, pd, pdd, zero)
    b = np.zeros((n, 5))
    for j in range(5):
        t = zero.copy()
        t[:, j] = step
        b[:, j] = (d_alpha_of(robot, p, pd, pdd, t) - a0) / step
    return a0, b


def weighted(J, rhs, weights):
    """tau_a = W^-1 J_a (J_a^T W^-1 J_a)^-1 (Q - Q_ext), W = diag(weights) (n, k)."""
    Winv = 1.0 / np.asarray(weights)
    JW = J * Winv[:, None]
    M = np.einsum("nki,nkj->nij", J, JW)
    return np.einsum("nki,ni->nk", JW, np.linalg.solve(M, rhs[..., None])[..., 0])


def _lp(c, A_ub, b_ub, A_eq, b_eq, bounds):
    res = linprog(
        c,
        A_ub=A_ub,
        b_ub=b_ub,
        A_eq=A_eq,
        b_eq=b_eq,
        bounds=bounds,
        method="highs-ds",
        options={"primal_feasibility_tolerance": 1e-10, "dual_feasibility_tolerance": 1e-10},
    )
    return res


def least_deformation(J, rhs, a0, b, lim):
    """min |a0 + b . tau| over J_a^T tau = rhs, |tau_j| <= lim_j, by linprog, per sample.

    Returns (value (n,), tau (n, k) a minimizer (a vertex), feasible (n,) bool). Variables
    scaled: tau_j / lim_j and the value in units of sum_j |b_j| lim_j.
    """
    n, k = b.shape
    out, ok = np.full(n, np.nan), np.zeros(n, bool)
    tau = np.full((n, k), np.nan)
    for i in range(n):
        sd = np.sum(np.abs(b[i]) * lim)
        bs = b[i] * lim / sd
        c = np.r_[np.zeros(k), 1.0]
        A_ub = np.array([np.r_[bs, -1.0], np.r_[-bs, -1.0]])
        b_ub = np.array([-a0[i] / sd, a0[i] / sd])
        A_eq = np.c_[(J[i] * lim[:, None]).T, np.zeros(3)]
        res = _lp(c, A_ub, b_ub, A_eq, rhs[i], [(-1.0, 1.0)] * k + [(0.0, None)])
        if res.status == 0:
            out[i], ok[i] = res.x[-1] * sd, True
            tau[i] = res.x[:k] * lim
        elif res.status != 2:
            raise RuntimeError(f"linprog failed at sample {i}: {res.message}")
    return out, tau, ok


def least_ratio(J, rhs, lim):
    """s* = min max_j |tau_j| / lim_j over J_a^T tau = rhs, by linprog, per sample.

    Returns (s* (n,), tau (n, k) a minimizer (a vertex)).
    """
    n, k = J.shape[:2]
    out = np.empty(n)
    tau = np.empty((n, k))
    for i in range(n):
        c = np.r_[np.zeros(k), 1.0]
        eye = np.eye(k)
        A_ub = np.r_[np.c_[eye, -np.ones(k)], np.c_[-eye, -np.ones(k)]]
        A_eq = np.c_[(J[i] * lim[:, None]).T, np.zeros(3)]
        res = _lp(c, A_ub, np.zeros(2 * k), A_eq, rhs[i], [(None, None)] * k + [(0.0, None)])
        if res.status != 0:
            raise RuntimeError(f"linprog failed at sample {i}: {res.message}")
        out[i] = res.x[-1]
        tau[i] = res.x[:k] * lim
    return out, tau


def largest_payload(J, rhs, a0, b, lim, allow, unit):
    """max F >= 0 with J_a^T tau = rhs - F unit, |tau_j| <= lim_j, |a0 + b . tau| <= allow,
    by linprog, per sample; 0 where F = 0 is already infeasible (MODEL.md: a limit exceeded
    without payload gives 0, even if a larger F would be feasible), inf where unbounded."""
    n, k = b.shape
    out = np.empty(n)
    for i in range(n):
        c = np.r_[np.zeros(k), -1.0]
        bs = b[i] * lim / allow
        A_ub = np.array([np.r_[bs, 0.0], np.r_[-bs, 0.0]])
        b_ub = np.array([1.0 - a0[i] / allow, 1.0 + a0[i] / allow])
        A_eq = np.c_[(J[i] * lim[:, None]).T, unit[i]]
        if _lp(c, A_ub, b_ub, A_eq, rhs[i], [(-1.0, 1.0)] * k + [(0.0, 0.0)]).status == 2:
            out[i] = 0.0
            continue
        res = _lp(c, A_ub, b_ub, A_eq, rhs[i], [(-1.0, 1.0)] * k + [(0.0, None)])
        if res.status == 0:
            out[i] = res.x[-1]
        elif res.status == 2:
            out[i] = 0.0
        elif res.status == 3:
            out[i] = np.inf
        else:
            raise RuntimeError(f"linprog failed at sample {i}: {res.message}")
    return out


def least_norm(J, rhs, G, h, E=None, e=None, rtol=1e-10):
    """The least-norm tau (n, k) with J_a^T tau = rhs, [E tau = e] and G tau <= h, per sample.

    G (n, m, k), h (n, m): inequalities; E (n, q, k), e (n, q): extra equalities. The convex
    QP's optimum is the least-norm point of the affine set of some active subset of the
    inequalities (at most k - 3 - q + 1 of them here, the last for faces that shrink to a
    point at an optimal level); every subset is solved for all samples at once, the feasible
    candidates (to ``rtol`` of each right-hand side's scale) kept, the one of least norm wins.
    """
    n, k = J.shape[:2]
    A0 = np.swapaxes(J, 1, 2)  # (n, 3, k)
    c0 = rhs
    if E is not None:
        A0 = np.concatenate([A0, E], axis=1)
        c0 = np.concatenate([c0, e], axis=1)
    m = G.shape[1]
    free = k - A0.shape[1]
    best = np.full(n, np.inf)
    out = np.full((n, k), np.nan)
    scale = np.abs(h) + 1e-300
    for size in range(0, free + 2):
        for S in combinations(range(m), size):
            A = np.concatenate([A0, G[:, list(S), :]], axis=1)
            c = np.concatenate([c0, h[:, list(S)]], axis=1)
            # least-norm (least-squares where the rows are dependent) solution of A tau = c,
            # rows scaled to unit norm (b is ~1e-8 rad/N, J ~1)
            rn = np.linalg.norm(A, axis=2)
            As, cs = A / rn[..., None], c / rn
            tau = np.einsum("nkq,nq->nk", np.linalg.pinv(As, rcond=1e-13), cs)
            tn = np.linalg.norm(tau, axis=1, keepdims=True)
            viol = np.einsum("nmk,nk->nm", G, tau) - h
            res = np.abs(np.einsum("nqk,nk->nq", A, tau) - c)
            ok = (viol <= rtol * (scale + np.linalg.norm(G, axis=2) * tn)).all(axis=1)
            ok &= (res <= rtol * (np.abs(c) + np.linalg.norm(A, axis=2) * tn)).all(axis=1)
            nrm = np.einsum("nk,nk->n", tau, tau)
            better = ok & (nrm < best)
            best[better] = nrm[better]
            out[better] = tau[better]
    return out
