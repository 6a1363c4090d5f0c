"""The compiled per-sample programs of :mod:`pkmflex.forces.general`: the linear programs on
their duals (a dense simplex, the basis re-inverted from the data at every pivot, Bland's rule
after a run of degenerate pivots), their certificates, and the least norm over the optimal face
(a primal active-set method started at the program's vertex).

Every compiled function here calls only functions of this file (Numba's cache, ``cache=True``,
is keyed by the file alone); the rows of the programs and the public functions are in
:mod:`pkmflex.forces.general`, which describes the method.
"""

import math

import numpy as np
from numba import njit

#: Status codes, per sample.
OK, INFEASIBLE, FAILED = 0, 1, 2
#: A row of the orthonormal basis this small (absolute) is zero: the actuator's force is fixed
#: by the balance. Also the relative size under which N^T b and the slopes in Fx are zero.
BASIS_NOISE = 1e-13
#: Largest number of active actuators (and so r <= MAX_ACTUATORS - 3).
MAX_ACTUATORS = 8
#: Tolerance of the orthonormality of N checked by the wrappers (max |N^T N - I|).
ORTHONORMAL_TOL = 1e-8

_PIV = 1e-10  # smallest pivot of the simplex, relative to the entering column's largest entry
_RC = 1e-11  # negative reduced cost that enters, relative to |cost| + |dual|
_CHECK = 1e-9  # primal and dual feasibility of the final basis (unit rows)
_PHASE1 = 1e-9  # sum of the artificials above which the dual has no feasible point
_ZERO_ROW = 1e-14  # a unit row whose lam part is this small is constant on the face
YPOS = 1e-12  # a dual weight above this fraction of their sum holds its row as an equality
_MAXIT = 500
FEASIBLE = 1e-12  # a least ratio up to 1 + this is within the limits (rounding)

# LP results
LP_OK, LP_INFEASIBLE, LP_FAILED, LP_UNBOUNDED = 0, 1, 2, 3
FACE_FAILED = 4


# -- the linear program ------------------------------------------------------------------------
@njit(cache=True, error_model="numpy")
def _invert(Mf, basis, p, Bm, Bi):
    """Bi = B^-1 for the basis B = Mf[:, basis] (p x p), by Gauss-Jordan elimination with
    partial pivoting (Bm: scratch); False if B is singular."""
    for k in range(p):
        for i in range(p):
            Bm[i, k] = Mf[i, basis[k]]
            Bi[i, k] = 1.0 if i == k else 0.0
    for k in range(p):
        piv = k
        big = abs(Bm[k, k])
        for i in range(k + 1, p):
            if abs(Bm[i, k]) > big:
                big = abs(Bm[i, k])
                piv = i
        if not big > 0.0:
            return False
        if piv != k:
            for j in range(p):
                Bm[k, j], Bm[piv, j] = Bm[piv, j], Bm[k, j]
                Bi[k, j], Bi[piv, j] = Bi[piv, j], Bi[k, j]
        d = Bm[k, k]
        for j in range(p):
            Bm[k, j] /= d
            Bi[k, j] /= d
        for i in range(p):
            f = Bm[i, k]
            if i != k and f != 0.0:
                for j in range(p):
                    Bm[i, j] -= f * Bm[k, j]
                    Bi[i, j] -= f * Bi[k, j]
    return True


