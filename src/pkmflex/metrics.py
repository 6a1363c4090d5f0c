"""What a design sweep reports per design and machine: a registry of metrics, and the one pass
over a path that computes the built-in ones.

For each design and case, the compiled kernel ``design_chain`` evaluates every sample of the
path (joint coordinates, minimum-norm forces, d_alpha and their slopes per unit force at A), and
:func:`_path_stats`, a compiled loop over those outputs, reduces them to the built-in metrics
in the same pass: validity (the count of invalid samples, the first one and its reason), the
largest |d_alpha| and |tau_j|, the minimum and mean of the maximum payload along +X and -X at A
(MODEL.md; the binding limit at the minimum), and the ranges of the strut lengths and slider
positions.

The compiled pass decides exactly the two feasibility checks, the sliders on their columns and
the active struts within their telescopic ranges; for the model's own failures (a pose out of
reach, a zero strut, a possibly singular ``J_a``, a non-finite value) it only flags the design,
which is then evaluated again through :func:`pkmflex.batches.evaluate`, whose checks are the
definition (:func:`exact_stats`). Both give the same row; the metrics are taken over the samples
where the model is defined (reason ``valid``, ``slider off column`` or ``strut out of
telescopic range``), NaN if there are none.

Metrics beyond the built-in ones are registered with :func:`register_metric`: a function of a
:class:`PathContext` (the design's :class:`~pkmflex.Manipulator`, the path and the per-sample
values) returning named numbers; they run per design in Python, after the compiled pass.
"""

from __future__ import annotations

import math
import warnings
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np
from numba import njit

from . import validation
from .batches import evaluate
from .manipulator import JOINTS, PAPER_CASES, Manipulator
from .parameters import PARAMETER_NAMES

# -- layout of the per-design statistics --------------------------------------------------------
STAT_NAMES = (
    "n_suspect", "n_invalid", "first_invalid", "first_code", "max_abs_d_alpha",
    "max_abs_tau_q1", "max_abs_tau_q2", "max_abs_tau_l1", "max_abs_tau_l2", "max_abs_tau_l3",
    "min_max_payload", "sum_max_payload", "binding_min", "min_max_payload_minus_x",
    "sum_max_payload_minus_x", "binding_min_minus_x",
    "l1_min", "l1_max", "l2_min", "l2_max", "l3_min", "l3_max",
    "q1_min", "q1_max", "q2_min", "q2_max", "n_model",
)
S = {name: k for k, name in enumerate(STAT_NAMES)}
N_STATS = len(STAT_NAMES)

#: The limits a payload can hit, in the order of the binding index of the statistics.
LIMIT_NAMES = ("d_alpha",) + JOINTS

#: Units of the sweep's columns (parameters' units are those of :data:`pkmflex.parameters.UNITS`).
UNITS = {"n_samples": "-", "n_invalid": "-", "first_invalid": "-", "max_abs_d_alpha": "rad",
         "peak_tau": "N", "min_max_payload": "N", "mean_max_payload": "N",
         "min_max_payload_minus_x": "N", "mean_max_payload_minus_x": "N",
         **{f"max_abs_tau_{j}": "N" for j in JOINTS},
         **{f"l{i}_{e}": "m" for i in (1, 2, 3) for e in ("min", "max")},
         **{f"q{i}_{e}": "m" for i in (1, 2) for e in ("min", "max", "stroke")}}


# -- the compiled pass ----------------------------------------------------------------------------
@njit(cache=True, error_model="numpy")
def _payload(a, b, c, use, direction):
    """Largest F >= 0 with |a_k + direction b_k F| <= c_k for the used k, and the binding index:
    the scalar form of :func:`pkmflex.simulation.largest_load` (-1 where F is infinite)."""
    best = math.inf
    which = -1
    exceeded = -1
    for k in range(a.shape[0]):
        if not use[k]:
            continue
        bk = direction * b[k]
        if abs(a[k]) > c[k] and exceeded < 0:
            exceeded = k
        if bk != 0.0:
            f = (c[k] - a[k] * (1.0 if bk > 0.0 else -1.0)) / abs(bk)
            if f < 0.0:
                f = 0.0
            if f < best:
                best = f
                which = k
    if exceeded >= 0:
        return 0.0, exceeded
    return best, which


