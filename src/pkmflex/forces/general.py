"""Exact per-sample force distributions for any redundancy r = n_a - 3 (0 to 5).

:mod:`pkmflex.forces.exact` solves the programs of the redundancy by enumerating certificates
and vertices, which is written for r <= 2. This module solves the same programs for any r by
finite pivoting algorithms that end at an optimal vertex or face with its certificate; there
is no iteration to a tolerance. Its compiled functions call nothing outside this file (Numba's
cache, ``cache=True``, is keyed by this file alone) and need neither SciPy nor LAPACK.

The problems
------------
Per sample, n_a active actuators (3 <= n_a <= 8), r = n_a - 3, the balancing forces
``tau = tau_mn + N lam`` (``N`` an orthonormal basis of null(J_a^T), n_a x r), the deformation
``d_alpha = a0 + b . tau`` and the limits ``|tau_j| <= tau_max_j``. ``tau_mn`` is first made
orthogonal to ``N`` (it already is if it is the minimum-norm solution), so that
``|tau|^2 = |tau_mn|^2 + |lam|^2`` and "the least 2-norm of tau" is "the least |lam|".

- ``"min-deformation"``: min |d_alpha| within the limits; ties by the least 2-norm;
- ``"min-max-force"``: min s = max_j |tau_j| / tau_max_j; ties by the least 2-norm;
- ``"optimal"`` payload: the largest Fx for which some lam keeps every force and |d_alpha|
  within its limit, the forces and d_alpha affine in Fx.

Each is a linear program in x = (lam, t) (t the bound s, |d_alpha| or Fx), at most r + 1 <= 6
unknowns and 2 n_a + 2 rows ``A x <= h``, followed for the tie-break by a least-norm problem
over the program's optimal face.

The method
----------
- Scaling: lam in units of max_j tau_max_j, every force in units of its limit, d_alpha in
  units of sum_j |b_j| tau_max_j (or of ``allow``), Fx so that the largest force slope is 1;
  each row ``A_i x <= h_i`` then divided by its 2-norm. A row of ``N`` of norm at most
  :data:`BASIS_NOISE` (the actuator's force fixed by the balance), ``N^T b`` within
  :data:`BASIS_NOISE` of zero relative to sum_j |b_j| (d_alpha independent of the null space)
  and force or d_alpha slopes in Fx within :data:`BASIS_NOISE` of zero relative to their scale
  are set to zero: they are rounding. A row left without coefficients is a condition on the
  data alone: checked, then kept as ``0 <= 1``, which never binds.
- The linear program ``min c . x s.t. A x <= h`` (x free) is solved through its dual in
  standard form, ``min h . y s.t. A^T y = -c, y >= 0`` (r + 1 equations): a revised simplex
  that inverts its basis afresh from the data at every pivot (Gauss-Jordan with partial
  pivoting, at most 6 x 6), so that rounding does not build up; the most negative reduced
  cost enters, Bland's rule after r + 1 degenerate pivots in a row (no cycling), tolerances
  relative to the data. Programs in min t start from a feasible basis of the dual (the two
  rows of one bound t with equal weights, completed to a basis); the payload's from phase 1
  (one artificial per equation). The final basis is r + 1 rows of the primal, the
  certificate: ``x`` solves them as equalities, ``y`` are their dual weights, both checked
  (primal feasibility, ``y >= 0``, to 1e-9 on the unit rows). A dual without a feasible point
  means an unbounded primal, an unbounded dual an infeasible primal.
- The optimal face is the feasible set with every row of positive dual weight held as an
  equality (complementary slackness, for any dual optimum) and t fixed at its optimum (at
  exactly 0 where both sides of one bound carry weight). The least |lam| on it is a strictly
  convex quadratic program, solved by the primal active-set method started at the program's
  vertex (feasible, so no phase 1): the least-norm point of the working set's affine set
  (from its right-hand sides, by Gram-Schmidt twice on at most 5 rows), its Lagrange
  multipliers, drop the most negative, else step to the first blocking row. Finite.

Status codes (int8 per sample): :data:`OK` 0; :data:`INFEASIBLE` 1 (no balancing force within
the limits; for the payload: a limit exceeded already at Fx = 0); :data:`FAILED` 2 (the
algorithm did not settle the sample within rounding: a singular basis, a certificate that
fails its check, an iteration cap; the results are NaN).

Layout: samples first, ``(S, n_a)`` forces, ``(S, n_a, r)`` bases, ``(S,)`` scalars. The
rows of the programs are built with NumPy over the batch; the compiled kernel
(:func:`solve`) loops over the samples, serially, with scratch arrays allocated once per call.
"""

