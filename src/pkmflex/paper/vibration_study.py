"""The elastic model's vibration along Section 4's path, beside the quasi-static deflection
(MODEL.md, "Vibration").

For the cases none, one and two, with the rigid drives and links of Table 1 and with the finite
set of the stiffness comparison (:func:`pkmflex.paper.stiffness_study.finite_parameters`):

- the natural frequencies along the path (the lowest, and how many modes);
- the elastic response along the paper's motion (sampled for :data:`RESOLUTION` steps a period
  of the highest frequency), modal damping :data:`DAMPING`, against the stiffness model's
  quasi-static deflection and the paper's Eq. 49 ``d_alpha``: the dynamic amplification
  ``max |dynamic| / max |quasi-static|`` per coordinate;
- how the amplification of case two changes with the S-curve's jerk limit (:data:`JERKS`) and
  the drive stiffness (:data:`DRIVES`).

:func:`run` computes them (``pkmflex.paper.run`` stores them under ``"vibration"``);
:func:`summary_markdown` and :func:`summary_columns` report them.
"""

from __future__ import annotations

import math

import numpy as np

from ..model.parameters import Parameters
from ..model.study import CASES
from ..motion.elastic_response import DAMPING, RESOLUTION, elastic_response, samples_needed
from ..motion.trajectory import line_trajectory
from ..robot.manipulator import Manipulator
from ..stiffness.springs import ball_screw_stiffness
from .stiffness_study import finite_parameters, finite_text

#: The sets of the study: Table 1's rigid drives and links, and the finite set.
SETS = ("rigid", "finite")
#: The jerk limits of the amplification study (m/s^3); the paper's default is 100.
JERKS = (25.0, 50.0, 100.0, 200.0, 400.0, 1000.0)
#: The drive stiffnesses of the amplification study (N/m): a third of the ball screw's, the
#: ball screw's (1.01e8) and three times it; the links of the finite set.
DRIVES = (ball_screw_stiffness() / 3, ball_screw_stiffness(), 3 * ball_screw_stiffness())


def _motion(study, robots, j_max=None):
    """The paper's path with ``j_max``, sampled for the elastic response of every one of
    ``robots`` (the most samples any needs, at least the study's)."""
    j_max = study.j_max if j_max is None else j_max
    probe = line_trajectory(study.start, study.end, study.v_max, study.a_max, j_max, n=1001)
    duration = float(probe.t[-1])
    # 2 % beyond what the probe's poses need: the highest frequency between them
    need = [samples_needed(r, 1.02 * duration, RESOLUTION, probe.p) for r in robots]
    n = max([study.n] + need)
    return line_trajectory(study.start, study.end, study.v_max, study.a_max, j_max, n=n)


def _regular(robot, trajectory) -> bool:
    """True if ``robot``'s elastic model is regular along ``trajectory``."""
    try:
        robot.natural_frequencies(trajectory.p)
    except ValueError:
        return False
    return True


def run(params: Parameters, study, trajectory) -> dict:
    """The frequencies along ``trajectory`` and the elastic responses along the paper's motion.

    Returns ``{"finite_parameters": Parameters, "motion": Trajectory (the responses'), set:
    {case: {"hz": (N, k), "response": ElasticResponse}}, "amplification": {"jerk": (J,),
    "k_slider": (D,), "d_alpha": (D, J), "dA": (D, J)}}``.
    """
    finite = finite_parameters(params)
    out = {"finite_parameters": finite}
    robots = {
        (name, case): Manipulator.paper_case(case, par)
        for name, par in (("rigid", params), ("finite", finite))
        for case in CASES
    }
    try:
        motion = _motion(study, robots.values())
    except ValueError:  # some elastic model is singular: sample for the others
        regular = [r for r in robots.values() if _regular(r, trajectory)]
        motion = _motion(study, regular)
    out["motion"] = motion
    for name in SETS:
        out[name] = {}
        for case in CASES:
            robot = robots[name, case]
            try:
                out[name][case] = {
                    "hz": np.atleast_2d(robot.natural_frequencies(trajectory.p).hz),
                    "response": elastic_response(robot, motion, damping=DAMPING),
                }
            except ValueError as exc:  # the elastic model is singular for these parameters
                out[name][case] = {"error": " ".join(str(exc).split())}
    amp_a = np.empty((len(DRIVES), len(JERKS)))
    amp_A = np.empty((len(DRIVES), len(JERKS)))
    for d, k_slider in enumerate(DRIVES):
        robot = Manipulator.paper_case("two", finite.replace(k_slider=k_slider))
        for j, jerk in enumerate(JERKS):
            try:
                res = elastic_response(robot, _motion(study, [robot], jerk), damping=DAMPING)
            except ValueError:
                amp_a[d, j] = amp_A[d, j] = math.nan
                continue
            amp_a[d, j] = res.amplification[2]
            dA = np.hypot(res.dp[:, 0], res.dp[:, 1])
            dA_qs = np.hypot(res.dp_quasi_static[:, 0], res.dp_quasi_static[:, 1])
            amp_A[d, j] = dA.max() / dA_qs.max()
    out["amplification"] = {
        "jerk": np.array(JERKS),
        "k_slider": np.array(DRIVES),
        "d_alpha": amp_a,
        "dA": amp_A,
    }
    return out