@njit(cache=True, error_model="numpy")
def _path_stats(p, q, cb, tau, tau_fx, d_alpha, d_alpha_fx, cond, bounds, limits, use,
                checks, out):
    """Reduce one design's per-sample kernel outputs (``(k, N)`` arrays) into ``out`` (N_STATS,).

    bounds : (9,) x_lo, x_hi (reach of both links), H - h, telescopic lower (3) and upper (3)
    limits : (9,) d_alpha_allow, tau_max (5), cond_max, STRUT_MIN, ALPHA_MAX
    use : (6,) bool, the limits that count (d_alpha and the active actuators)
    checks : (5,) bool, check the columns, then strut i against its range (i = 1, 2, 3), and
        whether strut checks are on at all (index 4, unused here)
    """
    n = p.shape[1]
    for k in range(N_STATS):
        out[k] = math.nan
    n_suspect = 0
    n_invalid = 0
    first = -1
    first_code = 0
    max_da = 0.0
    max_tau = np.zeros(5)
    min_pay, sum_pay, bind_min = math.inf, 0.0, -1
    min_neg, sum_neg, bind_neg = math.inf, 0.0, -1
    lmin = np.full(3, math.inf)
    lmax = np.full(3, -math.inf)
    qmin = np.full(2, math.inf)
    qmax = np.full(2, -math.inf)
    a = np.empty(6)
    b = np.empty(6)
    c = np.empty(6)
    c[0] = limits[0]
    for j in range(5):
        c[1 + j] = limits[1 + j]
    cond_max, strut_min, alpha_max = limits[6], limits[7], limits[8]
    for i in range(n):
        x = p[0, i]
        suspect = not (x > bounds[0] and x < bounds[1]) or not (abs(p[2, i]) <= alpha_max)
        suspect = suspect or not (cb[0, i] > 0.0 and cb[1, i] > 0.0)
        for r in range(3):
            length = q[2 + r, i]
            if not (length > strut_min and length < math.inf):
                suspect = True
        if not (math.sqrt(cond[0, i]) <= cond_max):
            suspect = True
        a[0] = d_alpha[0, i]
        b[0] = d_alpha_fx[0, i]
        for j in range(5):
            a[1 + j] = tau[j, i]
            b[1 + j] = tau_fx[j, i]
        for k in range(6):
            if not (math.isfinite(a[k]) and math.isfinite(b[k])):
                suspect = True
        if suspect:
            n_suspect += 1
            continue
        code = 0
        if checks[0] and not (q[0, i] >= 0.0 and q[0, i] <= bounds[2]
                              and q[1, i] >= 0.0 and q[1, i] <= bounds[2]):
            code = 5                                     # validation.OFF_COLUMN
        if code == 0:
            for r in range(3):
                if checks[1 + r] and not (q[2 + r, i] >= bounds[3 + r]
                                          and q[2 + r, i] <= bounds[6 + r]):
                    code = 8                             # validation.TELESCOPIC
        if code != 0:
            n_invalid += 1
            if first < 0:
                first = i
                first_code = code
        max_da = max(max_da, abs(a[0]))
        for j in range(5):
            max_tau[j] = max(max_tau[j], abs(a[1 + j]))
        f, w = _payload(a, b, c, use, 1.0)
        sum_pay += f
        if f < min_pay:
            min_pay, bind_min = f, w
        f, w = _payload(a, b, c, use, -1.0)
        sum_neg += f
        if f < min_neg:
            min_neg, bind_neg = f, w
        for r in range(3):
            lmin[r] = min(lmin[r], q[2 + r, i])
            lmax[r] = max(lmax[r], q[2 + r, i])
        for r in range(2):
            qmin[r] = min(qmin[r], q[r, i])
            qmax[r] = max(qmax[r], q[r, i])
    out[0] = n_suspect
    out[1] = n_invalid
    out[2] = first
    out[3] = first_code
    if n_suspect == 0 and n > 0:
        out[4] = max_da
        for j in range(5):
            out[5 + j] = max_tau[j]
        out[10], out[11], out[12] = min_pay, sum_pay, bind_min
        out[13], out[14], out[15] = min_neg, sum_neg, bind_neg
        for r in range(3):
            out[16 + 2 * r] = lmin[r]
            out[17 + 2 * r] = lmax[r]
        for r in range(2):
            out[22 + 2 * r] = qmin[r]
            out[23 + 2 * r] = qmax[r]
        out[26] = n


