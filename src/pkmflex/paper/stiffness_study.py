"""The stiffness model beside the paper's deformation along Section 4's path.

For the cases none, one and two, without and with the payload of Section 4.2, four angular
deformations ``d_alpha``:

- ``paper``: Eq. 49 under the minimum-norm forces (the paper's model, :meth:`deformation`);
- ``weighted``: Eq. 49 with its least squares weighted by the strut chain stiffnesses ``k_i``,
  same forces (:meth:`weighted_deformation`);
- ``stiffness_rigid``: the position-controlled stiffness model with rigid slider drives and links
  (:meth:`deflection`), where A cannot move;
- ``stiffness_finite``: the stiffness model with finite drives and links
  (:func:`finite_parameters`), where A moves too: ``dA = sqrt(dx^2 + dy^2)``.

:func:`run` computes them (``pkmflex.paper.run`` stores the result under ``"stiffness"``),
:func:`summary_columns` and :func:`summary_markdown` report the maxima.
"""

from __future__ import annotations

import math

import numpy as np

from ..forces.payload import wrench_at_A
from ..model.parameters import Parameters
from ..model.study import CASES
from ..robot.manipulator import Manipulator
from ..stiffness.springs import realistic_parameters

#: The four models, in the order of the figure and the summary.
MODELS = ("paper", "weighted", "stiffness_rigid", "stiffness_finite")
MODEL_LABELS = {
    "paper": "Eq. 49 (paper: unweighted, min-norm forces)",
    "weighted": "Eq. 49 weighted by k_i",
    "stiffness_rigid": "stiffness model, rigid drives and links",
    "stiffness_finite": "stiffness model, finite drives and links",
}


def finite_parameters(params: Parameters) -> Parameters:
    """The finite set of the comparison: ``params`` itself if it gives a finite ``k_slider`` or
    ``k_link``, otherwise :func:`pkmflex.stiffness.realistic_parameters` (ball-screw drives,
    links of the struts' section)."""
    if math.isfinite(params.k_slider) or math.isfinite(params.k_link):
        return params
    return realistic_parameters(params)


def run(params: Parameters, study, trajectory, runs: dict | None = None) -> dict:
    """The four deformations and ``dA`` along ``trajectory`` for the paper's cases.

    Parameters
    ----------
    params : Parameters
    study : PaperStudy (its payload ``fx`` at ``at``)
    trajectory : Trajectory
    runs : the result of :func:`pkmflex.paper.run` (its paper d_alpha is reused), or None

    Returns
    -------
    dict
        ``{"rigid": Parameters, "finite": Parameters, case: {"free" | "loaded": {model: (N,)
        d_alpha (rad), "dA_finite": (N,) m, "dx_finite", "dy_finite": (N,) m}}}``
    """

    rigid = params.replace(k_slider=math.inf, k_link=math.inf)
    finite = finite_parameters(params)
    p, pd, pdd = trajectory.p, trajectory.pdot, trajectory.pddot
    out = {"rigid": rigid, "finite": finite}
    for case in CASES:
        r_rigid = Manipulator.paper_case(case, rigid)
        r_finite = Manipulator.paper_case(case, finite)
        loads = {
            "free": np.zeros_like(p),
            "loaded": wrench_at_A(r_rigid, p, [study.fx, 0.0, 0.0], study.at),
        }
        out[case] = {}
        for key, F in loads.items():
            if runs is not None:
                paper_d_alpha = runs[case][key].d_alpha
            else:
                paper_d_alpha = r_rigid.deformation(p, pd, pdd, F).d_alpha
            finite_dp = r_finite.deflection(p, pd, pdd, F).dp
            out[case][key] = {
                "paper": paper_d_alpha,
                "weighted": r_rigid.weighted_deformation(p, pd, pdd, F).d_alpha,
                "stiffness_rigid": r_rigid.deflection(p, pd, pdd, F).dp[:, 2],
                "stiffness_finite": finite_dp[:, 2],
                "dx_finite": finite_dp[:, 0],
                "dy_finite": finite_dp[:, 1],
                "dA_finite": np.hypot(finite_dp[:, 0], finite_dp[:, 1]),
            }
    return out


def finite_text(finite: Parameters) -> str:
    """Where the finite stiffnesses come from, in one phrase."""
    realistic = realistic_parameters(finite)
    if finite.k_slider == realistic.k_slider and finite.k_link == realistic.k_link:
        return (
            f"k_slider = {finite.k_slider:.3g} N/m (ball-screw drive), k_link = "
            f"{finite.k_link:.3g} N/m (links of the struts' section, E0 SA / L)"
        )
    return f"k_slider = {finite.k_slider:.3g} N/m, k_link = {finite.k_link:.3g} N/m (given)"


