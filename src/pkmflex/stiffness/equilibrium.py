"""The stiffness model of any machine of the family, solved per sample from its elements.

The family's kernels (``stiffness_elements``, ``derive/model/elements.py``) give every element's
first-order elongation row ``a_e`` in ``z = (dx, dy, d_alpha, s_1, s_2)`` and its compliance
``c_e`` (0 for a rigid element). With the element tensions ``f`` the model of MODEL.md,
"Stiffness", is the equilibrium and the elements' laws,

    sum_e a_e f_e = (g, 0, 0),      a_e . z = c_e f_e,       g = Q_ext - Q,

a symmetric linear system in ``(z, f)`` (elements present: a drive only on an actuated
slider, a strut only when actuated; the links always). Per sample the compliant elements
condense into a 5 x 5 stiffness and the rigid ones stay as constraints, a system of at most 9
unknowns solved by Gaussian elimination with partial pivoting (compiled).
On the paper's layout it is the closed form of :mod:`pkmflex.generated.stiffness` (tested).
The actuator forces are the tensions' opposites (``tau = -f``, positive pushing a slider up, a
strut longer), the link forces the links' tensions, the slider deviations ``s``.
"""

from __future__ import annotations

import numpy as np
from numba import njit

#: The entries of z: the platform's displacement, then the sliders' deviations.
Z = ("dx", "dy", "d_alpha", "s1", "s2")


def present(active) -> np.ndarray:
    """(m_all,) bool: the elements present for the activity weights ``active`` (n_joints,):
    drives of the actuated sliders, both links, the actuated struts."""
    active = np.asarray(active) > 0
    return np.r_[active[:2], True, True, active[2:]]


def solve(rows, compliance, active, loads):
    """``(z, f)`` of the equilibrium under the loads on the platform.

    Parameters
    ----------
    rows : (5 m_all, S) elongation rows of every element (the kernel's layout)
    compliance : (m_all, S) compliances (m/N)
    active : (n_joints,) activity weights, joint order
    loads : (S, 3, K) K loads ``g`` per sample (N, N, N m)

    Returns
    -------
    z : (S, 5, K) displacements and slider deviations (m, m, rad, m, m); NaN where the system
        is singular (a free direction)
    f : (S, m_all, K) element tensions (N), 0 for an element not present
    """
    keep = present(active)
    S = rows.shape[1]
    K = loads.shape[2]
    z = np.empty((S, 5, K))
    f = np.zeros((S, keep.size, K))
    _solve(
        np.ascontiguousarray(rows),
        np.ascontiguousarray(compliance),
        keep,
        np.ascontiguousarray(loads, dtype=np.float64),
        z,
        f,
    )
    return z, f


@njit(cache=True, error_model="numpy")
def _solve(rows, comp, keep, loads, z, f):
    """Per sample: the compliant elements condensed into the stiffness ``H = sum a a^T / c``
    (5 x 5), the rigid ones (``c = 0``) kept as constraints ``a . z = 0`` with their tensions
    as multipliers, ``[[H, G^T], [G, 0]] [z; f_G] = [g, 0, 0; 0]`` solved by Gaussian
    elimination with partial pivoting (NaN where singular); the compliant tensions are then
    ``a . z / c``."""
    m_all = keep.size
    K = loads.shape[2]
    for i in range(rows.shape[1]):
        n_rigid = 0
        for e in range(m_all):
            if keep[e] and comp[e, i] == 0.0:
                n_rigid += 1
        size = 5 + n_rigid
        A = np.zeros((size, size + K))
        r = 5
        for e in range(m_all):
            if not keep[e]:
                continue
            c = comp[e, i]
            if c == 0.0:
                for k in range(5):
                    A[r, k] = rows[5 * e + k, i]
                    A[k, r] = rows[5 * e + k, i]
                r += 1
            else:
                for k in range(5):
                    for q in range(5):
                        A[k, q] += rows[5 * e + k, i] * rows[5 * e + q, i] / c
        for k in range(3):
            for j in range(K):
                A[k, size + j] = loads[i, k, j]
        singular = False
        for col in range(size):  # elimination with partial pivoting
            piv, big = col, abs(A[col, col])
            for rr in range(col + 1, size):
                if abs(A[rr, col]) > big:
                    piv, big = rr, abs(A[rr, col])
            if not big > 0.0:
                singular = True
                break
            if piv != col:
                for q in range(size + K):
                    A[col, q], A[piv, q] = A[piv, q], A[col, q]
            for rr in range(col + 1, size):
                factor = A[rr, col] / A[col, col]
                if factor != 0.0:
                    for q in range(col, size + K):
                        A[rr, q] -= factor * A[col, q]
        if singular:
            z[i] = np.nan
            for e in range(m_all):
                for j in range(K):
                    f[i, e, j] = np.nan if keep[e] else 0.0
            continue
        x = np.empty((size, K))
        for rr in range(size - 1, -1, -1):
            for j in range(K):
                acc = A[rr, size + j]
                for q in range(rr + 1, size):
                    acc -= A[rr, q] * x[q, j]
                x[rr, j] = acc / A[rr, rr]
        r = 5
        for e in range(m_all):
            if not keep[e]:
                continue
            c = comp[e, i]
            for j in range(K):
                if c == 0.0:
                    f[i, e, j] = x[r, j]
                else:
                    elong = 0.0
                    for k in range(5):
                        elong += rows[5 * e + k, i] * x[k, j]
                    f[i, e, j] = elong / c
            if c == 0.0:
                r += 1
        for k in range(5):
            for j in range(K):
                z[i, k, j] = x[k, j]


