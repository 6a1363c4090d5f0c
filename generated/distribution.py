"""The force distributions over the redundant actuators in one pass.

Emitted by ``derive/codegen/emit.py`` from the derivation in ``derive/``: do not edit; run
``make generate``. Implements Eqs. 1-49, the projector onto null(J_a^T), d_alpha affine in tau and the distributions of pkmflex.distributions.

Template: derive/codegen/backends/numba/kernel_module.py
Template: derive/codegen/backends/numba/vector_programs.py
"""
import math

import numpy as np
from numba import njit, prange

#: Order of the parameter vector ``theta`` every kernel here takes.
PARAMETERS = ('l0', 'L1', 'L2', 'h', 'H', 'd', 'l11', 'l21', 'l31', 'l12', 'l22', 'l32', 'I21', 'I22', 'I31', 'I32', 'I33', 'I41', 'I42', 'I43', 'IN', 'm11', 'm12', 'm21', 'm22', 'm31', 'm32', 'm33', 'm41', 'm42', 'm43', 'mN', 'E0', 'SA', 'k', 'g', 'k_slider', 'k_link')


@njit(inline="always", error_model="numpy")
def _reduce_quadrant(x):
    """(quadrant mod 4, sin r, cos r) with x = quadrant * pi/2 + r, |r| <= pi/4."""
    q = math.floor(x * 0.6366197723675814 + 0.5)
    r = ((x - q * 1.5707963267341256) - q * 6.077100506303966e-11) - q * 2.0222662487111665e-21
    z = r * r
    s = r + r * z * (((((1.5896230157654656e-10 * z - 2.5050747762857807e-08) * z
                        + 2.7557313621385722e-06) * z - 1.9841269829589539e-04) * z
                      + 8.3333333333221186e-03) * z - 1.6666666666666630e-01)
    c = 1.0 - 0.5 * z + z * z * (((((-1.1358536521387682e-11 * z + 2.0875700841974731e-09) * z
                                    - 2.7557314179296739e-07) * z + 2.4801587288851704e-05) * z
                                  - 1.3888888888873056e-03) * z + 4.1666666666666593e-02)
    return np.int64(q) & 3, s, c


@njit(inline="always", error_model="numpy")
def _sin(x):
    n, s, c = _reduce_quadrant(x)
    v = c if n & 1 else s
    return -v if n & 2 else v


@njit(inline="always", error_model="numpy")
def _cos(x):
    n, s, c = _reduce_quadrant(x)
    v = s if n & 1 else c
    return -v if (n + 1) & 2 else v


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