import numpy as np

from ..model.errors import shown
from .programs import (
    BASIS_NOISE,
    FAILED,
    FEASIBLE,
    INFEASIBLE,
    LP_INFEASIBLE,
    LP_OK,
    LP_UNBOUNDED,
    MAX_ACTUATORS,
    OK,
    ORTHONORMAL_TOL,
    YPOS,
    solve,
)


# -- the programs' rows (NumPy, over the batch) ------------------------------------------------
def _rows(G, alpha, beta, kappa, rho):
    """Rows of the quantities ``q_k = alpha_k + G_k . mu + beta_k z`` with
    ``|q_k| <= rho_k + kappa_k t`` (z or t the last unknown), per sample:
    ``+-(G_k mu + beta_k z) - kappa_k t <= rho_k -+ alpha_k`` divided by their norm.

    G (S, K, r), the others (S, K) (or broadcast). Returns A (S, 2K, r + 1), h (S, 2K), the
    quantity of each row (2K,) and ok (S,): the rows without coefficients (set to 0 <= 1,
    which never binds) hold.
    """
    S, K, r = G.shape
    alpha, beta, kappa, rho = (np.broadcast_to(a, (S, K)) for a in (alpha, beta, kappa, rho))
    A = np.empty((S, K, 2, r + 1))
    A[:, :, 0, :r] = G
    A[:, :, 1, :r] = -G
    A[:, :, 0, r] = beta - kappa
    A[:, :, 1, r] = -beta - kappa
    h = np.stack([rho - alpha, rho + alpha], axis=2)
    A = A.reshape(S, 2 * K, r + 1)
    h = h.reshape(S, 2 * K)
    nrm = np.sqrt((A * A).sum(axis=2))
    zero = nrm == 0.0
    ok = np.ones(S, dtype=bool)
    if zero.any():
        size = np.repeat(np.maximum(1.0, np.maximum(np.abs(rho), np.abs(alpha))), 2, axis=1)
        ok = ~(zero & (h < -1e-12 * size)).any(axis=1)
        nrm[zero] = 1.0
        h[zero] = 1.0
    A /= nrm[..., None]
    h /= nrm
    return A, h, np.repeat(np.arange(K), 2), ok


def _run(A, h, sense, face, pair=None):
    """:func:`solve` for min (sense 1) or max (sense -1) of the last unknown; ``pair`` (S,):
    per sample a quantity whose bound is t (min t), its two rows a feasible start of the
    dual."""
    S, m, p = A.shape
    pair = np.full(S, -1, np.int64) if pair is None else np.ascontiguousarray(2 * pair, np.int64)
    c = np.zeros(p)
    c[-1] = sense
    x = np.zeros((S, p))
    y = np.zeros((S, m))
    code = np.zeros(S, dtype=np.int8)
    # the scratch arrays (allocated here rather than in the kernel: it compiles faster)
    r = max(p - 1, 1)
    f, i = np.zeros, np.int64
    work = (f((p, m + p)), f(m + p), f(p, i), f((p, p)), f((p, p)), f((3, p)), f(p))
    work += (f((m, r)), f(m), f((r, r)), f((r, r)), f(r), f(r), f(r), f(r), f(m, i), f(m, i))
    work += (f(r, i),)
    solve(A, h, c, pair, face, x, y, code, *work)
    return x, y, code


def _binding(y, owner, n_a):
    """Bit mask (S,) of the rows of positive dual weight: bit 0 d_alpha, bit 1 + j actuator j."""
    pos = y > YPOS * y.sum(axis=1, keepdims=True)
    bits = np.where(owner == n_a, 1, np.left_shift(1, 1 + owner)).astype(np.int64)
    return np.bitwise_or.reduce(np.where(pos, bits, 0), axis=1)


def _mv(N, w):
    """N (S, n, r) times w (S, r), per sample."""
    return np.matmul(N, w[:, :, None])[:, :, 0]


def _vm(v, N):
    """v (S, n) times N (S, n, r), per sample."""
    return np.matmul(v[:, None, :], N)[:, 0, :]