def summary_columns(vib: dict) -> dict:
    """Per-case numbers as summary columns ``{case: {column: value}}``."""
    cols = {}
    for case in CASES:
        row = {}
        for name in SETS:
            if "error" in vib[name][case]:
                row[f"min_lowest_hz_{name} [Hz]"] = math.nan
                row[f"max_lowest_hz_{name} [Hz]"] = math.nan
                row[f"amplification_d_alpha_{name} [-]"] = math.nan
                continue
            hz = vib[name][case]["hz"]
            res = vib[name][case]["response"]
            row[f"min_lowest_hz_{name} [Hz]"] = float(np.nanmin(hz[:, 0]))
            row[f"max_lowest_hz_{name} [Hz]"] = float(np.nanmax(hz[:, 0]))
            row[f"amplification_d_alpha_{name} [-]"] = float(res.amplification[2])
        cols[case] = row
    return cols


def summary_markdown(vib: dict) -> str:
    """The study as a Markdown section (appended to ``summary.md``)."""
    cols = summary_columns(vib)
    out = [
        "",
        "## Vibration: natural frequencies and the elastic response",
        "",
        f"Finite set: {finite_text(vib['finite_parameters'])}; rigid set: k_slider = k_link = inf "
        f"(one mode, the turn about A). Modal damping {DAMPING:.0%}; the response along the "
        f"paper's motion, {RESOLUTION} steps a period of the highest frequency, from the "
        "quasi-static deflection at rest. Amplification: max |dynamic| / max |quasi-static| "
        "d_alpha.",
        "",
        "| case | lowest frequency, rigid (Hz) | amplification, rigid | lowest frequency, "
        "finite (Hz) | modes, finite | amplification, finite |",
        "|---|---|---|---|---|---|",
    ]
    for case in CASES:
        c = cols[case]
        modes = vib["finite"][case]["hz"].shape[1] if "hz" in vib["finite"][case] else 0
        out.append(
            f"| {case} | {c['min_lowest_hz_rigid [Hz]']:.1f} to {c['max_lowest_hz_rigid [Hz]']:.1f}"
            f" | {c['amplification_d_alpha_rigid [-]']:.4f} | "
            f"{c['min_lowest_hz_finite [Hz]']:.1f} to {c['max_lowest_hz_finite [Hz]']:.1f} | "
            f"{modes} | {c['amplification_d_alpha_finite [-]']:.4f} |"
        )
    for name in SETS:
        for case in CASES:
            if "error" in vib[name][case]:
                out.append(f"\n{case}, {name} set: not computed: {vib[name][case]['error']}")
    amp = vib["amplification"]
    out += [
        "",
        "Case two, finite links, amplification of d_alpha (and of |dA|) against the jerk limit "
        "and the drive stiffness:",
        "",
        "| k_slider (N/m) | " + " | ".join(f"j_max {j:g} m/s^3" for j in amp["jerk"]) + " |",
        "|---|" + "---|" * len(amp["jerk"]),
    ]
    for d, k in enumerate(amp["k_slider"]):
        cells = [f"{a:.4f} ({b:.4f})" for a, b in zip(amp["d_alpha"][d], amp["dA"][d])]
        out.append(f"| {k:.3g} | " + " | ".join(cells) + " |")
    worst = float(np.nanmax(amp["d_alpha"])) if np.isfinite(amp["d_alpha"]).any() else math.nan
    out += [
        "",
        f"The largest amplification of d_alpha in the table is {worst:.4f}: "
        + (
            "the S-curve's loads change slowly against the machine's periods, and the "
            "quasi-static deflection is the dynamic one to within "
            f"{100 * (worst - 1):.2g} %."
            if math.isfinite(worst) and worst < 1.1
            else "the motion excites the machine's modes."
        ),
        "",
    ]
    return "\n".join(out)
