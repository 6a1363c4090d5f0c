"""The force distributions side by side along Section 4's path.

For the cases none, one and two and each strategy of :data:`STRATEGIES` (the force limits
``tau_max`` of the study, :attr:`pkmflex.paper.PaperStudy.tau_max`, on every actuator), without
and with the payload of Section 4.2: the angular deformation ``d_alpha`` and the actuator forces
along the path; and the maximum payload along +X under each distribution of
:data:`PAYLOAD_DISTRIBUTIONS`. A sample where a constrained strategy finds no balancing forces
within the limits is masked (NaN) and counted, not raised.

:func:`run` computes them (``pkmflex.paper.run`` stores the result under ``"distributions"``),
:func:`summary_columns` and :func:`summary_markdown` report the maxima and
:func:`summary_lines` the conclusion in numbers.
"""

from __future__ import annotations

import math

import numpy as np

from ..forces.distributions import PAYLOAD_DISTRIBUTIONS, STRATEGIES
from ..forces.payload import wrench_at_A
from ..model.machine import JOINTS
from ..model.study import CASES
from ..motion.simulation import simulate
from ..robot.manipulator import Manipulator

#: The two loads of a run: key of :func:`run`'s result and tag of the summary columns.
LOADS = (("free", "no_payload"), ("loaded", "payload"))


def run(params, study, trajectory, runs: dict | None = None) -> dict:
    """Every strategy's deformation and forces, and every distribution's payload, per case.

    Parameters
    ----------
    params : Parameters
    study : PaperStudy
        Its payload ``fx`` at ``at`` (the loaded run), ``tau_max`` (N, every actuator's limit)
        and ``d_alpha_allow`` (rad, of the maximum payload).
    trajectory : Trajectory
        The path, N samples.
    runs : dict or None
        The result of :func:`pkmflex.paper.run`: its unloaded minimum-norm runs carry the
        payloads and its min-norm payload is reused; None simulates them here.

    Returns
    -------
    dict
        ``{case: {"actuators": tuple, "forces": {strategy: {"free" | "loaded": {"d_alpha": (N,) rad,
        "tau": (N, n_joints) N, "infeasible": int, "reasons": {reason: count}}}},
        "payload": {distribution: Payload}}}``; masked samples hold NaN.
    """

    p, pd, pdd = trajectory.p, trajectory.pdot, trajectory.pddot
    out = {}
    for case in CASES:
        robot = Manipulator.paper_case(case, params)
        loads = {
            "free": np.zeros_like(p),
            "loaded": wrench_at_A(robot, p, [study.fx, 0.0, 0.0], study.at),
        }
        forces = {}
        for strategy in STRATEGIES:
            forces[strategy] = {}
            for key, F in loads.items():
                m = robot.deformation(
                    p,
                    pd,
                    pdd,
                    F,
                    on_invalid="mask",
                    distribution=strategy,
                    tau_max=study.tau_max,
                )
                forces[strategy][key] = {
                    "d_alpha": m.value.d_alpha,
                    "tau": m.value.tau,
                    "infeasible": int(np.count_nonzero(~m.valid)),
                    "reasons": dict(m.counts),
                }
        free = runs[case]["free"] if runs is not None else simulate(robot, trajectory)
        payload = {}
        for dist in PAYLOAD_DISTRIBUTIONS:
            if dist == "min-norm" and runs is not None:
                payload[dist] = runs[case]["payload+"]
                continue
            payload[dist] = free.max_payload(
                study.d_alpha_allow, study.tau_max, +1, at=study.at, distribution=dist
            )
        out[case] = {"actuators": robot.actuators, "forces": forces, "payload": payload}
    return out


def _peak(values) -> float:
    """max |values| over the feasible (finite) samples; NaN if there are none."""
    v = np.abs(np.asarray(values, dtype=np.float64))
    v = v[np.isfinite(v)]
    return float(v.max()) if v.size else math.nan


