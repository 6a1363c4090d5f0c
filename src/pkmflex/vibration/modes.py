"""Natural frequencies and mode shapes of the elastic model about a pose (MODEL.md, "Vibration").

The elastic model is the stiffness model's (:mod:`pkmflex.stiffness.equilibrium`): its
coordinates ``z = (dx, dy, d_alpha, s_1, s_2)``, its compliant elements condensed into the
stiffness ``H = sum_e a_e a_e^T / c_e`` and its rigid elements (``c_e = 0``: a rigid drive of an
actuated slider, a rigid link) constraints ``a_e . z = 0``. The family's kernel
``elastic_mass`` gives the consistent mass ``M_z`` of ``z`` (every moving body on its pivot,
``derive/model/vibration.py``). Per sample, on an orthonormal basis ``T`` of the motions the
rigid elements allow, ``T^T H T x = omega^2 T^T M_z T x``: a Cholesky factor of the mass, the
symmetric eigenproblem by cyclic Jacobi rotations (compiled), the modes ``z = T x``
mass-normalized. Every machine runs on the family's kernels (the paper's on those of three
struts with its own layout): the same model.
"""

from __future__ import annotations

import math

import numpy as np
from numba import njit, prange

from ..engine import kernels, poses
from ..engine.batches import evaluate
from ..engine.inputs import as_batch
from ..model import errors
from ..model.results import Modes
from ..stiffness.equilibrium import Z, present

#: Relative size below which an eigenvalue of the stiffness is a free direction.
FREE_TOL = 1.0e-12

#: Samples per kernel call: the kernels write (k, S) rows, read back per sample, so a chunk
#: stays in the cache.
CHUNK = 4000

#: The kernel's verdicts per sample.
OK, FREE, MASS = 0, 1, 2


def family_arguments(robot):
    """The family's kernel set and parameter vector of ``robot``'s machine (the paper's machine
    on the kernels of three struts with its own layout)."""
    machine = robot.machine
    ks = kernels.family(machine.n_struts)
    return ks, kernels.family_theta(machine, ks.description, robot._active)


def rigid_elements(robot) -> np.ndarray:
    """(m_all,) bool: the elements present that are rigid (drives of actuated sliders with
    ``k_slider = inf``, links with ``k_link = inf``); the struts are always compliant."""
    par = robot.params
    keep = present(robot._active)
    rigid = np.zeros(keep.size, dtype=bool)
    rigid[:2] = keep[:2] & math.isinf(par.k_slider)
    rigid[2:4] = math.isinf(par.k_link)
    return rigid


def coordinates(robot) -> tuple:
    """The names of the modes' rows: ``dx, dy, d_alpha`` and each slider's deviation that no
    rigid drive holds at zero."""
    rigid = rigid_elements(robot)
    return Z[:3] + tuple(Z[3 + i] for i in range(2) if not rigid[i])


