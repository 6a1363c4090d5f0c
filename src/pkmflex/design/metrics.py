"""What a design sweep reports per design and machine: a registry of metrics, and the cases a
sweep runs.

The built-in metrics (``validity``, ``deformation``, ``forces``, ``payload``, ``strokes``) are
the statistics of one compiled pass over the path (:mod:`pkmflex.design.path_statistics`).
Metrics beyond the built-in ones are registered with :func:`register_metric`: a function of a
:class:`PathContext` (the design's :class:`~pkmflex.Manipulator`, the path and the per-sample
values) returning named numbers; they run per design in Python, after the compiled pass.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from functools import cached_property

import numpy as np

from ..model.errors import shown
from ..model.machine import JOINTS, N_STRUTS, SLIDERS, STRUTS
from ..model.study import PAPER_CASES
from ..robot.manipulator import Manipulator
from .fields import distribution_fields, stiffness_fields
from .path_statistics import N_STATS, UNITS, Limits, Path, design_machine, exact_stats


# -- the cases of a sweep ------------------------------------------------------------------------
def case_actuators(case) -> tuple:
    """The actuators of a case: a paper case name or actuator names (comma-separated)."""
    if isinstance(case, str) and case in PAPER_CASES:
        return PAPER_CASES[case]
    acts = tuple(case.split(",")) if isinstance(case, str) else tuple(case)
    unknown = [a for a in acts if a not in JOINTS]
    if unknown or len(acts) < 3 or len(set(acts)) != len(acts):
        raise ValueError(
            f"a case is one of {tuple(PAPER_CASES)} or at least 3 distinct "
            f"actuators among {JOINTS}, got {shown(case)}"
        )
    return tuple(j for j in JOINTS if j in acts)


def case_label(case) -> str:
    """The name of a case in a sweep's rows: the paper case's name, or its actuators joined by
    commas in joint order."""
    return case if isinstance(case, str) and case in PAPER_CASES else ",".join(case_actuators(case))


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
        The built-in statistics of this design and case
        (:data:`~pkmflex.design.path_statistics.STAT_NAMES`).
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
        return (
            self._exact["robot"]
            if self._exact
            else design_machine(self.params, self.actuators, self.limits.cond_max)
        )

    @cached_property
    def samples(self) -> dict:
        """Per-sample ``design_chain`` values (``q``, ``tau``, ``tau_fx``, ``d_alpha``, ...,
        NaN where the model is not defined), ``model_valid`` (N,) and the reason ``code`` (N,)."""
        if self._exact is None:
            scratch = np.empty(N_STATS)
            self._exact = exact_stats(self.params, self.actuators, self.path, self.limits, scratch)
        return {
            **self._exact["values"],
            "model_valid": self._exact["model_valid"],
            "code": self._exact["code"],
        }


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


def register_metric(
    name: str, columns: dict, compute: Callable | None, doc: str = "", replace: bool = False
) -> Metric:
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


_builtin(
    "validity",
    ("n_samples", "n_invalid", "first_invalid", "first_reason"),
    "samples on the path, invalid samples (every check), the first one and its reason",
)
_builtin("deformation", ("max_abs_d_alpha",), "largest |d_alpha| along the path")
_builtin(
    "forces",
    tuple(f"max_abs_tau_{j}" for j in JOINTS) + ("peak_tau",),
    "largest |tau_j| per actuator (NaN if inactive) and over the active ones",
)
_builtin(
    "payload",
    (
        "min_max_payload",
        "mean_max_payload",
        "binding_min_payload",
        "min_max_payload_minus_x",
        "mean_max_payload_minus_x",
        "binding_min_payload_minus_x",
    ),
    "minimum and mean over the path of the maximum payload at A along +X (and -X), and "
    "the limit binding at the minimum",
)
_builtin(
    "strokes",
    tuple(f"{s}_{e}" for s in STRUTS for e in ("min", "max"))
    + tuple(f"{q}_{e}" for q in SLIDERS for e in ("min", "max", "stroke")),
    "ranges of the strut lengths (NaN if absent) and of the slider positions",
)


def _strut_deformation(ctx: PathContext) -> dict:
    d = ctx.robot.deformation(
        ctx.path.p.T, ctx.path.pdot.T, ctx.path.pddot.T, ctx.path.f_ext.T, on_invalid="mask"
    )
    ok = d.valid
    out = {}
    for i in range(N_STRUTS):
        active = f"l{i + 1}" in ctx.actuators and ok.any()
        out[f"max_abs_u{i + 1}"] = float(np.max(np.abs(d.value.u[ok, i]))) if active else math.nan
        out[f"max_abs_uJ{i + 1}"] = (
            float(np.max(np.abs(d.value.u_joint[ok, i]))) if active else math.nan
        )
    return out


register_metric(
    "strut_deformation",
    {
        **{f"max_abs_u{i}": "m" for i in range(1, N_STRUTS + 1)},
        **{f"max_abs_uJ{i}": "m" for i in range(1, N_STRUTS + 1)},
    },
    _strut_deformation,
    "largest axial deformation of every active strut and its joint (through "
    "Manipulator.deformation, per design: slower than the built-in metrics)",
)


def _model_samples(ctx: PathContext):
    """The path's poses and motion (N, 3) at the samples where the model is defined."""
    ok = ctx.samples["model_valid"]
    path = ctx.path
    return ok, tuple(a.T[ok] for a in (path.p, path.pdot, path.pddot, path.f_ext))


