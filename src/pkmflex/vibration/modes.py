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
from numba import njit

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
CHUNK = 1024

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
        code = np.zeros(S, dtype=np.int8) if report is None else report.code.copy()
        reason = {FREE: poses.FREE, MASS: poses.BAD_RESULT}
        for i in bad:
            code[i] = reason[int(verdict[i])]
        first = _message(P, int(bad[0]), int(verdict[bad[0]]))
        if report is None:
            raise errors.InvalidSampleError(
                first, index=int(bad[0]), reason=poses.REASONS[code[bad[0]]]
            )
        earlier = report.first if not report.valid[: bad[0]].all() else None
        report = poses.report(code, earlier or first)
    out = Modes(hz[0] if single else hz, shapes[0] if single else shapes, names)
    return poses.Masked(out, report) if on_invalid == "mask" else out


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


@njit(cache=True, error_model="numpy")
def _jacobi(A, V):
    """Eigenvalues of the symmetric ``A`` (n x n, overwritten: its diagonal) and their vectors
    into ``V`` (columns), by cyclic Jacobi rotations to round-off."""
    n = A.shape[0]
    for r in range(n):
        for c in range(n):
            V[r, c] = 1.0 if r == c else 0.0
    for _ in range(60):
        off, scale = 0.0, 0.0
        for r in range(n):
            scale += A[r, r] * A[r, r]
            for c in range(r + 1, n):
                off += A[r, c] * A[r, c]
        if off <= 1e-30 * scale:  # off-diagonal below 1e-15 of the matrix: round-off
            return
        for a in range(n - 1):
            for b in range(a + 1, n):
                if A[a, b] == 0.0:
                    continue
                theta = (A[b, b] - A[a, a]) / (2.0 * A[a, b])
                t = (1.0 if theta >= 0.0 else -1.0) / (abs(theta) + math.sqrt(theta * theta + 1.0))
                cs = 1.0 / math.sqrt(t * t + 1.0)
                sn = t * cs
                for r in range(n):  # A <- A J
                    ra, rb = A[r, a], A[r, b]
                    A[r, a], A[r, b] = cs * ra - sn * rb, sn * ra + cs * rb
                for c in range(n):  # A <- J^T A
                    ac, bc = A[a, c], A[b, c]
                    A[a, c], A[b, c] = cs * ac - sn * bc, sn * ac + cs * bc
                for r in range(n):
                    va, vb = V[r, a], V[r, b]
                    V[r, a], V[r, b] = cs * va - sn * vb, sn * va + cs * vb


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
def _system(rows, comp, keep, rigid, M, i, U, pe, MT, Kr, Mr):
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
def _eigen(Kr, Mr, L, X, A, V, order, lam, Xm):
    """``Kr x = lam Mr x``: ``lam`` (k,) ascending, ``Xm`` (k, k) its mass-normalized vectors
    (columns); a Cholesky factor ``L`` of ``Mr``, ``A = L^-1 Kr L^-T`` by Jacobi rotations.
    Returns OK, MASS (``Mr`` not positive definite) or FREE (an eigenvalue <= FREE_TOL times
    the largest)."""
    k = Kr.shape[0]
    for a in range(k):  # Cholesky Mr = L L^T
        for b in range(a + 1):
            acc = Mr[a, b]
            for q in range(b):
                acc -= L[a, q] * L[b, q]
            if a == b:
                if not acc > 0.0:
                    return MASS
                L[a, a] = math.sqrt(acc)
            else:
                L[a, b] = acc / L[b, b]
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
    else:
        _jacobi(A, V)
    top = 0.0
    for a in range(k):  # the order, ascending (insertion sort)
        top = max(top, abs(A[a, a]))
        order[a] = a
        r = a
        while r > 0 and A[order[r - 1], order[r - 1]] > A[a, a]:
            order[r] = order[r - 1]
            r -= 1
        order[r] = a
    verdict = OK
    for j in range(k):
        a = order[j]
        lam[j] = A[a, a]
        if not lam[j] > FREE_TOL * top:
            verdict = FREE
        for r in range(k - 1, -1, -1):  # x = L^-T v
            acc = V[r, a]
            for q in range(r + 1, k):
                acc -= L[q, r] * Xm[q, j]
            Xm[r, j] = acc / L[r, r]
    return verdict


@njit(cache=True, error_model="numpy")
def _modes(rows, comp, keep, rigid, M, valid, rows_kept, hz, shapes, flag):
    """Per sample where ``valid``: the reduced system (:func:`_system`) and its eigenproblem
    (:func:`_eigen`): ``hz`` (S, k) ascending, ``shapes`` (S, len(rows_kept), k) the
    mass-normalized modes' rows ``rows_kept`` of z (the largest entry of each positive),
    ``flag`` (S,) OK, FREE or MASS. NaN where not valid."""
    k = hz.shape[1]
    S = rows.shape[1]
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
    lam = np.empty(k)
    Zm = np.empty(5)
    order = np.empty(k, dtype=np.int64)
    two_pi = 2.0 * math.pi
    for i in range(S):
        flag[i] = OK
        if not valid[i]:
            for j in range(k):
                hz[i, j] = math.nan
                for r in range(rows_kept.size):
                    shapes[i, r, j] = math.nan
            continue
        n_r = _system(rows, comp, keep, rigid, M, i, U, pe, MT, Kr, Mr)
        flag[i] = _eigen(Kr, Mr, L, X, A, V, order, lam, Xm)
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