def natural_frequencies(robot, p, on_invalid: str = "raise", progress=None):
    """Natural frequencies (Hz) and mass-normalized mode shapes of ``robot``'s elastic model
    about the pose(s) ``p``, the actuators held; see
    :meth:`pkmflex.Manipulator.natural_frequencies`."""
    checked = evaluate(robot, "compliance", p, on_invalid, progress)
    Pt, single = as_batch("p", p, finite=False)
    P = Pt.T
    report = checked.report if on_invalid == "mask" else None
    S = P.shape[0]
    rigid = rigid_elements(robot)
    k = 5 - int(rigid.sum())
    names = coordinates(robot)
    rows_kept = np.array([r for r, name in enumerate(Z) if name in names], dtype=np.int64)
    hz = np.empty((S, k))
    shapes = np.empty((S, rows_kept.size, k))
    valid = np.ones(S, dtype=np.bool_) if report is None else report.valid
    verdict = np.zeros(S, dtype=np.int64)
    ks, theta = family_arguments(robot)
    keep = present(robot._active)
    for lo in range(0, S, CHUNK):
        hi = min(S, lo + CHUNK)
        Pc = np.ascontiguousarray(Pt[:, lo:hi])
        rows, comp = ks.empty_outputs("stiffness_elements", hi - lo)
        ks.stiffness_elements(Pc, theta, rows, comp)
        (M,) = ks.empty_outputs("elastic_mass", hi - lo)
        ks.elastic_mass(Pc, theta, M)
        _modes(
            rows,
            comp,
            keep,
            rigid,
            M,
            valid[lo:hi],
            rows_kept,
            hz[lo:hi],
            shapes[lo:hi],
            verdict[lo:hi],
        )
    bad = np.flatnonzero(verdict != OK)
    if bad.size:
        hz[bad], shapes[bad] = np.nan, np.nan
        if report is None:
            refuse(P, verdict)
        code = report.code.copy()
        reason = {FREE: poses.FREE, MASS: poses.BAD_RESULT}
        for i in bad:
            code[i] = reason[int(verdict[i])]
        first = _message(P, int(bad[0]), int(verdict[bad[0]]))
        earlier = report.first if not report.valid[: bad[0]].all() else None
        report = poses.report(code, earlier or first)
    out = Modes(hz[0] if single else hz, shapes[0] if single else shapes, names)
    return poses.Masked(out, report) if on_invalid == "mask" else out


def refuse(P, verdict) -> None:
    """Raise :class:`~pkmflex.InvalidSampleError` for the first sample of ``verdict`` (S,)
    that is not OK (a free direction, a mass not positive definite), ``P`` (S, 3) the poses."""
    bad = np.flatnonzero(verdict != OK)
    if bad.size:
        i = int(bad[0])
        reason = poses.REASONS[poses.FREE if verdict[i] == FREE else poses.BAD_RESULT]
        raise errors.InvalidSampleError(_message(P, i, int(verdict[i])), index=i, reason=reason)


def _message(P, i, verdict) -> str:
    if verdict == FREE:
        why = (
            "free direction: the elastic model has a motion no element resists (a natural "
            "frequency of 0 Hz); actuate more, or give finite stiffnesses to what holds it"
        )
    else:
        why = (
            "the consistent mass is not positive definite: an inertia about its pivot below "
            "m r^2 of its part (pkmflex check-params lists them)"
        )
    return poses.invalid_message(P.T, i, why)


@njit(cache=True, error_model="numpy", inline="always")
def _hypot(a, b):
    """sqrt(a^2 + b^2) without the libm call where the squares cannot overflow."""
    big = max(abs(a), abs(b))
    if big < 1e150:
        return math.sqrt(a * a + b * b)
    return big * math.sqrt((a / big) ** 2 + (b / big) ** 2)


