"""Exact per-sample maximum payload under the force and deformation limits of the redundancy.

The problems are those of :mod:`pkmflex.forces.exact` (its docstring states the basis ``N``,
the scaled rows ``alpha``, ``gamma`` and the certificates), with a payload F added:

- the optimal payload: with ``t = t0 + F t1`` the slabs move linearly with the payload F and the
  deformation limit is one more slab; by Helly's theorem they intersect iff every r + 1 of them
  do, and each such condition is ``|c_S . alpha_S(F)| <= |c_S|_1``, linear in F, so the largest
  F is the least of closed-form bounds, as for the minimum-norm forces;
- the payload under ``"min-max-force"``: ``s*(F)`` is the upper envelope of the certificate
  lines, walked piece by piece; on a piece lam is affine in F, and so is d_alpha.

Exact up to rounding, as the distributions: no iteration, no tolerance on an optimum.

Numba's cache: the compiled :func:`payload` calls, besides the functions of this file, the
distributions' helpers :func:`~pkmflex.forces.exact.scaled_rows` (the basis and the scaled
rows of a sample), :func:`~pkmflex.forces.exact.cofactors3` (with the ``_cross`` it calls)
and the constants :data:`~pkmflex.forces.exact.BASIS_NOISE` and
:data:`~pkmflex.forces.exact.N_JOINTS` (the widths it is written for), imported from
:mod:`pkmflex.forces.exact` rather than copied, so that both programs share one definition of
the rows. Numba resolves them when it compiles this file and keeps their code in this file's
cache entry, whose validity it judges by this file alone: a change to them in ``exact.py``
would leave the cached payload programs running the old ones. Hence :data:`HELPERS_SHA256`,
a digest of their source that ``tests/test_redundancy.py`` recomputes: a change to the helpers
fails that test until the digest here is updated, and updating it changes this file, which
makes Numba compile these programs again (the safe seam: the one-way import keeps a single
definition of the rows, and the digest makes the cache follow it).

Layout: structure of arrays, ``(k, N)`` in and ``(N,)`` out, as
:func:`~pkmflex.forces.exact.distribute`; a ``prange`` over blocks of samples, each block with
its own scratch arrays.
"""

import math

import numpy as np
from numba import njit, prange

from .exact import BASIS_NOISE, N_JOINTS, cofactors3, scaled_rows

#: Payload modes of :func:`payload`.
OPTIMAL, MIN_MAX_PAYLOAD = 0, 1

#: SHA-256 of the text of ``exact.py`` that this file's compiled code takes in: from the
#: comment of ``BASIS_NOISE`` to the end of the section "the basis and the scaled rows"
#: (the widths ``N_JOINTS`` and ``N_STRUTS``, ``scaled_rows``, ``_cross``, ``cofactors3``). See
#: the module's docstring; the test that checks it prints the new value.
HELPERS_SHA256 = "059276eb543aec087f3a3f84178c7ca9c2b5eaa16580b111507695245f0fceae"

#: Samples per block of the ``prange`` (each block has its own scratch arrays).
_BLOCK = 256


# -- the rows of the payload problem -----------------------------------------------------------
@njit(cache=True)
def _slabs(t0, t1, i, na, idx, lim, al, ga, bb, sig, nr, a0i, allow, c0, c1, A, B, G):
    """Rows of the payload problem: |A_k + B_k F + G_k . lam| <= 1, the actuators then d_alpha.

    al, ga hold the scaled rows at F = 0 (from :func:`~pkmflex.forces.exact.scaled_rows`);
    returns the row count.
    """
    dA = a0i
    dB = 0.0
    for k in range(na):
        j = idx[k]
        A[k] = al[k]
        B[k] = (t1[j, i] - t0[j, i]) / lim[j]
        G[k, 0] = ga[k, 0]
        G[k, 1] = ga[k, 1]
        dA += bb[k] * t0[j, i]
        dB += bb[k] * (t1[j, i] - t0[j, i])
    A[na] = dA / allow
    B[na] = dB / allow
    scale = 0.0
    for k in range(na):
        scale += abs(bb[k])
    sig[na] = scale / allow
    flat = math.hypot(c0, c1) <= BASIS_NOISE * scale  # d_alpha independent of the null space
    G[na, 0] = 0.0 if flat else c0 / allow
    G[na, 1] = 0.0 if flat else c1 / allow
    nr[na] = math.sqrt(G[na, 0] * G[na, 0] + G[na, 1] * G[na, 1])
    return na + 1