def summary_columns(comp: dict) -> dict:
    """Per-case maxima as summary columns ``{case: {column: value}}``."""

    cols = {}
    for case in CASES:
        row = {}
        for key, tag in (("free", "no_payload"), ("loaded", "payload")):
            for model in MODELS:
                row[f"max_abs_d_alpha_{model}_{tag} [rad]"] = float(
                    np.max(np.abs(comp[case][key][model]))
                )
            row[f"max_dA_finite_{tag} [m]"] = float(np.max(comp[case][key]["dA_finite"]))
        cols[case] = row
    return cols


def summary_lines(comp: dict) -> list[str]:
    """What the comparison shows, in numbers (one line each)."""

    cols = summary_columns(comp)

    def worst(key, a, b, cases=CASES):
        return max(float(np.max(np.abs(comp[c][key][a] - comp[c][key][b]))) for c in cases)

    lines = []
    lines.append(
        "Eq. 49 weighted by k_i against the stiffness model with rigid drives and links: they "
        "differ by what u_i + u^J_i holds beyond -tau_i / k_i, the struts' own inertia and "
        "weight (Eqs. 45, 48) and the joint, which Eq. 48 loads with those alone and the "
        "stiffness model with the whole strut force; at most "
        f"{worst('free', 'weighted', 'stiffness_rigid') * 1e6:.2f} urad without and "
        f"{worst('loaded', 'weighted', 'stiffness_rigid') * 1e6:.2f} urad with payload."
    )
    ratio = {
        c: cols[c]["max_abs_d_alpha_paper_no_payload [rad]"]
        / cols[c]["max_abs_d_alpha_weighted_no_payload [rad]"]
        for c in CASES
    }
    lines.append(
        "Unweighted (paper) against weighted Eq. 49, max |d_alpha| ratio without payload: "
        + ", ".join(f"{c} {v:.3f}" for c, v in ratio.items())
        + " (the weights matter only with more than one active strut)."
    )
    for _key, tag, what in (("free", "no_payload", "without"), ("loaded", "payload", "with")):
        parts = []
        for c in CASES:
            fin = cols[c][f"max_abs_d_alpha_stiffness_finite_{tag} [rad]"]
            rig = cols[c][f"max_abs_d_alpha_stiffness_rigid_{tag} [rad]"]
            dA = cols[c][f"max_dA_finite_{tag} [m]"]
            parts.append(f"{c} {rig * 1e6:.2f} -> {fin * 1e6:.2f} urad, |dA| <= {dA * 1e6:.1f} um")
        lines.append(
            f"Finite drives and links, {what} payload (max |d_alpha| rigid -> finite; "
            "max |dA|): " + "; ".join(parts) + "."
        )
    one, two = (
        cols[c]["max_abs_d_alpha_stiffness_finite_no_payload [rad]"] for c in ("one", "two")
    )
    lines.append(
        f"Stiffness model with finite drives and links, max |d_alpha| one / two = "
        f"{one / two:.3f} without payload."
    )
    return lines


def summary_markdown(comp: dict) -> str:
    """The comparison as a Markdown section (appended to ``summary.md``)."""

    cols = summary_columns(comp)
    head = ["case"] + [f"max abs d_alpha (urad), {MODEL_LABELS[m]}" for m in MODELS]
    head += ["max abs dA (um), finite"]
    out = [
        "",
        "## The stiffness model beside Eq. 49",
        "",
        f"Finite set: {finite_text(comp['finite'])}; rigid set: k_slider = k_link = inf. "
        "Each cell: no payload / payload.",
        "",
        "| " + " | ".join(head) + " |",
        "|" + "---|" * len(head),
    ]
    for c in CASES:
        cells = [c]
        for m in MODELS:
            a = cols[c][f"max_abs_d_alpha_{m}_no_payload [rad]"]
            b = cols[c][f"max_abs_d_alpha_{m}_payload [rad]"]
            cells.append(f"{a * 1e6:.2f} / {b * 1e6:.2f}")
        cells.append(
            f"{cols[c]['max_dA_finite_no_payload [m]'] * 1e6:.1f} / "
            f"{cols[c]['max_dA_finite_payload [m]'] * 1e6:.1f}"
        )
        out.append("| " + " | ".join(cells) + " |")
    out += [""] + [f"- {line}" for line in summary_lines(comp)]
    return "\n".join(out) + "\n"


__all__ = [
    "MODELS",
    "run",
    "finite_parameters",
    "finite_text",
    "summary_columns",
    "summary_lines",
    "summary_markdown",
]