@njit(cache=True, error_model="numpy")
def _symmetric_eigen(V, d, e):
    """Eigenvalues ``d`` (n,) and eigenvectors (the columns of ``V``) of the symmetric matrix
    given in ``V`` (n x n, overwritten): Householder reduction to tridiagonal form, then the
    implicit QL iteration (EISPACK's tred2 and tql2, as in JAMA); ``e`` (n,) scratch. Not
    sorted."""
    n = d.size
    for j in range(n):
        d[j] = V[n - 1, j]
    for i in range(n - 1, 0, -1):  # tred2
        scale, h = 0.0, 0.0
        for k in range(i):
            scale += abs(d[k])
        if scale == 0.0:
            e[i] = d[i - 1]
            for j in range(i):
                d[j] = V[i - 1, j]
                V[i, j] = 0.0
                V[j, i] = 0.0
        else:
            for k in range(i):
                d[k] /= scale
                h += d[k] * d[k]
            f = d[i - 1]
            g = math.sqrt(h)
            if f > 0.0:
                g = -g
            e[i] = scale * g
            h -= f * g
            d[i - 1] = f - g
            for j in range(i):
                e[j] = 0.0
            for j in range(i):
                f = d[j]
                V[j, i] = f
                g = e[j] + V[j, j] * f
                for k in range(j + 1, i):
                    g += V[k, j] * d[k]
                    e[k] += V[k, j] * f
                e[j] = g
            f = 0.0
            for j in range(i):
                e[j] /= h
                f += e[j] * d[j]
            hh = f / (h + h)
            for j in range(i):
                e[j] -= hh * d[j]
            for j in range(i):
                f, g = d[j], e[j]
                for k in range(j, i):
                    V[k, j] -= f * e[k] + g * d[k]
                d[j] = V[i - 1, j]
                V[i, j] = 0.0
        d[i] = h
    for i in range(n - 1):  # accumulate the transformations
        V[n - 1, i] = V[i, i]
        V[i, i] = 1.0
        h = d[i + 1]
        if h != 0.0:
            for k in range(i + 1):
                d[k] = V[k, i + 1] / h
            for j in range(i + 1):
                g = 0.0
                for k in range(i + 1):
                    g += V[k, i + 1] * V[k, j]
                for k in range(i + 1):
                    V[k, j] -= g * d[k]
        for k in range(i + 1):
            V[k, i + 1] = 0.0
    for j in range(n):
        d[j] = V[n - 1, j]
        V[n - 1, j] = 0.0
    V[n - 1, n - 1] = 1.0
    e[0] = 0.0
    for i in range(1, n):  # tql2
        e[i - 1] = e[i]
    e[n - 1] = 0.0
    f, tst1, eps = 0.0, 0.0, 2.0**-52
    for l in range(n):  # noqa: E741 (EISPACK's name)
        tst1 = max(tst1, abs(d[l]) + abs(e[l]))
        m = l
        while m < n - 1 and abs(e[m]) > eps * tst1:
            m += 1
        if m > l:
            for _ in range(64):
                g = d[l]
                p = (d[l + 1] - g) / (2.0 * e[l])
                r = _hypot(p, 1.0)
                if p < 0.0:
                    r = -r
                d[l] = e[l] / (p + r)
                d[l + 1] = e[l] * (p + r)
                dl1 = d[l + 1]
                h = g - d[l]
                for i in range(l + 2, n):
                    d[i] -= h
                f += h
                p = d[m]
                c, c2, c3 = 1.0, 1.0, 1.0
                el1 = e[l + 1]
                s, s2 = 0.0, 0.0
                for i in range(m - 1, l - 1, -1):
                    c3, c2, s2 = c2, c, s
                    g = c * e[i]
                    h = c * p
                    r = _hypot(p, e[i])
                    e[i + 1] = s * r
                    s = e[i] / r
                    c = p / r
                    p = c * d[i] - s * g
                    d[i + 1] = h + s * (c * g + s * d[i])
                    for k in range(n):
                        h = V[k, i + 1]
                        V[k, i + 1] = s * V[k, i] + c * h
                        V[k, i] = c * V[k, i] - s * h
                p = -s * s2 * c3 * el1 * e[l] / dl1
                e[l] = s * p
                d[l] = c * p
                if not abs(e[l]) > eps * tst1:
                    break
        d[l] = d[l] + f
        e[l] = 0.0


@njit(cache=True, error_model="numpy", inline="always")
def _orthonormalize(U, n):
    """Row ``n`` of ``U`` made orthogonal to rows ``0..n-1`` (orthonormal) and of unit norm."""
    for u in range(n):
        d = 0.0
        for q in range(5):
            d += U[u, q] * U[n, q]
        for q in range(5):
            U[n, q] -= d * U[u, q]
    nrm = 0.0
    for q in range(5):
        nrm += U[n, q] * U[n, q]
    inv = 1.0 / math.sqrt(nrm)
    for q in range(5):
        U[n, q] *= inv


