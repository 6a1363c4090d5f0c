"""The straight-line per-sample programs of the force distributions, copied into
``generated/distribution.py``.

The same algorithms as the general path of ``pkmflex.lpsolve`` (whose docstring states the
problems and their solutions), written over scalars with selects instead of branches, so that
LLVM vectorizes the loops across samples. They are not derived: they are an algorithm, written by
hand, and ``derive/codegen/emit.py`` copies everything below the marker line verbatim into the
emitted module, after its header. There the emitted one-pass chains (``weighted_chain``,
``min_deformation_chain``, ``min_max_force_chain``) call :func:`_sample2` on the quantities of
the redundancy chain, so each chain is one kernel, and Numba's cache, which is keyed by the
file of each function, sees every change to the programs. The kernels over the redundancy
chain's outputs (``_vector2_*``, ``_vector1``, ``_vector0``) are what
``pkmflex.lpsolve.distribute`` runs.

This file is a template, not a module of the runtime: nothing imports it but the emitter (and
the linter, which is why it has the imports the emitted module's header provides).
"""

import math

import numpy as np
from numba import njit, prange

# -- copied into generated/distribution.py from here ------------------------------------------
#: Strategy codes (those of ``pkmflex.lpsolve``).
WEIGHTED, MIN_DEFORMATION, MIN_MAX_FORCE = 0, 1, 2
#: Absolute error of the orthonormal basis (it comes from P, accurate to about eps cond(N)):
#: a basis row this small is zero, and so is a cross product of two rows within its rounding.
_NOISE = 1e-13


# -- the straight-line kernels -----------------------------------------------------------------
# Per sample, the same algorithms as above written as straight-line code over scalars, with
# selects instead of branches, so that LLVM vectorizes the loops across samples (the general
# path above, with its small arrays and branches, runs at about 1 us per sample; these at
# 18-43 ns). Only the per-sample functions called from the loops are inlined by Numba
# (inline="always"), which LLVM needs to vectorize the loop; the small helpers they call are
# left to LLVM's own inliner. Inlining those too in Numba gains little (13-37 ns) and takes
# Numba about 9 minutes to compile, against 20 s. A sample these do not settle (a degenerate
# certificate, d_alpha independent of the null space, an infeasible sample under
# "min-deformation", a basis that is not of rank r) is flagged and solved by :func:`_general`.
@njit(error_model="numpy")
def _pick(v, best, k, kb):
    up = v > best
    return (v if up else best), (k if up else kb)


@njit(error_model="numpy")
def _sel(k, x0, x1, x2, x3, x4):
    return x0 if k == 0 else (x1 if k == 1 else (x2 if k == 2 else (x3 if k == 3 else x4)))


@njit(error_model="numpy")
def _sel3(k, x0, x1, x2):
    return x0 if k == 0 else (x1 if k == 1 else x2)


@njit(error_model="numpy")
def _cliv(x, lo, hi):
    return 0.5 * (lo + hi) if lo > hi else min(max(x, lo), hi)


@njit(inline="always", error_model="numpy")
def _basis_v(p00, p01, p02, p03, p04, p11, p12, p13, p14, p22, p23, p24, p33, p34, p44, r):
    """The pivoted Cholesky factor of P (rank r, its upper triangle given): the smallest pivot
    less 1e-3 (an exact projector's pivots are >= 1/5), first column (5), second column (5).

    The kernels load the arrays themselves: a load inside an inlined helper keeps LLVM from
    proving the loop free of aliasing, and so from vectorizing it.
    """
    best, k = p00, 0
    best, k = _pick(p11, best, 1, k)
    best, k = _pick(p22, best, 2, k)
    best, k = _pick(p33, best, 3, k)
    best, k = _pick(p44, best, 4, k)
    ok = best - 1e-3
    sc = 1.0 / math.sqrt(best)
    x0 = _sel(k, p00, p01, p02, p03, p04) * sc
    x1 = _sel(k, p01, p11, p12, p13, p14) * sc
    x2 = _sel(k, p02, p12, p22, p23, p24) * sc
    x3 = _sel(k, p03, p13, p23, p33, p34) * sc
    x4 = _sel(k, p04, p14, p24, p34, p44) * sc
    y0 = y1 = y2 = y3 = y4 = 0.0
    if r == 2:
        e0, e1, e2 = p00 - x0 * x0, p11 - x1 * x1, p22 - x2 * x2
        e3, e4 = p33 - x3 * x3, p44 - x4 * x4
        best, k = e0, 0
        best, k = _pick(e1, best, 1, k)
        best, k = _pick(e2, best, 2, k)
        best, k = _pick(e3, best, 3, k)
        best, k = _pick(e4, best, 4, k)
        ok = min(ok, best - 1e-3)
        sc = 1.0 / math.sqrt(best)
        xk = _sel(k, x0, x1, x2, x3, x4)
        y0 = (_sel(k, p00, p01, p02, p03, p04) - x0 * xk) * sc
        y1 = (_sel(k, p01, p11, p12, p13, p14) - x1 * xk) * sc
        y2 = (_sel(k, p02, p12, p22, p23, p24) - x2 * xk) * sc
        y3 = (_sel(k, p03, p13, p23, p33, p34) - x3 * xk) * sc
        y4 = (_sel(k, p04, p14, p24, p34, p44) - x4 * xk) * sc
    return ok, x0, x1, x2, x3, x4, y0, y1, y2, y3, y4