@njit(cache=True)
def _bound(off, slope):
    """Largest F >= 0 with |off + slope F| <= 1: (F, exceeded at F = 0)."""
    if abs(off) > 1.0:
        return 0.0, True
    if slope > 0.0:
        return (1.0 - off) / slope, False
    if slope < 0.0:
        return (-1.0 - off) / slope, False
    return np.inf, False


@njit(cache=True)
def _mask(idx, rows, weights, count, na):
    """Bit mask of the limits in a certificate: bit 0 d_alpha (row na), bit 1 + j actuator j."""
    m = 0
    for q in range(count):
        if weights[q] != 0.0:
            k = rows[q]
            m |= 1 if k == na else 1 << (1 + idx[k])
    return m


@njit(cache=True)
def _payload_optimal(nrow, na, r, A, B, G, sig, nr, idx):
    """Largest F such that some lam satisfies every row; (F, binding mask)."""
    best = np.inf
    mask = 0
    hit = False
    rows = np.empty(3, dtype=np.int64)
    wq = np.empty(3)
    if r == 0:
        # d_alpha first, as the minimum-norm payload reports a limit exceeded without payload
        for q in range(nrow):
            k = (q + nrow - 1) % nrow
            f, ex = _bound(A[k], B[k])
            rows[0] = k
            wq[0] = 1.0
            if ex and not hit:
                hit = True
                best = 0.0
                mask = _mask(idx, rows, wq, 1, na)
            elif not hit and f < best:
                best = f
                mask = _mask(idx, rows, wq, 1, na)
        return best, mask
    if r == 1:
        for i in range(nrow):
            for j in range(i + 1, nrow):
                ci, cj = G[j, 0], -G[i, 0]
                den = abs(ci) + abs(cj)
                if den == 0.0:
                    continue
                f, ex = _bound((ci * A[i] + cj * A[j]) / den, (ci * B[i] + cj * B[j]) / den)
                rows[0], rows[1] = i, j
                wq[0], wq[1] = ci, cj
                if ex and not hit:
                    hit = True
                    best = 0.0
                    mask = _mask(idx, rows, wq, 2, na)
                elif not hit and f < best:
                    best = f
                    mask = _mask(idx, rows, wq, 2, na)
        return best, mask
    for i in range(nrow):
        for j in range(i + 1, nrow):
            for k in range(j + 1, nrow):
                ci, cj, ck = cofactors3(G, sig, nr, i, j, k)
                den = abs(ci) + abs(cj) + abs(ck)
                if den == 0.0:
                    continue
                f, ex = _bound(
                    (ci * A[i] + cj * A[j] + ck * A[k]) / den,
                    (ci * B[i] + cj * B[j] + ck * B[k]) / den,
                )
                rows[0], rows[1], rows[2] = i, j, k
                wq[0], wq[1], wq[2] = ci, cj, ck
                if ex and not hit:
                    hit = True
                    best = 0.0
                    mask = _mask(idx, rows, wq, 3, na)
                elif not hit and f < best:
                    best = f
                    mask = _mask(idx, rows, wq, 3, na)
    return best, mask