def elements(ks, p, theta):
    """The kernel's rows (5 m_all, S) and compliances (m_all, S) at the poses ``p`` (3, S)."""
    rows, comp = ks.empty_outputs("stiffness_elements", p.shape[1])
    ks.stiffness_elements(p, theta, rows, comp)
    return rows, comp


def compliance_chain(ks, p, theta, w, out_C, out_J):
    """The Cartesian compliance C (9, S) (row-major; m/N, 1/N, rad/(N m)) and the Jacobian
    (for the check of a free direction) over a ``(3, S)`` chunk."""
    rows, comp = elements(ks, p, theta)
    S = p.shape[1]
    z, _ = solve(rows, comp, w, np.broadcast_to(np.eye(3), (S, 3, 3)))
    out_C[:] = z[:, :3, :].reshape(S, 9).T
    ks.jacobian(p, theta, out_J)


def stiffness_chain(ks, p, theta, w, out_K, out_J):
    """``K = C^-1`` (9, S) (row-major; N/m, N, N m/rad) over a ``(3, S)`` chunk (finite only
    without a rigid chain, which the caller refuses)."""
    C = np.empty((9, p.shape[1]))
    compliance_chain(ks, p, theta, w, C, out_J)
    K = np.full((p.shape[1], 3, 3), np.nan)
    Cs = C.T.reshape(-1, 3, 3)
    ok = np.isfinite(Cs).all(axis=(1, 2)) & (np.abs(np.linalg.det(Cs)) > 0)
    K[ok] = np.linalg.inv(Cs[ok])
    out_K[:] = K.reshape(-1, 9).T


def deflection_chain(ks, p, pd, pdd, fext, theta, w, out_dp, out_tau, out_link, out_dev, out_J):
    """Deflection ``dp = C (Q_ext - Q)`` (3, S), actuator forces (n_joints, S), link tensions
    (2, S) and slider deviations (2, S) over a ``(3, S)`` chunk."""
    S = p.shape[1]
    (Q,) = ks.empty_outputs("generalized_forces", S)
    ks.generalized_forces(p, pd, pdd, theta, Q)
    rows, comp = elements(ks, p, theta)
    z, f = solve(rows, comp, w, (fext - Q).T[:, :, None])
    out_dp[:] = z[:, :3, 0].T
    out_dev[:] = z[:, 3:5, 0].T
    out_link[:] = f[:, 2:4, 0].T
    tension = np.concatenate([f[:, :2, 0], f[:, 4:, 0]], axis=1)  # drives, struts: joint order
    out_tau[:] = -tension.T * (w[:, None] > 0)
    ks.jacobian(p, theta, out_J)


def weighted_deformation_chain(
    ks, p, pd, pdd, fext, theta, w, out_tau, out_u, out_u_joint, out_U, out_d_alpha, out_cond
):
    """As the deformation chain (minimum-norm forces, Eqs. 44-48), with the least squares of
    Eq. 49 weighted by the strut chain stiffnesses ``1 / c_S,j`` (the elements' compliances)."""
    ks.deformation_chain(
        p, pd, pdd, fext, theta, w, out_tau, out_u, out_u_joint, out_U, out_d_alpha, out_cond
    )
    _, comp = elements(ks, p, theta)
    k = w[2:, None] / comp[4:]  # strut chain stiffness, 0 if absent
    with np.errstate(all="ignore"):
        out_d_alpha[0] = (k * out_U * (out_u + out_u_joint)).sum(0) / (k * out_U**2).sum(0)
