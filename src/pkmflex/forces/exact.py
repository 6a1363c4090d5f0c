"""Exact per-sample solutions of the small linear and quadratic programs of the redundancy.

The physics comes from the emitted kernel ``generated/redundancy.py``: per sample the
minimum-norm forces ``t`` (one per joint), the projector ``P`` onto the null space of
``J_a^T`` and the coefficients of ``d_alpha = a0 + b . tau``. What is left is an algorithm,
not physics, and it is written by hand here rather than emitted: it branches (pivoting,
enumeration of certificates and vertices), which the emitted kernels, straight-line and
branch-free by design, do not. Its compiled functions call nothing outside this file, so that
Numba's cache (``cache=True``), which is keyed by this file alone, stays valid; the emitted
programs are called from Python only. For the same reason the widths they are written for,
:data:`N_JOINTS` and :data:`N_STRUTS`, are constants of this file, checked at import against
the machine description (:func:`check_widths`), rather than read from it. The maximum
payload's programs (:mod:`pkmflex.forces.exact_payload`) call three of its helpers,
:func:`scaled_rows`, :func:`cofactors3` and :data:`BASIS_NOISE`, and take :data:`N_JOINTS`
(public for that reason): Numba compiles them into that file's cached code, which a change here
does not invalidate, so a change to them must come with a change to that file (its
:data:`~pkmflex.forces.exact_payload.HELPERS_SHA256`, which a test checks).

The problems
------------
Per sample, with n_a active actuators and r = n_a - 3 <= 2 redundant ones:

- a basis: the pivoted Cholesky factor of ``P`` (rank r) is an orthonormal basis ``N``
  (n_a x r) of null(J_a^T), so every balancing force is ``tau = t + N lam``,
  ``|tau|^2 = |t|^2 + |lam|^2`` (``t`` is orthogonal to the null space) and
  ``d_alpha = d + c . lam`` with ``d = a0 + b . t``, ``c = N^T b``;
- limits ``|tau_j| <= m_j`` read, with ``alpha_j = t_j / m_j`` and ``gamma_j = N_j / m_j``,
  ``|alpha_j + gamma_j . lam| <= 1``: an intersection of slabs in lam (an interval for r = 1,
  a convex polygon for r = 2);
- the least ratio ``s* = min_lam max_j |tau_j| / m_j`` is, by linear-programming duality,
  ``max |c_S . alpha_S| / |c_S|_1`` over the subsets S of r + 1 rows, ``c_S`` spanning the
  left null space of ``gamma_S`` (its cofactors; for r = 1 the pair ``(gamma_k, -gamma_j)``);
  the best subset is the certificate, and at the optimum every row of it is at
  ``+-s* m_j`` with the sign of its dual weight. ``s* <= 1`` is feasibility;
- ``"min-max-force"``: lam at ``s*`` (unique unless the certificate is degenerate; ties by
  the least |lam|, i.e. the least 2-norm of tau);
- ``"min-deformation"``: along a level line ``d_alpha = v`` of the objective, each slab is an
  interval of the line's parameter; the pairwise conditions ``lower_j <= upper_k`` are linear in
  v and give the exact range ``[v_lo, v_hi]`` of d_alpha over the feasible set; v* is the value
  of least magnitude in it and lam the point of least norm on that level line (the tie-break);
  with ``c = 0`` the point of least norm of the feasible set;
- ``"weighted"``: ``lam = -(N^T W N)^-1 N^T W t`` (the minimum of ``tau^T W tau``);
- the maximum payload: :mod:`pkmflex.forces.exact_payload`, on the same scaled rows.

Everything is exact up to rounding: no iteration, no tolerance on an optimum. Degenerate
certificates (two parallel rows of ``gamma`` or a zero row, which happen only at isolated poses)
fall back to an enumeration of the candidate points of least norm (the origin, the projections
onto every slab boundary and every vertex), feasible to a relative 1e-12.

Two paths. The straight-line programs write the same algorithms over scalars, with selects
instead of branches, vectorized by LLVM (13-35 ns per sample). They live in the emitted module
``generated/distribution.py`` (from the template ``derive/codegen/vector_programs.py``), where
the one-pass chains of five active actuators call them on the redundancy chain's quantities
without leaving the kernel; :func:`distribute` runs their kernels over the redundancy chain's
outputs. Each writes a margin per sample, and a sample they do not settle (a degenerate
certificate, d_alpha independent of the null space, an infeasible sample, a basis not of rank
r) is solved again by the general path here (``general``: small arrays, branches, every case;
about 1 us per sample), on which the payload's programs build.

Layout: structure of arrays, ``(k, N)`` in and out, as the emitted kernels; a ``prange`` over
samples (vectorized) or over blocks of samples, each block with its own scratch arrays
(general).
"""