class _Sample:
    """The per-sample data of the programs, scaled (module docstring)."""

    def __init__(self, tau_mn, N, lim, a0=None, b=None):
        S, na, r = N.shape
        self.N, self.lim, self.r, self.na = N, lim, r, na
        # u = tau_mn orthogonal to N; Nz = N with its rounding rows zeroed
        self.u = tau_mn - _mv(N, _vm(tau_mn, N))
        keep = np.sqrt((N * N).sum(axis=2)) > BASIS_NOISE
        self.Nz = np.where(keep[..., None], N, 0.0)
        self.M = lim.max(axis=1)  # the unit of lam
        self.G = self.Nz * (self.M[:, None] / lim)[..., None]
        self.alpha = self.u / lim
        if b is not None:
            c = _vm(b, self.Nz)
            flat = np.sqrt((c * c).sum(axis=1)) <= BASIS_NOISE * np.abs(b).sum(axis=1)
            self.c = np.where(flat[:, None], 0.0, c)
            self.dd = a0 + (b * self.u).sum(axis=1)  # d_alpha at u

    def deformation(self, scale):
        """G (S, 1, r), alpha (S, 1) of d_alpha / scale."""
        g = (self.c * (self.M / scale)[:, None])[:, None, :]
        return g, (self.dd / scale)[:, None]

    def forces(self, x, fx=None, v=None):
        tau = self.u + _mv(self.Nz, self.M[:, None] * x[:, : self.r])
        if fx is not None:
            tau = tau + np.where(np.isfinite(fx), fx, 0.0)[:, None] * v
        return tau

    def take(self, rows):
        out = object.__new__(_Sample)
        for k, v in vars(self).items():
            out.__dict__[k] = v[rows] if isinstance(v, np.ndarray) else v
        return out


def _min_max(sm):
    """The least max ratio over the samples of ``sm``: (tau, s, status)."""
    A, h, _, _ = _rows(sm.G, sm.alpha, 0.0, 1.0, 0.0)
    x, _, code = _run(A, h, 1.0, True, np.abs(sm.alpha).argmax(axis=1))
    tau = sm.forces(x)
    s = (np.abs(tau) / sm.lim).max(axis=1)
    status = np.where(s > 1.0 + FEASIBLE, INFEASIBLE, OK).astype(np.int8)
    bad = code != LP_OK
    status[bad] = FAILED
    tau[bad] = np.nan
    s[bad] = np.nan
    return tau, s, status


# -- the public functions ----------------------------------------------------------------------
def _batch(name, what, value, shape):
    """float64 C array of ``shape`` from ``value`` (broadcast), finite; ValueError otherwise."""
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name}: {what} must be numbers, got {shown(value)}") from None
    try:
        a = np.broadcast_to(a, shape)
    except ValueError:
        raise ValueError(
            f"{name}: {what} has the shape {a.shape}; expected {shape} (or one that broadcasts)"
        ) from None
    bad = np.argwhere(~np.isfinite(a))
    if bad.size:
        at = f" at sample {bad[0][0]}" if a.ndim else ""
        raise ValueError(f"{name}: {what} is not finite{at} (index {tuple(bad[0].tolist())})")
    return np.array(a, order="C")  # a writable copy: one compiled signature for every call


def _common(name, tau_mn, N, tau_max):
    """The checked (tau_mn (S, n_a), N (S, n_a, r), tau_max (S, n_a))."""
    t = np.asarray(tau_mn, dtype=np.float64)
    if t.ndim != 2:
        raise ValueError(f"{name}: tau_mn must be (n_samples, n_a), got the shape {t.shape}")
    S, na = t.shape
    if not 3 <= na <= MAX_ACTUATORS:
        raise ValueError(
            f"{name}: {na} actuators (tau_mn's second axis); between 3 and {MAX_ACTUATORS} are "
            "supported (r = n_a - 3 redundant, 0 to 5)"
        )
    r = na - 3
    tau_mn = _batch(name, "tau_mn", t, (S, na))
    Nb = np.asarray(N, dtype=np.float64)
    if Nb.shape != (S, na, r):
        raise ValueError(
            f"{name}: N must be (n_samples, n_a, n_a - 3) = {(S, na, r)}, got {Nb.shape}"
        )
    N = _batch(name, "N", Nb, (S, na, r))
    if S and r:
        err = np.abs(np.matmul(np.swapaxes(N, 1, 2), N) - np.eye(r)).max(axis=(1, 2))
        bad = np.flatnonzero(~(err <= ORTHONORMAL_TOL))
        if bad.size:
            raise ValueError(
                f"{name}: N[{bad[0]}] is not orthonormal (max |N^T N - I| = {err[bad[0]]:.3g} > "
                f"{ORTHONORMAL_TOL:g}); {bad.size} sample(s) in all. Use null_basis(P, r) for a "
                "basis from the projector"
            )
    lim = _batch(name, "tau_max", tau_max, (S, na))
    bad = np.argwhere(~(lim > 0.0))
    if bad.size:
        raise ValueError(f"{name}: tau_max must be > 0 (sample {bad[0][0]}, actuator {bad[0][1]})")
    return tau_mn, N, lim