@njit(cache=True)
def _lines(na, r, A, B, G, sig, nr, L0, L1, Lr, Lw):
    """The certificate lines of s*(F) over the actuator rows: s*(F) = max_q L0_q + L1_q F.

    Lr (K, 3) rows, Lw (K, 3) dual weights (sum |w| = 1) of line q; returns K.
    """
    K = 0
    if r == 0:
        for k in range(na):
            for sg in (-1.0, 1.0):
                L0[K], L1[K] = sg * A[k], sg * B[k]
                Lr[K, 0], Lw[K, 0], Lw[K, 1], Lw[K, 2] = k, sg, 0.0, 0.0
                K += 1
        return K
    if r == 1:
        for i in range(na):
            for j in range(i + 1, na):
                ci, cj = G[j, 0], -G[i, 0]
                den = abs(ci) + abs(cj)
                if den == 0.0:
                    continue
                for sg in (-1.0, 1.0):
                    wi, wj = sg * ci / den, sg * cj / den
                    L0[K] = wi * A[i] + wj * A[j]
                    L1[K] = wi * B[i] + wj * B[j]
                    Lr[K, 0], Lr[K, 1] = i, j
                    Lw[K, 0], Lw[K, 1], Lw[K, 2] = wi, wj, 0.0
                    K += 1
        return K
    for i in range(na):
        for j in range(i + 1, na):
            for k in range(j + 1, na):
                ci, cj, ck = cofactors3(G, sig, nr, i, j, k)
                den = abs(ci) + abs(cj) + abs(ck)
                if den == 0.0:
                    continue
                for sg in (-1.0, 1.0):
                    wi, wj, wk = sg * ci / den, sg * cj / den, sg * ck / den
                    L0[K] = wi * A[i] + wj * A[j] + wk * A[k]
                    L1[K] = wi * B[i] + wj * B[j] + wk * B[k]
                    Lr[K, 0], Lr[K, 1], Lr[K, 2] = i, j, k
                    Lw[K, 0], Lw[K, 1], Lw[K, 2] = wi, wj, wk
                    K += 1
    return K


@njit(cache=True)
def _lam_on_line(r, A, B, G, F, s, rows, wts, lam):
    """lam at payload F where the rows of a certificate line are at +-s (r = 1, 2)."""
    lam[0] = 0.0
    lam[1] = 0.0
    if r == 1:
        # the row with the larger |gamma| of the pair
        k = rows[0] if abs(G[rows[0], 0]) >= abs(G[rows[1], 0]) else rows[1]
        q = 0 if k == rows[0] else 1
        target = s if wts[q] > 0.0 else -s
        lam[0] = (target - A[k] - B[k] * F) / G[k, 0]
        return
    if r == 2:
        e = 0
        for q in range(1, 3):
            if abs(wts[q]) > abs(wts[e]):
                e = q
        p1, p2 = (e + 1) % 3, (e + 2) % 3
        a, c = rows[p1], rows[p2]
        ra = (s if wts[p1] > 0.0 else -s) - A[a] - B[a] * F
        rc = (s if wts[p2] > 0.0 else -s) - A[c] - B[c] * F
        det = G[a, 0] * G[c, 1] - G[a, 1] * G[c, 0]
        lam[0] = (ra * G[c, 1] - rc * G[a, 1]) / det
        lam[1] = (G[a, 0] * rc - G[c, 0] * ra) / det


@njit(cache=True)
def _payload_min_max(na, r, A, B, G, sig, nr, idx):
    """Largest F with every load under the min-max distribution within its limit.

    Walks the upper envelope s*(F) of the certificate lines from F = 0; on each piece the
    distribution (lam) and d_alpha are affine in F. (F, binding mask).
    """
    K = 40
    L0 = np.empty(K)
    L1 = np.empty(K)
    Lr = np.zeros((K, 3), dtype=np.int64)
    Lw = np.zeros((K, 3))
    K = _lines(na, r, A, B, G, sig, nr, L0, L1, Lr, Lw)
    lam = np.zeros(2)
    rows = np.empty(3, dtype=np.int64)
    wq = np.empty(3)
    # the line on top at F = 0 (ties: the steeper one)
    cur = 0
    for q in range(1, K):
        if L0[q] > L0[cur] or (L0[q] == L0[cur] and L1[q] > L1[cur]):
            cur = q
    dk = na  # the d_alpha row
    Fa = 0.0
    for _ in range(K + 1):
        for q in range(3):
            rows[q] = Lr[cur, q]
            wq[q] = Lw[cur, q]
        s_a = L0[cur] + L1[cur] * Fa
        # next breakpoint of the envelope: the first steeper line to cross the current one.
        # The current line is on top at Fa, so a steeper one crosses it at Fa or later; one
        # that crosses earlier does so only by rounding and counts as crossing at Fa.
        # Ties: the steepest.
        Fb = np.inf
        nxt = -1
        for q in range(K):
            if L1[q] > L1[cur]:
                f = max((L0[cur] - L0[q]) / (L1[q] - L1[cur]), Fa)
                if f < Fb or (f == Fb and L1[q] > L1[nxt]):
                    Fb = f
                    nxt = q
        # where the envelope reaches 1 on this piece
        F1 = (1.0 - L0[cur]) / L1[cur] if L1[cur] > 0.0 else np.inf
        E = min(Fb, F1)
        # d_alpha on the piece, affine: at Fa and at Fa + 1
        _lam_on_line(r, A, B, G, Fa, s_a, rows, wq, lam)
        da = A[dk] + B[dk] * Fa + G[dk, 0] * lam[0] + G[dk, 1] * lam[1]
        s_b = L0[cur] + L1[cur] * (Fa + 1.0)
        _lam_on_line(r, A, B, G, Fa + 1.0, s_b, rows, wq, lam)
        db = A[dk] + B[dk] * (Fa + 1.0) + G[dk, 0] * lam[0] + G[dk, 1] * lam[1] - da
        if abs(da) > 1.0:
            return Fa, 1
        if s_a > 1.0:  # only at F = 0: no distribution fits
            return 0.0, _mask(idx, rows, wq, r + 1, na)
        if db > 0.0:
            Fc = Fa + (1.0 - da) / db
        elif db < 0.0:
            Fc = Fa + (-1.0 - da) / db
        else:
            Fc = np.inf
        if Fc <= E:
            return Fc, 1
        if F1 <= Fb:
            return F1, _mask(idx, rows, wq, r + 1, na)
        if nxt < 0:
            return np.inf, 0
        Fa = Fb
        cur = nxt
    return Fa, 0