import math

import numpy as np
from numba import njit, prange

from ..generated import distribution as programs
from ..model import machine

#: Strategy codes of :func:`distribute`.
WEIGHTED, MIN_DEFORMATION, MIN_MAX_FORCE = 0, 1, 2

_EPS = 2.220446049250313e-16
#: Absolute error of the orthonormal basis (it comes from P, accurate to about eps cond(N)):
#: a basis row this small is zero, and so is a cross product of two rows within its rounding.
BASIS_NOISE = 1e-13
#: The widths the compiled programs are written for: the joints (the rows of the forces, the
#: sliders then the struts) and the struts among them (the rows of ``b``). Constants of this
#: file, not the arrays' shapes: with them LLVM unrolls the small loops over the joints (bounds
#: read from the shapes made the general path 12-50 % and the payload's programs 15 % slower,
#: measured), and Numba's cache, keyed by this file, follows a change to them. The programs are
#: otherwise written for any widths (r <= 2 redundant actuators); :func:`check_widths` compares
#: them with the machine description at import.
N_JOINTS = 5
N_STRUTS = 3
_N_SLIDERS = N_JOINTS - N_STRUTS
#: Samples per block of the general path's ``prange`` (each block has its own scratch arrays).
_BLOCK = 256


def check_widths(joints, struts) -> None:
    """Raise ImportError unless the machine's ``joints`` and ``struts`` (names, the struts last)
    have the widths :data:`N_JOINTS` and :data:`N_STRUTS` the compiled programs are written
    for."""
    joints, struts = tuple(joints), tuple(struts)
    if (len(joints), len(struts)) != (N_JOINTS, N_STRUTS) or joints[-len(struts) :] != struts:
        raise ImportError(
            f"pkmflex.forces.exact: the compiled force distributions are written for "
            f"{N_JOINTS} joints whose last {N_STRUTS} are struts; the machine description "
            f"(generated/machine.py) has the joints {joints} and the struts {struts}. The "
            "compiled programs must be extended for this machine: set N_JOINTS and N_STRUTS in "
            "forces/exact.py to its widths (and HELPERS_SHA256 in forces/exact_payload.py)"
        )


check_widths(machine.JOINTS, machine.STRUTS)