def null_basis(P, r):
    """Orthonormal basis of the range of the projector ``P`` (onto null(J_a^T)), of rank r.

    Parameters
    ----------
    P : (n, n) or (S, n, n) symmetric projectors (dimensionless), ``N N^T``
    r : int, their rank (the number of redundant actuators, ``n - 3`` for the machine)

    Returns
    -------
    N : (n, r) or (S, n, r) orthonormal columns spanning range(P), per sample (samples first,
        as the solvers take it); each column's entry of largest magnitude is positive.

    Raises ValueError, naming the sample, where P is not finite, not symmetric (to 1e-8) or not
    a projector of rank r (its eigenvalues not within 1e-6 of r ones and n - r zeros).
    """
    Pa = np.asarray(P, dtype=np.float64)
    single = Pa.ndim == 2
    if single:
        Pa = Pa[None]
    if Pa.ndim != 3 or Pa.shape[1] != Pa.shape[2]:
        raise ValueError(f"null_basis: P must be (n, n) or (S, n, n), got the shape {np.shape(P)}")
    n = Pa.shape[1]
    if isinstance(r, bool) or not isinstance(r, (int, np.integer)) or not 0 <= r <= n:
        raise ValueError(f"null_basis: r must be an integer from 0 to {n}, got {shown(r)}")
    r = int(r)
    for i in range(Pa.shape[0]):
        if not np.isfinite(Pa[i]).all():
            raise ValueError(f"null_basis: P of sample {i} is not finite")
    asym = np.abs(Pa - np.swapaxes(Pa, 1, 2)).max(axis=(1, 2)) if Pa.size else np.zeros(0)
    bad = np.flatnonzero(asym > 1e-8)
    if bad.size:
        raise ValueError(
            f"null_basis: P of sample {bad[0]} is not symmetric (max |P - P^T| = "
            f"{asym[bad[0]]:.3g})"
        )
    w, V = np.linalg.eigh(0.5 * (Pa + np.swapaxes(Pa, 1, 2)))  # ascending
    want = np.r_[np.zeros(n - r), np.ones(r)]
    err = np.abs(w - want).max(axis=1) if Pa.size else np.zeros(0)
    bad = np.flatnonzero(~(err <= 1e-6))
    if bad.size:
        raise ValueError(
            f"null_basis: P of sample {bad[0]} is not a projector of rank {r} (eigenvalues "
            f"{np.round(w[bad[0]], 9).tolist()})"
        )
    N = V[:, :, n - r :]
    if r:
        big = np.take_along_axis(N, np.abs(N).argmax(axis=1)[:, None, :], axis=1)
        N = N * np.where(big < 0.0, -1.0, 1.0)
    N = np.ascontiguousarray(N)
    return N[0] if single else N


def min_max_force(tau_mn, N, tau_max):
    """The balancing forces of the least ``s = max_j |tau_j| / tau_max_j``; ties by the least
    2-norm.

    Parameters
    ----------
    tau_mn : (S, n_a) minimum-norm forces (N), 3 <= n_a <= 8 (any balancing forces will do:
        the part along N is moved into lam)
    N : (S, n_a, r) orthonormal basis of null(J_a^T), r = n_a - 3 (:func:`null_basis`)
    tau_max : (n_a,) or (S, n_a) force limits (N), > 0

    Returns
    -------
    tau : (S, n_a) the forces (N), ``tau_mn + N lam``
    s : (S,) the least ratio s* (dimensionless), above 1 where no balancing force is within
        the limits
    status : (S,) int8, OK; INFEASIBLE where s* > 1 (tau and s are still the least ratio's);
        FAILED (NaN)
    """
    tau_mn, N, lim = _common("min_max_force", tau_mn, N, tau_max)
    return _min_max(_Sample(tau_mn, N, lim))