def summary_columns(dist: dict) -> dict:
    """Per-case summary columns ``{case: {column: value}}``.

    Columns: ``max_abs_d_alpha_{no_payload|payload}_{strategy} [rad]``,
    ``max_abs_tau_{joint}_{no_payload|payload}_{strategy} [N]`` (NaN for an inactive joint),
    ``infeasible_{no_payload|payload}_{strategy}`` (samples masked), and
    ``payload_{min|mean}_+X_{distribution} [N]``.
    """
    cols = {}
    for case, res in dist.items():
        row = {}
        for key, tag in LOADS:
            for s in STRATEGIES:
                row[f"max_abs_d_alpha_{tag}_{s} [rad]"] = _peak(res["forces"][s][key]["d_alpha"])
        for key, tag in LOADS:
            for s in STRATEGIES:
                tau = res["forces"][s][key]["tau"]
                for j, joint in enumerate(JOINTS):
                    active = joint in res["actuators"]
                    row[f"max_abs_tau_{joint}_{tag}_{s} [N]"] = (
                        _peak(tau[:, j]) if active else math.nan
                    )
        for key, tag in LOADS:
            for s in STRATEGIES:
                row[f"infeasible_{tag}_{s}"] = res["forces"][s][key]["infeasible"]
        for d in PAYLOAD_DISTRIBUTIONS:
            fx = res["payload"][d].fx_max
            row[f"payload_min_+X_{d} [N]"] = float(np.min(fx))
            row[f"payload_mean_+X_{d} [N]"] = float(np.mean(fx))
        cols[case] = row
    return cols


def _div(a, b):
    return a / b if b != 0.0 else (math.nan if a == 0.0 else math.inf)


def summary_lines(dist: dict, study) -> list[str]:
    """What the strategies change, in numbers (one line each)."""
    cols = summary_columns(dist)
    cases = tuple(dist)
    lines = []
    for _key, tag, what in (
        ("free", "no_payload", "without payload"),
        ("loaded", "payload", f"with payload Fx = {study.fx:g} N"),
    ):
        parts = []
        for c in cases:
            mn = cols[c][f"max_abs_d_alpha_{tag}_min-norm [rad]"]
            md = cols[c][f"max_abs_d_alpha_{tag}_min-deformation [rad]"]
            parts.append(f"{c} {mn * 1e6:.2f} -> {md * 1e6:.2f} urad ({_div(md, mn):.3f})")
        lines.append(
            f"Min-deformation against min-norm, max |d_alpha| {what}: " + "; ".join(parts) + "."
        )
    if "one" in cols and "two" in cols:
        for _key, tag, what in (("free", "no_payload", "without"), ("loaded", "payload", "with")):
            r = {
                s: _div(
                    cols["one"][f"max_abs_d_alpha_{tag}_{s} [rad]"],
                    cols["two"][f"max_abs_d_alpha_{tag}_{s} [rad]"],
                )
                for s in STRATEGIES
            }
            better = r["min-deformation"] > 1.0
            lines.append(
                f"Two additional branches against one, {what} payload: max |d_alpha| one / two "
                + ", ".join(f"{r[s]:.3f} ({s})" for s in STRATEGIES)
                + "; with the redundancy spent on the deformation, two "
                + ("deforms less than one" if better else "does not deform less than one")
                + f" (one / two {r['min-deformation']:.3f} under min-deformation against "
                f"{r['min-norm']:.3f} under min-norm)."
            )
    parts = []
    for c in cases:
        lo = _div(cols[c]["payload_min_+X_optimal [N]"], cols[c]["payload_min_+X_min-norm [N]"])
        mean = _div(cols[c]["payload_mean_+X_optimal [N]"], cols[c]["payload_mean_+X_min-norm [N]"])
        parts.append(
            f"{c} min {cols[c]['payload_min_+X_min-norm [N]']:.0f} -> "
            f"{cols[c]['payload_min_+X_optimal [N]']:.0f} N ({lo:.3f}), mean "
            f"{cols[c]['payload_mean_+X_min-norm [N]']:.0f} -> "
            f"{cols[c]['payload_mean_+X_optimal [N]']:.0f} N ({mean:.3f})"
        )
    lines.append(
        "Maximum payload +X, min-norm -> optimal (optimal / min-norm): " + "; ".join(parts) + "."
    )
    short = {}
    for d in PAYLOAD_DISTRIBUTIONS[:-1]:
        worst = 0.0
        for c in cases:
            best = dist[c]["payload"]["optimal"].fx_max
            fx = dist[c]["payload"][d].fx_max
            ok = best > 0
            if ok.any():
                worst = max(worst, float(np.max((best[ok] - fx[ok]) / best[ok])))
        short[d] = worst
    lines.append(
        "Largest shortfall of a distribution's payload below the optimal one, over the samples "
        "and cases ((optimal - F) / optimal): "
        + ", ".join(f"{d} {v:.3g}" for d, v in short.items())
        + "."
    )
    parts = []
    for c in cases:
        peak = {
            s: np.nanmax(
                [cols[c][f"max_abs_tau_{j}_no_payload_{s} [N]"] for j in JOINTS], initial=0.0
            )
            for s in ("min-norm", "min-max-force")
        }
        parts.append(f"{c} {peak['min-norm']:.0f} -> {peak['min-max-force']:.0f} N")
    lines.append(
        "Largest actuator force without payload, min-norm -> min-max-force: "
        + "; ".join(parts)
        + "."
    )
    lines.append(
        "Weighted (default weights 1 / tau_max^2) is min-norm itself when every actuator "
        f"has the same limit, as here ({study.tau_max:g} N)."
    )
    saturated = []
    for c in cases:
        at_limit = [
            j
            for j in JOINTS
            if cols[c][f"max_abs_tau_{j}_no_payload_min-deformation [N]"]
            >= study.tau_max * (1.0 - 1e-9)
        ]
        if at_limit:
            saturated.append(f"{c} {','.join(at_limit)}")
    if saturated:
        lines.append(
            "Min-deformation spends the force limits: its forces reach |tau_j| = "
            f"{study.tau_max:g} N without payload at " + "; ".join(saturated) + "."
        )
    masked = [
        f"{c} {s} {tag.replace('_', ' ')}: {n}"
        for c in cases
        for s in STRATEGIES
        for _key, tag in LOADS
        if (n := cols[c][f"infeasible_{tag}_{s}"])
    ]
    n = len(next(iter(dist.values()))["forces"]["min-norm"]["free"]["d_alpha"])
    lines.append(
        f"Samples with no balancing forces within |tau_j| <= {study.tau_max:g} N (masked, out "
        f"of {n}): " + ("; ".join(masked) if masked else "none") + "."
    )
    return lines