@njit(cache=True, error_model="numpy", inline="always")
def sample_system(rows, comp, keep, rigid, M, i, U, pe, MT, Kr, Mr):
    """Sample ``i``'s reduced system: ``U`` (5, 5) orthonormal rows, the rigid elements' rows
    (Gram-Schmidt) then the basis ``T`` of the motions they allow (rows ``n_r..4``, the unit
    vector with the largest residual in turn); ``Kr = sum_e (T^T a_e)(T^T a_e)^T / c_e`` over
    the compliant elements and ``Mr = T^T M_z T`` (k, k). Returns ``n_r``."""
    m_all = keep.size
    k = Kr.shape[0]
    n_u = 0
    for e in range(m_all):
        if not (keep[e] and rigid[e]):
            continue
        for q in range(5):
            U[n_u, q] = rows[5 * e + q, i]
        _orthonormalize(U, n_u)
        n_u += 1
    n_r = n_u
    if n_r == 0:  # no rigid element: T is the identity
        for a in range(5):
            for b in range(5):
                U[a, b] = 1.0 if a == b else 0.0
                Kr[a, b] = 0.0
                Mr[a, b] = M[5 * a + b, i]
        for e in range(m_all):
            if keep[e]:
                c_e = comp[e, i]
                for a in range(5):
                    ra = rows[5 * e + a, i] / c_e
                    for b in range(a, 5):
                        Kr[a, b] += ra * rows[5 * e + b, i]
        for a in range(5):
            for b in range(a):
                Kr[a, b] = Kr[b, a]
        return 0
    while n_u < 5:
        best, best_q = -1.0, 0
        for cand in range(5):
            res = 1.0
            for u in range(n_u):
                res -= U[u, cand] * U[u, cand]
            if res > best:
                best, best_q = res, cand
        for q in range(5):
            U[n_u, q] = 1.0 if q == best_q else 0.0
        _orthonormalize(U, n_u)
        n_u += 1
    for a in range(k):
        for b in range(k):
            Kr[a, b] = 0.0
    for e in range(m_all):
        if not keep[e] or rigid[e]:
            continue
        for a in range(k):
            acc = 0.0
            for q in range(5):
                acc += rows[5 * e + q, i] * U[n_r + a, q]
            pe[a] = acc
        c_e = comp[e, i]
        for a in range(k):
            for b in range(k):
                Kr[a, b] += pe[a] * pe[b] / c_e
    for r in range(5):
        for b in range(k):
            acc = 0.0
            for c in range(5):
                acc += M[5 * r + c, i] * U[n_r + b, c]
            MT[r, b] = acc
    for a in range(k):
        for b in range(k):
            acc = 0.0
            for r in range(5):
                acc += U[n_r + a, r] * MT[r, b]
            Mr[a, b] = acc
    return n_r


@njit(cache=True, error_model="numpy", inline="always")
def cholesky(A, L):
    """The lower Cholesky factor ``L`` of the symmetric ``A`` (k, k) (the lower triangle
    written); False if ``A`` is not positive definite."""
    k = A.shape[0]
    for a in range(k):
        for b in range(a + 1):
            acc = A[a, b]
            for q in range(b):
                acc -= L[a, q] * L[b, q]
            if a == b:
                if not acc > 0.0:
                    return False
                L[a, a] = math.sqrt(acc)
            else:
                L[a, b] = acc / L[b, b]
    return True


@njit(cache=True, error_model="numpy", inline="always")
def sample_eigen(Kr, Mr, L, X, A, V, order, lam, Xm, ev, ew):
    """``Kr x = lam Mr x``: ``lam`` (k,) ascending, ``Xm`` (k, k) its mass-normalized vectors
    (columns); a Cholesky factor ``L`` of ``Mr``, ``A = L^-1 Kr L^-T`` by
    :func:`_symmetric_eigen` (``ev``, ``ew``: (k,) scratch).
    Returns OK, MASS (``Mr`` not positive definite) or FREE (an eigenvalue <= FREE_TOL times
    the largest)."""
    k = Kr.shape[0]
    if not cholesky(Mr, L):
        return MASS
    for b in range(k):  # X = L^-1 Kr
        for a in range(k):
            acc = Kr[a, b]
            for q in range(a):
                acc -= L[a, q] * X[q, b]
            X[a, b] = acc / L[a, a]
    for a in range(k):  # A = X L^-T = L^-1 Kr L^-T
        for b in range(k):
            acc = X[a, b]
            for q in range(b):
                acc -= A[a, q] * L[b, q]
            A[a, b] = acc / L[b, b]
    for a in range(k):  # symmetric to round-off: take the mean
        for b in range(a + 1, k):
            s = 0.5 * (A[a, b] + A[b, a])
            A[a, b], A[b, a] = s, s
    if k == 1:
        V[0, 0] = 1.0
        ev[0] = A[0, 0]
    else:
        for a in range(k):
            for b in range(k):
                V[a, b] = A[a, b]
        _symmetric_eigen(V, ev, ew)
    top = 0.0
    for a in range(k):  # the order, ascending (insertion sort)
        top = max(top, abs(ev[a]))
        order[a] = a
        r = a
        while r > 0 and ev[order[r - 1]] > ev[a]:
            order[r] = order[r - 1]
            r -= 1
        order[r] = a
    verdict = OK
    for j in range(k):
        a = order[j]
        lam[j] = ev[a]
        if not lam[j] > FREE_TOL * top:
            verdict = FREE
        for r in range(k - 1, -1, -1):  # x = L^-T v
            acc = V[r, a]
            for q in range(r + 1, k):
                acc -= L[q, r] * Xm[q, j]
            Xm[r, j] = acc / L[r, r]
    return verdict