# -- settings of a sweep ----------------------------------------------------------------------------
@dataclass(frozen=True)
class Limits:
    """Limits and checks of a sweep (SI units).

    d_alpha_allow : allowable |d_alpha| of the payload (rad)
    tau_max : (5,) actuator force limits (N), joint order
    cond_max : threshold on cond(J_a) above which a sample is singular
    check_columns, check_struts : count a slider off its column, an active strut outside its
        telescopic range, as an invalid sample
    """

    d_alpha_allow: float
    tau_max: tuple
    cond_max: float = validation.COND_MAX
    check_columns: bool = True
    check_struts: bool = True

    def vector(self) -> np.ndarray:
        return np.array([self.d_alpha_allow, *self.tau_max, self.cond_max, validation.STRUT_MIN,
                         validation.ALPHA_MAX])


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
    def from_arrays(cls, p, pdot, pddot, f_ext=None) -> "Path":
        arrays = []
        for name, a in (("p", p), ("pdot", pdot), ("pddot", pddot)):
            a = np.asarray(validation.real_array(name, a), dtype=np.float64)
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
                raise ValueError(f"the trajectory's {name} is not finite at sample "
                                 f"{int(np.argmax(bad))}")
        if not (np.abs(arrays[0][:, 2]) <= validation.ALPHA_MAX).all():
            raise ValueError(f"the trajectory's alpha exceeds {validation.ALPHA_MAX:g} rad")
        F = np.zeros(3) if f_ext is None else np.asarray(
            validation.real_array("f_ext", f_ext), dtype=np.float64)
        if F.shape != (3,) or not np.isfinite(F).all():
            raise ValueError(f"f_ext must be a finite wrench (Fx, Fy, Mz) (3,), got {f_ext!r}")
        return cls(*(np.ascontiguousarray(a.T) for a in arrays),
                   np.ascontiguousarray(np.broadcast_to(F[:, None], (3, n))))


def case_actuators(case) -> tuple:
    """The actuators of a case: a paper case name or actuator names (comma-separated)."""
    if isinstance(case, str) and case in PAPER_CASES:
        return PAPER_CASES[case]
    acts = tuple(case.split(",")) if isinstance(case, str) else tuple(case)
    unknown = [a for a in acts if a not in JOINTS]
    if unknown or len(acts) < 3 or len(set(acts)) != len(acts):
        raise ValueError(f"a case is one of {tuple(PAPER_CASES)} or at least 3 distinct "
                         f"actuators among {JOINTS}, got {case!r}")
    return tuple(j for j in JOINTS if j in acts)


def case_label(case) -> str:
    return case if isinstance(case, str) and case in PAPER_CASES else ",".join(
        case_actuators(case))


def design_bounds(values: np.ndarray) -> np.ndarray:
    """(D, 9) per design: the reach interval of x (both links), H - h and the telescopic
    ranges, from parameter rows (D, 36); the bounds :func:`_path_stats` checks against."""
    k = {n: i for i, n in enumerate(PARAMETER_NAMES)}
    v = values
    up = np.column_stack([v[:, k[f"l{i}1"]] for i in (1, 2, 3)])
    low = np.column_stack([v[:, k[f"l{i}2"]] for i in (1, 2, 3)])
    # as validation.reach_codes: |x - c_i| < L_i for both links
    return np.column_stack([v[:, k["d"]] / 2 - v[:, k["L2"]], -v[:, k["d"]] / 2 + v[:, k["L1"]],
                            v[:, k["H"]] - v[:, k["h"]], np.maximum(up, low), up + low])


