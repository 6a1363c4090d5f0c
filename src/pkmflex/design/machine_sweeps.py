"""A sweep's rows for the family's machines: every design of a
:class:`~pkmflex.design.machine_designs.MachineDesignTable` for every case along a path.

The paper's sweep (:mod:`pkmflex.design.sweeps`) runs a compiled pass written out for the paper's
five joints; a machine of the family has its own joints, so each design runs through
:func:`pkmflex.engine.batches.evaluate` on its own kernels (the ``design`` quantity: joint
coordinates, minimum-norm forces, d_alpha and their slopes per unit force at A), the route whose
checks are the definition. The built-in metrics are the paper sweep's, with a column per joint of
the base machine (``max_abs_tau_l4``, ``l4_min`` ...), NaN where a design lacks the joint or does
not actuate it; registered metrics see the design's :class:`~pkmflex.Manipulator` in
``ctx.robot``.

A case is ``"all"`` (every actuator of the design) or actuator names (a list or comma-separated);
a case naming an actuator some design lacks is refused before any work.
"""

from __future__ import annotations

import math

import numpy as np

from ..engine import poses
from ..model.study import PAPER_CASES
from . import metrics as mt
from .fields import payload_limits
from .machine_designs import MachineDesignTable, design_columns
from .machine_designs import units as design_units
from .path_statistics import UNITS as STAT_UNITS
from .path_statistics import design_machine, design_samples

#: The case of every actuator of a design.
ALL = "all"


def joints_of(n_struts: int) -> tuple:
    """The joint names of a machine of ``n_struts`` struts: ``q1, q2, l1 ... ln``."""
    return ("q1", "q2") + tuple(f"l{j}" for j in range(1, n_struts + 1))


def case_actuators(case, n_struts: int, design: int | None = None) -> tuple:
    """The actuators of ``case`` on a design of ``n_struts`` struts, in joint order.

    Raises ``ValueError`` (one line) for a paper case name, an actuator the design lacks, a
    name listed twice or fewer than 3 actuators.
    """
    joints = joints_of(n_struts)
    if isinstance(case, str) and case == ALL:
        return joints
    if isinstance(case, str) and case in PAPER_CASES:
        raise ValueError(
            f"case {case!r} is a case of the paper's machine; a machine sweep takes "
            f"{ALL!r} or actuator names, e.g. 'q1,q2,l2,l3'"
        )
    acts = tuple(case.split(",")) if isinstance(case, str) else tuple(case)
    lacking = [a for a in acts if a not in joints]
    if lacking:
        who = "the machine" if design is None else f"design {design}"
        raise ValueError(
            f"case {case_label(case)!r} names {', '.join(lacking)}, which {who} "
            f"({n_struts} struts) lacks; its actuators are {', '.join(joints)}"
        )
    if len(set(acts)) != len(acts) or len(acts) < 3:
        raise ValueError(
            f"a case is {ALL!r} or at least 3 distinct actuators, got {case_label(case)!r}"
        )
    return tuple(j for j in joints if j in acts)


def case_label(case) -> str:
    """A case's name in the rows: ``"all"`` or its actuators joined by commas."""
    return case if isinstance(case, str) else ",".join(case)


def check_cases(table: MachineDesignTable, cases) -> None:
    """Refuse (``ValueError``) a case that names an actuator some design lacks."""
    for c in cases:
        for i in range(len(table)):
            case_actuators(c, table.values(i)["struts"], i)


def columns(n_struts: int, chosen) -> dict:
    """The metric columns of a machine sweep with joints up to ``n_struts`` struts, with units:
    the built-in metrics' columns per joint of the machine, then the registered ones'."""
    joints = joints_of(n_struts)
    struts = joints[2:]
    builtin = {
        "validity": ("n_samples", "n_invalid", "first_invalid", "first_reason"),
        "deformation": ("max_abs_d_alpha",),
        "forces": tuple(f"max_abs_tau_{j}" for j in joints) + ("peak_tau",),
        "payload": tuple(mt.METRICS["payload"].columns),
        "strokes": tuple(f"{s}_{e}" for s in struts for e in ("min", "max"))
        + tuple(f"{q}_{e}" for q in ("q1", "q2") for e in ("min", "max", "stroke")),
    }
    out = {}
    for m in chosen:
        if m.compute is None:
            for c in builtin[m.name]:
                out[c] = "-" if c in ("first_reason",) else _unit(c)
        else:
            out.update(m.columns)
    return out


def _unit(column: str) -> str:
    if column in STAT_UNITS:
        return STAT_UNITS[column]
    if column.startswith("max_abs_tau_"):
        return "N"
    if column.startswith("binding"):
        return "-"
    return "m"  # strut lengths and slider ranges


def units(n_struts: int, chosen=None) -> dict:
    """Unit of every column of a machine sweep (design columns and metrics)."""
    return {**design_units(n_struts), **columns(n_struts, mt.resolve(chosen))}