# -- the basis and the scaled rows --------------------------------------------------------------
@njit(cache=True)
def scaled_rows(tau, P, a0, b, i, act, lim, r, Pm, Nb, idx, al, ga, bb, sig, nr):
    """Fill the scaled rows of sample ``i``; return (n_a, d, c0, c1, ok).

    With n = :data:`N_JOINTS`: Pm (n, n), Nb (n, 2): scratch; idx (n,) int: joint index of
    active row k; al (n,): alpha_k; ga (n, 2): gamma_k; bb (n,): b of row k (rad/N); sig
    (n + 1,): the scale 1 / m_k of row k's rounding (:func:`cofactors3`); nr (n + 1,):
    |gamma_k|. A basis row within its rounding of 0 (the actuator's force is fixed by the
    balance) is set to 0.
    """
    n = N_JOINTS
    k = 0
    for j in range(n):
        for l in range(j, n):
            v = P[k, i]
            Pm[j, l] = v
            Pm[l, j] = v
            k += 1
    ok = True
    for c in range(2):
        for j in range(n):
            Nb[j, c] = 0.0
    for c in range(r):
        best = -1.0
        kb = -1
        for j in range(n):
            if act[j] > 0.0 and Pm[j, j] > best:
                best = Pm[j, j]
                kb = j
        # trace(P) = r, so an exact projector has a pivot >= 1/n at every step
        if not best > 1e-3:
            ok = False
            break
        s = 1.0 / math.sqrt(best)
        for j in range(n):
            Nb[j, c] = Pm[j, kb] * s if act[j] > 0.0 else 0.0
        for j in range(n):
            for l in range(n):
                Pm[j, l] -= Nb[j, c] * Nb[l, c]
    na = 0
    d = a0[0, i]
    c0 = 0.0
    c1 = 0.0
    for j in range(n):
        if Nb[j, 0] * Nb[j, 0] + Nb[j, 1] * Nb[j, 1] <= BASIS_NOISE * BASIS_NOISE:
            Nb[j, 0] = 0.0
            Nb[j, 1] = 0.0
    for j in range(n):
        bj = b[j - _N_SLIDERS, i] if j >= _N_SLIDERS else 0.0
        d += bj * tau[j, i]
        if act[j] > 0.0:
            idx[na] = j
            al[na] = tau[j, i] / lim[j]
            ga[na, 0] = Nb[j, 0] / lim[j]
            ga[na, 1] = Nb[j, 1] / lim[j]
            bb[na] = bj
            sig[na] = 1.0 / lim[j]
            nr[na] = math.sqrt(ga[na, 0] * ga[na, 0] + ga[na, 1] * ga[na, 1])
            c0 += bj * Nb[j, 0]
            c1 += bj * Nb[j, 1]
            na += 1
    return na, d, c0, c1, ok


@njit(cache=True)
def _cross(ga, p, q):
    return ga[p, 0] * ga[q, 1] - ga[p, 1] * ga[q, 0]


@njit(cache=True)
def cofactors3(ga, sig, nr, i, j, k):
    """Cofactors (ci, cj, ck) of rows i, j, k: ci g_i + cj g_j + ck g_k = 0.

    A cofactor within the rounding of its cross product,
    BASIS_NOISE (sig_a |g_b| + sig_b |g_a|), is set to 0 (the two rows are parallel).
    """
    ci = _cross(ga, j, k)
    cj = _cross(ga, k, i)
    ck = _cross(ga, i, j)
    ni, nj, nk = nr[i], nr[j], nr[k]
    if abs(ci) <= BASIS_NOISE * (sig[j] * nk + sig[k] * nj):
        ci = 0.0
    if abs(cj) <= BASIS_NOISE * (sig[k] * ni + sig[i] * nk):
        cj = 0.0
    if abs(ck) <= BASIS_NOISE * (sig[i] * nj + sig[j] * ni):
        ck = 0.0
    return ci, cj, ck


# -- the least ratio s* and its certificate ------------------------------------------------------
@njit(cache=True)
def _chebyshev(na, r, al, ga, sig, nr, cert, cw):
    """s* = min over lam of max_k |al_k + ga_k . lam|; the certificate rows and dual weights.

    cert (3,) int, cw (3,) float: rows and weights y_k (sum |y_k| = 1, y . al = s*) of the
    best subset; returns (s*, size of the subset).
    """
    best = -1.0
    size = 0
    if r == 0:
        for k in range(na):
            if abs(al[k]) > best:
                best = abs(al[k])
                cert[0] = k
                cw[0] = 1.0 if al[k] >= 0.0 else -1.0
        return best, 1
    if r == 1:
        for i in range(na):
            for j in range(i + 1, na):
                ci = ga[j, 0]
                cj = -ga[i, 0]
                den = abs(ci) + abs(cj)
                if den > 0.0:
                    num = ci * al[i] + cj * al[j]
                    v = abs(num) / den
                    if v > best:
                        best = v
                        sg = 1.0 if num >= 0.0 else -1.0
                        cert[0], cert[1] = i, j
                        cw[0], cw[1] = sg * ci / den, sg * cj / den
                        size = 2
        return best, size
    for i in range(na):
        for j in range(i + 1, na):
            for k in range(j + 1, na):
                ci, cj, ck = cofactors3(ga, sig, nr, i, j, k)
                den = abs(ci) + abs(cj) + abs(ck)
                if den > 0.0:
                    num = ci * al[i] + cj * al[j] + ck * al[k]
                    v = abs(num) / den
                    if v > best:
                        best = v
                        sg = 1.0 if num >= 0.0 else -1.0
                        cert[0], cert[1], cert[2] = i, j, k
                        cw[0], cw[1], cw[2] = sg * ci / den, sg * cj / den, sg * ck / den
                        size = 3
    return best, size