@njit(parallel=True, cache=True, error_model="numpy")
def weighted_chain(p, pd, pdd, fext, theta, w, lim, wts, out_tau, out_d_alpha, out_s, out_margin, out_cond, out_checks):
    """Actuator forces tau (N) of the least tau^T W tau, W = diag(wts), in one pass for five active actuators: the redundancy chain (minimum-norm forces, the projector onto null(J_a^T) and d_alpha = a0 + b . tau) handed per sample to the template's program ``_sample2``; plus d_alpha at those forces, the force ratio s, a margin, the Frobenius condition number of J_a^T J_a and the quantities of the runtime's pose checks.

    Operations per sample of the emitted expressions: 276 additions, 508 multiplications, 16 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    lim : (5,) float64, force limits (N), > 0, joint order
    wts : (5,) float64, weights W of weighted (1/N^2), > 0, joint order
    out_tau : (5, N) float64, written: tau1..tau5 (N) of the distribution
    out_d_alpha : (1, N) float64, written: d_alpha = a0 + b . tau at those forces (rad, Eq. 49)
    out_s : (1, N) float64, written: above 1 where no balancing force is within the limits (then s* = min over balancing tau of max_j |tau_j| / lim_j); otherwise s* for min-max-force, the largest ratio of the forces found for min-deformation, 0 for weighted
    out_margin : (1, N) float64, written: <= 0 where the sample is left to the general path of lpsolve
    out_cond : (1, N) float64, written: condF(J_a^T J_a)
    out_checks : (7, N) float64, written: q1, q2, l1, l2, l3 (m), cos(beta_1), cos(beta_2), for the checks
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
    l11 = theta[6]
    l21 = theta[7]
    l31 = theta[8]
    l12 = theta[9]
    l22 = theta[10]
    l32 = theta[11]
    I21 = theta[12]
    I22 = theta[13]
    I31 = theta[14]
    I32 = theta[15]
    I33 = theta[16]
    I41 = theta[17]
    I42 = theta[18]
    I43 = theta[19]
    IN = theta[20]
    m11 = theta[21]
    m12 = theta[22]
    m21 = theta[23]
    m22 = theta[24]
    m31 = theta[25]
    m32 = theta[26]
    m33 = theta[27]
    m41 = theta[28]
    m42 = theta[29]
    m43 = theta[30]
    mN = theta[31]
    E0 = theta[32]
    SA = theta[33]
    k = theta[34]
    g = theta[35]
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
    w4 = w[3]
    w5 = w[4]
    inv_lim = (1.0 / lim[0], 1.0 / lim[1], 1.0 / lim[2], 1.0 / lim[3], 1.0 / lim[4])
    wts_t = (wts[0], wts[1], wts[2], wts[3], wts[4])
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        xd = pd[0, i]
        yd = pd[1, i]
        alphad = pd[2, i]
        xdd = pdd[0, i]
        ydd = pdd[1, i]
        alphadd = pdd[2, i]
        Fx = fext[0, i]
        Fy = fext[1, i]
        Mz = fext[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        t0 = -x
        t1 = l0*sa
        B_x = -t0 - t1  # position of B (m)
        t2 = ca*l0
        B_y = t2 + y  # position of B (m)
        # Eq. 2
        t3 = 1.0/L1
        t4 = (0.5)*d
        sb1 = t3*(t4 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t5 = L1*cb1
        q1 = t5 + y  # slider 1 position (m)
        # Eq. 2
        t6 = 1.0/L2
        sb2 = t6*(-t0 - t4)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t7 = L2*cb2
        q2 = t7 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t4  # E_1 - B (m)
        t8 = -B_y + h
        BE1_y = q1 + t8  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B_x + t4  # E_2 - B (m)
        BE2_y = q2 + t8  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t10 = 1.0/l2
        sphi2 = -BE2_x*t10  # sin(phi_2)
        cphi2 = BE2_y*t10  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t11 = 1.0/l3
        sphi3 = -BE3_x*t11  # sin(phi_3)
        cphi3 = BE3_y*t11  # cos(phi_3)
        # Eq. 9
        vB_x = -alphad*t2 + xd  # velocity of B (m/s)
        vB_y = -alphad*t1 + yd  # velocity of B (m/s)
        # Eq. 10
        t12 = 1.0/cb1
        t13 = sb1*xd
        t14 = cb1*yd - t13
        qd1 = t12*t14  # slider 1 rate (m/s)
        # Eq. 11
        t15 = t12*t3
        bd1 = t15*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t16 = 1.0/cb2
        t17 = sb2*xd
        t18 = cb2*yd - t17
        qd2 = t16*t18  # slider 2 rate (m/s)
        # Eq. 11
        t19 = t16*t6
        bd2 = t19*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t20 = sphi1*vB_x
        ld1 = cphi1*qd1 - cphi1*vB_y + t20  # strut 1 stretch rate (m/s)
        # Eq. 13
        t21 = cphi1*vB_x - qd1*sphi1 + sphi1*vB_y
        phid1 = t21*t9  # d phi_1/dt (rad/s)
        # Eq. 12
        t22 = sphi2*vB_x
        ld2 = cphi2*qd2 - cphi2*vB_y + t22  # strut 2 stretch rate (m/s)
        # Eq. 13
        t23 = cphi2*vB_x - qd2*sphi2 + sphi2*vB_y
        phid2 = t10*t23  # d phi_2/dt (rad/s)
        # Eq. 12
        t24 = cphi3*vB_y
        ld3 = sphi3*vB_x - t24  # strut 3 stretch rate (m/s)
        # Eq. 13
        t25 = cphi3*vB_x + sphi3*vB_y
        phid3 = t11*t25  # d phi_3/dt (rad/s)
        # Eq. 15
        t26 = sb1*t12
        J_q1_x = -t26  # dq1/dx (m/m)
        t27 = sb2*t16
        J_q2_x = -t27  # dq2/dx (m/m)
        J_l1_x = -cphi1*t26 + sphi1  # dl1/dx (m/m)
        J_l1_a = l0*(-ca*sphi1 + cphi1*sa)  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t27 + sphi2  # dl2/dx (m/m)
        J_l2_a = l0*(-ca*sphi2 + cphi2*sa)  # dl2/dalpha (m/rad)
        J_l3_y = -cphi3  # dl3/dy (m/m)
        J_l3_a = l0*(-ca*sphi3 + cphi3*sa)  # dl3/dalpha (m/rad)
        # Eq. 26
        t28 = (alphad*alphad)
        t29 = t1*t28
        t30 = alphadd*t2
        aB_x = t29 - t30 + xdd  # acceleration of B (m/s^2)
        t31 = -ydd
        t32 = alphadd*t1
        t33 = t2*t28
        aB_y = -t31 - t32 - t33  # acceleration of B (m/s^2)
        # Eq. 29
        t34 = 1.0/(cb1*cb1)
        bdd1 = bd1*t13*t3*t34 + t15*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t12*yd - t14*t34) - bd1*xd - t26*xdd - t31  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t35 = 1.0/(cb2*cb2)
        bdd2 = bd2*t17*t35*t6 + t19*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t16*yd - t18*t35) - bd2*xd - t27*xdd - t31  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t36 = cphi1*t9
        t37 = sphi1*t9
        t38 = -vB_y
        phidd1 = aB_x*t36 + aB_y*t37 - phid1*t20*t9 + phid1*t36*(-qd1 - t38) - qdd1*t37 - ld1*t21/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t39 = cphi2*t10
        t40 = sphi2*t10
        phidd2 = aB_x*t39 + aB_y*t40 - phid2*t10*t22 + phid2*t39*(-qd2 - t38) - qdd2*t40 - ld2*t23/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t41 = cphi3*t11
        t42 = sphi3*t11
        t43 = phid3*t11
        phidd3 = aB_x*t41 + aB_y*t42 - sphi3*t43*vB_x + t24*t43 - ld3*t25/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        # Eqs. 32-33
        t44 = g + qdd1
        F_slider1_y = -m11*t44  # inertial force on slider1 (N)
        t45 = g + qdd2
        F_slider2_y = -m12*t45  # inertial force on slider2 (N)
        # Eqs. 34-35
        t46 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t5 + bdd1*t46 + t44)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t44*t46  # inertial moment on link1 about its pivot (N m)
        t47 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t7 + bdd2*t47 + t45)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t45*t47  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t48 = (0.5)*l11
        t49 = (phid1*phid1)
        t50 = cphi1*t49
        t51 = phidd1*sphi1
        t52 = t48*t50 + t48*t51
        F_upper1_y = -m31*(t44 + t52)  # inertial force on upper1 (N)
        t53 = sphi1*t48
        M_upper1 = -I31*phidd1 - m31*t44*t53  # inertial moment on upper1 about its pivot (N m)
        t54 = (0.5)*l21
        t55 = (phid2*phid2)
        t56 = cphi2*t55
        t57 = phidd2*sphi2
        t58 = t54*t56 + t54*t57
        F_upper2_y = -m32*(t45 + t58)  # inertial force on upper2 (N)
        t59 = sphi2*t54
        M_upper2 = -I32*phidd2 - m32*t45*t59  # inertial moment on upper2 about its pivot (N m)
        t60 = (0.5)*l31
        t61 = sphi3*t60
        M_upper3 = -I33*phidd3 - g*m33*t61  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t62 = (0.5)*l12
        t63 = sphi1*t62
        t64 = cphi1*t62
        t65 = aB_x - phidd1*t64 + t49*t63
        F_lower1_x = -m41*t65  # inertial force on lower1 (N)
        t66 = t50*t62
        t67 = t51*t62
        t68 = aB_y + g
        F_lower1_y = -m41*(-t66 - t67 + t68)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB_x*t64 - t63*t68)  # inertial moment on lower1 about its pivot (N m)
        t69 = (0.5)*l22
        t70 = sphi2*t69
        t71 = cphi2*t69
        t72 = aB_x - phidd2*t71 + t55*t70
        F_lower2_x = -m42*t72  # inertial force on lower2 (N)
        t73 = t56*t69
        t74 = t57*t69
        F_lower2_y = -m42*(t68 - t73 - t74)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB_x*t71 - t68*t70)  # inertial moment on lower2 about its pivot (N m)
        t75 = (phid3*phid3)
        t76 = (0.5)*l32
        t77 = t75*t76
        t78 = phidd3*t76
        t79 = aB_x - cphi3*t78 + sphi3*t77
        F_lower3_x = -m43*t79  # inertial force on lower3 (N)
        t80 = cphi3*t77
        t81 = sphi3*t78
        F_lower3_y = -m43*(t68 - t80 - t81)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB_x*cphi3*t76 - sphi3*t68*t76)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        F_platform_x = -mN*((0.5)*t29 - 0.5*t30 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(g - t31 - 0.5*t32 - 0.5*t33)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-0.5*t1*(g + ydd) - 0.5*t2*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t82 = t9*(cphi1 + sphi1*t26)
        t83 = t10*(cphi2 + sphi2*t27)
        Q_x = F_link1_y*sb1*t12 + F_link2_y*sb2*t16 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t12 + F_slider2_y*sb2*t16 + F_upper1_y*sb1*t12 + F_upper2_y*sb2*t16 - M_link1*t15 - M_link2*t19 - M_lower1*t82 - M_lower2*t83 - M_lower3*t41 - M_upper1*t82 - M_upper2*t83 - M_upper3*t41  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y - F_upper2_y - M_lower3*t42 - M_upper3*t42  # generalized force on y (N)
        t84 = l0*t9*(ca*cphi1 + sa*sphi1)
        t85 = l0*t10*(ca*cphi2 + sa*sphi2)
        t86 = l0*t11*(ca*cphi3 + sa*sphi3)
        Q_alpha = F_lower1_x*t2 + F_lower1_y*t1 + F_lower2_x*t2 + F_lower2_y*t1 + F_lower3_x*t2 + F_lower3_y*t1 + M_lower1*t84 + M_lower2*t85 + M_lower3*t86 - M_platform + M_upper1*t84 + M_upper2*t85 + M_upper3*t86  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2 + (sphi3*sphi3)*w5  # J_a^T J_a, entry (0, 0)
        t87 = sphi3*w5
        N01 = J_l3_y*t87 + J_q1_x*w1 + J_q2_x*w2  # J_a^T J_a, entry (0, 1)
        t88 = J_l1_a*w3
        t89 = J_l2_a*w4
        N02 = J_l1_x*t88 + J_l2_x*t89 + J_l3_a*t87  # J_a^T J_a, entry (0, 2)
        N11 = (J_l3_y*J_l3_y)*w5 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t90 = J_l3_a*w5
        N12 = J_l3_y*t90  # J_a^T J_a, entry (1, 2)
        t91 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5
        N22 = t91  # J_a^T J_a, entry (2, 2)
        t92 = (N12*N12)
        t93 = N11*N22 - t92
        t94 = -N01*N22 + N02*N12
        t95 = N01*N12 - N02*N11
        detN = N00*t93 + N01*t94 + N02*t95  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t93  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t94  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t95  # (J_a^T J_a)^-1, entry (0, 2)
        t96 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t96)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t97 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t97)  # (J_a^T J_a)^-1, entry (2, 2)
        t98 = -Fx + Q_x
        t99 = -Fy + Q_y
        t100 = -Mz + Q_alpha
        lam0 = Ninv00*t98 + Ninv01*t99 + Ninv02*t100  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t98 + Ninv11*t99 + Ninv12*t100  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t98 + Ninv12*t99 + Ninv22*t100  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_y*lam1 + lam0*sphi3)  # force of actuator l3 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t92 + 2.0*t96 + 2.0*t97)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 46
        a_upper1_x = cphi1*phidd1*t48 - t49*t53  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = qdd1 + t52  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        a_lower1_x = t65  # acceleration of the centre of lower part 1 (m/s^2)
        t101 = -aB_y
        a_lower1_y = -t101 - t66 - t67  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        # Eq. 48
        t102 = 1.0/k
        uJ1 = t102*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        a_upper2_x = cphi2*phidd2*t54 - t55*t59  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = qdd2 + t58  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        a_lower2_x = t72  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = -t101 - t73 - t74  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        # Eq. 48
        uJ2 = t102*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        t103 = cphi3*t60
        a_upper3_x = phidd3*t103 - t61*t75  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = phidd3*t61 + t103*t75  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        a_lower3_x = t79  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = -t101 - t80 - t81  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        # Eq. 48
        uJ3 = t102*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # null space
        JNinv_q1_0 = J_q1_x*Ninv00 + Ninv01  # (J N^-1)[q1, 0]
        JNinv_q1_1 = J_q1_x*Ninv01 + Ninv11  # (J N^-1)[q1, 1]
        JNinv_q1_2 = J_q1_x*Ninv02 + Ninv12  # (J N^-1)[q1, 2]
        JNinv_q2_0 = J_q2_x*Ninv00 + Ninv01  # (J N^-1)[q2, 0]
        JNinv_q2_1 = J_q2_x*Ninv01 + Ninv11  # (J N^-1)[q2, 1]
        JNinv_q2_2 = J_q2_x*Ninv02 + Ninv12  # (J N^-1)[q2, 2]
        JNinv_l1_0 = J_l1_a*Ninv02 + J_l1_x*Ninv00  # (J N^-1)[l1, 0]
        JNinv_l1_1 = J_l1_a*Ninv12 + J_l1_x*Ninv01  # (J N^-1)[l1, 1]
        JNinv_l1_2 = J_l1_a*Ninv22 + J_l1_x*Ninv02  # (J N^-1)[l1, 2]
        JNinv_l2_0 = J_l2_a*Ninv02 + J_l2_x*Ninv00  # (J N^-1)[l2, 0]
        JNinv_l2_1 = J_l2_a*Ninv12 + J_l2_x*Ninv01  # (J N^-1)[l2, 1]
        JNinv_l2_2 = J_l2_a*Ninv22 + J_l2_x*Ninv02  # (J N^-1)[l2, 2]
        JNinv_l3_0 = J_l3_a*Ninv02 + J_l3_y*Ninv01 + Ninv00*sphi3  # (J N^-1)[l3, 0]
        JNinv_l3_1 = J_l3_a*Ninv12 + J_l3_y*Ninv11 + Ninv01*sphi3  # (J N^-1)[l3, 1]
        JNinv_l3_2 = J_l3_a*Ninv22 + J_l3_y*Ninv12 + Ninv02*sphi3  # (J N^-1)[l3, 2]
        P_q1_q1 = -(w1*w1)*(JNinv_q1_0*J_q1_x + JNinv_q1_1) + w1  # projector onto null(J_a^T), entry (q1, q1)
        P_q1_q2 = -w1*w2*(JNinv_q1_0*J_q2_x + JNinv_q1_1)  # projector onto null(J_a^T), entry (q1, q2)
        P_q1_l1 = -w1*w3*(JNinv_q1_0*J_l1_x + JNinv_q1_2*J_l1_a)  # projector onto null(J_a^T), entry (q1, l1)
        P_q1_l2 = -w1*w4*(JNinv_q1_0*J_l2_x + JNinv_q1_2*J_l2_a)  # projector onto null(J_a^T), entry (q1, l2)
        P_q1_l3 = -w1*w5*(JNinv_q1_0*sphi3 + JNinv_q1_1*J_l3_y + JNinv_q1_2*J_l3_a)  # projector onto null(J_a^T), entry (q1, l3)
        P_q2_q2 = -(w2*w2)*(JNinv_q2_0*J_q2_x + JNinv_q2_1) + w2  # projector onto null(J_a^T), entry (q2, q2)
        P_q2_l1 = -w2*w3*(JNinv_q2_0*J_l1_x + JNinv_q2_2*J_l1_a)  # projector onto null(J_a^T), entry (q2, l1)
        P_q2_l2 = -w2*w4*(JNinv_q2_0*J_l2_x + JNinv_q2_2*J_l2_a)  # projector onto null(J_a^T), entry (q2, l2)
        P_q2_l3 = -w2*w5*(JNinv_q2_0*sphi3 + JNinv_q2_1*J_l3_y + JNinv_q2_2*J_l3_a)  # projector onto null(J_a^T), entry (q2, l3)
        P_l1_l1 = -(w3*w3)*(JNinv_l1_0*J_l1_x + JNinv_l1_2*J_l1_a) + w3  # projector onto null(J_a^T), entry (l1, l1)
        P_l1_l2 = -w3*w4*(JNinv_l1_0*J_l2_x + JNinv_l1_2*J_l2_a)  # projector onto null(J_a^T), entry (l1, l2)
        P_l1_l3 = -w3*w5*(JNinv_l1_0*sphi3 + JNinv_l1_1*J_l3_y + JNinv_l1_2*J_l3_a)  # projector onto null(J_a^T), entry (l1, l3)
        P_l2_l2 = -(w4*w4)*(JNinv_l2_0*J_l2_x + JNinv_l2_2*J_l2_a) + w4  # projector onto null(J_a^T), entry (l2, l2)
        P_l2_l3 = -w4*w5*(JNinv_l2_0*sphi3 + JNinv_l2_1*J_l3_y + JNinv_l2_2*J_l3_a)  # projector onto null(J_a^T), entry (l2, l3)
        P_l3_l3 = -(w5*w5)*(JNinv_l3_0*sphi3 + JNinv_l3_1*J_l3_y + JNinv_l3_2*J_l3_a) + w5  # projector onto null(J_a^T), entry (l3, l3)
        # Eq. 49
        t104 = 1.0/t91
        t105 = 1.0/(E0*SA)
        t106 = t104*t105
        b_l1 = -l1*t106*t88  # d d_alpha / d tau_l1 (rad/N)
        b_l2 = -l2*t106*t89  # d d_alpha / d tau_l2 (rad/N)
        b_l3 = -l3*t106*t90  # d d_alpha / d tau_l3 (rad/N)
        # Eq. 45
        u0_1 = t105*(fs_lower1*t62 - fs_upper1*t48)  # axial deformation of strut 1 at tau = 0 (m)
        u0_2 = t105*(fs_lower2*t69 - fs_upper2*t54)  # axial deformation of strut 2 at tau = 0 (m)
        u0_3 = t105*(fs_lower3*t76 - fs_upper3*t60)  # axial deformation of strut 3 at tau = 0 (m)
        # Eq. 49
        a0 = t104*(t88*(u0_1 + uJ1) + t89*(u0_2 + uJ2) + t90*(u0_3 + uJ3))  # angular deformation of the platform at tau = 0 (rad)
        # outputs
        out_cond[0, i] = cond_N
        out_checks[0, i] = q1
        out_checks[1, i] = q2
        out_checks[2, i] = l1
        out_checks[3, i] = l2
        out_checks[4, i] = l3
        out_checks[5, i] = cb1
        out_checks[6, i] = cb2
        # the per-sample program
        v0, v1, v2, v3, v4, da, s, mg = _sample2((tau1, tau2, tau3, tau4, tau5), (P_q1_q1, P_q1_q2, P_q1_l1, P_q1_l2, P_q1_l3, P_q2_q2, P_q2_l1, P_q2_l2, P_q2_l3, P_l1_l1, P_l1_l2, P_l1_l3, P_l2_l2, P_l2_l3, P_l3_l3), a0, b_l1, b_l2, b_l3, inv_lim, wts_t, WEIGHTED)
        out_tau[0, i] = v0
        out_tau[1, i] = v1
        out_tau[2, i] = v2
        out_tau[3, i] = v3
        out_tau[4, i] = v4
        out_d_alpha[0, i] = da
        out_s[0, i] = s
        out_margin[0, i] = mg


@njit(parallel=True, cache=True, error_model="numpy")
def min_deformation_chain(p, pd, pdd, fext, theta, w, lim, wts, out_tau, out_d_alpha, out_s, out_margin, out_cond, out_checks):
    """Actuator forces tau (N) of the least |d_alpha| with |tau_j| <= lim_j (ties by the least 2-norm), in one pass for five active actuators: the redundancy chain (minimum-norm forces, the projector onto null(J_a^T) and d_alpha = a0 + b . tau) handed per sample to the template's program ``_sample2``; plus d_alpha at those forces, the force ratio s, a margin, the Frobenius condition number of J_a^T J_a and the quantities of the runtime's pose checks.

    Operations per sample of the emitted expressions: 276 additions, 508 multiplications, 16 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    lim : (5,) float64, force limits (N), > 0, joint order
    wts : (5,) float64, weights W of weighted (1/N^2), > 0, joint order
    out_tau : (5, N) float64, written: tau1..tau5 (N) of the distribution
    out_d_alpha : (1, N) float64, written: d_alpha = a0 + b . tau at those forces (rad, Eq. 49)
    out_s : (1, N) float64, written: above 1 where no balancing force is within the limits (then s* = min over balancing tau of max_j |tau_j| / lim_j); otherwise s* for min-max-force, the largest ratio of the forces found for min-deformation, 0 for weighted
    out_margin : (1, N) float64, written: <= 0 where the sample is left to the general path of lpsolve
    out_cond : (1, N) float64, written: condF(J_a^T J_a)
    out_checks : (7, N) float64, written: q1, q2, l1, l2, l3 (m), cos(beta_1), cos(beta_2), for the checks
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
    l11 = theta[6]
    l21 = theta[7]
    l31 = theta[8]
    l12 = theta[9]
    l22 = theta[10]
    l32 = theta[11]
    I21 = theta[12]
    I22 = theta[13]
    I31 = theta[14]
    I32 = theta[15]
    I33 = theta[16]
    I41 = theta[17]
    I42 = theta[18]
    I43 = theta[19]
    IN = theta[20]
    m11 = theta[21]
    m12 = theta[22]
    m21 = theta[23]
    m22 = theta[24]
    m31 = theta[25]
    m32 = theta[26]
    m33 = theta[27]
    m41 = theta[28]
    m42 = theta[29]
    m43 = theta[30]
    mN = theta[31]
    E0 = theta[32]
    SA = theta[33]
    k = theta[34]
    g = theta[35]
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
    w4 = w[3]
    w5 = w[4]
    inv_lim = (1.0 / lim[0], 1.0 / lim[1], 1.0 / lim[2], 1.0 / lim[3], 1.0 / lim[4])
    wts_t = (wts[0], wts[1], wts[2], wts[3], wts[4])
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        xd = pd[0, i]
        yd = pd[1, i]
        alphad = pd[2, i]
        xdd = pdd[0, i]
        ydd = pdd[1, i]
        alphadd = pdd[2, i]
        Fx = fext[0, i]
        Fy = fext[1, i]
        Mz = fext[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        t0 = -x
        t1 = l0*sa
        B_x = -t0 - t1  # position of B (m)
        t2 = ca*l0
        B_y = t2 + y  # position of B (m)
        # Eq. 2
        t3 = 1.0/L1
        t4 = (0.5)*d
        sb1 = t3*(t4 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t5 = L1*cb1
        q1 = t5 + y  # slider 1 position (m)
        # Eq. 2
        t6 = 1.0/L2
        sb2 = t6*(-t0 - t4)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t7 = L2*cb2
        q2 = t7 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t4  # E_1 - B (m)
        t8 = -B_y + h
        BE1_y = q1 + t8  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B_x + t4  # E_2 - B (m)
        BE2_y = q2 + t8  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t10 = 1.0/l2
        sphi2 = -BE2_x*t10  # sin(phi_2)
        cphi2 = BE2_y*t10  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t11 = 1.0/l3
        sphi3 = -BE3_x*t11  # sin(phi_3)
        cphi3 = BE3_y*t11  # cos(phi_3)
        # Eq. 9
        vB_x = -alphad*t2 + xd  # velocity of B (m/s)
        vB_y = -alphad*t1 + yd  # velocity of B (m/s)
        # Eq. 10
        t12 = 1.0/cb1
        t13 = sb1*xd
        t14 = cb1*yd - t13
        qd1 = t12*t14  # slider 1 rate (m/s)
        # Eq. 11
        t15 = t12*t3
        bd1 = t15*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t16 = 1.0/cb2
        t17 = sb2*xd
        t18 = cb2*yd - t17
        qd2 = t16*t18  # slider 2 rate (m/s)
        # Eq. 11
        t19 = t16*t6
        bd2 = t19*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t20 = sphi1*vB_x
        ld1 = cphi1*qd1 - cphi1*vB_y + t20  # strut 1 stretch rate (m/s)
        # Eq. 13
        t21 = cphi1*vB_x - qd1*sphi1 + sphi1*vB_y
        phid1 = t21*t9  # d phi_1/dt (rad/s)
        # Eq. 12
        t22 = sphi2*vB_x
        ld2 = cphi2*qd2 - cphi2*vB_y + t22  # strut 2 stretch rate (m/s)
        # Eq. 13
        t23 = cphi2*vB_x - qd2*sphi2 + sphi2*vB_y
        phid2 = t10*t23  # d phi_2/dt (rad/s)
        # Eq. 12
        t24 = cphi3*vB_y
        ld3 = sphi3*vB_x - t24  # strut 3 stretch rate (m/s)
        # Eq. 13
        t25 = cphi3*vB_x + sphi3*vB_y
        phid3 = t11*t25  # d phi_3/dt (rad/s)
        # Eq. 15
        t26 = sb1*t12
        J_q1_x = -t26  # dq1/dx (m/m)
        t27 = sb2*t16
        J_q2_x = -t27  # dq2/dx (m/m)
        J_l1_x = -cphi1*t26 + sphi1  # dl1/dx (m/m)
        J_l1_a = l0*(-ca*sphi1 + cphi1*sa)  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t27 + sphi2  # dl2/dx (m/m)
        J_l2_a = l0*(-ca*sphi2 + cphi2*sa)  # dl2/dalpha (m/rad)
        J_l3_y = -cphi3  # dl3/dy (m/m)
        J_l3_a = l0*(-ca*sphi3 + cphi3*sa)  # dl3/dalpha (m/rad)
        # Eq. 26
        t28 = (alphad*alphad)
        t29 = t1*t28
        t30 = alphadd*t2
        aB_x = t29 - t30 + xdd  # acceleration of B (m/s^2)
        t31 = -ydd
        t32 = alphadd*t1
        t33 = t2*t28
        aB_y = -t31 - t32 - t33  # acceleration of B (m/s^2)
        # Eq. 29
        t34 = 1.0/(cb1*cb1)
        bdd1 = bd1*t13*t3*t34 + t15*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t12*yd - t14*t34) - bd1*xd - t26*xdd - t31  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t35 = 1.0/(cb2*cb2)
        bdd2 = bd2*t17*t35*t6 + t19*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t16*yd - t18*t35) - bd2*xd - t27*xdd - t31  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t36 = cphi1*t9
        t37 = sphi1*t9
        t38 = -vB_y
        phidd1 = aB_x*t36 + aB_y*t37 - phid1*t20*t9 + phid1*t36*(-qd1 - t38) - qdd1*t37 - ld1*t21/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t39 = cphi2*t10
        t40 = sphi2*t10
        phidd2 = aB_x*t39 + aB_y*t40 - phid2*t10*t22 + phid2*t39*(-qd2 - t38) - qdd2*t40 - ld2*t23/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t41 = cphi3*t11
        t42 = sphi3*t11
        t43 = phid3*t11
        phidd3 = aB_x*t41 + aB_y*t42 - sphi3*t43*vB_x + t24*t43 - ld3*t25/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        # Eqs. 32-33
        t44 = g + qdd1
        F_slider1_y = -m11*t44  # inertial force on slider1 (N)
        t45 = g + qdd2
        F_slider2_y = -m12*t45  # inertial force on slider2 (N)
        # Eqs. 34-35
        t46 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t5 + bdd1*t46 + t44)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t44*t46  # inertial moment on link1 about its pivot (N m)
        t47 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t7 + bdd2*t47 + t45)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t45*t47  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t48 = (0.5)*l11
        t49 = (phid1*phid1)
        t50 = cphi1*t49
        t51 = phidd1*sphi1
        t52 = t48*t50 + t48*t51
        F_upper1_y = -m31*(t44 + t52)  # inertial force on upper1 (N)
        t53 = sphi1*t48
        M_upper1 = -I31*phidd1 - m31*t44*t53  # inertial moment on upper1 about its pivot (N m)
        t54 = (0.5)*l21
        t55 = (phid2*phid2)
        t56 = cphi2*t55
        t57 = phidd2*sphi2
        t58 = t54*t56 + t54*t57
        F_upper2_y = -m32*(t45 + t58)  # inertial force on upper2 (N)
        t59 = sphi2*t54
        M_upper2 = -I32*phidd2 - m32*t45*t59  # inertial moment on upper2 about its pivot (N m)
        t60 = (0.5)*l31
        t61 = sphi3*t60
        M_upper3 = -I33*phidd3 - g*m33*t61  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t62 = (0.5)*l12
        t63 = sphi1*t62
        t64 = cphi1*t62
        t65 = aB_x - phidd1*t64 + t49*t63
        F_lower1_x = -m41*t65  # inertial force on lower1 (N)
        t66 = t50*t62
        t67 = t51*t62
        t68 = aB_y + g
        F_lower1_y = -m41*(-t66 - t67 + t68)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB_x*t64 - t63*t68)  # inertial moment on lower1 about its pivot (N m)
        t69 = (0.5)*l22
        t70 = sphi2*t69
        t71 = cphi2*t69
        t72 = aB_x - phidd2*t71 + t55*t70
        F_lower2_x = -m42*t72  # inertial force on lower2 (N)
        t73 = t56*t69
        t74 = t57*t69
        F_lower2_y = -m42*(t68 - t73 - t74)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB_x*t71 - t68*t70)  # inertial moment on lower2 about its pivot (N m)
        t75 = (phid3*phid3)
        t76 = (0.5)*l32
        t77 = t75*t76
        t78 = phidd3*t76
        t79 = aB_x - cphi3*t78 + sphi3*t77
        F_lower3_x = -m43*t79  # inertial force on lower3 (N)
        t80 = cphi3*t77
        t81 = sphi3*t78
        F_lower3_y = -m43*(t68 - t80 - t81)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB_x*cphi3*t76 - sphi3*t68*t76)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        F_platform_x = -mN*((0.5)*t29 - 0.5*t30 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(g - t31 - 0.5*t32 - 0.5*t33)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-0.5*t1*(g + ydd) - 0.5*t2*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t82 = t9*(cphi1 + sphi1*t26)
        t83 = t10*(cphi2 + sphi2*t27)
        Q_x = F_link1_y*sb1*t12 + F_link2_y*sb2*t16 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t12 + F_slider2_y*sb2*t16 + F_upper1_y*sb1*t12 + F_upper2_y*sb2*t16 - M_link1*t15 - M_link2*t19 - M_lower1*t82 - M_lower2*t83 - M_lower3*t41 - M_upper1*t82 - M_upper2*t83 - M_upper3*t41  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y - F_upper2_y - M_lower3*t42 - M_upper3*t42  # generalized force on y (N)
        t84 = l0*t9*(ca*cphi1 + sa*sphi1)
        t85 = l0*t10*(ca*cphi2 + sa*sphi2)
        t86 = l0*t11*(ca*cphi3 + sa*sphi3)
        Q_alpha = F_lower1_x*t2 + F_lower1_y*t1 + F_lower2_x*t2 + F_lower2_y*t1 + F_lower3_x*t2 + F_lower3_y*t1 + M_lower1*t84 + M_lower2*t85 + M_lower3*t86 - M_platform + M_upper1*t84 + M_upper2*t85 + M_upper3*t86  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2 + (sphi3*sphi3)*w5  # J_a^T J_a, entry (0, 0)
        t87 = sphi3*w5
        N01 = J_l3_y*t87 + J_q1_x*w1 + J_q2_x*w2  # J_a^T J_a, entry (0, 1)
        t88 = J_l1_a*w3
        t89 = J_l2_a*w4
        N02 = J_l1_x*t88 + J_l2_x*t89 + J_l3_a*t87  # J_a^T J_a, entry (0, 2)
        N11 = (J_l3_y*J_l3_y)*w5 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t90 = J_l3_a*w5
        N12 = J_l3_y*t90  # J_a^T J_a, entry (1, 2)
        t91 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5
        N22 = t91  # J_a^T J_a, entry (2, 2)
        t92 = (N12*N12)
        t93 = N11*N22 - t92
        t94 = -N01*N22 + N02*N12
        t95 = N01*N12 - N02*N11
        detN = N00*t93 + N01*t94 + N02*t95  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t93  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t94  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t95  # (J_a^T J_a)^-1, entry (0, 2)
        t96 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t96)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t97 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t97)  # (J_a^T J_a)^-1, entry (2, 2)
        t98 = -Fx + Q_x
        t99 = -Fy + Q_y
        t100 = -Mz + Q_alpha
        lam0 = Ninv00*t98 + Ninv01*t99 + Ninv02*t100  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t98 + Ninv11*t99 + Ninv12*t100  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t98 + Ninv12*t99 + Ninv22*t100  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_y*lam1 + lam0*sphi3)  # force of actuator l3 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t92 + 2.0*t96 + 2.0*t97)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 46
        a_upper1_x = cphi1*phidd1*t48 - t49*t53  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = qdd1 + t52  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        a_lower1_x = t65  # acceleration of the centre of lower part 1 (m/s^2)
        t101 = -aB_y
        a_lower1_y = -t101 - t66 - t67  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        # Eq. 48
        t102 = 1.0/k
        uJ1 = t102*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        a_upper2_x = cphi2*phidd2*t54 - t55*t59  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = qdd2 + t58  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        a_lower2_x = t72  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = -t101 - t73 - t74  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        # Eq. 48
        uJ2 = t102*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        t103 = cphi3*t60
        a_upper3_x = phidd3*t103 - t61*t75  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = phidd3*t61 + t103*t75  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        a_lower3_x = t79  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = -t101 - t80 - t81  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        # Eq. 48
        uJ3 = t102*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # null space
        JNinv_q1_0 = J_q1_x*Ninv00 + Ninv01  # (J N^-1)[q1, 0]
        JNinv_q1_1 = J_q1_x*Ninv01 + Ninv11  # (J N^-1)[q1, 1]
        JNinv_q1_2 = J_q1_x*Ninv02 + Ninv12  # (J N^-1)[q1, 2]
        JNinv_q2_0 = J_q2_x*Ninv00 + Ninv01  # (J N^-1)[q2, 0]
        JNinv_q2_1 = J_q2_x*Ninv01 + Ninv11  # (J N^-1)[q2, 1]
        JNinv_q2_2 = J_q2_x*Ninv02 + Ninv12  # (J N^-1)[q2, 2]
        JNinv_l1_0 = J_l1_a*Ninv02 + J_l1_x*Ninv00  # (J N^-1)[l1, 0]
        JNinv_l1_1 = J_l1_a*Ninv12 + J_l1_x*Ninv01  # (J N^-1)[l1, 1]
        JNinv_l1_2 = J_l1_a*Ninv22 + J_l1_x*Ninv02  # (J N^-1)[l1, 2]
        JNinv_l2_0 = J_l2_a*Ninv02 + J_l2_x*Ninv00  # (J N^-1)[l2, 0]
        JNinv_l2_1 = J_l2_a*Ninv12 + J_l2_x*Ninv01  # (J N^-1)[l2, 1]
        JNinv_l2_2 = J_l2_a*Ninv22 + J_l2_x*Ninv02  # (J N^-1)[l2, 2]
        JNinv_l3_0 = J_l3_a*Ninv02 + J_l3_y*Ninv01 + Ninv00*sphi3  # (J N^-1)[l3, 0]
        JNinv_l3_1 = J_l3_a*Ninv12 + J_l3_y*Ninv11 + Ninv01*sphi3  # (J N^-1)[l3, 1]
        JNinv_l3_2 = J_l3_a*Ninv22 + J_l3_y*Ninv12 + Ninv02*sphi3  # (J N^-1)[l3, 2]
        P_q1_q1 = -(w1*w1)*(JNinv_q1_0*J_q1_x + JNinv_q1_1) + w1  # projector onto null(J_a^T), entry (q1, q1)
        P_q1_q2 = -w1*w2*(JNinv_q1_0*J_q2_x + JNinv_q1_1)  # projector onto null(J_a^T), entry (q1, q2)
        P_q1_l1 = -w1*w3*(JNinv_q1_0*J_l1_x + JNinv_q1_2*J_l1_a)  # projector onto null(J_a^T), entry (q1, l1)
        P_q1_l2 = -w1*w4*(JNinv_q1_0*J_l2_x + JNinv_q1_2*J_l2_a)  # projector onto null(J_a^T), entry (q1, l2)
        P_q1_l3 = -w1*w5*(JNinv_q1_0*sphi3 + JNinv_q1_1*J_l3_y + JNinv_q1_2*J_l3_a)  # projector onto null(J_a^T), entry (q1, l3)
        P_q2_q2 = -(w2*w2)*(JNinv_q2_0*J_q2_x + JNinv_q2_1) + w2  # projector onto null(J_a^T), entry (q2, q2)
        P_q2_l1 = -w2*w3*(JNinv_q2_0*J_l1_x + JNinv_q2_2*J_l1_a)  # projector onto null(J_a^T), entry (q2, l1)
        P_q2_l2 = -w2*w4*(JNinv_q2_0*J_l2_x + JNinv_q2_2*J_l2_a)  # projector onto null(J_a^T), entry (q2, l2)
        P_q2_l3 = -w2*w5*(JNinv_q2_0*sphi3 + JNinv_q2_1*J_l3_y + JNinv_q2_2*J_l3_a)  # projector onto null(J_a^T), entry (q2, l3)
        P_l1_l1 = -(w3*w3)*(JNinv_l1_0*J_l1_x + JNinv_l1_2*J_l1_a) + w3  # projector onto null(J_a^T), entry (l1, l1)
        P_l1_l2 = -w3*w4*(JNinv_l1_0*J_l2_x + JNinv_l1_2*J_l2_a)  # projector onto null(J_a^T), entry (l1, l2)
        P_l1_l3 = -w3*w5*(JNinv_l1_0*sphi3 + JNinv_l1_1*J_l3_y + JNinv_l1_2*J_l3_a)  # projector onto null(J_a^T), entry (l1, l3)
        P_l2_l2 = -(w4*w4)*(JNinv_l2_0*J_l2_x + JNinv_l2_2*J_l2_a) + w4  # projector onto null(J_a^T), entry (l2, l2)
        P_l2_l3 = -w4*w5*(JNinv_l2_0*sphi3 + JNinv_l2_1*J_l3_y + JNinv_l2_2*J_l3_a)  # projector onto null(J_a^T), entry (l2, l3)
        P_l3_l3 = -(w5*w5)*(JNinv_l3_0*sphi3 + JNinv_l3_1*J_l3_y + JNinv_l3_2*J_l3_a) + w5  # projector onto null(J_a^T), entry (l3, l3)
        # Eq. 49
        t104 = 1.0/t91
        t105 = 1.0/(E0*SA)
        t106 = t104*t105
        b_l1 = -l1*t106*t88  # d d_alpha / d tau_l1 (rad/N)
        b_l2 = -l2*t106*t89  # d d_alpha / d tau_l2 (rad/N)
        b_l3 = -l3*t106*t90  # d d_alpha / d tau_l3 (rad/N)
        # Eq. 45
        u0_1 = t105*(fs_lower1*t62 - fs_upper1*t48)  # axial deformation of strut 1 at tau = 0 (m)
        u0_2 = t105*(fs_lower2*t69 - fs_upper2*t54)  # axial deformation of strut 2 at tau = 0 (m)
        u0_3 = t105*(fs_lower3*t76 - fs_upper3*t60)  # axial deformation of strut 3 at tau = 0 (m)
        # Eq. 49
        a0 = t104*(t88*(u0_1 + uJ1) + t89*(u0_2 + uJ2) + t90*(u0_3 + uJ3))  # angular deformation of the platform at tau = 0 (rad)
        # outputs
        out_cond[0, i] = cond_N
        out_checks[0, i] = q1
        out_checks[1, i] = q2
        out_checks[2, i] = l1
        out_checks[3, i] = l2
        out_checks[4, i] = l3
        out_checks[5, i] = cb1
        out_checks[6, i] = cb2
        # the per-sample program
        v0, v1, v2, v3, v4, da, s, mg = _sample2((tau1, tau2, tau3, tau4, tau5), (P_q1_q1, P_q1_q2, P_q1_l1, P_q1_l2, P_q1_l3, P_q2_q2, P_q2_l1, P_q2_l2, P_q2_l3, P_l1_l1, P_l1_l2, P_l1_l3, P_l2_l2, P_l2_l3, P_l3_l3), a0, b_l1, b_l2, b_l3, inv_lim, wts_t, MIN_DEFORMATION)
        out_tau[0, i] = v0
        out_tau[1, i] = v1
        out_tau[2, i] = v2
        out_tau[3, i] = v3
        out_tau[4, i] = v4
        out_d_alpha[0, i] = da
        out_s[0, i] = s
        out_margin[0, i] = mg