@njit(error_model="numpy")
def _zero_noise(x, y):
    small = x * x + y * y <= _NOISE * _NOISE
    return (0.0 if small else x), (0.0 if small else y)


@njit(error_model="numpy")
def _tri(st, ai, gi0, gi1, si, ni, aj, gj0, gj1, sj, nj, ak, gk0, gk1, sk, nk):
    """One subset of three rows in the scan for s*: keep it in ``st`` if its value is larger.

    st = (value, wi, wj, wk, ai, gi0, gi1, aj, gj0, gj1, ak, gk0, gk1), w the signed
    cofactors (the dual weights up to their sum).
    """
    ci = gj0 * gk1 - gj1 * gk0
    cj = gk0 * gi1 - gk1 * gi0
    ck = gi0 * gj1 - gi1 * gj0
    ci = 0.0 if abs(ci) <= _NOISE * (sj * nk + sk * nj) else ci
    cj = 0.0 if abs(cj) <= _NOISE * (sk * ni + si * nk) else cj
    ck = 0.0 if abs(ck) <= _NOISE * (si * nj + sj * ni) else ck
    num = ci * ai + cj * aj + ck * ak
    v = abs(num) / (abs(ci) + abs(cj) + abs(ck))
    sg = 1.0 if num >= 0.0 else -1.0
    up = v > st[0]
    return (
        (v if up else st[0]),
        (sg * ci if up else st[1]),
        (sg * cj if up else st[2]),
        (sg * ck if up else st[3]),
        (ai if up else st[4]),
        (gi0 if up else st[5]),
        (gi1 if up else st[6]),
        (aj if up else st[7]),
        (gj0 if up else st[8]),
        (gj1 if up else st[9]),
        (ak if up else st[10]),
        (gk0 if up else st[11]),
        (gk1 if up else st[12]),
    )


@njit(error_model="numpy")
def _solve2v(a0_, a1_, ra, b0_, b1_, rb):
    """lam with a . lam = ra, b . lam = rb (Cramer), and the determinant."""
    det = a0_ * b1_ - a1_ * b0_
    return (ra * b1_ - rb * a1_) / det, (a0_ * rb - b0_ * ra) / det, det


@njit(inline="always", error_model="numpy")
def _cert_lam(st):
    """lam at which the three rows of the best subset are at +-s* (Cramer on the pair with
    the largest cross product); and a margin, 0 where the subset is degenerate (a zero
    weight)."""
    s = st[0]
    wi, wj, wk = st[1], st[2], st[3]
    ai, gi0, gi1, aj, gj0, gj1 = st[4], st[5], st[6], st[7], st[8], st[9]
    ak, gk0, gk1 = st[10], st[11], st[12]
    margin = min(min(abs(wi), abs(wj)), abs(wk))  # 0: degenerate
    e = 0
    e = 1 if abs(wj) > abs(wi) else e
    e = 2 if abs(wk) > max(abs(wi), abs(wj)) else e
    # the pair (p, q): (j, k) if e = i, (k, i) if e = j, (i, j) if e = k
    ap = _sel3(e, aj, ak, ai)
    gp0 = _sel3(e, gj0, gk0, gi0)
    gp1 = _sel3(e, gj1, gk1, gi1)
    wp = _sel3(e, wj, wk, wi)
    aq = _sel3(e, ak, ai, aj)
    gq0 = _sel3(e, gk0, gi0, gj0)
    gq1 = _sel3(e, gk1, gi1, gj1)
    wq = _sel3(e, wk, wi, wj)
    rp = (s if wp > 0.0 else -s) - ap
    rq = (s if wq > 0.0 else -s) - aq
    l0, l1, det = _solve2v(gp0, gp1, rp, gq0, gq1, rq)
    return l0, l1, min(margin, abs(det))


