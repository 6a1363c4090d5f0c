"""Input and pose checks shared by every entry point of :class:`~pkmflex.Manipulator`.

Inputs are converted to float64 batches. Each sample then gets a reason code (:data:`REASONS`,
0 = valid), the input and pose checks emitted with the kernels (the public API's row kernels
compute them as they go, the other kernels' chunks get them in one compiled pass; see
:mod:`pkmflex.engine.poses`), in this order, the first failing check giving the reason:

1. ``non-finite input``: a NaN or inf in the pose, rates, accelerations or wrench;
2. ``alpha out of range``: ``|alpha| > ALPHA_MAX`` (1e6 rad), beyond which the kernels' sine
   and cosine lose accuracy;
3. ``unreachable``: ``|x - c_i| >= L_i`` for link i (c_1 = -d/2, c_2 = +d/2);
4. ``zero strut length``: ``l_i <= STRUT_MIN`` for a strut i (B on top of E_i);
5. ``slider off column``: ``q_i`` outside ``[0, H - h]`` (only when the column check is on);
6. ``singular``: ``cond2(J_a) > cond_max`` (only where the active Jacobian is inverted, and in
   :meth:`Manipulator.check_poses`);
7. ``non-finite result``: a kernel output is NaN or inf although the checks above passed (or
   the geometry overflowed, |p| beyond ~1e154 m);
8. ``strut out of telescopic range`` (code 8): checked right after the columns, only when that
   check is on (``Manipulator(..., check_struts=True)``, and always in the workspace maps and
   design sweeps): an active strut i whose length ``l_i`` lies outside
   ``[max(l_i1, l_i2), l_i1 + l_i2]``, the range its two parts can span. The paper's own strut 3
   is outside it along the paper's path, so the check is off by default and the paper's results
   stay the defaults.
9. ``free direction`` (code 9): the stiffness model's name for check 6
   (:meth:`Manipulator.compliance`, :meth:`Manipulator.deflection`,
   :meth:`Manipulator.stiffness_forces`): the active chains do not constrain all three
   directions of the platform, so its compliance is unbounded.
10. ``singular mass matrix`` (code 10): ``condF(M) > cond_max`` (only where M is inverted, the
    forward dynamics); checked before 7.

11. ``infeasible`` (code 11): under a force distribution that keeps every force within its
    limit (``"min-deformation"``, ``"min-max-force"``), no balancing force does
    (``min max_j |tau_j| / tau_max_j > 1``); checked before 7.

Codes 8-11 come after the original seven so that those keep their numbers.

By default the first bad sample raises :class:`InvalidSampleError` (a ``ValueError``) naming the
argument, the index, the pose and the reason; in mask mode the codes are returned as a
:class:`PoseReport`.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
from numba import njit

from ..generated.chain import pose_codes as pose_codes
from ..model import machine
from . import validity

#: Not a reason: a sample whose outputs the chunk loop confirms (it becomes 0 or a reason there).
TO_CONFIRM = machine.REASON_CODES["TO_CONFIRM"]

#: Default threshold on cond(J_a) above which a pose counts as singular.
COND_MAX = 1.0e8

#: Strut lengths at or below this (m) count as zero (the strut direction is undefined).
STRUT_MIN = 1.0e-12

#: Largest |alpha| (rad) accepted: the kernels' range reduction of sin/cos is exact to 1 ulp up
#: to about 1.6e6 rad and degrades beyond (1e-9 absolute at 1e7 rad).
ALPHA_MAX = 1.0e6

#: Reason codes: ``REASONS[code]``; code 0 is a valid sample.
REASONS = (
    "valid",
    "non-finite input",
    "alpha out of range",
    "unreachable",
    "zero strut length",
    "slider off column",
    "singular",
    "non-finite result",
    "strut out of telescopic range",
    "free direction",
    "singular mass matrix",
    "infeasible",
)
(
    VALID,
    NONFINITE,
    ALPHA_RANGE,
    UNREACHABLE,
    ZERO_STRUT,
    OFF_COLUMN,
    SINGULAR,
    BAD_RESULT,
    TELESCOPIC,
    FREE,
    SINGULAR_MASS,
    INFEASIBLE,
) = range(len(REASONS))


@dataclass(frozen=True)
class PoseReport:
    """Which samples of a batch are valid, and why the others are not.

    Attributes
    ----------
    valid : (N,) bool
        True where the sample passed every check (N = 1 for a single sample).
    code : (N,) int8
        Reason code per sample, an index into :data:`REASONS` (0 = valid).
    counts : dict of str to int
        Number of samples per reason, for the reasons that occur (never ``"valid"``).
    first : str or None
        Full message for the first invalid sample (index, pose, reason with numbers), or None.
    """

    valid: np.ndarray
    code: np.ndarray
    counts: dict
    first: str | None = None

    @property
    def reasons(self) -> np.ndarray:
        """(N,) str: the reason name of each sample (``"valid"`` where valid)."""
        return np.asarray(REASONS)[self.code]

    @property
    def n_invalid(self) -> int:
        return int(self.valid.size - np.count_nonzero(self.valid))

    def __bool__(self):
        """True when every sample is valid."""
        return self.n_invalid == 0


@dataclass(frozen=True)
class Masked:
    """Result of a :class:`~pkmflex.Manipulator` method called with ``on_invalid="mask"``.

    Attributes
    ----------
    value
        What the method returns by default (array or result object), with NaN in every
        output of an invalid sample.
    report : PoseReport
        Which samples are valid, their reasons and the count per reason.
    """

    value: object
    report: PoseReport

    @property
    def valid(self) -> np.ndarray:
        return self.report.valid

    @property
    def counts(self) -> dict:
        return self.report.counts


# -- per-sample reason codes ------------------------------------------------------------------
def _set(code, bad, reason):
    """Give ``reason`` to the samples in ``bad`` that have no reason yet (in place)."""
    if bad.any():  # the common all-valid case stays cheap
        code[bad & (code == VALID)] = reason


def telescopic_range(params, desc=machine.PAPER):
    """(lower (n_struts,), upper (n_struts,)): the lengths (m) each strut of the machine
    ``desc`` can span, ``[max(l_i1, l_i2), l_i1 + l_i2]``."""
    upper = np.array([getattr(params, f"{s}1") for s in desc.STRUTS])
    lower = np.array([getattr(params, f"{s}2") for s in desc.STRUTS])
    return np.maximum(upper, lower), upper + lower


def active_cond_estimate(J, active):
    """Upper estimate ``sqrt(condF(J_a^T J_a)) >= cond2(J_a)`` per sample, vectorized.

    J : (3 n_joints, N) row-major n_joints x 3 Jacobians (the kernels' layout); active :
    (n_joints,) 0/1 weights.
    Returns (N,); inf where J_a^T J_a is exactly singular, NaN where J is not finite.
    """
    Jr = J.reshape(len(active), machine.N_POSE, -1)[np.asarray(active) > 0]  # (k, 3, N)
    N = np.einsum("rin,rjn->ijn", Jr, Jr)  # (3, 3, N) = J_a^T J_a
    a, b, c = N[0, 0], N[0, 1], N[0, 2]
    d, e, f = N[1, 1], N[1, 2], N[2, 2]
    # cofactors of the symmetric N (its adjugate)
    A, B, C = d * f - e * e, c * e - b * f, b * e - c * d
    D, E, F = a * f - c * c, b * c - a * e, a * d - b * b
    det = a * A + b * B + c * C
    normN = np.sqrt(a * a + d * d + f * f + 2.0 * (b * b + c * c + e * e))
    normAdj = np.sqrt(A * A + D * D + F * F + 2.0 * (B * B + C * C + E * E))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.sqrt(normN * normAdj / np.abs(det))


def exact_cond(J, active):
    """cond2(J_a) per sample by SVD; J (3 n_joints, M) as in :func:`active_cond_estimate`."""
    Ja = J.T.reshape(-1, len(active), machine.N_POSE)[:, np.asarray(active) > 0, :]
    finite = np.isfinite(Ja).all(axis=(1, 2))
    c = np.full(Ja.shape[0], np.inf)
    if finite.any():
        with np.errstate(all="ignore"):
            c[finite] = np.linalg.cond(Ja[finite])
    return c


def singular_codes(cond_est, jacobian_of, active, cond_max, code, reason=SINGULAR):
    """Mark samples with cond2(J_a) > cond_max (in place); return ``(code, {index: cond})``.

    ``cond_est`` (N,) is an upper estimate of cond2(J_a); samples above ``cond_max`` are
    confirmed with the exact condition number of ``jacobian_of(indices) -> (3 n_joints, M)``.
    ``reason``: the code they get (``SINGULAR``, or ``FREE`` for the stiffness model).
    """
    if not np.isfinite(cond_max):
        return code, {}
    suspect = np.flatnonzero(~(cond_est <= cond_max) & (code == VALID))
    if suspect.size == 0:
        return code, {}
    c = exact_cond(jacobian_of(suspect), active)
    bad = ~(c <= cond_max)
    code[suspect[bad]] = reason
    return code, dict(zip(suspect[bad].tolist(), c[bad].tolist()))


def mass_codes(cond_M, cond_max, code):
    """Mark samples with ``condF(M) > cond_max`` (in place); return ``(code, {index: cond})``.

    ``cond_M`` (N,): the Frobenius condition number of the mass matrix, an upper bound of
    cond2(M); NaN or inf (an exactly singular M) counts as singular.
    """
    if not np.isfinite(cond_max):
        return code, {}
    bad = np.flatnonzero(~(cond_M <= cond_max) & (code == VALID))
    code[bad] = SINGULAR_MASS
    return code, dict(zip(bad.tolist(), cond_M[bad].tolist()))


def infeasible_codes(code, ratio):
    """Mark samples whose least force ratio ``min max_j |tau_j| / tau_max_j`` (N,) exceeds 1
    (no balancing force within the limits) as infeasible (in place); return ``code``."""
    _set(code, ratio > 1.0, INFEASIBLE)
    return code


# -- reporting --------------------------------------------------------------------------------
def pose_text(P, i):
    x, y, a = P[:, i]
    return f"p = ({x:.6g}, {y:.6g}, {a:.6g})"


def describe(
    params,
    P,
    i,
    code,
    q=None,
    conds=None,
    cond_max=COND_MAX,
    what=None,
    struts=None,
    ratio=None,
    desc=machine.PAPER,
):
    """The reason of sample ``i``, with the numbers that make it so (``struts``: the
    (n_struts,) bool of struts checked against their telescopic range, None for all;
    ``ratio``: the least force ratio of a constrained force distribution; ``desc``: the
    machine's description)."""
    r = int(code[i])
    if r == INFEASIBLE:
        least = (
            ""
            if ratio is None
            else (
                f" (the least max_j |tau_j| / tau_max_j of the balancing forces is {ratio:.6g}:"
                f" limits {ratio:.6g} times as large would just fit)"
            )
        )
        return f"infeasible: no distribution of the forces within tau_max{least}"
    if r == ALPHA_RANGE:
        return f"alpha out of range: |alpha| = {abs(P[2, i]):.6g} rad > {ALPHA_MAX:.6g} rad"
    if r == UNREACHABLE:
        for k, (c, L) in enumerate(((-params.d / 2, params.L1), (params.d / 2, params.L2)), 1):
            off = abs(P[0, i] - c)
            if not off < L:
                return f"unreachable: |x - c{k}| = {off:.6g} m >= L{k} = {L:.6g} m"
        return "unreachable: a link is within rounding of its full extension (cos(beta) = 0)"
    if r == ZERO_STRUT and q is not None:
        k = int(np.argmin(q[desc.N_SLIDERS :, i]))
        return f"strut l{k + 1} has zero length ({q[2 + k, i]:.3g} m)"
    if r == OFF_COLUMN and q is not None:
        top = params.H - params.h
        k = 0 if not (0.0 <= q[0, i] <= top) else 1
        return (
            f"slider off column: q{k + 1} = {q[k, i]:.6g} m outside [0, H - h] = [0, {top:.6g}] m"
        )
    if r == TELESCOPIC and q is not None:
        lo, hi = telescopic_range(params, desc)
        out = [
            k
            for k in range(desc.N_STRUTS)
            if (struts is None or struts[k]) and not lo[k] <= q[desc.N_SLIDERS + k, i] <= hi[k]
        ]
        k = out[0] if out else 0
        s = k + 1
        return (
            f"strut out of telescopic range: l{s} = {q[2 + k, i]:.6g} m outside "
            f"[max(l{s}1, l{s}2), l{s}1 + l{s}2] = [{lo[k]:.6g}, {hi[k]:.6g}] m"
        )
    if r == SINGULAR and conds is not None and i in conds:
        return f"singular active Jacobian: cond(J_a) = {conds[i]:.3g} > {cond_max:.3g}"
    if r == FREE and conds is not None and i in conds:
        return (
            f"free direction: the active chains do not constrain all three directions of "
            f"the platform (cond(J_a) = {conds[i]:.3g} > {cond_max:.3g}), its compliance "
            "is unbounded"
        )
    if r == SINGULAR_MASS and conds is not None and i in conds:
        return (
            f"singular mass matrix: condF(M) = {conds[i]:.3g} > {cond_max:.3g}; the "
            "inertia cannot be inverted at this pose"
        )
    if r == BAD_RESULT:
        if q is not None and not np.isfinite(q[:, i]).all():
            return "inverse kinematics is not finite: pose too far from the machine"
        return f"{what or 'result'} is not finite: degenerate pose"
    return REASONS[r]


def report(code, message=None) -> PoseReport:
    """A :class:`PoseReport` from reason codes (N,)."""
    valid = code == VALID
    counts = {}
    if not valid.all():
        hist = np.bincount(code, minlength=len(REASONS))
        counts = {REASONS[r]: int(hist[r]) for r in range(1, len(REASONS)) if hist[r]}
    return PoseReport(valid=valid, code=code, counts=counts, first=message)


def first_invalid(code) -> int | None:
    """Index of the first sample with a reason (code != 0), or None."""
    if not code.any():  # the common case, without a temporary
        return None
    return int(np.argmax(code != VALID))


def invalid_message(P, i, reason, index=None):
    """Message for column ``i`` of ``P``, numbered ``index`` in the whole batch (default i)."""
    return f"invalid pose at sample {i if index is None else index} ({pose_text(P, i)}): {reason}"


# -- the limits of the emitted pose checks ----------------------------------------------------
def limits(params, alpha_max, strut_min, columns, struts, cond_max=math.inf, desc=machine.PAPER):
    """:func:`_limits`, remembered per setting (``struts``: None or an (n_struts,) bool
    array; ``desc``: the machine's description, whose slots ``lim`` has)."""
    key = None if struts is None else tuple(bool(s) for s in struts)
    return _limits(params, alpha_max, strut_min, bool(columns), key, float(cond_max), desc)


@functools.lru_cache(maxsize=64)
def _limits(params, alpha_max, strut_min, columns, struts, cond_max, desc):
    """The float vector of the pose checks (``lim``, slots named by ``machine.POSE_LIMITS``): the
    reach interval of x, ``alpha_max``,
    ``strut_min``, ``H - h``, 1.0 with the column check (0.0 without), the telescopic ranges of
    struts 1-3 (lower, upper; ``[-inf, inf]`` for a strut not checked, which every length that
    passes the finiteness check before it meets); the ``cond_max`` above which a row kernel
    flags a sample's condition estimate for the exact check (inf: no singularity check); and the
    small-deformation limits of :mod:`pkmflex.engine.validity`, ``D_ALPHA_MAX``, the reciprocals of
    the struts' scales and ``STRAIN_MAX``, beyond which the deformation kernel flags a sample."""

    at = desc.slot
    v = np.empty(len(desc.POSE_LIMITS))
    v[at("x_min")], v[at("x_max")] = params.d / 2 - params.L2, -params.d / 2 + params.L1
    v[at("alpha_max")], v[at("strut_min")] = alpha_max, strut_min
    v[at("column_top")] = params.H - params.h
    v[at("columns")] = 1.0 if columns else 0.0
    inv_scale = validity.inverse_strut_scale(params, desc.STRUTS)
    for i, s in enumerate(desc.STRUTS):
        a, b = getattr(params, f"{s}1"), getattr(params, f"{s}2")  # upper and lower part (m)
        on = struts is not None and struts[i]
        v[at(f"{s}_lo")] = max(a, b) if on else -np.inf
        v[at(f"{s}_hi")] = a + b if on else np.inf
        v[at(f"{s}_inv_scale")] = inv_scale[i]
    v[at("cond_max")] = cond_max
    v[at("d_alpha_max")] = validity.D_ALPHA_MAX
    v[at("strain_max")] = validity.STRAIN_MAX
    v.flags.writeable = False  # shared by every call with the same setting
    return v


@njit(cache=True, error_model="numpy")
def singular_candidates(cond, cond_max, code):
    """The samples still valid (``code`` 0) whose ``sqrt(cond)`` exceeds ``cond_max`` or is NaN.

    Parameters
    ----------
    cond : (m,) condF(J_a^T J_a), which bounds cond2(J_a)^2 from above
    cond_max : float
    code : (m,) int8 reason codes
    """
    suspects = 0
    for j in range(code.shape[0]):
        suspects += (code[j] == 0) & (not (math.sqrt(cond[j]) <= cond_max))
    return suspects