# -- points of least norm -------------------------------------------------------------------
@njit(cache=True)
def _interval(na, al, ga, s):
    """The interval of lam (r = 1) with |al_k + ga_k lam| <= s for every k."""
    lo = -np.inf
    hi = np.inf
    for k in range(na):
        g = ga[k, 0]
        if g > 0.0:
            lo = max(lo, (-s - al[k]) / g)
            hi = min(hi, (s - al[k]) / g)
        elif g < 0.0:
            lo = max(lo, (s - al[k]) / g)
            hi = min(hi, (-s - al[k]) / g)
    return lo, hi


@njit(cache=True)
def _clip(x, lo, hi):
    """x clipped to [lo, hi]; the midpoint if rounding left lo > hi."""
    if lo > hi:
        return 0.5 * (lo + hi)
    return min(max(x, lo), hi)


@njit(cache=True)
def _feasible(na, al, ga, s, l0, l1):
    lim = s * (1.0 + 1e-12) + 1e-300
    for k in range(na):
        if abs(al[k] + ga[k, 0] * l0 + ga[k, 1] * l1) > lim:
            return False
    return True


@njit(cache=True)
def _polygon_min_norm(na, al, ga, s, lam):
    """The point of least norm of {lam : |al_k + ga_k . lam| <= s} (r = 2), by enumeration.

    Candidates: the origin, the projection of the origin onto every boundary line and every
    vertex of two boundary lines; the feasible one (to 1e-12 relative) of least norm.
    Returns False if none is feasible.
    """
    best = np.inf
    if _feasible(na, al, ga, s, 0.0, 0.0):
        lam[0] = 0.0
        lam[1] = 0.0
        return True
    for k in range(na):
        g2 = ga[k, 0] * ga[k, 0] + ga[k, 1] * ga[k, 1]
        if g2 == 0.0:
            continue
        for sg in (-1.0, 1.0):
            h = (sg * s - al[k]) / g2
            l0, l1 = h * ga[k, 0], h * ga[k, 1]
            nrm = l0 * l0 + l1 * l1
            if nrm < best and _feasible(na, al, ga, s, l0, l1):
                best = nrm
                lam[0], lam[1] = l0, l1
    for k in range(na):
        for m in range(k + 1, na):
            det = _cross(ga, k, m)
            if det == 0.0:
                continue
            for sk in (-1.0, 1.0):
                for sm in (-1.0, 1.0):
                    rk = sk * s - al[k]
                    rm = sm * s - al[m]
                    l0 = (rk * ga[m, 1] - rm * ga[k, 1]) / det
                    l1 = (ga[k, 0] * rm - ga[m, 0] * rk) / det
                    nrm = l0 * l0 + l1 * l1
                    if nrm < best and _feasible(na, al, ga, s, l0, l1):
                        best = nrm
                        lam[0], lam[1] = l0, l1
    return best < np.inf


@njit(cache=True)
def _certificate_point(al, ga, s, cert, cw, lam):
    """lam (r = 2) at which the three certificate rows are at +-s; False if degenerate."""
    if cw[0] == 0.0 or cw[1] == 0.0 or cw[2] == 0.0:
        return False
    # solve the pair of rows whose cross product is largest (the excluded row's weight)
    e = 0
    for q in range(1, 3):
        if abs(cw[q]) > abs(cw[e]):
            e = q
    p1 = (e + 1) % 3
    p2 = (e + 2) % 3
    a, bq = cert[p1], cert[p2]
    ra = (s if cw[p1] > 0.0 else -s) - al[a]
    rb = (s if cw[p2] > 0.0 else -s) - al[bq]
    det = _cross(ga, a, bq)
    lam[0] = (ra * ga[bq, 1] - rb * ga[a, 1]) / det
    lam[1] = (ga[a, 0] * rb - ga[bq, 0] * ra) / det
    return True