@njit(error_model="numpy")
def _pair(st, Al, Pl, Ql, Sl, l, Ak, Pk, Qk, Sk, k):
    """One ordered pair of rows in the range of d_alpha: lower_l(v) <= upper_k(v), i.e.
    G v <= H.

    st = (hlo, glo, hhi, ghi, lo_l, lo_k, hi_l, hi_k, margin): the bounds v_lo = hlo / glo
    (glo < 0; -inf while glo = 0) and v_hi = hhi / ghi (ghi > 0; +inf while ghi = 0) kept
    as fractions, compared by cross-multiplication (no division); margin < 0 where a pair
    with G = 0 has no v at all.
    """
    G = Sk * Pk * Ql - Sl * Pl * Qk
    H = Ql + Qk - Sk * Ak * Ql + Sl * Al * Qk
    hlo, glo, hhi, ghi, ll, lk, hl, hk, margin = st
    up_hi = (G > 0.0) & (H * ghi < hhi * G)
    up_lo = (G < 0.0) & (H * glo > hlo * G)
    return (
        (H if up_lo else hlo),
        (G if up_lo else glo),
        (H if up_hi else hhi),
        (G if up_hi else ghi),
        (l if up_lo else ll),
        (k if up_lo else lk),
        (l if up_hi else hl),
        (k if up_hi else hk),
        min(margin, H if G == 0.0 else np.inf),
    )


@njit(error_model="numpy")
def _tb(st, A, Pv, iQ, S, v, k):
    """One row's interval of the level line's parameter t at d_alpha = v (iQ = 1 / |Q|).

    st = (tlo, thi, klo, khi).
    """
    tlo, thi, klo, khi = st
    base = S * (A + Pv * v)
    lo = (-1.0 - base) * iQ
    hi = (1.0 - base) * iQ
    use = iQ < np.inf
    up_lo = use & (lo > tlo)
    up_hi = use & (hi < thi)
    return (
        (lo if up_lo else tlo),
        (hi if up_hi else thi),
        (k if up_lo else klo),
        (k if up_hi else khi),
    )