@njit(cache=True, error_model="numpy")
def _simplex(Mf, q, cost, basis, p, nent, Bm, Bi, vec):
    """Revised simplex: min cost . v over Mf v = q, v >= 0, from the feasible basis ``basis``
    (p columns), entering among the columns < nent. Every iteration inverts its basis anew
    from the data (p <= 6, :func:`_invert`), so rounding does not build up along the pivots.
    The most negative reduced cost enters; Bland's rule after p degenerate pivots in a row,
    until the next nondegenerate one: a run of degenerate pivots ends (Bland's rule cannot
    cycle) and every other pivot lowers the objective, so no basis comes back and the method
    ends.

    Returns 0 optimal, 1 unbounded, 2 failed; Bm, Bi (p, p), vec (3, p): scratch, at the
    optimum Bi = B^-1, vec[0] the basic values B^-1 q and vec[1] the simplex multipliers
    B^-T cost_B.
    """
    xB, pi, w = vec[0], vec[1], vec[2]
    degenerate = 0
    for _ in range(_MAXIT):
        bland = degenerate >= p
        if not _invert(Mf, basis, p, Bm, Bi):
            return 2
        pin = 0.0
        for i in range(p):
            s = 0.0
            t = 0.0
            for k in range(p):
                s += Bi[i, k] * q[k]
                t += Bi[k, i] * cost[basis[k]]
            xB[i] = s
            pi[i] = t
            pin += t * t
        pin = math.sqrt(pin)
        e = np.int64(-1)
        best = 0.0
        for j in range(nent):
            isb = False
            for k in range(p):
                if basis[k] == j:
                    isb = True
            if isb:
                continue
            d = cost[j]
            for k in range(p):
                d -= pi[k] * Mf[k, j]
            if d < -_RC * (abs(cost[j]) + pin):
                if bland:
                    e = j
                    break
                if d < best:
                    best = d
                    e = j
        if e < 0:
            return 0
        wmax = 0.0
        for i in range(p):
            s = 0.0
            for k in range(p):
                s += Bi[i, k] * Mf[k, e]
            w[i] = s
            wmax = max(wmax, abs(s))
        l = np.int64(-1)
        ratio = np.inf
        for k in range(p):
            if w[k] > _PIV * wmax:
                t = max(xB[k], 0.0) / w[k]
                if t < ratio or (t == ratio and basis[k] < basis[l]):
                    ratio = t
                    l = k
        if l < 0:
            return 1
        degenerate = degenerate + 1 if ratio == 0.0 else 0
        basis[l] = e
    return 2


@njit(cache=True, error_model="numpy")
def _crash(A, m, p, pair, basis, Q, v):
    """A basis of the dual from the rows ``pair`` and ``pair + 1`` (the two sides of a bound
    t, whose equal weights alone solve A^T y = -c = (0, ..., 0, -1)) and rows completing them to a
    basis of R^p, the first ones with a residual of at least 0.3 after Gram-Schmidt (then
    1e-6). Q (p, p), v (p,): scratch. Returns False if the rows do not span R^p."""
    k = 0
    for thr in (0.3, 1e-6):
        for jj in range(m + 2):
            j = pair + jj if jj < 2 else jj - 2
            if k == p:
                return True
            taken = False
            for l in range(k):
                if basis[l] == j:
                    taken = True
            if taken:
                continue
            for i in range(p):
                v[i] = A[j, i]
            for _ in range(2):
                for l in range(k):
                    d = 0.0
                    for i in range(p):
                        d += Q[l, i] * v[i]
                    for i in range(p):
                        v[i] -= d * Q[l, i]
            nv = 0.0
            for i in range(p):
                nv += v[i] * v[i]
            nv = math.sqrt(nv)
            if nv >= thr:
                for i in range(p):
                    Q[k, i] = v[i] / nv
                basis[k] = j
                k += 1
    return k == p