def min_deformation(tau_mn, N, a0, b, tau_max):
    """The balancing forces within the limits of the least ``|d_alpha|``, ``d_alpha = a0 + b .
    tau``; ties (a face of minimizers, typically where d_alpha = 0 is reachable) by the least
    2-norm.

    Parameters
    ----------
    tau_mn : (S, n_a) minimum-norm forces (N), 3 <= n_a <= 8
    N : (S, n_a, r) orthonormal basis of null(J_a^T), r = n_a - 3 (:func:`null_basis`)
    a0 : (S,) d_alpha at tau = 0 (rad)
    b : (S, n_a) d d_alpha / d tau (rad/N)
    tau_max : (n_a,) or (S, n_a) force limits (N), > 0

    Returns
    -------
    tau : (S, n_a) the forces (N); where no balancing force is within the limits, those of
        the least max ratio (:func:`min_max_force`)
    status : (S,) int8, OK; INFEASIBLE (no balancing force within the limits); FAILED (NaN)
    """
    tau_mn, N, lim = _common("min_deformation", tau_mn, N, tau_max)
    S, na = tau_mn.shape
    a0 = _batch("min_deformation", "a0", a0, (S,))
    b = _batch("min_deformation", "b", b, (S, na))
    sm = _Sample(tau_mn, N, lim, a0, b)
    scale = (np.abs(b) * lim).sum(axis=1)  # the range of d_alpha over the limits' box
    scale = np.where(scale > 0.0, scale, np.where(sm.dd != 0.0, np.abs(sm.dd), 1.0))
    gd, ad = sm.deformation(scale)
    A, h, _, ok = _rows(
        np.concatenate([sm.G, gd], axis=1),
        np.concatenate([sm.alpha, ad], axis=1),
        0.0,
        np.r_[np.zeros(na), 1.0],
        np.r_[np.ones(na), 0.0],
    )
    x, _, code = _run(A, h, 1.0, True, np.full(S, na))
    code[~ok] = LP_INFEASIBLE
    tau = sm.forces(x)
    status = np.where(code == LP_OK, OK, FAILED).astype(np.int8)
    tau[code != LP_OK] = np.nan
    out = np.flatnonzero(code == LP_INFEASIBLE)
    if out.size:  # no tau within the limits: the forces of the least max ratio
        t_, _, st_ = _min_max(sm.take(out))
        tau[out] = t_
        status[out] = np.where(st_ == FAILED, FAILED, INFEASIBLE)
    return tau, status