# -- the strategies -----------------------------------------------------------------------------
@njit(cache=True)
def _min_max(na, r, al, ga, sig, nr, cert, cw, lam):
    """lam of the least max ratio (ties: least |lam|); returns s*."""
    s, size = _chebyshev(na, r, al, ga, sig, nr, cert, cw)
    lam[0] = 0.0
    lam[1] = 0.0
    if r == 1:
        lo, hi = _interval(na, al, ga, s)
        lam[0] = _clip(0.0, lo, hi)
    elif r == 2:
        if not _certificate_point(al, ga, s, cert, cw, lam):
            _polygon_min_norm(na, al, ga, s * (1.0 + 1e-12), lam)
    return s


@njit(cache=True)
def _min_deformation(na, r, al, ga, bb, d, c0, c1, lam, work):
    """lam of the least |d + c . lam| within the limits (ties: least |lam|), s* <= 1.

    work (4, N_JOINTS): scratch.
    """
    lam[0] = 0.0
    lam[1] = 0.0
    if r == 0:
        return
    # c is zero within its rounding: d_alpha does not depend on the null space
    scale = 0.0
    for k in range(na):
        scale += abs(bb[k])
    kappa = math.hypot(c0, c1)
    flat = kappa <= BASIS_NOISE * scale
    if r == 1:
        lo, hi = _interval(na, al, ga, 1.0)
        lam[0] = _clip(0.0 if flat else -d / c0, lo, hi)
        return
    if flat:
        if not _polygon_min_norm(na, al, ga, 1.0 + 1e-12, lam):
            lam[0] = np.nan
        return
    # lam(v, t) = chat (v - d) / kappa + t u on the level line d_alpha = v
    h0, h1 = c0 / kappa, c1 / kappa
    u0, u1 = -h1, h0
    A, Pk, Qa, Sg = work[0], work[1], work[2], work[3]
    for k in range(na):
        Pk[k] = (ga[k, 0] * h0 + ga[k, 1] * h1) / kappa
        A[k] = al[k] - Pk[k] * d
        q = ga[k, 0] * u0 + ga[k, 1] * u1
        Qa[k] = abs(q)
        Sg[k] = 1.0 if q >= 0.0 else -1.0
    # the range [vlo, vhi] of d_alpha over the feasible set, and the pair of rows bounding it
    vlo, vhi = -np.inf, np.inf
    lo_l, lo_k, hi_l, hi_k = -1, -1, -1, -1
    for l in range(na):
        for k in range(na):
            if k == l:
                continue
            # lower_l(v) <= upper_k(v), multiplied by |Q_l| |Q_k|
            G = Sg[k] * Pk[k] * Qa[l] - Sg[l] * Pk[l] * Qa[k]
            H = Qa[l] + Qa[k] - Sg[k] * A[k] * Qa[l] + Sg[l] * A[l] * Qa[k]
            if G > 0.0 and H / G < vhi:
                vhi = H / G
                hi_l, hi_k = l, k
            elif G < 0.0 and H / G > vlo:
                vlo = H / G
                lo_l, lo_k = l, k
            # G == 0 and H < 0 would be infeasible for every v: here (s* <= 1) only rounding
    v = _clip(0.0, vlo, vhi)
    # at v = vlo or vhi with both rows oblique to the level lines the optimum is the vertex of
    # row l's lower and row k's upper boundary (rho_l = -Sg_l, rho_k = +Sg_k): solved from
    # those two rows, so that both limits are met to rounding
    vl, vk = -1, -1
    if v == vlo and vlo > 0.0:
        vl, vk = lo_l, lo_k
    elif v == vhi and vhi < 0.0:
        vl, vk = hi_l, hi_k
    if vl >= 0 and Qa[vl] > 0.0 and Qa[vk] > 0.0:
        if _solve2(
            ga[vl, 0], ga[vl, 1], -Sg[vl] - al[vl], ga[vk, 0], ga[vk, 1], Sg[vk] - al[vk], lam
        ):
            return
    tlo, thi = -np.inf, np.inf
    klo, khi = -1, -1
    for k in range(na):
        if Qa[k] > 0.0:
            base = Sg[k] * (A[k] + Pk[k] * v)
            if (-1.0 - base) / Qa[k] > tlo:
                tlo = (-1.0 - base) / Qa[k]
                klo = k
            if (1.0 - base) / Qa[k] < thi:
                thi = (1.0 - base) / Qa[k]
                khi = k
    t = _clip(0.0, tlo, thi)
    lam[0] = h0 * (v - d) / kappa + t * u0
    lam[1] = h1 * (v - d) / kappa + t * u1
    # on the level line, at a limit: solved from the level line and that row
    if v == 0.0 and tlo <= thi and (t == tlo or t == thi):
        k, side = (klo, -Sg[klo]) if t == tlo else (khi, Sg[khi])
        _solve2(c0, c1, -d, ga[k, 0], ga[k, 1], side - al[k], lam)