def _table(title, head, rows):
    """A Markdown section: ``### title``, then the table of ``head`` and ``rows`` (lists of
    cells)."""
    lines = ["", f"### {title}", "", "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    return lines + ["| " + " | ".join(r) + " |" for r in rows]


def summary_markdown(dist: dict, study) -> str:
    """The comparison as a Markdown section (appended to ``summary.md``)."""
    cols = summary_columns(dist)
    cases = tuple(dist)

    def pair(c, key_a, key_b, scale, digits):
        return f"{cols[c][key_a] * scale:.{digits}f} / {cols[c][key_b] * scale:.{digits}f}"

    d_alpha = [
        [c]
        + [
            pair(
                c,
                f"max_abs_d_alpha_no_payload_{s} [rad]",
                f"max_abs_d_alpha_payload_{s} [rad]",
                1e6,
                2,
            )
            for s in STRATEGIES
        ]
        for c in cases
    ]
    tau = [
        [c, j]
        + [
            pair(c, f"max_abs_tau_{j}_no_payload_{s} [N]", f"max_abs_tau_{j}_payload_{s} [N]", 1, 1)
            for s in STRATEGIES
        ]
        for c in cases
        for j in JOINTS
        if not math.isnan(cols[c][f"max_abs_tau_{j}_no_payload_min-norm [N]"])
    ]
    payload = [
        [c]
        + [
            pair(c, f"payload_min_+X_{d} [N]", f"payload_mean_+X_{d} [N]", 1, 1)
            for d in PAYLOAD_DISTRIBUTIONS
        ]
        for c in cases
    ]
    out = [
        "",
        "## Force distributions: using the redundancy",
        "",
        f"Strategies over the redundant actuators, |tau_j| <= {study.tau_max:g} N for the "
        "constrained ones (min-deformation, min-max-force); payload "
        f"Fx = {study.fx:g} N at {study.at}; maximum payload within |d_alpha| <= "
        f"{study.d_alpha_allow:g} rad, |tau_j| <= {study.tau_max:g} N. The case none has no "
        "redundancy: every strategy gives the same forces.",
    ]
    out += _table("max abs d_alpha (urad), no payload / payload", ["case", *STRATEGIES], d_alpha)
    out += _table("max abs tau_j (N), no payload / payload", ["case", "joint", *STRATEGIES], tau)
    out += _table("max payload +X (N), min / mean", ["case", *PAYLOAD_DISTRIBUTIONS], payload)
    out += [""] + [f"- {line}" for line in summary_lines(dist, study)]
    return "\n".join(out) + "\n"


__all__ = [
    "LOADS",
    "run",
    "summary_columns",
    "summary_lines",
    "summary_markdown",
]
