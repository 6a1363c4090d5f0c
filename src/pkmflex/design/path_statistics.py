"""The built-in statistics of one design along a path: the compiled pass, the exact route, and
the sweep's columns from them.

For each design and case, the compiled kernel ``design_chain`` evaluates every sample of the
path (joint coordinates, minimum-norm forces, d_alpha and their slopes per unit force at A), and
:func:`path_stats`, compiled loops over those outputs, reduces them to the built-in metrics:
validity (the count of invalid samples, the first one and its reason), the
largest |d_alpha| and |tau_j|, the minimum and mean of the maximum payload along +X and -X at A
(MODEL.md; the binding limit at the minimum), and the ranges of the strut lengths and slider
positions (:data:`STAT_NAMES`; :func:`stat_columns` makes them the sweep's columns).

The compiled pass decides the reach, the zero struts, the sliders on their columns and the
active struts within their telescopic ranges as :mod:`pkmflex.engine.poses` does; where it cannot
decide (a possibly singular ``J_a``, a non-finite value) it flags the design, which is then
evaluated again through :func:`pkmflex.engine.batches.evaluate`, whose checks are the definition
(:func:`exact_stats`). Both give the same row; the metrics are taken over the samples
where the model is defined (reason ``valid``, ``slider off column`` or ``strut out of
telescopic range``), NaN if there are none. The compiled functions call nothing outside this
file, and spell the reason codes as numbers, so that Numba's cache, keyed by this file alone,
stays valid (the codes are tested against validation's). For speed they are written out per
joint (a variable and a slot of the statistics per joint, strut and slider), for the joints of
:data:`COMPILED_JOINTS`, which the import checks against the machine description
(:func:`check_compiled_joints`); the layout of the statistics (:data:`STAT_NAMES`) and
everything at the Python level are built from the description.

The settings a sweep passes along (:class:`Limits`, :class:`Path`) are defined here too; the
registry of metrics, which builds on these statistics, is :mod:`pkmflex.design.metrics`.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np
from numba import njit, prange

from ..engine import inputs, poses
from ..engine.batches import evaluate
from ..model import errors
from ..model.errors import shown
from ..model.machine import JOINTS, N_SLIDERS, SLIDERS, STRUTS
from ..model.parameters import PARAMETER_NAMES
from ..robot.manipulator import Manipulator
from .fields import payload_limits

# -- layout of the per-design statistics ----------------------------------------------------------
#: The joints the compiled pass (:func:`_path_stats`, :func:`_reduce`) is written out for, one
#: variable or statistics slot per joint, strut and slider (the sliders' columns, the struts'
#: lengths and telescopic ranges, the forces' limits): unrolled for speed, so that it holds for
#: this machine only. :func:`check_compiled_joints` compares them with the machine description
#: at import.
COMPILED_SLIDERS = ("q1", "q2")
COMPILED_STRUTS = ("l1", "l2", "l3")
COMPILED_JOINTS = COMPILED_SLIDERS + COMPILED_STRUTS


def check_compiled_joints(joints, sliders, struts) -> None:
    """Raise ImportError unless the machine's ``joints``, ``sliders`` and ``struts`` are those
    the compiled pass is written out for (:data:`COMPILED_JOINTS`)."""
    given = tuple(joints), tuple(sliders), tuple(struts)
    if given != (COMPILED_JOINTS, COMPILED_SLIDERS, COMPILED_STRUTS):
        raise ImportError(
            "pkmflex.design.path_statistics: the compiled pass of the sweep's statistics "
            f"(_path_stats, _reduce) is written out for the joints {COMPILED_JOINTS} (sliders "
            f"{COMPILED_SLIDERS}, struts {COMPILED_STRUTS}); the machine description "
            f"(generated/machine.py) has the joints {given[0]} (sliders {given[1]}, struts "
            f"{given[2]}). The compiled pass must be regenerated or extended for this machine "
            "(its per-joint variables and statistics slots), and COMPILED_SLIDERS and "
            "COMPILED_STRUTS with it"
        )


check_compiled_joints(JOINTS, SLIDERS, STRUTS)

#: The statistics of one design, in the slots the compiled pass writes (:func:`_reduce`).
STAT_NAMES = (
    "n_suspect",
    "n_invalid",
    "first_invalid",
    "first_code",
    "max_abs_d_alpha",
    *(f"max_abs_tau_{j}" for j in JOINTS),
    "min_max_payload",
    "sum_max_payload",
    "binding_min",
    "min_max_payload_minus_x",
    "sum_max_payload_minus_x",
    "binding_min_minus_x",
    *(f"{s}_{e}" for s in STRUTS for e in ("min", "max")),
    *(f"{q}_{e}" for q in SLIDERS for e in ("min", "max")),
    "n_model",
)
S = {name: k for k, name in enumerate(STAT_NAMES)}
N_STATS = len(STAT_NAMES)

#: The limits a payload can hit, in the order of the binding index of the statistics.
LIMIT_NAMES = ("d_alpha",) + JOINTS

#: Units of the sweep's columns (parameters' units are those of
#: :data:`pkmflex.model.parameters.UNITS`).
UNITS = {
    "n_samples": "-",
    "n_invalid": "-",
    "first_invalid": "-",
    "max_abs_d_alpha": "rad",
    "peak_tau": "N",
    "min_max_payload": "N",
    "mean_max_payload": "N",
    "min_max_payload_minus_x": "N",
    "mean_max_payload_minus_x": "N",
    **{f"max_abs_tau_{j}": "N" for j in JOINTS},
    **{f"{s}_{e}": "m" for s in STRUTS for e in ("min", "max")},
    **{f"{q}_{e}": "m" for q in SLIDERS for e in ("min", "max", "stroke")},
}


# -- the compiled pass ----------------------------------------------------------------------------
@njit(inline="always", error_model="numpy")
def _limit(a, b, c, on, k, n_p, d_p, w_p, n_m, d_m, w_m, exc, fin):
    """One limit |a + b F| <= c of the payload F >= 0 along +X and -X: the running minimum of
    the load at which it binds, kept as a fraction num/den (den = |b|; den = 0: no bound) so
    that the minimum over the limits takes no division; ``exc``: the first limit exceeded at
    F = 0. The scalar form of :func:`pkmflex.motion.simulation.largest_load`."""
    free = (b == 0.0) | (not on)
    den = 0.0 if free else abs(b)
    sa = a if b > 0.0 else -a
    num_p = 1.0 if free else max(c - sa, 0.0)
    num_m = 1.0 if free else max(c + sa, 0.0)
    lt_p = num_p * d_p < n_p * den
    lt_m = num_m * d_m < n_m * den
    e = on & (abs(a) > c) & (exc < 0.0)
    return (
        num_p if lt_p else n_p,
        den if lt_p else d_p,
        k if lt_p else w_p,
        num_m if lt_m else n_m,
        den if lt_m else d_m,
        k if lt_m else w_m,
        k if e else exc,
        fin & (abs(a) < math.inf) & (abs(b) < math.inf),
    )


@njit(parallel=True, cache=True, error_model="numpy")
def _path_stats(
    p,
    q,
    cb,
    tau,
    tau_fx,
    d_alpha,
    d_alpha_fx,
    cond,
    bounds,
    limits,
    use,
    checks,
    F_p,
    W_p,
    F_m,
    W_m,
    flag,
    out,
):
    """The statistics ``out`` (N_STATS,) of one design from the kernel's outputs, ``(k, N)``
    arrays, in two loops. First, per sample (branch-free, so that the loop vectorizes): the
    payload along
    +X and -X with the index of its binding limit (``F_*``, ``W_*``, -1 for none), and ``flag``:
    the reason code (0 valid, 3 unreachable, 4 zero strut length, 5 slider off column, 8 strut
    out of telescopic range), or -1 where it takes the exact route to decide (a possibly
    singular J_a, a non-finite value).

    bounds : (9,) x_lo, x_hi (reach of both links), H - h, telescopic lower (3), upper (3) (m)
    limits : (9,) d_alpha_allow, tau_max (5), cond_max, STRUT_MIN, ALPHA_MAX
    use : (6,) bool, the limits that count: d_alpha, then the active actuators
    checks : (4,) bool, check the columns, then strut i's telescopic range (i = 1, 2, 3)
    F_p, W_p, F_m, W_m, flag : (N,) scratch
    """
    c0, c1, c2, c3, c4, c5 = limits[0], limits[1], limits[2], limits[3], limits[4], limits[5]
    cond_max2 = limits[6] * limits[6]
    strut_min, alpha_max = limits[7], limits[8]
    x_lo, x_hi, top = bounds[0], bounds[1], bounds[2]
    lo1, lo2, lo3, hi1, hi2, hi3 = bounds[3], bounds[4], bounds[5], bounds[6], bounds[7], bounds[8]
    u1, u2, u3, u4, u5 = use[1], use[2], use[3], use[4], use[5]
    ch0, ch1, ch2, ch3 = checks[0], checks[1], checks[2], checks[3]
    inf = math.inf
    for i in prange(p.shape[1]):
        x = p[0, i]
        l1, l2, l3 = q[2, i], q[3, i], q[4, i]
        # the order of validation: out of reach (|x - c_i| < L_i fails, or cos(beta_i) = 0),
        # a zero-length strut, then the feasibility checks; a length that overflowed, alpha
        # out of range, a possibly singular J_a (sqrt(condF(J_a^T J_a)) bounds cond2(J_a) from
        # above) or a non-finite value where the model is defined send the design to the
        # exact route
        reach = (x > x_lo) & (x < x_hi) & (cb[0, i] > 0.0) & (cb[1, i] > 0.0)
        short = ~((l1 > strut_min) & (l2 > strut_min) & (l3 > strut_min))
        big = ~((l1 < inf) & (l2 < inf) & (l3 < inf))
        model = reach & ~short & ~big
        n_p, d_p, w_p, n_m, d_m, w_m, exc, fin = 1.0, 0.0, -1.0, 1.0, 0.0, -1.0, -1.0, True
        n_p, d_p, w_p, n_m, d_m, w_m, exc, fin = _limit(
            d_alpha[0, i], d_alpha_fx[0, i], c0, True, 0.0, n_p, d_p, w_p, n_m, d_m, w_m, exc, fin
        )
        n_p, d_p, w_p, n_m, d_m, w_m, exc, fin = _limit(
            tau[0, i], tau_fx[0, i], c1, u1, 1.0, n_p, d_p, w_p, n_m, d_m, w_m, exc, fin
        )
        n_p, d_p, w_p, n_m, d_m, w_m, exc, fin = _limit(
            tau[1, i], tau_fx[1, i], c2, u2, 2.0, n_p, d_p, w_p, n_m, d_m, w_m, exc, fin
        )
        n_p, d_p, w_p, n_m, d_m, w_m, exc, fin = _limit(
            tau[2, i], tau_fx[2, i], c3, u3, 3.0, n_p, d_p, w_p, n_m, d_m, w_m, exc, fin
        )
        n_p, d_p, w_p, n_m, d_m, w_m, exc, fin = _limit(
            tau[3, i], tau_fx[3, i], c4, u4, 4.0, n_p, d_p, w_p, n_m, d_m, w_m, exc, fin
        )
        n_p, d_p, w_p, n_m, d_m, w_m, exc, fin = _limit(
            tau[4, i], tau_fx[4, i], c5, u5, 5.0, n_p, d_p, w_p, n_m, d_m, w_m, exc, fin
        )
        ex = exc >= 0.0
        F_p[i] = 0.0 if ex else n_p / d_p
        W_p[i] = exc if ex else w_p
        F_m[i] = 0.0 if ex else n_m / d_m
        W_m[i] = exc if ex else w_m
        off = ch0 & ~((q[0, i] >= 0.0) & (q[0, i] <= top) & (q[1, i] >= 0.0) & (q[1, i] <= top))
        tel = (
            (ch1 & ~((l1 >= lo1) & (l1 <= hi1)))
            | (ch2 & ~((l2 >= lo2) & (l2 <= hi2)))
            | (ch3 & ~((l3 >= lo3) & (l3 <= hi3)))
        )
        # validation's UNREACHABLE, ZERO_STRUT, OFF_COLUMN, TELESCOPIC
        code = 3.0 if ~reach else (4.0 if short else (5.0 if off else (8.0 if tel else 0.0)))
        suspect = (
            (abs(p[2, i]) > alpha_max)
            | (reach & big)
            | (model & ~((cond[0, i] <= cond_max2) & fin))
        )
        flag[i] = -1.0 if suspect else code
    # then the reduction (:func:`_reduce`)
    _reduce(q, tau, d_alpha, F_p, W_p, F_m, W_m, flag, out)


@njit(cache=True, error_model="numpy")
def _reduce(q, tau, d_alpha, F_p, W_p, F_m, W_m, flag, out):
    """The statistics (N_STATS,) of one design from its samples, in one loop of independent
    running extrema (see :data:`STAT_NAMES`), over the samples where the model is defined; the
    metrics are left NaN if any sample is flagged -1 (the exact route then computes them)."""
    n = q.shape[1]
    n_model = 0
    inf = math.inf
    for k in range(out.shape[0]):
        out[k] = math.nan
    n_sus, n_inv, first, code = 0, 0, -1, 0.0
    mda, t0, t1, t2, t3, t4 = 0.0, 0.0, 0.0, 0.0, 0.0, 0.0
    b_p, w_p, s_p, b_m, w_m, s_m = inf, -1.0, 0.0, inf, -1.0, 0.0
    l1lo, l1hi, l2lo, l2hi, l3lo, l3hi = inf, -inf, inf, -inf, inf, -inf
    q1lo, q1hi, q2lo, q2hi = inf, -inf, inf, -inf
    for i in range(n):
        f = flag[i]
        if f < 0.0:
            n_sus += 1
            continue
        if f > 0.0:
            n_inv += 1
            if first < 0:
                first, code = i, f
            if f == 3.0 or f == 4.0:
                continue  # unreachable, zero strut: no values
        n_model += 1
        mda = max(mda, abs(d_alpha[0, i]))
        t0 = max(t0, abs(tau[0, i]))
        t1 = max(t1, abs(tau[1, i]))
        t2 = max(t2, abs(tau[2, i]))
        t3 = max(t3, abs(tau[3, i]))
        t4 = max(t4, abs(tau[4, i]))
        s_p += F_p[i]
        s_m += F_m[i]
        if F_p[i] < b_p:
            b_p, w_p = F_p[i], W_p[i]
        if F_m[i] < b_m:
            b_m, w_m = F_m[i], W_m[i]
        l1lo, l1hi = min(l1lo, q[2, i]), max(l1hi, q[2, i])
        l2lo, l2hi = min(l2lo, q[3, i]), max(l2hi, q[3, i])
        l3lo, l3hi = min(l3lo, q[4, i]), max(l3hi, q[4, i])
        q1lo, q1hi = min(q1lo, q[0, i]), max(q1hi, q[0, i])
        q2lo, q2hi = min(q2lo, q[1, i]), max(q2hi, q[1, i])
    out[0], out[1], out[2], out[3] = n_sus, n_inv, first, code
    out[26] = n_model
    if n_sus > 0 or n_model == 0:
        return
    out[4], out[5], out[6], out[7], out[8], out[9] = mda, t0, t1, t2, t3, t4
    out[10], out[11], out[12] = b_p, s_p, (w_p if b_p < inf else -1.0)
    out[13], out[14], out[15] = b_m, s_m, (w_m if b_m < inf else -1.0)
    out[16], out[17], out[18], out[19], out[20], out[21] = l1lo, l1hi, l2lo, l2hi, l3lo, l3hi
    out[22], out[23], out[24], out[25] = q1lo, q1hi, q2lo, q2hi


def path_stats(bufs, p, bounds, limits, use, checks, scratch, out) -> None:
    """The statistics (N_STATS,) of one design into ``out``, from the kernel's outputs
    ``bufs`` = (q, cb, tau, tau_fx, d_alpha, d_alpha_fx, cond), ``(k, N)`` each; ``scratch``:
    five (N,) arrays."""
    _path_stats(p, *bufs, bounds, limits, use, checks, *scratch, out)


# -- the settings of a sweep ----------------------------------------------------------------------
@dataclass(frozen=True)
class Limits:
    """Limits and checks of a sweep (SI units).

    d_alpha_allow : allowable |d_alpha| of the payload (rad)
    tau_max : actuator force limits (N), one per joint, joint order
    cond_max : threshold on cond(J_a) above which a sample is singular
    check_columns, check_struts : count a slider off its column, an active strut outside its
        telescopic range, as an invalid sample
    """

    d_alpha_allow: float
    tau_max: tuple
    cond_max: float = poses.COND_MAX
    check_columns: bool = True
    check_struts: bool = True

    def vector(self) -> np.ndarray:
        return np.array(
            [
                self.d_alpha_allow,
                *self.tau_max,
                self.cond_max,
                poses.STRUT_MIN,
                poses.ALPHA_MAX,
            ]
        )


@dataclass(frozen=True)
class Path:
    """A sampled path as the kernels take it: ``(3, N)`` float64 C arrays."""

    p: np.ndarray
    pdot: np.ndarray
    pddot: np.ndarray
    f_ext: np.ndarray

    @property
    def n(self) -> int:
        return int(self.p.shape[1])

    @classmethod
    def from_arrays(cls, p, pdot, pddot, f_ext=None) -> Path:
        arrays = []
        for name, a in (("p", p), ("pdot", pdot), ("pddot", pddot)):
            a = np.asarray(inputs.real_array(name, a), dtype=np.float64)
            if a.ndim != 2 or a.shape[1] != 3:
                raise ValueError(f"the trajectory's {name} must have shape (N, 3), got {a.shape}")
            arrays.append(a)
        n = arrays[0].shape[0]
        if n == 0:
            raise ValueError("the trajectory has no samples")
        if any(a.shape[0] != n for a in arrays):
            raise ValueError("the trajectory's p, pdot and pddot differ in length")
        for name, a in zip(("p", "pdot", "pddot"), arrays):
            bad = ~np.isfinite(a).all(axis=1)
            if bad.any():
                raise ValueError(
                    f"the trajectory's {name} is not finite at sample {int(np.argmax(bad))}"
                )
        if not (np.abs(arrays[0][:, 2]) <= poses.ALPHA_MAX).all():
            raise ValueError(f"the trajectory's alpha exceeds {poses.ALPHA_MAX:g} rad")
        F = (
            np.zeros(3)
            if f_ext is None
            else np.asarray(inputs.real_array("f_ext", f_ext), dtype=np.float64)
        )
        if F.shape != (3,) or not np.isfinite(F).all():
            raise ValueError(f"f_ext must be a finite wrench (Fx, Fy, Mz) (3,), got {shown(f_ext)}")
        return cls(
            *(np.ascontiguousarray(a.T) for a in arrays),
            np.ascontiguousarray(np.broadcast_to(F[:, None], (3, n))),
        )


def design_bounds(values: np.ndarray) -> np.ndarray:
    """(D, 9) per design: the reach interval of x (both links), H - h and the telescopic
    ranges, from parameter rows (D, 36); the bounds :func:`path_stats` checks against."""
    k = {n: i for i, n in enumerate(PARAMETER_NAMES)}
    v = values
    up = np.column_stack([v[:, k[f"{s}1"]] for s in STRUTS])
    low = np.column_stack([v[:, k[f"{s}2"]] for s in STRUTS])
    # as the runtime's reach check (pkmflex.posecodes): |x - c_i| < L_i for both links
    return np.column_stack(
        [
            v[:, k["d"]] / 2 - v[:, k["L2"]],
            -v[:, k["d"]] / 2 + v[:, k["L1"]],
            v[:, k["H"]] - v[:, k["h"]],
            np.maximum(up, low),
            up + low,
        ]
    )


# -- the exact path -------------------------------------------------------------------------------
def design_samples(robot, path: Path, limits: Limits) -> tuple:
    """``(model, checked)``: the ``design`` quantity of ``robot`` along ``path`` through
    :func:`pkmflex.engine.batches.evaluate`, masked, without the column and strut checks (where
    the model is defined) and with those of ``limits`` (the samples' reasons)."""
    given = {"pdot": path.pdot.T, "pddot": path.pddot.T, "f_ext": path.f_ext.T}
    model = evaluate(
        robot, "design", path.p.T, "mask", check_columns=False, check_struts=False, **given
    )
    checked = evaluate(
        robot,
        "design",
        path.p.T,
        "mask",
        check_columns=limits.check_columns,
        check_struts=limits.check_struts,
        **given,
    )
    return model, checked


def exact_stats(params, actuators, path: Path, limits: Limits, out: np.ndarray) -> dict:
    """The statistics of one design through :func:`pkmflex.engine.batches.evaluate` (the checks'
    definition); writes ``out`` (N_STATS,) as :func:`_path_stats` does and returns the
    per-sample values (NaN where the model is not defined) with the reason codes."""
    robot = design_machine(params, actuators, limits.cond_max)
    model, checked = design_samples(robot, path, limits)
    code = checked.report.code
    ok = model.valid
    v = model.value
    out[:] = np.nan
    out[S["n_suspect"]] = 0
    bad = np.flatnonzero(code != poses.VALID)
    out[S["n_invalid"]] = bad.size
    out[S["first_invalid"]] = bad[0] if bad.size else -1
    out[S["first_code"]] = code[bad[0]] if bad.size else 0
    out[S["n_model"]] = int(ok.sum())
    if ok.any():
        active = robot._active > 0
        out[S["max_abs_d_alpha"]] = np.max(np.abs(v["d_alpha"][ok]))
        for j, name in enumerate(JOINTS):
            out[S[f"max_abs_tau_{name}"]] = np.max(np.abs(v["tau"][ok, j]))
        a = np.column_stack([v["d_alpha"], v["tau"]])[ok]
        b = np.column_stack([v["d_alpha_fx"], v["tau_fx"]])[ok]
        for tag, direction in (("", +1), ("_minus_x", -1)):
            F, names = payload_limits(a, b, active, limits.d_alpha_allow, limits.tau_max, direction)
            m = int(np.argmin(F))
            out[S["min_max_payload" + tag]] = F[m]
            out[S["sum_max_payload" + tag]] = F.sum()
            out[S["binding_min" + tag]] = -1 if names[m] == "none" else LIMIT_NAMES.index(names[m])
        q = v["q"][ok]
        for r, name in enumerate(JOINTS):  # the sliders, then the struts
            out[S[f"{name}_min"]], out[S[f"{name}_max"]] = q[:, r].min(), q[:, r].max()
    return {"robot": robot, "values": v, "model_valid": ok, "code": code}


def design_machine(params, actuators, cond_max, machine=None) -> Manipulator:
    """The machine of a design (``params``, or a machine of the family ``machine``, with
    ``actuators`` and ``cond_max``), without the consistency warnings (a sweep reports its
    designs' strut and column ranges itself)."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", errors.PkmflexWarning)
        return Manipulator(params, actuators=actuators, cond_max=cond_max, machine=machine)


# -- rows -----------------------------------------------------------------------------------------
def stat_columns(stats: np.ndarray, active: np.ndarray, n: int) -> dict:
    """Built-in columns from the statistics (D, N_STATS) of one case, ``n`` samples each."""
    s = stats
    nm = s[:, S["n_model"]]
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = np.where(nm > 0, s[:, S["sum_max_payload"]] / nm, np.nan)
        mean_neg = np.where(nm > 0, s[:, S["sum_max_payload_minus_x"]] / nm, np.nan)
    names = np.array(("none",) + LIMIT_NAMES + ("",), dtype=object)

    def binding(col):
        k = s[:, S[col]]
        idx = np.where(np.isnan(k), len(names) - 1, k + 1).astype(int)
        return names[idx].astype(str)

    def count(col, missing):  # NaN for a design that is no machine
        return np.nan_to_num(s[:, S[col]], nan=missing).astype(np.int64)

    first_code = count("first_code", 0)
    cols = {
        "n_samples": np.full(s.shape[0], n, dtype=np.int64),
        "n_invalid": count("n_invalid", 0),
        "first_invalid": count("first_invalid", -1),
        "first_reason": np.where(first_code > 0, np.asarray(poses.REASONS)[first_code], "").astype(
            str
        ),
        "max_abs_d_alpha": s[:, S["max_abs_d_alpha"]],
    }
    taus = []
    for j, name in enumerate(JOINTS):
        v = s[:, S[f"max_abs_tau_{name}"]] if active[j] else np.full(s.shape[0], np.nan)
        cols[f"max_abs_tau_{name}"] = v
        if active[j]:
            taus.append(v)
    cols["peak_tau"] = np.max(np.column_stack(taus), axis=1)
    cols["min_max_payload"] = s[:, S["min_max_payload"]]
    cols["mean_max_payload"] = mean
    cols["binding_min_payload"] = binding("binding_min")
    cols["min_max_payload_minus_x"] = s[:, S["min_max_payload_minus_x"]]
    cols["mean_max_payload_minus_x"] = mean_neg
    cols["binding_min_payload_minus_x"] = binding("binding_min_minus_x")
    for j, s_name in enumerate(STRUTS, N_SLIDERS):
        for e in ("min", "max"):
            key = f"{s_name}_{e}"
            cols[key] = s[:, S[key]] if active[j] else np.full(s.shape[0], np.nan)
    for q in SLIDERS:
        cols[f"{q}_min"], cols[f"{q}_max"] = s[:, S[f"{q}_min"]], s[:, S[f"{q}_max"]]
        cols[f"{q}_stroke"] = cols[f"{q}_max"] - cols[f"{q}_min"]
    return cols
