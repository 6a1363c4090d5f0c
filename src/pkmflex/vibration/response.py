"""The elastic response along a motion: the elastic model's small deflection under the loads of
the rigid motion, integrated in time (MODEL.md, "Vibration").

Along the samples of a motion, at the pose of each, the elastic model of
:mod:`pkmflex.vibration.modes` (its reduced stiffness ``K``, consistent mass ``M`` and modes)
carries the load ``g = Q_ext - Q`` on the platform (the rigid motion's inertia and gravity, and
the external wrench): ``M x'' + C x' + K x = T^T (g, 0, 0)``, with the modal damping ``C = M Phi
diag(2 zeta omega) Phi^T M`` (``Phi`` the mass-normalized modes), the coefficients those of the
pose of the step (kineto-elastodynamics: the elastic motion does not change the rigid one). The
step is Newmark's average acceleration (``beta = 1/4``, ``gamma = 1/2``: unconditionally stable,
no numerical damping, the discrete energy balanced exactly for constant coefficients), from the
quasi-static deflection at the first sample, at rest. The state is carried in ``z`` and projected
on each step's basis, so the basis may turn with the pose.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit

from .modes import FREE, MASS, OK, cholesky, sample_eigen, sample_system

__all__ = ["respond", "OK", "FREE", "MASS"]


def respond(rows, comp, keep, rigid, M, g, t, zeta):
    """The response over the samples: ``(z, zdot, z_static, hz, flag)``, ``z``, ``zdot``,
    ``z_static`` (S, 5) in z = (dx, dy, d_alpha, s1, s2) (m, rad; per second), ``hz`` (S, 2)
    the lowest and the highest natural frequency, ``flag`` (S,) OK, FREE or MASS.

    rows, comp, M : the kernels' element rows (5 m_all, S), compliances (m_all, S) and
        consistent masses (25, S); keep, rigid : (m_all,) bool, the elements present and rigid;
        g : (3, S) the load on the platform (N, N, N m); t : (S,) increasing times (s);
        zeta : the modal damping ratio.
    """
    S = t.size
    z, zd, zs = np.empty((S, 5)), np.empty((S, 5)), np.empty((S, 5))
    hz = np.empty((S, 2))
    flag = np.empty(S, dtype=np.int64)
    _respond(rows, comp, keep, rigid, M, g, t, float(zeta), z, zd, zs, hz, flag)
    return z, zd, zs, hz, flag


@njit(cache=True, error_model="numpy", inline="always")
def _cholesky_solve(A, b, L, x):
    """``x = A^-1 b`` for a symmetric positive definite ``A`` (k, k); False if it is not."""
    k = A.shape[0]
    if not cholesky(A, L):
        return False
    for a in range(k):
        acc = b[a]
        for q in range(a):
            acc -= L[a, q] * x[q]
        x[a] = acc / L[a, a]
    for a in range(k - 1, -1, -1):
        acc = x[a]
        for q in range(a + 1, k):
            acc -= L[q, a] * x[q]
        x[a] = acc / L[a, a]
    return True


@njit(cache=True, error_model="numpy")
def _respond(rows, comp, keep, rigid, M, g, t, zeta, z, zd, zs, hz, flag):
    k = 5 - int(np.sum(keep & rigid))
    U = np.empty((5, 5))
    pe, F, Feff = np.empty(k), np.empty(k), np.empty(k)
    x0, v0, a0 = np.empty(k), np.empty(k), np.empty(k)
    x1, v1, a1 = np.empty(k), np.empty(k), np.empty(k)
    xs = np.empty(k)
    MT = np.empty((5, k))
    Kr, Mr, Cr, Keff = np.empty((k, k)), np.empty((k, k)), np.empty((k, k)), np.empty((k, k))
    L, X, A = np.empty((k, k)), np.empty((k, k)), np.empty((k, k))
    V, Xm = np.empty((k, k)), np.empty((k, k))
    MX = np.empty((k, k))
    lam, ev, ew = np.empty(k), np.empty(k), np.empty(k)
    order = np.empty(k, dtype=np.int64)
    zn, vn, an = np.zeros(5), np.zeros(5), np.zeros(5)
    beta, gamma = 0.25, 0.5
    for i in range(t.size):
        n_r = sample_system(rows, comp, keep, rigid, M, i, U, pe, MT, Kr, Mr)
        flag[i] = sample_eigen(Kr, Mr, L, X, A, V, order, lam, Xm, ev, ew)
        if flag[i] != OK:
            for r in range(5):
                z[i, r], zd[i, r], zs[i, r] = math.nan, math.nan, math.nan
            hz[i, 0], hz[i, 1] = math.nan, math.nan
            continue
        hz[i, 0] = math.sqrt(lam[0]) / (2.0 * math.pi)
        hz[i, 1] = math.sqrt(lam[k - 1]) / (2.0 * math.pi)
        for a in range(k):  # the load on the basis, T^T (g, 0, 0)
            acc = 0.0
            for r in range(3):
                acc += U[n_r + a, r] * g[r, i]
            F[a] = acc
        _cholesky_solve(Kr, F, L, xs)
        for r in range(5):
            acc = 0.0
            for a in range(k):
                acc += U[n_r + a, r] * xs[a]
            zs[i, r] = acc
        for a in range(k):  # C = M Xm diag(2 zeta omega) Xm^T M
            for c in range(k):
                acc = 0.0
                for q in range(k):
                    acc += Mr[a, q] * Xm[q, c]
                MX[a, c] = acc
        for a in range(k):
            for c in range(k):
                acc = 0.0
                for q in range(k):
                    acc += MX[a, q] * (2.0 * zeta * math.sqrt(max(lam[q], 0.0))) * MX[c, q]
                Cr[a, c] = acc
        if i == 0:  # the quasi-static deflection, at rest
            for a in range(k):
                x1[a], v1[a], a1[a] = xs[a], 0.0, 0.0
        else:
            dt = t[i] - t[i - 1]
            for a in range(k):  # the previous state on this step's basis
                ax, av, aa = 0.0, 0.0, 0.0
                for r in range(5):
                    u = U[n_r + a, r]
                    ax += u * zn[r]
                    av += u * vn[r]
                    aa += u * an[r]
                x0[a], v0[a], a0[a] = ax, av, aa
            c_m, c_c = 1.0 / (beta * dt * dt), gamma / (beta * dt)
            for a in range(k):
                acc = F[a]
                for c in range(k):
                    Keff[a, c] = Kr[a, c] + c_c * Cr[a, c] + c_m * Mr[a, c]
                    acc += Mr[a, c] * (
                        c_m * x0[c] + v0[c] / (beta * dt) + (0.5 / beta - 1.0) * a0[c]
                    )
                    acc += Cr[a, c] * (
                        c_c * x0[c]
                        + (gamma / beta - 1.0) * v0[c]
                        + dt * (0.5 * gamma / beta - 1.0) * a0[c]
                    )
                Feff[a] = acc
            _cholesky_solve(Keff, Feff, L, x1)
            for a in range(k):
                a1[a] = c_m * (x1[a] - x0[a]) - v0[a] / (beta * dt) - (0.5 / beta - 1.0) * a0[a]
                v1[a] = v0[a] + dt * ((1.0 - gamma) * a0[a] + gamma * a1[a])
        for r in range(5):
            ax, av, aa = 0.0, 0.0, 0.0
            for a in range(k):
                u = U[n_r + a, r]
                ax += u * x1[a]
                av += u * v1[a]
                aa += u * a1[a]
            zn[r], vn[r], an[r] = ax, av, aa
            z[i, r], zd[i, r] = ax, av