# -- the exact path -----------------------------------------------------------------------------
def exact_stats(params, actuators, path: Path, limits: Limits, out: np.ndarray) -> dict:
    """The statistics of one design through :func:`pkmflex.batches.evaluate` (the checks'
    definition); writes ``out`` (N_STATS,) as :func:`_path_stats` does and returns the
    per-sample values (NaN where the model is not defined) with the reason codes."""
    robot = _robot(params, actuators, limits.cond_max)
    given = {"pdot": path.pdot.T, "pddot": path.pddot.T, "f_ext": path.f_ext.T}
    model = evaluate(robot, "design", path.p.T, "mask", check_columns=False,
                     check_struts=False, **given)
    checked = evaluate(robot, "design", path.p.T, "mask", check_columns=limits.check_columns,
                       check_struts=limits.check_struts, **given)
    code = checked.report.code
    ok = model.valid
    v = model.value
    out[:] = np.nan
    out[S["n_suspect"]] = 0
    bad = np.flatnonzero(code != validation.VALID)
    out[S["n_invalid"]] = bad.size
    out[S["first_invalid"]] = bad[0] if bad.size else -1
    out[S["first_code"]] = code[bad[0]] if bad.size else 0
    out[S["n_model"]] = int(ok.sum())
    if ok.any():
        from .workspace import payload_limits

        active = robot._active > 0
        out[S["max_abs_d_alpha"]] = np.max(np.abs(v["d_alpha"][ok]))
        for j, name in enumerate(JOINTS):
            out[S[f"max_abs_tau_{name}"]] = np.max(np.abs(v["tau"][ok, j]))
        a = np.column_stack([v["d_alpha"], v["tau"]])[ok]
        b = np.column_stack([v["d_alpha_fx"], v["tau_fx"]])[ok]
        for tag, direction in (("", +1), ("_minus_x", -1)):
            F, names = payload_limits(a, b, active, limits.d_alpha_allow, limits.tau_max,
                                      direction)
            m = int(np.argmin(F))
            out[S["min_max_payload" + tag]] = F[m]
            out[S["sum_max_payload" + tag]] = F.sum()
            out[S["binding_min" + tag]] = (-1 if names[m] == "none"
                                           else LIMIT_NAMES.index(names[m]))
        q = v["q"][ok]
        for r in range(3):
            out[S[f"l{r + 1}_min"]], out[S[f"l{r + 1}_max"]] = q[:, 2 + r].min(), q[:, 2 + r].max()
        for r in range(2):
            out[S[f"q{r + 1}_min"]], out[S[f"q{r + 1}_max"]] = q[:, r].min(), q[:, r].max()
    return {"robot": robot, "values": v, "model_valid": ok, "code": code}


def _robot(params, actuators, cond_max):
    with warnings.catch_warnings():
        # a sweep reports its designs' strut and column ranges itself
        warnings.simplefilter("ignore", validation.PkmflexWarning)
        return Manipulator(params, actuators=actuators, cond_max=cond_max)


# -- the registry ---------------------------------------------------------------------------------
@dataclass
class PathContext:
    """What a registered metric sees of one design and case.

    Attributes
    ----------
    params : Parameters
    actuators : tuple of str
    path : Path
        The path, ``(3, N)`` arrays ``p``, ``pdot``, ``pddot``, ``f_ext``.
    limits : Limits
    stats : dict
        The built-in statistics of this design and case (:data:`STAT_NAMES`).
    """

    params: object
    actuators: tuple
    path: Path
    limits: Limits
    stats: dict
    _exact: dict | None = field(default=None, repr=False)

    @cached_property
    def robot(self) -> Manipulator:
        """The design's machine (no consistency warnings)."""
        return self._exact["robot"] if self._exact else _robot(self.params, self.actuators,
                                                               self.limits.cond_max)

    @cached_property
    def samples(self) -> dict:
        """Per-sample ``design_chain`` values (``q``, ``tau``, ``tau_fx``, ``d_alpha``, ...,
        NaN where the model is not defined), ``model_valid`` (N,) and the reason ``code`` (N,)."""
        if self._exact is None:
            scratch = np.empty(N_STATS)
            self._exact = exact_stats(self.params, self.actuators, self.path, self.limits,
                                      scratch)
        return {**self._exact["values"], "model_valid": self._exact["model_valid"],
                "code": self._exact["code"]}


@dataclass(frozen=True)
class Metric:
    """A named group of sweep columns.

    Attributes
    ----------
    name : str
    columns : dict of str to str
        Column name -> unit.
    compute : callable or None
        ``compute(ctx: PathContext) -> {column: number}`` per design and case; None for the
        built-in metrics of the compiled pass.
    doc : str
    """

    name: str
    columns: dict
    compute: Callable | None = None
    doc: str = ""


METRICS: dict = {}

#: The metrics a sweep reports by default: every built-in one.
DEFAULT_METRICS = ("validity", "deformation", "forces", "payload", "strokes")