@njit(inline="always", error_model="numpy")
def _mindef2(
    a0_, a1_, a2_, a3_, a4_, g00, g10, g20, g30, g40, g01, g11, g21, g31, g41, d, c0, c1, bsum
):
    """lam of "min-deformation" for r = 2 (five rows k: a_k, (gk0, gk1)):
    (lam0, lam1, margin). margin <= 0: not settled, d_alpha independent of the null space or
    an empty (or single-point) feasible set (for :func:`_general`)."""
    kappa = math.sqrt(c0 * c0 + c1 * c1)
    ik = 1.0 / kappa
    h0, h1 = c0 * ik, c1 * ik
    u0, u1 = -h1, h0
    # rows along the level lines: rho_k = A_k + P_k v + q_k t
    P0, P1, P2 = (g00 * h0 + g01 * h1) * ik, (g10 * h0 + g11 * h1) * ik, (g20 * h0 + g21 * h1) * ik
    P3, P4 = (g30 * h0 + g31 * h1) * ik, (g40 * h0 + g41 * h1) * ik
    A0, A1, A2, A3, A4 = a0_ - P0 * d, a1_ - P1 * d, a2_ - P2 * d, a3_ - P3 * d, a4_ - P4 * d
    q0, q1, q2 = g00 * u0 + g01 * u1, g10 * u0 + g11 * u1, g20 * u0 + g21 * u1
    q3, q4 = g30 * u0 + g31 * u1, g40 * u0 + g41 * u1
    Q0, Q1, Q2, Q3, Q4 = abs(q0), abs(q1), abs(q2), abs(q3), abs(q4)
    S0 = 1.0 if q0 >= 0.0 else -1.0
    S1 = 1.0 if q1 >= 0.0 else -1.0
    S2 = 1.0 if q2 >= 0.0 else -1.0
    S3 = 1.0 if q3 >= 0.0 else -1.0
    S4 = 1.0 if q4 >= 0.0 else -1.0
    st = (1.0, 0.0, 1.0, 0.0, 0, 0, 0, 0, np.inf)
    st = _pair(st, A0, P0, Q0, S0, 0, A1, P1, Q1, S1, 1)
    st = _pair(st, A0, P0, Q0, S0, 0, A2, P2, Q2, S2, 2)
    st = _pair(st, A0, P0, Q0, S0, 0, A3, P3, Q3, S3, 3)
    st = _pair(st, A0, P0, Q0, S0, 0, A4, P4, Q4, S4, 4)
    st = _pair(st, A1, P1, Q1, S1, 1, A0, P0, Q0, S0, 0)
    st = _pair(st, A1, P1, Q1, S1, 1, A2, P2, Q2, S2, 2)
    st = _pair(st, A1, P1, Q1, S1, 1, A3, P3, Q3, S3, 3)
    st = _pair(st, A1, P1, Q1, S1, 1, A4, P4, Q4, S4, 4)
    st = _pair(st, A2, P2, Q2, S2, 2, A0, P0, Q0, S0, 0)
    st = _pair(st, A2, P2, Q2, S2, 2, A1, P1, Q1, S1, 1)
    st = _pair(st, A2, P2, Q2, S2, 2, A3, P3, Q3, S3, 3)
    st = _pair(st, A2, P2, Q2, S2, 2, A4, P4, Q4, S4, 4)
    st = _pair(st, A3, P3, Q3, S3, 3, A0, P0, Q0, S0, 0)
    st = _pair(st, A3, P3, Q3, S3, 3, A1, P1, Q1, S1, 1)
    st = _pair(st, A3, P3, Q3, S3, 3, A2, P2, Q2, S2, 2)
    st = _pair(st, A3, P3, Q3, S3, 3, A4, P4, Q4, S4, 4)
    st = _pair(st, A4, P4, Q4, S4, 4, A0, P0, Q0, S0, 0)
    st = _pair(st, A4, P4, Q4, S4, 4, A1, P1, Q1, S1, 1)
    st = _pair(st, A4, P4, Q4, S4, 4, A2, P2, Q2, S2, 2)
    st = _pair(st, A4, P4, Q4, S4, 4, A3, P3, Q3, S3, 3)
    hlo, glo, hhi, ghi, ll, lk, hl, hk, pair_margin = st
    vlo = hlo / glo if glo != 0.0 else -np.inf
    vhi = hhi / ghi
    v = _cliv(0.0, vlo, vhi)
    # at an end of the range: the vertex of row l's lower and row k's upper boundary
    at_lo = (v == vlo) & (vlo > 0.0)
    at_hi = (v == vhi) & (vhi < 0.0)
    vl = ll if at_lo else hl
    vk = lk if at_lo else hk
    gl0 = _sel(vl, g00, g10, g20, g30, g40)
    gl1 = _sel(vl, g01, g11, g21, g31, g41)
    al = _sel(vl, a0_, a1_, a2_, a3_, a4_)
    Sl = _sel(vl, S0, S1, S2, S3, S4)
    Ql = _sel(vl, Q0, Q1, Q2, Q3, Q4)
    gk0 = _sel(vk, g00, g10, g20, g30, g40)
    gk1 = _sel(vk, g01, g11, g21, g31, g41)
    ak = _sel(vk, a0_, a1_, a2_, a3_, a4_)
    Sk = _sel(vk, S0, S1, S2, S3, S4)
    Qk = _sel(vk, Q0, Q1, Q2, Q3, Q4)
    x0, x1, xdet = _solve2v(gl0, gl1, -Sl - al, gk0, gk1, Sk - ak)
    vertex = (at_lo | at_hi) & (Ql > 0.0) & (Qk > 0.0) & (xdet != 0.0)
    # otherwise on the level line d_alpha = v: the least |t|, at a row's limit or not
    ts = (-np.inf, np.inf, 0, 0)
    ts = _tb(ts, A0, P0, 1.0 / Q0, S0, v, 0)
    ts = _tb(ts, A1, P1, 1.0 / Q1, S1, v, 1)
    ts = _tb(ts, A2, P2, 1.0 / Q2, S2, v, 2)
    ts = _tb(ts, A3, P3, 1.0 / Q3, S3, v, 3)
    ts = _tb(ts, A4, P4, 1.0 / Q4, S4, v, 4)
    tlo, thi, klo, khi = ts
    t = _cliv(0.0, tlo, thi)
    w0 = h0 * (v - d) * ik + t * u0
    w1 = h1 * (v - d) * ik + t * u1
    on_lo = (t == tlo) & (tlo <= thi)
    on_hi = (t == thi) & (tlo <= thi)
    kb = klo if on_lo else khi
    Sb = _sel(kb, S0, S1, S2, S3, S4)
    side = -Sb if on_lo else Sb
    gb0 = _sel(kb, g00, g10, g20, g30, g40)
    gb1 = _sel(kb, g01, g11, g21, g31, g41)
    ab = _sel(kb, a0_, a1_, a2_, a3_, a4_)
    z0, z1, zdet = _solve2v(c0, c1, -d, gb0, gb1, side - ab)
    line_limit = (v == 0.0) & (on_lo | on_hi) & (zdet != 0.0)
    lam0 = x0 if vertex else (z0 if line_limit else w0)
    lam1 = x1 if vertex else (z1 if line_limit else w1)
    margin = min(min(kappa - _NOISE * bsum, pair_margin), vhi - vlo)
    return lam0, lam1, margin