@njit(cache=True)
def _solve2(a0_, a1_, ra, b0_, b1_, rb, lam):
    """lam with a . lam = ra and b . lam = rb (Cramer); False (lam untouched) if singular."""
    det = a0_ * b1_ - a1_ * b0_
    if det == 0.0:
        return False
    lam[0] = (ra * b1_ - rb * a1_) / det
    lam[1] = (a0_ * rb - b0_ * ra) / det
    return True


@njit(cache=True)
def _weighted(na, r, al, ga, lim, idx, wts, lam):
    """lam minimizing tau^T W tau: (N^T W N) lam = -N^T W t (in the scaled rows)."""
    a00 = 0.0
    a01 = 0.0
    a11 = 0.0
    r0 = 0.0
    r1 = 0.0
    for k in range(na):
        m = lim[idx[k]]
        wk = wts[idx[k]] * m * m
        n0, n1 = ga[k, 0], ga[k, 1]
        a00 += wk * n0 * n0
        a01 += wk * n0 * n1
        a11 += wk * n1 * n1
        r0 -= wk * n0 * al[k]
        r1 -= wk * n1 * al[k]
    lam[0] = 0.0
    lam[1] = 0.0
    if r == 1:
        lam[0] = r0 / a00
    elif r == 2:
        det = a00 * a11 - a01 * a01
        lam[0] = (a11 * r0 - a01 * r1) / det
        lam[1] = (a00 * r1 - a01 * r0) / det


@njit(parallel=True, cache=True)
def general(tau_mn, P, a0, b, act, lim, wts, strategy, out_tau, out_d_alpha, out_s, rows):
    """:func:`distribute` at the samples ``rows`` only, one sample at a time, every case
    (degenerate certificates, d_alpha independent of the null space, infeasible samples)."""
    nj = N_JOINTS
    na_act = 0
    for j in range(nj):
        if act[j] > 0.0:
            na_act += 1
    r = na_act - 3
    n = rows.shape[0]
    nblk = (n + _BLOCK - 1) // _BLOCK
    for blk in prange(nblk):
        Pm = np.empty((nj, nj))
        Nb = np.empty((nj, 2))
        idx = np.empty(nj, dtype=np.int64)
        al = np.empty(nj)
        ga = np.empty((nj, 2))
        bb = np.empty(nj)
        cert = np.empty(3, dtype=np.int64)
        cw = np.zeros(3)
        lam = np.zeros(2)
        work = np.empty((4, nj))
        sig = np.empty(nj + 1)
        nr = np.empty(nj + 1)
        for q in range(blk * _BLOCK, min(n, (blk + 1) * _BLOCK)):
            i = rows[q]
            na, d, c0, c1, ok = scaled_rows(
                tau_mn, P, a0, b, i, act, lim, r, Pm, Nb, idx, al, ga, bb, sig, nr
            )
            s = 0.0
            if not ok:
                lam[0] = np.nan
                lam[1] = np.nan
            elif strategy == WEIGHTED:
                _weighted(na, r, al, ga, lim, idx, wts, lam)
            else:
                s = _min_max(na, r, al, ga, sig, nr, cert, cw, lam)
                if strategy == MIN_DEFORMATION and s <= 1.0:
                    _min_deformation(na, r, al, ga, bb, d, c0, c1, lam, work)
            da = a0[0, i]
            mx = 0.0
            for j in range(nj):
                v = tau_mn[j, i] + Nb[j, 0] * lam[0] + Nb[j, 1] * lam[1]
                v = v if act[j] > 0.0 else 0.0
                out_tau[j, i] = v
                mx = max(mx, abs(v) / lim[j])
                if j >= _N_SLIDERS:
                    da += b[j - _N_SLIDERS, i] * v
            out_d_alpha[0, i] = da
            if strategy == MIN_DEFORMATION and s <= 1.0:
                s = min(mx, 1.0)
            out_s[0, i] = s