def _min_deformation(ctx: PathContext) -> dict:

    ok, (p, pd, pdd, fe) = _model_samples(ctx)
    out = {"max_abs_d_alpha_min_deformation": math.nan, "max_force_ratio": math.nan}
    out["n_infeasible"] = 0
    if not ok.any():
        return out
    limits = np.asarray(ctx.limits.tau_max, dtype=np.float64)
    _, d_alpha, _ = distribution_fields(ctx.robot, p, pd, pdd, fe, "min-deformation", limits)
    # the least force ratio is the min-max program's (min-deformation's is its own forces')
    ratio = distribution_fields(ctx.robot, p, pd, pdd, fe, "min-max-force", limits)[2]
    feasible = ratio <= 1.0
    out["n_infeasible"] = int((~feasible).sum())
    out["max_force_ratio"] = float(ratio.max())
    if feasible.any():
        out["max_abs_d_alpha_min_deformation"] = float(np.max(np.abs(d_alpha[feasible])))
    return out


register_metric(
    "min_deformation",
    {"max_abs_d_alpha_min_deformation": "rad", "max_force_ratio": "-", "n_infeasible": "-"},
    _min_deformation,
    "largest |d_alpha| along the path under the min-deformation forces (over the samples where "
    "some distribution fits within tau_max), the largest least force ratio "
    "min max_j |tau_j| / tau_max_j (> 1: infeasible) and the number of infeasible samples "
    "(per-sample linear programs: slower than the built-in metrics)",
)


def _principal_stiffness(ctx: PathContext) -> dict:

    ok, (p, *_) = _model_samples(ctx)
    names = ("k_min", "k_x", "k_y", "k_alpha")
    cols = ("min_principal_stiffness", "min_stiffness_x", "min_stiffness_y", "min_stiffness_alpha")
    if not ok.any():
        return dict.fromkeys(cols, math.nan)
    f = stiffness_fields(ctx.robot, p)
    return {c: float(np.nanmin(f[n])) for c, n in zip(cols, names)}


register_metric(
    "principal_stiffness",
    {
        "min_principal_stiffness": "N/m",
        "min_stiffness_x": "N/m",
        "min_stiffness_y": "N/m",
        "min_stiffness_alpha": "N m/rad",
    },
    _principal_stiffness,
    "softest principal stiffness of the stiffness model along the path (in (x, y, l0 alpha)), "
    "and the least stiffness along x, y (1 / C_xx, 1 / C_yy) and in rotation (1 / C_aa); the "
    "design's k_slider, k_link: with rigid ones (inf) their directions are infinitely stiff "
    "(the minimum is the rotation's, k_x and k_y may be inf)",
)


def _frequencies(ctx: PathContext) -> dict:
    ok, (p, *_) = _model_samples(ctx)
    cols = ("min_lowest_hz", "max_lowest_hz", "max_highest_hz")
    if not ok.any():
        return dict.fromkeys(cols, math.nan)
    hz = np.atleast_2d(ctx.robot.natural_frequencies(p, on_invalid="mask").value.hz)
    return {
        "min_lowest_hz": float(np.nanmin(hz[:, 0])),
        "max_lowest_hz": float(np.nanmax(hz[:, 0])),
        "max_highest_hz": float(np.nanmax(hz[:, -1])),
    }


register_metric(
    "frequencies",
    {"min_lowest_hz": "Hz", "max_lowest_hz": "Hz", "max_highest_hz": "Hz"},
    _frequencies,
    "the lowest natural frequency of the elastic model along the path (its least and largest "
    "value) and the highest one's largest (Manipulator.natural_frequencies with the design's "
    "k_slider, k_link: one mode with rigid ones)",
)


def resolve(metrics) -> tuple:
    """Metric names -> :class:`Metric` objects (default :data:`DEFAULT_METRICS`)."""
    names = (
        DEFAULT_METRICS
        if metrics is None
        else ((metrics,) if isinstance(metrics, str) else tuple(metrics))
    )
    unknown = [m for m in names if m not in METRICS]
    if unknown:
        raise ValueError(f"unknown metric(s) {unknown}; registered: {tuple(METRICS)}")
    if "validity" not in names:
        names = ("validity",) + names
    return tuple(METRICS[m] for m in dict.fromkeys(names))