@njit(cache=True, error_model="numpy")
def _lp(A, h, c, m, p, pair, Mf, cost, basis, Bi, Bm, vec, x, y, q):
    """min c . x over A x <= h (m unit rows, x in R^p free), by the simplex on the dual.

    The dual in standard form: min h . y over A^T y = -c, y >= 0. With ``pair`` >= 0 (the
    program is min t and rows pair, pair + 1 are the two sides of a bound t) the dual starts
    from the feasible basis of :func:`_crash`; otherwise (or if it fails) from phase 1, with
    one artificial per equation. Returns LP_OK (x (p,), the dual weights y (m,) >= 0 and the
    basis (p rows) written), LP_INFEASIBLE, LP_UNBOUNDED (the dual has no feasible point)
    or LP_FAILED.
    Mf (p, m + p), cost (m + p,), q (p,), Bm, Bi (p, p), vec (3, p): scratch.
    """
    n = m + p
    for k in range(p):
        sg = 1.0 if c[k] <= 0.0 else -1.0
        for j in range(m):
            Mf[k, j] = sg * A[j, k]
        for j in range(m, n):
            Mf[k, j] = 0.0
        Mf[k, m + k] = 1.0
        q[k] = -sg * c[k]
        basis[k] = m + k
    crashed = False
    if pair >= 0 and _crash(A, m, p, pair, basis, Bm, vec[2]):
        if _invert(Mf, basis, p, Bm, Bi):
            crashed = True
            for i in range(p):
                s = 0.0
                for k in range(p):
                    s += Bi[i, k] * q[k]
                crashed = crashed and s >= -1e-12
    if not crashed:
        for k in range(p):
            basis[k] = m + k
        for j in range(n):
            cost[j] = 0.0 if j < m else 1.0
        if _simplex(Mf, q, cost, basis, p, m, Bm, Bi, vec) != 0:
            return LP_FAILED
        s = 0.0
        for k in range(p):
            s += cost[basis[k]] * vec[0][k]
        if s > _PHASE1:
            return LP_UNBOUNDED
    # the artificials left in the basis (at zero) out of it
    for k in range(p):
        if basis[k] >= m:
            # row k of B^-1 times a column: its entry in the basic solution's row k
            if not _invert(Mf, basis, p, Bm, Bi):
                return LP_FAILED
            big = 0.0
            e = np.int64(-1)
            for j in range(m):
                isb = False
                for l in range(p):
                    if basis[l] == j:
                        isb = True
                if isb:
                    continue
                v = 0.0
                for i in range(p):
                    v += Bi[k, i] * Mf[i, j]
                if abs(v) > big:
                    big = abs(v)
                    e = j
            if not big > _PIV:
                return LP_FAILED  # the rows of A do not span R^p
            basis[k] = e
    # phase 2: costs h / sig (the program is homogeneous in (h, x): tolerances relative)
    sig = 0.0
    for j in range(m):
        sig = max(sig, abs(h[j]))
    if not sig > 0.0:
        sig = 1.0
    for j in range(n):
        cost[j] = h[j] / sig if j < m else 0.0
    st = _simplex(Mf, q, cost, basis, p, m, Bm, Bi, vec)
    if st == 1:
        return LP_INFEASIBLE
    if st != 0:
        return LP_FAILED
    # the certificate, from the final basis factored afresh: y_B = B^-1 q (the dual weights)
    # and x = diag(sg) B^-T h_B (the basis rows as equalities, A_B x = h_B)
    for j in range(m):
        y[j] = 0.0
    for k in range(p):
        if vec[0][k] < -_CHECK:
            return LP_FAILED
        y[basis[k]] = max(vec[0][k], 0.0)
        x[k] = (1.0 if c[k] <= 0.0 else -1.0) * vec[1][k]
    scale = 1.0
    for l in range(p):
        scale = max(scale, abs(x[l]))
    for i in range(m):
        s = -h[i] / sig
        for l in range(p):
            s += A[i, l] * x[l]
        if s > _CHECK * scale:
            return LP_FAILED
    for l in range(p):
        x[l] *= sig
    return LP_OK