def distribute(tau_mn, P, a0, b, act, lim, wts, strategy, out_tau, out_d_alpha, out_s):
    """Balancing actuator forces by a strategy, per sample.

    Parameters
    ----------
    tau_mn : (n, N) minimum-norm forces (N), joint order (n = :data:`N_JOINTS` joints: the
        sliders, then the :data:`N_STRUTS` struts)
    P : (n (n + 1) / 2, N) upper triangle of the projector onto null(J_a^T), row by row
    a0 : (1, N) d_alpha at tau = 0 (rad)
    b : (n_struts, N) d d_alpha / d tau of the struts (rad/N)
    act : (n,) activity weights (1 active, 0 inactive)
    lim : (n,) force limits (N), > 0
    wts : (n,) weights W of ``"weighted"`` (1/N^2), > 0
    strategy : int, WEIGHTED, MIN_DEFORMATION or MIN_MAX_FORCE
    out_tau : (n, N) written: the forces (N), 0 for inactive actuators
    out_d_alpha : (1, N) written: d_alpha = a0 + b . tau (rad)
    out_s : (1, N) written: above 1 where no balancing force is within the limits (then
        s* = min over balancing tau of max_j |tau_j| / lim_j); otherwise s* for
        ``"min-max-force"``, the largest ratio max_j |tau_j| / lim_j of the forces found (at
        most 1) for ``"min-deformation"``; 0 for ``"weighted"``
    """
    act = np.asarray(act, dtype=np.float64)
    on = np.flatnonzero(act > 0.0)
    r = on.size - 3
    n_joints, n = tau_mn.shape
    if r == 0:
        programs._vector0(tau_mn, a0, b, act, lim, strategy, out_tau, out_d_alpha, out_s)
        return
    # a margin per sample, > 0 where the vectorized kernel settled it (a float, not a flag:
    # a boolean stored keeps LLVM from vectorizing the loop)
    flag = np.empty(n)
    if r == 2 and strategy == WEIGHTED:
        programs._vector2_weighted(tau_mn, P, a0, b, lim, wts, out_tau, out_d_alpha, out_s, flag)
    elif r == 2 and strategy == MIN_MAX_FORCE:
        programs._vector2_minmax(tau_mn, P, a0, b, lim, wts, out_tau, out_d_alpha, out_s, flag)
    elif r == 2:
        programs._vector2_mindef(tau_mn, P, a0, b, lim, wts, out_tau, out_d_alpha, out_s, flag)
        # infeasible samples: the min-max-force forces and s* > 1, from the same kernel
        bad = np.flatnonzero(~(flag > 0.0))
        if bad.size:
            k = bad.size
            t_, m_ = np.empty((n_joints, k)), np.empty(k)
            d_, s_ = np.empty((1, k)), np.empty((1, k))
            programs._minmax2_at(tau_mn, P, a0, b, lim, bad, t_, d_, s_, m_)
            over = (s_[0] > 1.0) & (m_ > 0.0)
            done = bad[over]
            out_tau[:, done] = t_[:, over]
            out_d_alpha[:, done] = d_[:, over]
            out_s[:, done] = s_[:, over]
            flag[done] = 1.0
    else:
        programs._vector1(
            tau_mn,
            P,
            a0,
            b,
            lim,
            wts,
            strategy,
            on.astype(np.int64),
            out_tau,
            out_d_alpha,
            out_s,
            flag,
        )
    rows = np.flatnonzero(~(flag > 0.0))
    if rows.size:
        general(tau_mn, P, a0, b, act, lim, wts, strategy, out_tau, out_d_alpha, out_s, rows)