def design_metrics(robot, path, limits, n_struts: int) -> tuple:
    """The built-in metrics of one design and case along ``path``, ``({column: value},
    samples)``; ``samples`` as :func:`pkmflex.design.path_statistics.exact_stats` returns them
    (``robot``, ``values``, ``model_valid``, ``code``), for the registered metrics.

    The joints up to ``n_struts`` struts each get a column, NaN where ``robot`` lacks or does
    not actuate the joint; the metrics are taken over the samples where the model is defined
    (reason valid, slider off column, strut out of telescopic range), NaN if there are none.
    """
    model, checked = design_samples(robot, path, limits)
    code = checked.report.code
    ok, v = model.valid, model.value
    joints = robot.joints
    active = robot._active > 0
    bad = np.flatnonzero(code != poses.VALID)
    out = {
        "n_samples": path.n,
        "n_invalid": int(bad.size),
        "first_invalid": int(bad[0]) if bad.size else -1,
        "first_reason": poses.REASONS[code[bad[0]]] if bad.size else "",
    }
    nan = math.nan
    any_ok = bool(ok.any())
    out["max_abs_d_alpha"] = float(np.max(np.abs(v["d_alpha"][ok]))) if any_ok else nan
    peak = []
    for name in joints_of(n_struts):
        j = joints.index(name) if name in joints else -1
        value = nan
        if j >= 0 and active[j] and any_ok:
            value = float(np.max(np.abs(v["tau"][ok, j])))
            peak.append(value)
        out[f"max_abs_tau_{name}"] = value
    out["peak_tau"] = max(peak) if peak else nan
    tau_max = np.asarray(limits.tau_max[: len(joints)], dtype=np.float64)
    a = np.column_stack([v["d_alpha"], v["tau"]])[ok]
    b = np.column_stack([v["d_alpha_fx"], v["tau_fx"]])[ok]
    for tag, direction in (("", +1), ("_minus_x", -1)):
        if any_ok:
            F, names = payload_limits(
                a, b, active, limits.d_alpha_allow, tau_max, direction, joints
            )
            m = int(np.argmin(F))
            out["min_max_payload" + tag] = float(F[m])
            out["mean_max_payload" + tag] = float(F.mean())
            out["binding_min_payload" + tag] = str(names[m])
        else:
            out["min_max_payload" + tag] = out["mean_max_payload" + tag] = nan
            out["binding_min_payload" + tag] = ""
    q = v["q"][ok]
    for name in joints_of(n_struts)[2:]:
        j = joints.index(name) if name in joints else -1
        on = j >= 0 and active[j] and any_ok
        out[f"{name}_min"] = float(q[:, j].min()) if on else nan
        out[f"{name}_max"] = float(q[:, j].max()) if on else nan
    for r, name in enumerate(("q1", "q2")):
        lo, hi = (float(q[:, r].min()), float(q[:, r].max())) if any_ok else (nan, nan)
        out[f"{name}_min"], out[f"{name}_max"], out[f"{name}_stroke"] = lo, hi, hi - lo
    samples = {"robot": robot, "values": v, "model_valid": ok, "code": code}
    return out, samples


def run_partition(
    table: MachineDesignTable,
    start: int,
    cases: tuple,
    path,
    limits,
    chosen: tuple,
    exact: bool = False,
) -> dict:
    """Rows (design-major: every case of a design in turn) for the designs of ``table``,
    numbered from ``start``, as ``{column: (R,) array}`` (the form of
    :func:`pkmflex.design.sweeps.run_partition`; ``exact`` is accepted for that form: every
    design of the family runs the exact route)."""
    n_struts = table.base.n_struts
    wanted = columns(n_struts, chosen)
    D, C = len(table), len(cases)
    rows = []
    for i in range(D):
        machine = table.machines[i]
        n = table.values(i)["struts"]
        for case in cases:
            acts = case_actuators(case, n, start + i)
            row = {"actuators": ",".join(acts), "status": "ok"}
            if machine is None:
                row["status"] = f"invalid design: {table.problems[i]}"
                row.update(_invalid_metrics(wanted, path.n))
                rows.append(row)
                continue
            robot = design_machine(None, acts, limits.cond_max, machine)
            values, samples = design_metrics(robot, path, limits, n_struts)
            if values["n_invalid"] > 0:
                row["status"] = values["first_reason"]
            for m in chosen:
                if m.compute is None:
                    continue
                ctx = mt.PathContext(robot.params, acts, path, limits, values, samples)
                values.update({c: m.compute(ctx)[c] for c in m.columns})
            row.update({c: values[c] for c in wanted})
            rows.append(row)
    out = {
        "design": np.repeat(np.arange(start, start + D, dtype=np.int64), C),
        "case": np.tile(np.array([case_label(c) for c in cases], dtype=object), D).astype(str),
        "actuators": np.array([r["actuators"] for r in rows], dtype=object).astype(str),
    }
    out.update(table.columns(np.repeat(np.arange(D), C)))
    out["status"] = np.array([r["status"] for r in rows], dtype=object).astype(str)
    for c in wanted:
        col = [r[c] for r in rows]
        kind = str if c in ("first_reason",) or c.startswith("binding") else None
        if kind is str:
            out[c] = np.array(col, dtype=object).astype(str)
        elif c in ("n_samples", "n_invalid", "first_invalid"):
            out[c] = np.array(col, dtype=np.int64)
        else:
            out[c] = np.array(col, dtype=np.float64)
    return out


def _invalid_metrics(wanted: dict, n: int) -> dict:
    """The metrics of a design that is no machine: every sample invalid, no values."""
    out = {}
    for c in wanted:
        if c.startswith("binding") or c == "first_reason":
            out[c] = "invalid design" if c == "first_reason" else ""
        else:
            out[c] = math.nan
    out.update({"n_samples": n, "n_invalid": n, "first_invalid": 0})
    return out


__all__ = [
    "ALL",
    "case_actuators",
    "case_label",
    "check_cases",
    "columns",
    "design_columns",
    "design_metrics",
    "run_partition",
    "units",
]