# -- the least norm over the optimal face ------------------------------------------------------
@njit(cache=True, error_model="numpy")
def _face(A, h, x, y, m, r, Aq, hq, Q, R, pv, mu, W, kind, ind, v, ys):
    """Least |x[:r]| over the LP's optimal face, from its vertex x[:r] (x[r] = t* fixed).

    Rows of positive dual weight y are equalities, the others inequalities. Returns OK (x[:r]
    overwritten) or FAILED (iteration cap; x[:r] a point of the face, the vertex or better).
    Aq (m, r), hq (m,), Q, R (r, r), pv, mu, v, ys (r,), W, kind (m,), ind (r,): scratch.
    """
    if r == 0:
        return OK
    t = x[r]
    ysum = 0.0
    for i in range(m):
        ysum += y[i]
    nW = 0
    for i in range(m):
        nrm = 0.0
        for q in range(r):
            nrm += A[i, q] * A[i, q]
        nrm = math.sqrt(nrm)
        if nrm <= _ZERO_ROW:
            kind[i] = 0
            continue
        for q in range(r):
            Aq[i, q] = A[i, q] / nrm
        hq[i] = (h[i] - A[i, r] * t) / nrm
        kind[i] = 1
        if y[i] > YPOS * ysum:
            kind[i] = 2
            W[nW] = i
            nW += 1
    for _ in range(_MAXIT):
        # orthonormal rows Q (k x r) spanning the working set's rows, R (k x k) upper
        # triangular with row W[ind[q]] = sum_l R[l, q] Q[l]; Gram-Schmidt twice (orthogonal
        # to rounding), a row dependent on the others skipped (the certificate's r + 1 rows)
        k = 0
        for w in range(nW):
            if k == r:
                break
            i = W[w]
            for l in range(k + 1):
                R[l, k] = 0.0
            for q in range(r):
                v[q] = Aq[i, q]
            for _ in range(2):
                for l in range(k):
                    d = 0.0
                    for q in range(r):
                        d += Q[l, q] * v[q]
                    R[l, k] += d
                    for q in range(r):
                        v[q] -= d * Q[l, q]
            nv = 0.0
            for q in range(r):
                nv += v[q] * v[q]
            nv = math.sqrt(nv)
            if nv > 1e-10:
                for q in range(r):
                    Q[k, q] = v[q] / nv
                R[k, k] = nv
                ind[k] = w
                k += 1
        # the least-norm point of the working set's affine set, from its right-hand sides (not
        # from x, which may be far larger): ys = sum_l z_l Q_l with R^T z = hq_W
        for q in range(k):
            s = hq[W[ind[q]]]
            for l in range(q):
                s -= R[l, q] * mu[l]
            mu[q] = s / R[q, q]
        xn = 0.0
        pn = 0.0
        for q in range(r):
            s = 0.0
            for l in range(k):
                s += mu[l] * Q[l, q]
            ys[q] = s
            pv[q] = s - x[q]
            xn += s * s
            pn += pv[q] * pv[q]
        xn = math.sqrt(xn)
        pn = math.sqrt(pn)
        if pn <= 1e-15 * xn:
            # at it: the multipliers of ys + sum_w lam_w a_w = 0, i.e. R lam = -z
            for l in range(k - 1, -1, -1):
                s = -mu[l]
                for q in range(l + 1, k):
                    s -= R[l, q] * mu[q]
                mu[l] = s / R[l, l]
            worst = -1e-12 * xn
            drop = -1
            for l in range(k):
                if kind[W[ind[l]]] == 1 and mu[l] < worst:
                    worst = mu[l]
                    drop = ind[l]
            if drop < 0:
                return OK
            for w in range(drop, nW - 1):
                W[w] = W[w + 1]
            nW -= 1
            continue
        # step towards it, up to the first blocking row
        alpha = 1.0
        blk = -1
        for i in range(m):
            if kind[i] != 1:
                continue
            inw = False
            for w in range(nW):
                if W[w] == i:
                    inw = True
                    break
            if inw:
                continue
            ap = 0.0
            ax = 0.0
            for q in range(r):
                ap += Aq[i, q] * pv[q]
                ax += Aq[i, q] * x[q]
            if ap > 1e-14 * pn:
                ratio = max(hq[i] - ax, 0.0) / ap
                if ratio < alpha:
                    alpha = ratio
                    blk = i
        if blk < 0:
            for q in range(r):
                x[q] = ys[q]
        else:
            for q in range(r):
                x[q] += alpha * pv[q]
            W[nW] = blk
            nW += 1
    return FAILED


# -- the compiled per-sample loop -------------------------------------------------------------
@njit(cache=True, error_model="numpy")
def solve(
    A,
    h,
    c,
    pair,
    face,
    x,
    y,
    code,
    Mf,
    cost,
    basis,
    Bi,
    Bm,
    vec,
    q,
    Aq,
    hq,
    Q,
    R,
    pv,
    mu,
    vt,
    ys,
    W,
    kind,
    ind,
):
    """Per sample i: min c . x over A[i] x <= h[i] (unit rows, x in R^p free); then, with
    ``face``, the least |x[:r]| over its optimal face (r = p - 1, x[r] fixed).

    A (S, m, p), h (S, m), c (p,), pair (S,) (:func:`_lp`; -1 for none); written: x (S, p),
    y (S, m) (the dual weights), code (S,) int8: an _LP_* code, or FACE_FAILED (the LP
    solved, the face's iteration cap reached). The others: scratch (:func:`_lp`,
    :func:`_face`).

    In the programs in min t (pair >= 0), rows 2k and 2k + 1 are the two sides of one
    quantity, ``+-q_k <= t``: where both carry a positive dual weight both are tight, so
    t* = 0, and x[r] is set to exactly 0 (rather than to its value within the rounding of the
    largest right-hand side, which can be far larger than the quantity's own: limits of the
    forces against d_alpha).
    """
    S, m, p = A.shape
    r = p - 1
    for i in range(S):
        st = _lp(A[i], h[i], c, m, p, pair[i], Mf, cost, basis, Bi, Bm, vec, x[i], y[i], q)
        if st == LP_OK and pair[i] >= 0:
            ysum = 0.0
            for j in range(m):
                ysum += y[i, j]
            for k in range(m // 2):
                if y[i, 2 * k] > YPOS * ysum and y[i, 2 * k + 1] > YPOS * ysum:
                    x[i, r] = 0.0
        if st == LP_OK and face:
            if (
                _face(A[i], h[i], x[i], y[i], m, r, Aq, hq, Q, R, pv, mu, W, kind, ind, vt, ys)
                != OK
            ):
                st = FACE_FAILED
        code[i] = st