@njit(parallel=True, cache=True)
def payload(tau0, tau1, P, a0, b, act, lim, allow, mode, out_f, out_mask):
    """Largest payload per sample, for a unit payload that changes the minimum-norm forces
    from ``tau0`` to ``tau1``.

    Parameters
    ----------
    tau0, tau1 : (n, N) minimum-norm forces (N) without and with a unit payload, joint order
        (n = :data:`~pkmflex.forces.exact.N_JOINTS`)
    P, a0, b : as :func:`~pkmflex.forces.exact.distribute` (they do not depend on the payload)
    act, lim : (n,) activity weights and force limits (N)
    allow : float, allowable |d_alpha| (rad)
    mode : OPTIMAL (some balancing tau within the limits keeps |d_alpha| <= allow) or
        MIN_MAX_PAYLOAD (the min-max-force distribution does)
    out_f : (N,) written: the largest payload (in units of the unit payload), 0 where a limit
        is exceeded without payload, inf where none depends on it
    out_mask : (N,) int64 written: the binding limits, bit 0 d_alpha, bit 1 + j actuator j
    """
    n = tau0.shape[1]
    nj = N_JOINTS  # the payload problem has a row per active joint, then d_alpha
    na_act = 0
    for j in range(nj):
        if act[j] > 0.0:
            na_act += 1
    r = na_act - 3
    nblk = (n + _BLOCK - 1) // _BLOCK
    for blk in prange(nblk):
        Pm = np.empty((nj, nj))
        Nb = np.empty((nj, 2))
        idx = np.empty(nj, dtype=np.int64)
        al = np.empty(nj)
        ga = np.empty((nj, 2))
        bb = np.empty(nj)
        A = np.empty(nj + 1)
        B = np.empty(nj + 1)
        G = np.zeros((nj + 1, 2))
        sig = np.empty(nj + 1)
        nr = np.empty(nj + 1)
        for i in range(blk * _BLOCK, min(n, (blk + 1) * _BLOCK)):
            na, d, c0, c1, ok = scaled_rows(
                tau0, P, a0, b, i, act, lim, r, Pm, Nb, idx, al, ga, bb, sig, nr
            )
            if not ok:
                out_f[i] = np.nan
                out_mask[i] = 0
                continue
            nrow = _slabs(
                tau0, tau1, i, na, idx, lim, al, ga, bb, sig, nr, a0[0, i], allow, c0, c1, A, B, G
            )
            if mode == OPTIMAL:
                f, m = _payload_optimal(nrow, na, r, A, B, G, sig, nr, idx)
            else:
                f, m = _payload_min_max(na, r, A, B, G, sig, nr, idx)
            out_f[i] = f
            out_mask[i] = m