def register_metric(name: str, columns: dict, compute: Callable | None, doc: str = "",
                    replace: bool = False) -> Metric:
    """Add a metric to :data:`METRICS` (``replace=True`` to redefine one).

    ``compute(ctx)`` returns a number for each of ``columns`` (name -> unit); it runs once per
    design and case whose parameters are a valid machine, after the compiled pass, and may use
    ``ctx.robot`` (any :class:`~pkmflex.Manipulator` method), ``ctx.path`` and ``ctx.samples``.
    """
    if name in METRICS and not replace:
        raise ValueError(f"metric {name!r} is already registered")
    m = Metric(name, dict(columns), compute, doc)
    METRICS[name] = m
    return m


def _builtin(name, columns, doc):
    register_metric(name, {c: UNITS.get(c, "-") for c in columns}, None, doc)


_builtin("validity", ("n_samples", "n_invalid", "first_invalid", "first_reason"),
         "samples on the path, invalid samples (every check), the first one and its reason")
_builtin("deformation", ("max_abs_d_alpha",), "largest |d_alpha| along the path")
_builtin("forces", tuple(f"max_abs_tau_{j}" for j in JOINTS) + ("peak_tau",),
         "largest |tau_j| per actuator (NaN if inactive) and over the active ones")
_builtin("payload", ("min_max_payload", "mean_max_payload", "binding_min_payload",
                     "min_max_payload_minus_x", "mean_max_payload_minus_x",
                     "binding_min_payload_minus_x"),
         "minimum and mean over the path of the maximum payload at A along +X (and -X), and "
         "the limit binding at the minimum")
_builtin("strokes", tuple(f"l{i}_{e}" for i in (1, 2, 3) for e in ("min", "max"))
         + tuple(f"q{i}_{e}" for i in (1, 2) for e in ("min", "max", "stroke")),
         "ranges of the strut lengths (NaN if absent) and of the slider positions")


def _strut_deformation(ctx: PathContext) -> dict:
    d = ctx.robot.deformation(ctx.path.p.T, ctx.path.pdot.T, ctx.path.pddot.T,
                              ctx.path.f_ext.T, on_invalid="mask")
    ok = d.valid
    out = {}
    for i in range(3):
        active = f"l{i + 1}" in ctx.actuators and ok.any()
        out[f"max_abs_u{i + 1}"] = float(np.max(np.abs(d.value.u[ok, i]))) if active else math.nan
        out[f"max_abs_uJ{i + 1}"] = (float(np.max(np.abs(d.value.u_joint[ok, i]))) if active
                                     else math.nan)
    return out


register_metric("strut_deformation",
                {**{f"max_abs_u{i}": "m" for i in (1, 2, 3)},
                 **{f"max_abs_uJ{i}": "m" for i in (1, 2, 3)}},
                _strut_deformation,
                "largest axial deformation of every active strut and its joint (through "
                "Manipulator.deformation, per design: slower than the built-in metrics)")


def resolve(metrics) -> tuple:
    """Metric names -> :class:`Metric` objects (default :data:`DEFAULT_METRICS`)."""
    names = DEFAULT_METRICS if metrics is None else (
        (metrics,) if isinstance(metrics, str) else tuple(metrics))
    unknown = [m for m in names if m not in METRICS]
    if unknown:
        raise ValueError(f"unknown metric(s) {unknown}; registered: {tuple(METRICS)}")
    if "validity" not in names:
        names = ("validity",) + names
    return tuple(METRICS[m] for m in dict.fromkeys(names))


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

    first_code = s[:, S["first_code"]].astype(int)
    cols = {
        "n_samples": np.full(s.shape[0], n, dtype=np.int64),
        "n_invalid": s[:, S["n_invalid"]].astype(np.int64),
        "first_invalid": s[:, S["first_invalid"]].astype(np.int64),
        "first_reason": np.where(first_code > 0, np.asarray(validation.REASONS)[first_code],
                                 "").astype(str),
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
    for i in (1, 2, 3):
        present = active[1 + i]
        for e in ("min", "max"):
            cols[f"l{i}_{e}"] = s[:, S[f"l{i}_{e}"]] if present else np.full(s.shape[0], np.nan)
    for i in (1, 2):
        cols[f"q{i}_min"], cols[f"q{i}_max"] = s[:, S[f"q{i}_min"]], s[:, S[f"q{i}_max"]]
        cols[f"q{i}_stroke"] = cols[f"q{i}_max"] - cols[f"q{i}_min"]
    return cols