#: Samples per block of the compiled loop: each block (a thread's share) has its own scratch.
BLOCK = 256


@njit(cache=True, error_model="numpy", parallel=True)
def _modes(rows, comp, keep, rigid, M, valid, rows_kept, hz, shapes, flag):
    """Per sample where ``valid``: the reduced system (:func:`sample_system`) and its eigenproblem
    (:func:`sample_eigen`): ``hz`` (S, k) ascending, ``shapes`` (S, len(rows_kept), k) the
    mass-normalized modes' rows ``rows_kept`` of z (the largest entry of each positive),
    ``flag`` (S,) OK, FREE or MASS. NaN where not valid. Blocks of :data:`BLOCK` samples run
    in parallel, each with its own scratch."""
    S = rows.shape[1]
    for blk in prange((S + BLOCK - 1) // BLOCK):
        _modes_block(
            rows,
            comp,
            keep,
            rigid,
            M,
            valid,
            rows_kept,
            hz,
            shapes,
            flag,
            blk * BLOCK,
            min(S, (blk + 1) * BLOCK),
        )


@njit(cache=True, error_model="numpy")
def _modes_block(rows, comp, keep, rigid, M, valid, rows_kept, hz, shapes, flag, lo, hi):
    """:func:`_modes` for the samples ``lo:hi``."""
    k = hz.shape[1]
    U = np.empty((5, 5))
    pe = np.empty(k)
    MT = np.empty((5, k))
    Kr = np.empty((k, k))
    Mr = np.empty((k, k))
    L = np.empty((k, k))
    A = np.empty((k, k))
    V = np.empty((k, k))
    X = np.empty((k, k))
    Xm = np.empty((k, k))
    lam, ev, ew = np.empty(k), np.empty(k), np.empty(k)
    Zm = np.empty(5)
    order = np.empty(k, dtype=np.int64)
    two_pi = 2.0 * math.pi
    for i in range(lo, hi):
        flag[i] = OK
        if not valid[i]:
            for j in range(k):
                hz[i, j] = math.nan
                for r in range(rows_kept.size):
                    shapes[i, r, j] = math.nan
            continue
        n_r = sample_system(rows, comp, keep, rigid, M, i, U, pe, MT, Kr, Mr)
        flag[i] = sample_eigen(Kr, Mr, L, X, A, V, order, lam, Xm, ev, ew)
        if flag[i] == MASS:
            continue
        for j in range(k):
            hz[i, j] = math.sqrt(max(lam[j], 0.0)) / two_pi
            big, sign = 0.0, 1.0
            for r in range(5):  # z = T x, the largest entry positive
                acc = 0.0
                for a in range(k):
                    acc += U[n_r + a, r] * Xm[a, j]
                Zm[r] = acc
                if abs(acc) > big:
                    big, sign = abs(acc), (1.0 if acc > 0.0 else -1.0)
            for r in range(rows_kept.size):
                shapes[i, r, j] = sign * Zm[rows_kept[r]]