@njit(parallel=True, cache=True, error_model="numpy")
def min_max_force_chain(p, pd, pdd, fext, theta, w, lim, wts, out_tau, out_d_alpha, out_s, out_margin, out_cond, out_checks):
    """Actuator forces tau (N) of the least max_j |tau_j| / lim_j (ties by the least 2-norm), in one pass for five active actuators: the redundancy chain (minimum-norm forces, the projector onto null(J_a^T) and d_alpha = a0 + b . tau) handed per sample to the template's program ``_sample2``; plus d_alpha at those forces, the force ratio s, a margin, the Frobenius condition number of J_a^T J_a and the quantities of the runtime's pose checks.

    Operations per sample of the emitted expressions: 276 additions, 508 multiplications, 16 divisions, 7 square roots, 2 sines and cosines.

    Parameters
    ----------
    p : (3, N) float64, rows (x, y, alpha)
    pd : (3, N) float64, rows (xd, yd, alphad)
    pdd : (3, N) float64, rows (xdd, ydd, alphadd)
    fext : (3, N) float64, rows (Fx, Fy, Mz)
    theta : (38,) float64, parameters in the order of ``PARAMETERS``; for a strut that is absent (not actuated), its m3i, m4i, I3i, I4i set to 0
    w : (5,) float64, actuator activity weights (1 active, 0 inactive), joint order
    lim : (5,) float64, force limits (N), > 0, joint order
    wts : (5,) float64, weights W of weighted (1/N^2), > 0, joint order
    out_tau : (5, N) float64, written: tau1..tau5 (N) of the distribution
    out_d_alpha : (1, N) float64, written: d_alpha = a0 + b . tau at those forces (rad, Eq. 49)
    out_s : (1, N) float64, written: above 1 where no balancing force is within the limits (then s* = min over balancing tau of max_j |tau_j| / lim_j); otherwise s* for min-max-force, the largest ratio of the forces found for min-deformation, 0 for weighted
    out_margin : (1, N) float64, written: <= 0 where the sample is left to the general path of lpsolve
    out_cond : (1, N) float64, written: condF(J_a^T J_a)
    out_checks : (7, N) float64, written: q1, q2, l1, l2, l3 (m), cos(beta_1), cos(beta_2), for the checks
    """
    l0 = theta[0]
    L1 = theta[1]
    L2 = theta[2]
    h = theta[3]
    H = theta[4]
    d = theta[5]
    l11 = theta[6]
    l21 = theta[7]
    l31 = theta[8]
    l12 = theta[9]
    l22 = theta[10]
    l32 = theta[11]
    I21 = theta[12]
    I22 = theta[13]
    I31 = theta[14]
    I32 = theta[15]
    I33 = theta[16]
    I41 = theta[17]
    I42 = theta[18]
    I43 = theta[19]
    IN = theta[20]
    m11 = theta[21]
    m12 = theta[22]
    m21 = theta[23]
    m22 = theta[24]
    m31 = theta[25]
    m32 = theta[26]
    m33 = theta[27]
    m41 = theta[28]
    m42 = theta[29]
    m43 = theta[30]
    mN = theta[31]
    E0 = theta[32]
    SA = theta[33]
    k = theta[34]
    g = theta[35]
    w1 = w[0]
    w2 = w[1]
    w3 = w[2]
    w4 = w[3]
    w5 = w[4]
    inv_lim = (1.0 / lim[0], 1.0 / lim[1], 1.0 / lim[2], 1.0 / lim[3], 1.0 / lim[4])
    wts_t = (wts[0], wts[1], wts[2], wts[3], wts[4])
    for i in prange(p.shape[1]):
        x = p[0, i]
        y = p[1, i]
        alpha = p[2, i]
        xd = pd[0, i]
        yd = pd[1, i]
        alphad = pd[2, i]
        xdd = pdd[0, i]
        ydd = pdd[1, i]
        alphadd = pdd[2, i]
        Fx = fext[0, i]
        Fy = fext[1, i]
        Mz = fext[2, i]
        # Eq. 1
        ca = _cos(alpha)  # cos(alpha)
        sa = _sin(alpha)  # sin(alpha)
        t0 = -x
        t1 = l0*sa
        B_x = -t0 - t1  # position of B (m)
        t2 = ca*l0
        B_y = t2 + y  # position of B (m)
        # Eq. 2
        t3 = 1.0/L1
        t4 = (0.5)*d
        sb1 = t3*(t4 + x)  # sin(beta_1)
        cb1 = math.sqrt(1.0 - (sb1*sb1))  # cos(beta_1) > 0
        # Eq. 4
        t5 = L1*cb1
        q1 = t5 + y  # slider 1 position (m)
        # Eq. 2
        t6 = 1.0/L2
        sb2 = t6*(-t0 - t4)  # sin(beta_2)
        cb2 = math.sqrt(1.0 - (sb2*sb2))  # cos(beta_2) > 0
        # Eq. 5
        t7 = L2*cb2
        q2 = t7 + y  # slider 2 position (m)
        # Eq. 3
        BE1_x = -B_x - t4  # E_1 - B (m)
        t8 = -B_y + h
        BE1_y = q1 + t8  # E_1 - B (m)
        # Eq. 6
        l1 = math.sqrt((BE1_x*BE1_x) + (BE1_y*BE1_y))  # strut 1 length (m)
        # Eq. 3
        t9 = 1.0/l1
        sphi1 = -BE1_x*t9  # sin(phi_1)
        cphi1 = BE1_y*t9  # cos(phi_1)
        BE2_x = -B_x + t4  # E_2 - B (m)
        BE2_y = q2 + t8  # E_2 - B (m)
        # Eq. 7
        l2 = math.sqrt((BE2_x*BE2_x) + (BE2_y*BE2_y))  # strut 2 length (m)
        # Eq. 3
        t10 = 1.0/l2
        sphi2 = -BE2_x*t10  # sin(phi_2)
        cphi2 = BE2_y*t10  # cos(phi_2)
        BE3_x = -B_x  # E_3 - B (m)
        BE3_y = -B_y + H  # E_3 - B (m)
        # Eq. 8
        l3 = math.sqrt((BE3_x*BE3_x) + (BE3_y*BE3_y))  # strut 3 length (m)
        # Eq. 3
        t11 = 1.0/l3
        sphi3 = -BE3_x*t11  # sin(phi_3)
        cphi3 = BE3_y*t11  # cos(phi_3)
        # Eq. 9
        vB_x = -alphad*t2 + xd  # velocity of B (m/s)
        vB_y = -alphad*t1 + yd  # velocity of B (m/s)
        # Eq. 10
        t12 = 1.0/cb1
        t13 = sb1*xd
        t14 = cb1*yd - t13
        qd1 = t12*t14  # slider 1 rate (m/s)
        # Eq. 11
        t15 = t12*t3
        bd1 = t15*xd  # d beta_1/dt (rad/s)
        # Eq. 10
        t16 = 1.0/cb2
        t17 = sb2*xd
        t18 = cb2*yd - t17
        qd2 = t16*t18  # slider 2 rate (m/s)
        # Eq. 11
        t19 = t16*t6
        bd2 = t19*xd  # d beta_2/dt (rad/s)
        # Eq. 12
        t20 = sphi1*vB_x
        ld1 = cphi1*qd1 - cphi1*vB_y + t20  # strut 1 stretch rate (m/s)
        # Eq. 13
        t21 = cphi1*vB_x - qd1*sphi1 + sphi1*vB_y
        phid1 = t21*t9  # d phi_1/dt (rad/s)
        # Eq. 12
        t22 = sphi2*vB_x
        ld2 = cphi2*qd2 - cphi2*vB_y + t22  # strut 2 stretch rate (m/s)
        # Eq. 13
        t23 = cphi2*vB_x - qd2*sphi2 + sphi2*vB_y
        phid2 = t10*t23  # d phi_2/dt (rad/s)
        # Eq. 12
        t24 = cphi3*vB_y
        ld3 = sphi3*vB_x - t24  # strut 3 stretch rate (m/s)
        # Eq. 13
        t25 = cphi3*vB_x + sphi3*vB_y
        phid3 = t11*t25  # d phi_3/dt (rad/s)
        # Eq. 15
        t26 = sb1*t12
        J_q1_x = -t26  # dq1/dx (m/m)
        t27 = sb2*t16
        J_q2_x = -t27  # dq2/dx (m/m)
        J_l1_x = -cphi1*t26 + sphi1  # dl1/dx (m/m)
        J_l1_a = l0*(-ca*sphi1 + cphi1*sa)  # dl1/dalpha (m/rad)
        J_l2_x = -cphi2*t27 + sphi2  # dl2/dx (m/m)
        J_l2_a = l0*(-ca*sphi2 + cphi2*sa)  # dl2/dalpha (m/rad)
        J_l3_y = -cphi3  # dl3/dy (m/m)
        J_l3_a = l0*(-ca*sphi3 + cphi3*sa)  # dl3/dalpha (m/rad)
        # Eq. 26
        t28 = (alphad*alphad)
        t29 = t1*t28
        t30 = alphadd*t2
        aB_x = t29 - t30 + xdd  # acceleration of B (m/s^2)
        t31 = -ydd
        t32 = alphadd*t1
        t33 = t2*t28
        aB_y = -t31 - t32 - t33  # acceleration of B (m/s^2)
        # Eq. 29
        t34 = 1.0/(cb1*cb1)
        bdd1 = bd1*t13*t3*t34 + t15*xdd  # d2 beta_1/dt2 (rad/s^2)
        # Eq. 27
        qdd1 = -bd1*sb1*(t12*yd - t14*t34) - bd1*xd - t26*xdd - t31  # slider 1 acceleration (m/s^2)
        # Eq. 29
        t35 = 1.0/(cb2*cb2)
        bdd2 = bd2*t17*t35*t6 + t19*xdd  # d2 beta_2/dt2 (rad/s^2)
        # Eq. 27
        qdd2 = -bd2*sb2*(t16*yd - t18*t35) - bd2*xd - t27*xdd - t31  # slider 2 acceleration (m/s^2)
        # Eq. 30
        t36 = cphi1*t9
        t37 = sphi1*t9
        t38 = -vB_y
        phidd1 = aB_x*t36 + aB_y*t37 - phid1*t20*t9 + phid1*t36*(-qd1 - t38) - qdd1*t37 - ld1*t21/(l1*l1)  # d2 phi_1/dt2 (rad/s^2)
        t39 = cphi2*t10
        t40 = sphi2*t10
        phidd2 = aB_x*t39 + aB_y*t40 - phid2*t10*t22 + phid2*t39*(-qd2 - t38) - qdd2*t40 - ld2*t23/(l2*l2)  # d2 phi_2/dt2 (rad/s^2)
        t41 = cphi3*t11
        t42 = sphi3*t11
        t43 = phid3*t11
        phidd3 = aB_x*t41 + aB_y*t42 - sphi3*t43*vB_x + t24*t43 - ld3*t25/(l3*l3)  # d2 phi_3/dt2 (rad/s^2)
        # Eqs. 32-33
        t44 = g + qdd1
        F_slider1_y = -m11*t44  # inertial force on slider1 (N)
        t45 = g + qdd2
        F_slider2_y = -m12*t45  # inertial force on slider2 (N)
        # Eqs. 34-35
        t46 = (0.5)*L1*sb1
        F_link1_y = -m21*((0.5)*(bd1*bd1)*t5 + bdd1*t46 + t44)  # inertial force on link1 (N)
        M_link1 = -I21*bdd1 - m21*t44*t46  # inertial moment on link1 about its pivot (N m)
        t47 = (0.5)*L2*sb2
        F_link2_y = -m22*((0.5)*(bd2*bd2)*t7 + bdd2*t47 + t45)  # inertial force on link2 (N)
        M_link2 = -I22*bdd2 - m22*t45*t47  # inertial moment on link2 about its pivot (N m)
        # Eqs. 36-37
        t48 = (0.5)*l11
        t49 = (phid1*phid1)
        t50 = cphi1*t49
        t51 = phidd1*sphi1
        t52 = t48*t50 + t48*t51
        F_upper1_y = -m31*(t44 + t52)  # inertial force on upper1 (N)
        t53 = sphi1*t48
        M_upper1 = -I31*phidd1 - m31*t44*t53  # inertial moment on upper1 about its pivot (N m)
        t54 = (0.5)*l21
        t55 = (phid2*phid2)
        t56 = cphi2*t55
        t57 = phidd2*sphi2
        t58 = t54*t56 + t54*t57
        F_upper2_y = -m32*(t45 + t58)  # inertial force on upper2 (N)
        t59 = sphi2*t54
        M_upper2 = -I32*phidd2 - m32*t45*t59  # inertial moment on upper2 about its pivot (N m)
        t60 = (0.5)*l31
        t61 = sphi3*t60
        M_upper3 = -I33*phidd3 - g*m33*t61  # inertial moment on upper3 about its pivot (N m)
        # Eqs. 38-39
        t62 = (0.5)*l12
        t63 = sphi1*t62
        t64 = cphi1*t62
        t65 = aB_x - phidd1*t64 + t49*t63
        F_lower1_x = -m41*t65  # inertial force on lower1 (N)
        t66 = t50*t62
        t67 = t51*t62
        t68 = aB_y + g
        F_lower1_y = -m41*(-t66 - t67 + t68)  # inertial force on lower1 (N)
        M_lower1 = -I41*phidd1 - m41*(-aB_x*t64 - t63*t68)  # inertial moment on lower1 about its pivot (N m)
        t69 = (0.5)*l22
        t70 = sphi2*t69
        t71 = cphi2*t69
        t72 = aB_x - phidd2*t71 + t55*t70
        F_lower2_x = -m42*t72  # inertial force on lower2 (N)
        t73 = t56*t69
        t74 = t57*t69
        F_lower2_y = -m42*(t68 - t73 - t74)  # inertial force on lower2 (N)
        M_lower2 = -I42*phidd2 - m42*(-aB_x*t71 - t68*t70)  # inertial moment on lower2 about its pivot (N m)
        t75 = (phid3*phid3)
        t76 = (0.5)*l32
        t77 = t75*t76
        t78 = phidd3*t76
        t79 = aB_x - cphi3*t78 + sphi3*t77
        F_lower3_x = -m43*t79  # inertial force on lower3 (N)
        t80 = cphi3*t77
        t81 = sphi3*t78
        F_lower3_y = -m43*(t68 - t80 - t81)  # inertial force on lower3 (N)
        M_lower3 = -I43*phidd3 - m43*(-aB_x*cphi3*t76 - sphi3*t68*t76)  # inertial moment on lower3 about its pivot (N m)
        # Eqs. 40-41
        F_platform_x = -mN*((0.5)*t29 - 0.5*t30 + xdd)  # inertial force on platform (N)
        F_platform_y = -mN*(g - t31 - 0.5*t32 - 0.5*t33)  # inertial force on platform (N)
        M_platform = -IN*alphadd - mN*(-0.5*t1*(g + ydd) - 0.5*t2*xdd)  # inertial moment on platform about its pivot (N m)
        # Eq. 43
        t82 = t9*(cphi1 + sphi1*t26)
        t83 = t10*(cphi2 + sphi2*t27)
        Q_x = F_link1_y*sb1*t12 + F_link2_y*sb2*t16 - F_lower1_x - F_lower2_x - F_lower3_x - F_platform_x + F_slider1_y*sb1*t12 + F_slider2_y*sb2*t16 + F_upper1_y*sb1*t12 + F_upper2_y*sb2*t16 - M_link1*t15 - M_link2*t19 - M_lower1*t82 - M_lower2*t83 - M_lower3*t41 - M_upper1*t82 - M_upper2*t83 - M_upper3*t41  # generalized force on x (N)
        Q_y = -F_link1_y - F_link2_y - F_lower1_y - F_lower2_y - F_lower3_y - F_platform_y - F_slider1_y - F_slider2_y - F_upper1_y - F_upper2_y - M_lower3*t42 - M_upper3*t42  # generalized force on y (N)
        t84 = l0*t9*(ca*cphi1 + sa*sphi1)
        t85 = l0*t10*(ca*cphi2 + sa*sphi2)
        t86 = l0*t11*(ca*cphi3 + sa*sphi3)
        Q_alpha = F_lower1_x*t2 + F_lower1_y*t1 + F_lower2_x*t2 + F_lower2_y*t1 + F_lower3_x*t2 + F_lower3_y*t1 + M_lower1*t84 + M_lower2*t85 + M_lower3*t86 - M_platform + M_upper1*t84 + M_upper2*t85 + M_upper3*t86  # generalized force on alpha (N m)
        # min-norm
        N00 = (J_l1_x*J_l1_x)*w3 + (J_l2_x*J_l2_x)*w4 + (J_q1_x*J_q1_x)*w1 + (J_q2_x*J_q2_x)*w2 + (sphi3*sphi3)*w5  # J_a^T J_a, entry (0, 0)
        t87 = sphi3*w5
        N01 = J_l3_y*t87 + J_q1_x*w1 + J_q2_x*w2  # J_a^T J_a, entry (0, 1)
        t88 = J_l1_a*w3
        t89 = J_l2_a*w4
        N02 = J_l1_x*t88 + J_l2_x*t89 + J_l3_a*t87  # J_a^T J_a, entry (0, 2)
        N11 = (J_l3_y*J_l3_y)*w5 + w1 + w2  # J_a^T J_a, entry (1, 1)
        t90 = J_l3_a*w5
        N12 = J_l3_y*t90  # J_a^T J_a, entry (1, 2)
        t91 = (J_l1_a*J_l1_a)*w3 + (J_l2_a*J_l2_a)*w4 + (J_l3_a*J_l3_a)*w5
        N22 = t91  # J_a^T J_a, entry (2, 2)
        t92 = (N12*N12)
        t93 = N11*N22 - t92
        t94 = -N01*N22 + N02*N12
        t95 = N01*N12 - N02*N11
        detN = N00*t93 + N01*t94 + N02*t95  # det(J_a^T J_a)
        inv_detN = 1.0/detN  # 1 / det(J_a^T J_a)
        Ninv00 = inv_detN*t93  # (J_a^T J_a)^-1, entry (0, 0)
        Ninv01 = inv_detN*t94  # (J_a^T J_a)^-1, entry (0, 1)
        Ninv02 = inv_detN*t95  # (J_a^T J_a)^-1, entry (0, 2)
        t96 = (N02*N02)
        Ninv11 = inv_detN*(N00*N22 - t96)  # (J_a^T J_a)^-1, entry (1, 1)
        Ninv12 = inv_detN*(-N00*N12 + N01*N02)  # (J_a^T J_a)^-1, entry (1, 2)
        t97 = (N01*N01)
        Ninv22 = inv_detN*(N00*N11 - t97)  # (J_a^T J_a)^-1, entry (2, 2)
        t98 = -Fx + Q_x
        t99 = -Fy + Q_y
        t100 = -Mz + Q_alpha
        lam0 = Ninv00*t98 + Ninv01*t99 + Ninv02*t100  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam1 = Ninv01*t98 + Ninv11*t99 + Ninv12*t100  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        lam2 = Ninv02*t98 + Ninv12*t99 + Ninv22*t100  # lambda = (J_a^T J_a)^-1 (Q - Q_ext)
        tau1 = w1*(J_q1_x*lam0 + lam1)  # force of actuator q1 (N)
        tau2 = w2*(J_q2_x*lam0 + lam1)  # force of actuator q2 (N)
        tau3 = w3*(J_l1_a*lam2 + J_l1_x*lam0)  # force of actuator l1 (N)
        tau4 = w4*(J_l2_a*lam2 + J_l2_x*lam0)  # force of actuator l2 (N)
        tau5 = w5*(J_l3_a*lam2 + J_l3_y*lam1 + lam0*sphi3)  # force of actuator l3 (N)
        cond_N = math.sqrt((N00*N00) + (N11*N11) + (N22*N22) + 2.0*t92 + 2.0*t96 + 2.0*t97)*math.sqrt((Ninv00*Ninv00) + 2.0*(Ninv01*Ninv01) + 2.0*(Ninv02*Ninv02) + (Ninv11*Ninv11) + 2.0*(Ninv12*Ninv12) + (Ninv22*Ninv22))  # condF(J_a^T J_a) = |N|_F |N^-1|_F >= cond2(J_a)^2
        # Eq. 46
        a_upper1_x = cphi1*phidd1*t48 - t49*t53  # acceleration of the centre of upper part 1 (m/s^2)
        a_upper1_y = qdd1 + t52  # acceleration of the centre of upper part 1 (m/s^2)
        # Eq. 47
        a_lower1_x = t65  # acceleration of the centre of lower part 1 (m/s^2)
        t101 = -aB_y
        a_lower1_y = -t101 - t66 - t67  # acceleration of the centre of lower part 1 (m/s^2)
        # Eq. 45
        fs_upper1 = m31*(a_upper1_x*sphi1 + cphi1*(-a_upper1_y - g))  # m31 s_1.(g - a_u) (N)
        fs_lower1 = m41*(a_lower1_x*sphi1 + cphi1*(-a_lower1_y - g))  # m41 s_1.(g - a_l) (N)
        # Eq. 48
        t102 = 1.0/k
        uJ1 = t102*(-fs_lower1 - fs_upper1)  # deformation of joint 1 (m)
        # Eq. 46
        a_upper2_x = cphi2*phidd2*t54 - t55*t59  # acceleration of the centre of upper part 2 (m/s^2)
        a_upper2_y = qdd2 + t58  # acceleration of the centre of upper part 2 (m/s^2)
        # Eq. 47
        a_lower2_x = t72  # acceleration of the centre of lower part 2 (m/s^2)
        a_lower2_y = -t101 - t73 - t74  # acceleration of the centre of lower part 2 (m/s^2)
        # Eq. 45
        fs_upper2 = m32*(a_upper2_x*sphi2 + cphi2*(-a_upper2_y - g))  # m32 s_2.(g - a_u) (N)
        fs_lower2 = m42*(a_lower2_x*sphi2 + cphi2*(-a_lower2_y - g))  # m42 s_2.(g - a_l) (N)
        # Eq. 48
        uJ2 = t102*(-fs_lower2 - fs_upper2)  # deformation of joint 2 (m)
        # Eq. 46
        t103 = cphi3*t60
        a_upper3_x = phidd3*t103 - t61*t75  # acceleration of the centre of upper part 3 (m/s^2)
        a_upper3_y = phidd3*t61 + t103*t75  # acceleration of the centre of upper part 3 (m/s^2)
        # Eq. 47
        a_lower3_x = t79  # acceleration of the centre of lower part 3 (m/s^2)
        a_lower3_y = -t101 - t80 - t81  # acceleration of the centre of lower part 3 (m/s^2)
        # Eq. 45
        fs_upper3 = m33*(a_upper3_x*sphi3 + cphi3*(-a_upper3_y - g))  # m33 s_3.(g - a_u) (N)
        fs_lower3 = m43*(a_lower3_x*sphi3 + cphi3*(-a_lower3_y - g))  # m43 s_3.(g - a_l) (N)
        # Eq. 48
        uJ3 = t102*(-fs_lower3 - fs_upper3)  # deformation of joint 3 (m)
        # null space
        JNinv_q1_0 = J_q1_x*Ninv00 + Ninv01  # (J N^-1)[q1, 0]
        JNinv_q1_1 = J_q1_x*Ninv01 + Ninv11  # (J N^-1)[q1, 1]
        JNinv_q1_2 = J_q1_x*Ninv02 + Ninv12  # (J N^-1)[q1, 2]
        JNinv_q2_0 = J_q2_x*Ninv00 + Ninv01  # (J N^-1)[q2, 0]
        JNinv_q2_1 = J_q2_x*Ninv01 + Ninv11  # (J N^-1)[q2, 1]
        JNinv_q2_2 = J_q2_x*Ninv02 + Ninv12  # (J N^-1)[q2, 2]
        JNinv_l1_0 = J_l1_a*Ninv02 + J_l1_x*Ninv00  # (J N^-1)[l1, 0]
        JNinv_l1_1 = J_l1_a*Ninv12 + J_l1_x*Ninv01  # (J N^-1)[l1, 1]
        JNinv_l1_2 = J_l1_a*Ninv22 + J_l1_x*Ninv02  # (J N^-1)[l1, 2]
        JNinv_l2_0 = J_l2_a*Ninv02 + J_l2_x*Ninv00  # (J N^-1)[l2, 0]
        JNinv_l2_1 = J_l2_a*Ninv12 + J_l2_x*Ninv01  # (J N^-1)[l2, 1]
        JNinv_l2_2 = J_l2_a*Ninv22 + J_l2_x*Ninv02  # (J N^-1)[l2, 2]
        JNinv_l3_0 = J_l3_a*Ninv02 + J_l3_y*Ninv01 + Ninv00*sphi3  # (J N^-1)[l3, 0]
        JNinv_l3_1 = J_l3_a*Ninv12 + J_l3_y*Ninv11 + Ninv01*sphi3  # (J N^-1)[l3, 1]
        JNinv_l3_2 = J_l3_a*Ninv22 + J_l3_y*Ninv12 + Ninv02*sphi3  # (J N^-1)[l3, 2]
        P_q1_q1 = -(w1*w1)*(JNinv_q1_0*J_q1_x + JNinv_q1_1) + w1  # projector onto null(J_a^T), entry (q1, q1)
        P_q1_q2 = -w1*w2*(JNinv_q1_0*J_q2_x + JNinv_q1_1)  # projector onto null(J_a^T), entry (q1, q2)
        P_q1_l1 = -w1*w3*(JNinv_q1_0*J_l1_x + JNinv_q1_2*J_l1_a)  # projector onto null(J_a^T), entry (q1, l1)
        P_q1_l2 = -w1*w4*(JNinv_q1_0*J_l2_x + JNinv_q1_2*J_l2_a)  # projector onto null(J_a^T), entry (q1, l2)
        P_q1_l3 = -w1*w5*(JNinv_q1_0*sphi3 + JNinv_q1_1*J_l3_y + JNinv_q1_2*J_l3_a)  # projector onto null(J_a^T), entry (q1, l3)
        P_q2_q2 = -(w2*w2)*(JNinv_q2_0*J_q2_x + JNinv_q2_1) + w2  # projector onto null(J_a^T), entry (q2, q2)
        P_q2_l1 = -w2*w3*(JNinv_q2_0*J_l1_x + JNinv_q2_2*J_l1_a)  # projector onto null(J_a^T), entry (q2, l1)
        P_q2_l2 = -w2*w4*(JNinv_q2_0*J_l2_x + JNinv_q2_2*J_l2_a)  # projector onto null(J_a^T), entry (q2, l2)
        P_q2_l3 = -w2*w5*(JNinv_q2_0*sphi3 + JNinv_q2_1*J_l3_y + JNinv_q2_2*J_l3_a)  # projector onto null(J_a^T), entry (q2, l3)
        P_l1_l1 = -(w3*w3)*(JNinv_l1_0*J_l1_x + JNinv_l1_2*J_l1_a) + w3  # projector onto null(J_a^T), entry (l1, l1)
        P_l1_l2 = -w3*w4*(JNinv_l1_0*J_l2_x + JNinv_l1_2*J_l2_a)  # projector onto null(J_a^T), entry (l1, l2)
        P_l1_l3 = -w3*w5*(JNinv_l1_0*sphi3 + JNinv_l1_1*J_l3_y + JNinv_l1_2*J_l3_a)  # projector onto null(J_a^T), entry (l1, l3)
        P_l2_l2 = -(w4*w4)*(JNinv_l2_0*J_l2_x + JNinv_l2_2*J_l2_a) + w4  # projector onto null(J_a^T), entry (l2, l2)
        P_l2_l3 = -w4*w5*(JNinv_l2_0*sphi3 + JNinv_l2_1*J_l3_y + JNinv_l2_2*J_l3_a)  # projector onto null(J_a^T), entry (l2, l3)
        P_l3_l3 = -(w5*w5)*(JNinv_l3_0*sphi3 + JNinv_l3_1*J_l3_y + JNinv_l3_2*J_l3_a) + w5  # projector onto null(J_a^T), entry (l3, l3)
        # Eq. 49
        t104 = 1.0/t91
        t105 = 1.0/(E0*SA)
        t106 = t104*t105
        b_l1 = -l1*t106*t88  # d d_alpha / d tau_l1 (rad/N)
        b_l2 = -l2*t106*t89  # d d_alpha / d tau_l2 (rad/N)
        b_l3 = -l3*t106*t90  # d d_alpha / d tau_l3 (rad/N)
        # Eq. 45
        u0_1 = t105*(fs_lower1*t62 - fs_upper1*t48)  # axial deformation of strut 1 at tau = 0 (m)
        u0_2 = t105*(fs_lower2*t69 - fs_upper2*t54)  # axial deformation of strut 2 at tau = 0 (m)
        u0_3 = t105*(fs_lower3*t76 - fs_upper3*t60)  # axial deformation of strut 3 at tau = 0 (m)
        # Eq. 49
        a0 = t104*(t88*(u0_1 + uJ1) + t89*(u0_2 + uJ2) + t90*(u0_3 + uJ3))  # angular deformation of the platform at tau = 0 (rad)
        # outputs
        out_cond[0, i] = cond_N
        out_checks[0, i] = q1
        out_checks[1, i] = q2
        out_checks[2, i] = l1
        out_checks[3, i] = l2
        out_checks[4, i] = l3
        out_checks[5, i] = cb1
        out_checks[6, i] = cb2
        # the per-sample program
        v0, v1, v2, v3, v4, da, s, mg = _sample2((tau1, tau2, tau3, tau4, tau5), (P_q1_q1, P_q1_q2, P_q1_l1, P_q1_l2, P_q1_l3, P_q2_q2, P_q2_l1, P_q2_l2, P_q2_l3, P_l1_l1, P_l1_l2, P_l1_l3, P_l2_l2, P_l2_l3, P_l3_l3), a0, b_l1, b_l2, b_l3, inv_lim, wts_t, MIN_MAX_FORCE)
        out_tau[0, i] = v0
        out_tau[1, i] = v1
        out_tau[2, i] = v2
        out_tau[3, i] = v3
        out_tau[4, i] = v4
        out_d_alpha[0, i] = da
        out_s[0, i] = s
        out_margin[0, i] = mg