def optimal_payload(tau_mn, t_fx, N, a0, a_fx, b, tau_max, allow):
    """The largest payload ``Fx >= 0`` for which some balancing force meets both limits.

    With the payload the minimum-norm forces are ``tau_mn + Fx t_fx`` and d_alpha is
    ``a0 + Fx a_fx + b . tau``; Fx is the largest value with some lam such that
    ``tau = tau_mn + Fx t_fx + N lam`` has every ``|tau_j| <= tau_max_j`` and
    ``|d_alpha| <= allow`` (a linear program in Fx and lam). ``tau_mn`` and ``t_fx`` need not
    be orthogonal to ``N`` (their parts along it are moved into lam).

    Parameters
    ----------
    tau_mn : (S, n_a) minimum-norm forces without payload (N), 3 <= n_a <= 8
    t_fx : (S, n_a) their slope in Fx (N/N)
    N : (S, n_a, r) orthonormal basis of null(J_a^T), r = n_a - 3 (:func:`null_basis`)
    a0 : (S,) d_alpha at tau = 0 without payload (rad)
    a_fx : (S,) the slope of a0 in Fx (rad/N)
    b : (S, n_a) d d_alpha / d tau (rad/N)
    tau_max : (n_a,) or (S, n_a) force limits (N), > 0
    allow : float or (S,), the allowable |d_alpha| (rad), > 0

    Returns
    -------
    fx : (S,) the largest payload (N); 0 where a limit is exceeded already at Fx = 0 whatever
        lam; ``inf`` where no limit bounds it (nothing binds: the forces and d_alpha that can
        be kept within the limits do not depend on Fx)
    tau : (S, n_a) the forces at fx (N), the least 2-norm among those meeting the limits;
        where a limit is exceeded at Fx = 0, the forces at Fx = 0 of the least
        ``max(max_j |tau_j| / tau_max_j, |d_alpha| / allow)``; NaN where fx is inf
    binding : (S,) int64 bit mask of the limits that bind (the rows of positive dual weight
        of the certificate: together they cannot all be met beyond fx; where more limits than
        that meet at fx, those of one certificate): bit 0 d_alpha, bit 1 + j the force of
        actuator j (0 <= j < n_a); where a limit is exceeded at Fx = 0, the limits that set
        the least ratio there; 0 where fx is inf
    status : (S,) int8, OK (fx finite or inf); INFEASIBLE (a limit exceeded at Fx = 0, fx 0);
        FAILED (fx NaN)
    """
    name = "optimal_payload"
    tau_mn, N, lim = _common(name, tau_mn, N, tau_max)
    S, na = tau_mn.shape
    t_fx = _batch(name, "t_fx", t_fx, (S, na))
    a0 = _batch(name, "a0", a0, (S,))
    a_fx = _batch(name, "a_fx", a_fx, (S,))
    b = _batch(name, "b", b, (S, na))
    allow = _batch(name, "allow", allow, (S,))
    bad = np.flatnonzero(~(allow > 0.0))
    if bad.size:
        raise ValueError(f"{name}: allow must be > 0 (sample {bad[0]}: {allow[bad[0]]!r})")
    sm = _Sample(tau_mn, N, lim, a0, b)
    r = sm.r
    # the slopes in Fx: of the forces (orthogonal to N) and of d_alpha, rounding set to zero
    v = t_fx - _mv(N, _vm(t_fx, N))
    vmax = np.abs(t_fx).max(axis=1)
    v = np.where(np.abs(v) <= BASIS_NOISE * vmax[:, None], 0.0, v)
    dB = a_fx + (b * v).sum(axis=1)
    dB = np.where(np.abs(dB) <= BASIS_NOISE * (np.abs(a_fx) + np.abs(b * v).sum(axis=1)), 0.0, dB)
    fx = np.zeros(S)
    tau = np.full((S, na), np.nan)
    binding = np.zeros(S, dtype=np.int64)
    status = np.full(S, OK, dtype=np.int8)
    gd, ad = sm.deformation(allow)
    G = np.concatenate([sm.G, gd], axis=1)
    alpha = np.concatenate([sm.alpha, ad], axis=1)
    # 1. at Fx = 0: min t with every |tau_j| / m_j and |d_alpha| / allow <= t
    A, h, owner, _ = _rows(G, alpha, 0.0, 1.0, 0.0)
    most = np.abs(alpha).argmax(axis=1)
    x, y, code = _run(A, h, 1.0, False, most)
    failed = code != LP_OK
    over = ~failed & (x[:, r] > 1.0 + FEASIBLE)
    status[failed] = FAILED
    fx[failed] = np.nan
    status[over] = INFEASIBLE
    binding[over] = _binding(y[over], owner, na)
    if over.any():  # the forces of the least worst ratio: ties by the least 2-norm
        x_, _, code_ = _run(A[over], h[over], 1.0, True, most[over])
        t_ = sm.take(over).forces(x_)
        t_[code_ != LP_OK] = np.nan
        tau[over] = t_
    # 2. max z over (lam, z), Fx = Fs z: forces and d_alpha affine in z
    go = np.flatnonzero(~failed & ~over)
    if go.size:
        sg = sm.take(go)
        Fs = sg.M / np.where(vmax[go] > 0.0, vmax[go], sg.M)  # 1 where no force depends on Fx
        beta = np.concatenate(
            [v[go] * Fs[:, None] / sg.lim, (dB[go] * Fs / allow[go])[:, None]], axis=1
        )
        A, h, owner, _ = _rows(G[go], alpha[go], beta, 0.0, 1.0)
        x, y, code = _run(A, h, -1.0, True)
        solved = code == LP_OK
        f = np.where(solved, np.maximum(x[:, r], 0.0) * Fs, np.nan)
        f[code == LP_UNBOUNDED] = np.inf
        f[code == LP_INFEASIBLE] = 0.0  # feasible at Fx = 0 only to rounding
        st = np.where(code == LP_INFEASIBLE, INFEASIBLE, OK).astype(np.int8)
        st[~solved & (code != LP_UNBOUNDED) & (code != LP_INFEASIBLE)] = FAILED
        fx[go] = f
        status[go] = st
        binding[go] = np.where(solved, _binding(y, owner, na), 0)
        t_ = sg.forces(x, f, v[go])
        t_[~solved] = np.nan
        tau[go] = t_
    return fx, tau, binding, status