@njit(inline="always", error_model="numpy")
def _scan3(
    a0_,
    a1_,
    a2_,
    a3_,
    a4_,
    g00,
    g10,
    g20,
    g30,
    g40,
    g01,
    g11,
    g21,
    g31,
    g41,
    m0,
    m1,
    m2,
    m3,
    m4,
    n0,
    n1,
    n2,
    n3,
    n4,
):
    """s* over the ten subsets of three of five rows, with the best subset (:func:`_tri`)."""
    st = (-1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    st = _tri(st, a0_, g00, g01, m0, n0, a1_, g10, g11, m1, n1, a2_, g20, g21, m2, n2)
    st = _tri(st, a0_, g00, g01, m0, n0, a1_, g10, g11, m1, n1, a3_, g30, g31, m3, n3)
    st = _tri(st, a0_, g00, g01, m0, n0, a1_, g10, g11, m1, n1, a4_, g40, g41, m4, n4)
    st = _tri(st, a0_, g00, g01, m0, n0, a2_, g20, g21, m2, n2, a3_, g30, g31, m3, n3)
    st = _tri(st, a0_, g00, g01, m0, n0, a2_, g20, g21, m2, n2, a4_, g40, g41, m4, n4)
    st = _tri(st, a0_, g00, g01, m0, n0, a3_, g30, g31, m3, n3, a4_, g40, g41, m4, n4)
    st = _tri(st, a1_, g10, g11, m1, n1, a2_, g20, g21, m2, n2, a3_, g30, g31, m3, n3)
    st = _tri(st, a1_, g10, g11, m1, n1, a2_, g20, g21, m2, n2, a4_, g40, g41, m4, n4)
    st = _tri(st, a1_, g10, g11, m1, n1, a3_, g30, g31, m3, n3, a4_, g40, g41, m4, n4)
    st = _tri(st, a2_, g20, g21, m2, n2, a3_, g30, g31, m3, n3, a4_, g40, g41, m4, n4)
    return st


@njit(inline="always", error_model="numpy")
def _sample2(t, p, a0i, b2, b3, b4, m, w, strategy):
    """One sample, r = 2: (tau (5), d_alpha, s, margin); margin <= 0: not settled.

    t: tau_mn (5-tuple); p: the upper triangle of P (15-tuple); m: 1 / lim (5-tuple); w: the
    weights (5-tuple).

    The kernels load the arrays and store the results themselves: a load or a store inside
    an inlined helper keeps LLVM from proving the loop free of aliasing, and so from
    vectorizing it.
    """
    t0, t1, t2, t3, t4 = t
    m0, m1, m2, m3, m4 = m
    w0, w1, w2, w3, w4 = w
    ok, x0, x1, x2, x3, x4, y0, y1, y2, y3, y4 = _basis_v(
        p[0],
        p[1],
        p[2],
        p[3],
        p[4],
        p[5],
        p[6],
        p[7],
        p[8],
        p[9],
        p[10],
        p[11],
        p[12],
        p[13],
        p[14],
        2,
    )
    x0, y0 = _zero_noise(x0, y0)
    x1, y1 = _zero_noise(x1, y1)
    x2, y2 = _zero_noise(x2, y2)
    x3, y3 = _zero_noise(x3, y3)
    x4, y4 = _zero_noise(x4, y4)
    d = a0i + b2 * t2 + b3 * t3 + b4 * t4
    c0 = b2 * x2 + b3 * x3 + b4 * x4
    c1 = b2 * y2 + b3 * y3 + b4 * y4
    s = 0.0
    margin = ok
    if strategy == WEIGHTED:
        m00 = w0 * x0 * x0 + w1 * x1 * x1 + w2 * x2 * x2 + w3 * x3 * x3 + w4 * x4 * x4
        m01 = w0 * x0 * y0 + w1 * x1 * y1 + w2 * x2 * y2 + w3 * x3 * y3 + w4 * x4 * y4
        m11 = w0 * y0 * y0 + w1 * y1 * y1 + w2 * y2 * y2 + w3 * y3 * y3 + w4 * y4 * y4
        r0 = -(w0 * x0 * t0 + w1 * x1 * t1 + w2 * x2 * t2 + w3 * x3 * t3 + w4 * x4 * t4)
        r1 = -(w0 * y0 * t0 + w1 * y1 * t1 + w2 * y2 * t2 + w3 * y3 * t3 + w4 * y4 * t4)
        lam0, lam1, _ = _solve2v(m00, m01, r0, m01, m11, r1)
    elif strategy == MIN_MAX_FORCE:
        g00, g10, g20, g30, g40 = x0 * m0, x1 * m1, x2 * m2, x3 * m3, x4 * m4
        g01, g11, g21, g31, g41 = y0 * m0, y1 * m1, y2 * m2, y3 * m3, y4 * m4
        st = _scan3(
            t0 * m0,
            t1 * m1,
            t2 * m2,
            t3 * m3,
            t4 * m4,
            g00,
            g10,
            g20,
            g30,
            g40,
            g01,
            g11,
            g21,
            g31,
            g41,
            m0,
            m1,
            m2,
            m3,
            m4,
            math.sqrt(g00 * g00 + g01 * g01),
            math.sqrt(g10 * g10 + g11 * g11),
            math.sqrt(g20 * g20 + g21 * g21),
            math.sqrt(g30 * g30 + g31 * g31),
            math.sqrt(g40 * g40 + g41 * g41),
        )
        lam0, lam1, cm = _cert_lam(st)
        s = st[0]
        margin = min(margin, cm)
    else:
        lam0, lam1, dm = _mindef2(
            t0 * m0,
            t1 * m1,
            t2 * m2,
            t3 * m3,
            t4 * m4,
            x0 * m0,
            x1 * m1,
            x2 * m2,
            x3 * m3,
            x4 * m4,
            y0 * m0,
            y1 * m1,
            y2 * m2,
            y3 * m3,
            y4 * m4,
            d,
            c0,
            c1,
            abs(b2) + abs(b3) + abs(b4),
        )
        margin = min(margin, dm)
    v0 = t0 + x0 * lam0 + y0 * lam1
    v1 = t1 + x1 * lam0 + y1 * lam1
    v2 = t2 + x2 * lam0 + y2 * lam1
    v3 = t3 + x3 * lam0 + y3 * lam1
    v4 = t4 + x4 * lam0 + y4 * lam1
    if strategy == MIN_DEFORMATION:
        s = min(
            1.0,
            max(
                max(abs(v0) * m0, abs(v1) * m1), max(max(abs(v2) * m2, abs(v3) * m3), abs(v4) * m4)
            ),
        )
    return v0, v1, v2, v3, v4, a0i + b2 * v2 + b3 * v3 + b4 * v4, s, margin


# One kernel per strategy, alike but for the constant they pass: with the strategy a run-time
# argument LLVM keeps every branch of _sample2 as selects (measured: 43-44 ns per sample for
# each strategy, against 13, 19 and 35 ns with the constant).
@njit(parallel=True, cache=True, error_model="numpy")
def _vector2_weighted(tau_mn, P, a0, b, lim, wts, out_tau, out_d_alpha, out_s, margin):
    """:func:`distribute` with "weighted" for five active actuators (r = 2), vectorized;
    ``margin`` (N,) written: <= 0 where :func:`_general` must settle the sample."""
    m = (1.0 / lim[0], 1.0 / lim[1], 1.0 / lim[2], 1.0 / lim[3], 1.0 / lim[4])
    w = (wts[0], wts[1], wts[2], wts[3], wts[4])
    for i in prange(tau_mn.shape[1]):
        v0, v1, v2, v3, v4, da, s, mg = _sample2(
            (tau_mn[0, i], tau_mn[1, i], tau_mn[2, i], tau_mn[3, i], tau_mn[4, i]),
            (
                P[0, i],
                P[1, i],
                P[2, i],
                P[3, i],
                P[4, i],
                P[5, i],
                P[6, i],
                P[7, i],
                P[8, i],
                P[9, i],
                P[10, i],
                P[11, i],
                P[12, i],
                P[13, i],
                P[14, i],
            ),
            a0[0, i],
            b[0, i],
            b[1, i],
            b[2, i],
            m,
            w,
            WEIGHTED,
        )
        out_tau[0, i] = v0
        out_tau[1, i] = v1
        out_tau[2, i] = v2
        out_tau[3, i] = v3
        out_tau[4, i] = v4
        out_d_alpha[0, i] = da
        out_s[0, i] = s
        margin[i] = mg


@njit(parallel=True, cache=True, error_model="numpy")
def _vector2_minmax(tau_mn, P, a0, b, lim, wts, out_tau, out_d_alpha, out_s, margin):
    """:func:`distribute` with "min-max-force" for five active actuators (r = 2), vectorized;
    ``margin`` (N,) written: <= 0 where :func:`_general` must settle the sample."""
    m = (1.0 / lim[0], 1.0 / lim[1], 1.0 / lim[2], 1.0 / lim[3], 1.0 / lim[4])
    w = (wts[0], wts[1], wts[2], wts[3], wts[4])
    for i in prange(tau_mn.shape[1]):
        v0, v1, v2, v3, v4, da, s, mg = _sample2(
            (tau_mn[0, i], tau_mn[1, i], tau_mn[2, i], tau_mn[3, i], tau_mn[4, i]),
            (
                P[0, i],
                P[1, i],
                P[2, i],
                P[3, i],
                P[4, i],
                P[5, i],
                P[6, i],
                P[7, i],
                P[8, i],
                P[9, i],
                P[10, i],
                P[11, i],
                P[12, i],
                P[13, i],
                P[14, i],
            ),
            a0[0, i],
            b[0, i],
            b[1, i],
            b[2, i],
            m,
            w,
            MIN_MAX_FORCE,
        )
        out_tau[0, i] = v0
        out_tau[1, i] = v1
        out_tau[2, i] = v2
        out_tau[3, i] = v3
        out_tau[4, i] = v4
        out_d_alpha[0, i] = da
        out_s[0, i] = s
        margin[i] = mg


@njit(parallel=True, cache=True, error_model="numpy")
def _vector2_mindef(tau_mn, P, a0, b, lim, wts, out_tau, out_d_alpha, out_s, margin):
    """:func:`distribute` with "min-deformation" for five active actuators (r = 2), vectorized;
    ``margin`` (N,) written: <= 0 where :func:`_general` must settle the sample."""
    m = (1.0 / lim[0], 1.0 / lim[1], 1.0 / lim[2], 1.0 / lim[3], 1.0 / lim[4])
    w = (wts[0], wts[1], wts[2], wts[3], wts[4])
    for i in prange(tau_mn.shape[1]):
        v0, v1, v2, v3, v4, da, s, mg = _sample2(
            (tau_mn[0, i], tau_mn[1, i], tau_mn[2, i], tau_mn[3, i], tau_mn[4, i]),
            (
                P[0, i],
                P[1, i],
                P[2, i],
                P[3, i],
                P[4, i],
                P[5, i],
                P[6, i],
                P[7, i],
                P[8, i],
                P[9, i],
                P[10, i],
                P[11, i],
                P[12, i],
                P[13, i],
                P[14, i],
            ),
            a0[0, i],
            b[0, i],
            b[1, i],
            b[2, i],
            m,
            w,
            MIN_DEFORMATION,
        )
        out_tau[0, i] = v0
        out_tau[1, i] = v1
        out_tau[2, i] = v2
        out_tau[3, i] = v3
        out_tau[4, i] = v4
        out_d_alpha[0, i] = da
        out_s[0, i] = s
        margin[i] = mg


@njit(parallel=True, cache=True, error_model="numpy")
def _minmax2_at(tau_mn, P, a0, b, lim, rows, out_tau, out_d_alpha, out_s, margin):
    """As :func:`_vector2_minmax` at the samples ``rows`` only, written compactly: row q of
    the outputs is sample rows[q]."""
    m = (1.0 / lim[0], 1.0 / lim[1], 1.0 / lim[2], 1.0 / lim[3], 1.0 / lim[4])
    w = (1.0, 1.0, 1.0, 1.0, 1.0)
    for q in prange(rows.shape[0]):
        i = rows[q]
        v0, v1, v2, v3, v4, da, s, mg = _sample2(
            (tau_mn[0, i], tau_mn[1, i], tau_mn[2, i], tau_mn[3, i], tau_mn[4, i]),
            (
                P[0, i],
                P[1, i],
                P[2, i],
                P[3, i],
                P[4, i],
                P[5, i],
                P[6, i],
                P[7, i],
                P[8, i],
                P[9, i],
                P[10, i],
                P[11, i],
                P[12, i],
                P[13, i],
                P[14, i],
            ),
            a0[0, i],
            b[0, i],
            b[1, i],
            b[2, i],
            m,
            w,
            MIN_MAX_FORCE,
        )
        out_tau[0, q] = v0
        out_tau[1, q] = v1
        out_tau[2, q] = v2
        out_tau[3, q] = v3
        out_tau[4, q] = v4
        out_d_alpha[0, q] = da
        out_s[0, q] = s
        margin[q] = mg


@njit(error_model="numpy")
def _bound1(lo, hi, a, g, lev):
    """Row (a, g) of r = 1 narrows [lo, hi] to |a + g lam| <= lev."""
    l1 = (-lev - a) / g
    h1 = (lev - a) / g
    lo = max(lo, l1 if g > 0.0 else (h1 if g < 0.0 else -np.inf))
    hi = min(hi, h1 if g > 0.0 else (l1 if g < 0.0 else np.inf))
    return lo, hi


@njit(error_model="numpy")
def _pairv(s, ap, gp, aq, gq):
    v = abs(gq * ap - gp * aq) / (abs(gp) + abs(gq))
    return v if v > s else s


@njit(parallel=True, cache=True, error_model="numpy")
def _vector1(tau_mn, P, a0, b, lim, wts, strategy, idx, out_tau, out_d_alpha, out_s, flag):
    """:func:`distribute` for four active actuators (r = 1), vectorized; ``idx`` (4,) their
    joints. Every case is settled here but a basis that is not of rank 1."""
    j0, j1, j2, j3 = idx[0], idx[1], idx[2], idx[3]
    m0, m1, m2, m3 = 1.0 / lim[j0], 1.0 / lim[j1], 1.0 / lim[j2], 1.0 / lim[j3]
    w0, w1, w2, w3 = wts[j0], wts[j1], wts[j2], wts[j3]
    # b of each slot: row max(j - 2, 0) of b, times 0 for a slider
    r0, r1, r2, r3 = max(j0 - 2, 0), max(j1 - 2, 0), max(j2 - 2, 0), max(j3 - 2, 0)
    f0 = 1.0 if j0 >= 2 else 0.0
    f1 = 1.0 if j1 >= 2 else 0.0
    f2 = 1.0 if j2 >= 2 else 0.0
    f3 = 1.0 if j3 >= 2 else 0.0
    minmax = strategy == MIN_MAX_FORCE
    weighted = strategy == WEIGHTED
    for i in prange(tau_mn.shape[1]):
        ok, x0, x1, x2, x3, x4, _, _, _, _, _ = _basis_v(
            P[0, i],
            P[1, i],
            P[2, i],
            P[3, i],
            P[4, i],
            P[5, i],
            P[6, i],
            P[7, i],
            P[8, i],
            P[9, i],
            P[10, i],
            P[11, i],
            P[12, i],
            P[13, i],
            P[14, i],
            1,
        )
        x0 = 0.0 if abs(x0) <= _NOISE else x0
        x1 = 0.0 if abs(x1) <= _NOISE else x1
        x2 = 0.0 if abs(x2) <= _NOISE else x2
        x3 = 0.0 if abs(x3) <= _NOISE else x3
        x4 = 0.0 if abs(x4) <= _NOISE else x4
        n0 = _sel(j0, x0, x1, x2, x3, x4)
        n1 = _sel(j1, x0, x1, x2, x3, x4)
        n2 = _sel(j2, x0, x1, x2, x3, x4)
        n3 = _sel(j3, x0, x1, x2, x3, x4)
        t0, t1, t2, t3 = tau_mn[j0, i], tau_mn[j1, i], tau_mn[j2, i], tau_mn[j3, i]
        e0, e1, e2, e3 = f0 * b[r0, i], f1 * b[r1, i], f2 * b[r2, i], f3 * b[r3, i]
        d = a0[0, i] + e0 * t0 + e1 * t1 + e2 * t2 + e3 * t3
        c = e0 * n0 + e1 * n1 + e2 * n2 + e3 * n3
        a_0, a_1, a_2, a_3 = t0 * m0, t1 * m1, t2 * m2, t3 * m3
        g0, g1, g2, g3 = n0 * m0, n1 * m1, n2 * m2, n3 * m3
        # weighted: the least tau^T W tau
        lam_w = -(w0 * n0 * t0 + w1 * n1 * t1 + w2 * n2 * t2 + w3 * n3 * t3) / (
            w0 * n0 * n0 + w1 * n1 * n1 + w2 * n2 * n2 + w3 * n3 * n3
        )
        # s* over the six pairs, and the interval of lam at the level s* or 1
        s = -1.0
        s = _pairv(s, a_0, g0, a_1, g1)
        s = _pairv(s, a_0, g0, a_2, g2)
        s = _pairv(s, a_0, g0, a_3, g3)
        s = _pairv(s, a_1, g1, a_2, g2)
        s = _pairv(s, a_1, g1, a_3, g3)
        s = _pairv(s, a_2, g2, a_3, g3)
        lev = s if minmax else 1.0
        lo, hi = -np.inf, np.inf
        lo, hi = _bound1(lo, hi, a_0, g0, lev)
        lo, hi = _bound1(lo, hi, a_1, g1, lev)
        lo, hi = _bound1(lo, hi, a_2, g2, lev)
        lo, hi = _bound1(lo, hi, a_3, g3, lev)
        flat = abs(c) <= _NOISE * (abs(e0) + abs(e1) + abs(e2) + abs(e3))
        target = 0.0 if (minmax | flat) else -d / c
        lam = lam_w if weighted else _cliv(target, lo, hi)
        v0, v1, v2, v3 = t0 + n0 * lam, t1 + n1 * lam, t2 + n2 * lam, t3 + n3 * lam
        for j in range(5):
            out_tau[j, i] = 0.0
        out_tau[j0, i] = v0
        out_tau[j1, i] = v1
        out_tau[j2, i] = v2
        out_tau[j3, i] = v3
        out_d_alpha[0, i] = a0[0, i] + e0 * v0 + e1 * v1 + e2 * v2 + e3 * v3
        mx = max(max(abs(v0) * m0, abs(v1) * m1), max(abs(v2) * m2, abs(v3) * m3))
        out_s[0, i] = 0.0 if weighted else (s if (minmax | (s > 1.0)) else min(1.0, mx))
        flag[i] = ok


@njit(parallel=True, cache=True, error_model="numpy")
def _vector0(tau_mn, a0, b, act, lim, strategy, out_tau, out_d_alpha, out_s):
    """:func:`distribute` without redundancy (r = 0): the only balancing forces."""
    for i in prange(tau_mn.shape[1]):
        mx = 0.0
        for j in range(5):
            v = tau_mn[j, i] if act[j] > 0.0 else 0.0
            out_tau[j, i] = v
            mx = max(mx, abs(v) / lim[j])
        out_d_alpha[0, i] = (
            a0[0, i] + b[0, i] * out_tau[2, i] + b[1, i] * out_tau[3, i] + b[2, i] * out_tau[4, i]
        )
        out_s[0, i] = 0.0 if strategy == WEIGHTED else mx
