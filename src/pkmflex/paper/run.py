"""The paper's study (Section 4): its defaults, its path, its consistency checks, its run and
its summary.

:data:`STUDY` (a :class:`PaperStudy`) owns every default of Section 4: the path, the motion
limits, the payload of Section 4.2 and the limits of the maximum payload. The trajectory
module, the simulation and the command line take their defaults from it.

:func:`reproduce` runs Sections 4.1 and 4.2 for the cases none, one and two and writes the
figures, their data and the summary; :func:`consistency_findings` checks a parameter set along
the path (or given poses), which is how the study finds that the paper's strut 3 is too short.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..engine import memory
from ..engine.batches import progress_hook
from ..engine.validity import findings
from ..io.tables import write_csv
from ..model.machine import JOINTS
from ..model.parameters import Parameters
from ..model.study import CASES, STUDY, PaperStudy
from ..motion.simulation import simulate
from ..motion.trajectory import line_trajectory
from ..plots import figures as plot_figures
from ..plots.drawing import figure1
from ..robot.manipulator import Manipulator
from . import distribution_study, figures, stiffness_study, vibration_study


# -- the study ---------------------------------------------------------------------------------
def run(params: Parameters | None = None, study: PaperStudy = STUDY, progress=None) -> dict:
    """Sections 4.1 and 4.2 for the cases none, one and two.

    Returns ``{case: {"free", "loaded": SimulationResult, "payload+", "payload-": Payload}}``,
    the trajectory under the key ``"trajectory"``, the stiffness model beside Eq. 49
    (:func:`pkmflex.paper.stiffness_study.run`) under ``"stiffness"``, the force distributions
    side by side (:func:`pkmflex.paper.distribution_study.run`) under ``"distributions"`` and
    the elastic model's vibration (:func:`pkmflex.paper.vibration_study.run`) under
    ``"vibration"``.
    """
    # imported here: the trajectory and simulation modules take their defaults from this one

    params = Parameters.paper() if params is None else params
    # every run of the study is kept for the figures: refuse what does not fit, up front
    memory.require(
        study.n,
        memory.TRAJECTORY_BYTES
        + 2 * len(CASES) * memory.SIMULATION_BYTES
        + 2 * len(CASES) * memory.PAYLOAD_BYTES,
        "the paper's study",
        "use fewer samples: the figures need every run of the study in memory (1001 "
        "samples resolve it; `pkmflex simulate --out FILE` streams a single run)",
    )
    traj = line_trajectory(
        study.start, study.end, v_max=study.v_max, a_max=study.a_max, j_max=study.j_max, n=study.n
    )
    runs = {"trajectory": traj}

    report = progress_hook(progress)
    stages = 4 * len(CASES)

    def stage(k):
        # one progress over the whole study: stage k of the 12 passes over the samples
        if report is None:
            return None
        return lambda done, total: report(k * total + done, stages * total)

    for c, case in enumerate(CASES):
        robot = Manipulator.paper_case(case, params)
        free = simulate(robot, traj, progress=stage(4 * c))
        loaded = simulate(
            robot, traj, f_ext=[study.fx, 0.0, 0.0], at=study.at, progress=stage(4 * c + 1)
        )
        runs[case] = {
            "free": free,
            "loaded": loaded,
            "payload+": free.max_payload(
                study.d_alpha_allow, study.tau_max, +1, at=study.at, progress=stage(4 * c + 2)
            ),
            "payload-": free.max_payload(
                study.d_alpha_allow, study.tau_max, -1, at=study.at, progress=stage(4 * c + 3)
            ),
        }

    runs["stiffness"] = stiffness_study.run(params, study, traj, runs)

    runs["distributions"] = distribution_study.run(params, study, traj, runs)
    runs["vibration"] = vibration_study.run(params, study, traj)
    return runs


def most_common(labels):
    values, counts = np.unique(labels, return_counts=True)
    order = np.argsort(-counts)
    return ", ".join(f"{values[i]} {100.0 * counts[i] / len(labels):.0f} %" for i in order)


def summary(runs: dict, study: PaperStudy = STUDY) -> tuple[list[dict], list[str]]:
    """Per-case summary rows (numbers) and the paper's conclusion checked in numbers (lines)."""

    rows = []
    for case in CASES:
        r = runs[case]
        row = {"case": case, "actuators": ",".join(r["free"].actuators)}
        for key, tag in (("free", "no_payload"), ("loaded", "payload")):
            row[f"max_abs_d_alpha_{tag} [rad]"] = float(np.max(np.abs(r[key].d_alpha)))
        for key, tag in (("free", "no_payload"), ("loaded", "payload")):
            for j, joint in enumerate(JOINTS):
                active = joint in r[key].actuators
                row[f"max_abs_tau_{joint}_{tag} [N]"] = (
                    float(np.max(np.abs(r[key].tau[:, j]))) if active else math.nan
                )
        for key, tag in (("payload+", "+X"), ("payload-", "-X")):
            row[f"payload_min_{tag} [N]"] = float(np.min(r[key].fx_max))
            row[f"payload_mean_{tag} [N]"] = float(np.mean(r[key].fx_max))
            row[f"binding_{tag}"] = most_common(r[key].binding)
        rows.append(row)

    by = {row["case"]: row for row in rows}

    def ratio(key):
        a, b = by["one"][key], by["two"][key]
        return a / b if b != 0.0 else (math.nan if a == 0.0 else math.inf)

    def rms_difference(key):
        diff = runs["one"][key].d_alpha - runs["two"][key].d_alpha
        return float(np.sqrt(np.mean(np.square(diff))))

    lines = []
    for key, tag, what in (
        ("free", "no_payload", "Without payload (Section 4.1)"),
        ("loaded", "payload", "With payload (Section 4.2)"),
    ):
        col = f"max_abs_d_alpha_{tag} [rad]"
        lines.append(
            f"{what}: max |d_alpha| one / two = {by['one'][col] * 1e6:.2f} / "
            f"{by['two'][col] * 1e6:.2f} urad = {ratio(col):.3f}; RMS of "
            f"d_alpha(one) - d_alpha(two) = {rms_difference(key) * 1e6:.2f} urad."
        )
    free_col, load_col = "max_abs_d_alpha_no_payload [rad]", "max_abs_d_alpha_payload [rad]"
    growth = {c: by[c][load_col] / by[c][free_col] for c in CASES}
    lines.append(
        "Effect of the payload on the deformation (max |d_alpha| with / without payload): "
        + ", ".join(f"{c} {g:.4f}" for c, g in growth.items())
        + "."
    )
    lines.append(
        "Maximum payload one / two: min "
        f"{ratio('payload_min_+X [N]'):.3f} (+X), {ratio('payload_min_-X [N]'):.3f} (-X); "
        f"mean {ratio('payload_mean_+X [N]'):.3f} (+X), "
        f"{ratio('payload_mean_-X [N]'):.3f} (-X)."
    )
    forces = [
        f"{j} {ratio(f'max_abs_tau_{j}_no_payload [N]'):.3f}; "
        f"{ratio(f'max_abs_tau_{j}_payload [N]'):.3f}"
        for j in ("q1", "q2", "l1", "l2")
    ]
    lines.append(
        "Driving forces one / two (max |tau_j|, no payload; with payload): "
        + ", ".join(forces)
        + "."
    )
    full = verdicts(runs, study)
    (r_free, r_load), holds, larger = full["ratios"], full["similar"], full["larger"]
    blocked = not_conclusive(runs, study)

    found = pose_findings(runs)
    flagged = sorted({f.split(":")[0] for f in found})
    qualifier = f", but see the pose findings ({', '.join(flagged)})" if found else ""

    def verdict(ok):
        if blocked:
            return "NOT CONCLUSIVE"
        return "HOLDS" if ok else "DOES NOT HOLD"

    lines.append(
        f"Conclusion (one additional branch deforms about as little as two, i.e. max |d_alpha| "
        f"one / two <= {study.similar_ratio}): {verdict(holds)} "
        f"({r_free:.3f} without, {r_load:.3f} with payload){qualifier}."
    )
    lines.append(
        "Conclusion (the deformation with payload is greater than without, cases one and two): "
        f"{verdict(larger)} (one {growth['one']:.4f}, two {growth['two']:.4f}){qualifier}."
    )
    lines += [f"Not conclusive: {why}" for why in blocked]
    lines += [f"Pose finding: {what}." for what in found]
    return rows, lines


def pose_findings(runs: dict) -> list[str]:
    """The pose checks each case's path fails, with the sliders' columns and every active
    strut's telescopic range checked (:meth:`Manipulator.check_poses`): one text per case and
    reason, ``"case two: strut out of telescopic range at 2001 of 2001 samples (the first:
    l3 = ...)"``.

    The paper's study runs every case along the whole path whatever these say (its Table 1
    gives the struts' part lengths, not their strokes); a conclusion drawn from a case that
    fails them is about a machine that could not make the motion as built."""
    traj = runs["trajectory"]
    out = []
    for case in CASES:
        robot = runs[case]["free"].robot
        report = robot.check_poses(traj.p, check_columns=True, check_struts=True)
        for reason, count in report.counts.items():
            # the report's own message is of its first invalid sample, whatever its reason
            first = int(np.flatnonzero(report.reasons == reason)[0])
            one = robot.check_poses(traj.p[first], check_columns=True, check_struts=True)
            detail = one.first.rsplit(f"{reason}: ", 1)[-1]
            out.append(
                f"case {case}: {reason} at {count} of {len(traj)} samples (the first: {detail})"
            )
    return out


#: Fewest samples in a phase of the S-profile for a run to resolve it.
MIN_SAMPLES_PER_PHASE = 10


def verdicts(runs: dict, study: PaperStudy = STUDY, every: int = 1) -> dict:
    """The two conclusions of the paper on every ``every``-th sample of the runs.

    Returns ``{"ratios": (no payload, payload) of max |d_alpha| one / two, "similar": bool,
    "growth": {case: max |d_alpha| with / without payload}, "larger": bool}``.
    """

    def peak(case, key):
        return float(np.max(np.abs(runs[case][key].d_alpha[::every])))

    def div(a, b):
        return a / b if b != 0.0 else (math.nan if a == 0.0 else math.inf)

    ratios = tuple(div(peak("one", key), peak("two", key)) for key in ("free", "loaded"))
    growth = {c: div(peak(c, "loaded"), peak(c, "free")) for c in CASES}
    return {
        "ratios": ratios,
        "similar": all(r <= study.similar_ratio for r in ratios),
        "growth": growth,
        "larger": all(growth[c] > 1.0 for c in ("one", "two")),
    }


def not_conclusive(runs: dict, study: PaperStudy = STUDY) -> list[str]:
    """Why the runs cannot decide the paper's conclusions (empty if they can).

    A run too coarse to conclude: a phase of the S-profile holds fewer than
    :data:`MIN_SAMPLES_PER_PHASE` samples, or a conclusion changes when only every other
    sample is used (the sampled maxima have not converged). A run outside the deformation
    model's validity (:mod:`pkmflex.engine.validity`) concludes nothing about the machine.
    """
    out = []
    traj = runs["trajectory"]
    dt = traj.duration / (len(traj) - 1)
    if traj.phases:
        begin, end, name = min(traj.phases, key=lambda ph: ph[1] - ph[0])
        per = (end - begin) / dt
        if per < MIN_SAMPLES_PER_PHASE:
            need = int(math.ceil(MIN_SAMPLES_PER_PHASE * traj.duration / (end - begin))) + 1
            out.append(
                f"too coarse to conclude: {len(traj)} samples put {per:.2g} in the shortest "
                f"phase of the S-profile ({name}, {end - begin:.3g} s), fewer than "
                f"{MIN_SAMPLES_PER_PHASE}; use at least n = {need}."
            )
    if len(traj) >= 5:
        full, half = verdicts(runs, study), verdicts(runs, study, every=2)
        changed = [k for k in ("similar", "larger") if full[k] != half[k]]
        if changed:
            out.append(
                "too coarse to conclude: the conclusion(s) "
                + ", ".join(
                    {"similar": "one ~ two", "larger": "payload > none"}[k] for k in changed
                )
                + f" change when only every other of the {len(traj)} samples is used; "
                "use more samples."
            )

    for case in CASES:
        for key in ("free", "loaded"):
            res = runs[case][key]
            found = findings(res.robot.params, res.d_alpha, res.u, res.u_joint)
            if found:
                out.append(
                    f"the deformation is outside the model's validity (case {case}): "
                    + "; ".join(found)
                    + "."
                )
                return out
    return out


def _fmt_number(v, scale=1.0, digits=1):
    return "-" if isinstance(v, float) and math.isnan(v) else f"{v * scale:.{digits}f}"


def summary_markdown(rows, lines, setup: str) -> str:
    """The summary as a Markdown document (the table printed by ``pkmflex reproduce``)."""

    head = ["case", "actuators", "max abs d_alpha (urad) no payload / payload"]
    head += [f"max abs tau {j} (N) no payload / payload" for j in JOINTS]
    head += ["max payload +X (N) min / mean", "max payload -X (N) min / mean", "binding +X"]
    out = [
        "# pkmflex reproduce: summary",
        "",
        setup,
        "",
        "| " + " | ".join(head) + " |",
        "|" + "---|" * len(head),
    ]
    for r in rows:
        cells = [
            r["case"],
            r["actuators"],
            f"{_fmt_number(r['max_abs_d_alpha_no_payload [rad]'], 1e6, 2)} / "
            f"{_fmt_number(r['max_abs_d_alpha_payload [rad]'], 1e6, 2)}",
        ]
        for j in JOINTS:
            a, b = r[f"max_abs_tau_{j}_no_payload [N]"], r[f"max_abs_tau_{j}_payload [N]"]
            cells.append("-" if math.isnan(a) else f"{_fmt_number(a)} / {_fmt_number(b)}")
        for tag in ("+X", "-X"):
            low, mean = r[f"payload_min_{tag} [N]"], r[f"payload_mean_{tag} [N]"]
            cells.append(f"{_fmt_number(low)} / {_fmt_number(mean)}")
        cells.append(r["binding_+X"])
        out.append("| " + " | ".join(cells) + " |")
    out += ["", "## The paper's conclusion, in numbers", ""] + [f"- {line}" for line in lines]
    return "\n".join(out) + "\n"


def setup_text(params: Parameters, study: PaperStudy, duration: float) -> str:
    """One paragraph stating the settings of a run."""
    return (
        f"Section 4: A from {tuple(study.start[:2])} m to {tuple(study.end[:2])} m, alpha "
        f"{study.start[2]:.4f} to {study.end[2]:.4f} rad; v_max = {study.v_max:g} m/s, "
        f"a_max = {study.a_max:g} m/s^2, j_max = {study.j_max:g} m/s^3, duration "
        f"{duration:.4f} s, {study.n} samples; joint stiffness k = {params.k:g} N/m; "
        f"payload (Section 4.2) Fx = {study.fx:g} N at {study.at}; maximum payload within "
        f"|d_alpha| <= {study.d_alpha_allow:g} rad, |tau_j| <= {study.tau_max:g} N."
    )


def reproduce(
    out_dir,
    params: Parameters | None = None,
    study: PaperStudy = STUDY,
    progress=None,
    fig_format: str = "png",
    dpi: int = 120,
) -> str:
    """Run the study and write Figs. 2-8 (``fig_format``: png, svg or pdf, and CSV), Fig. 1
    reconstructed (the machine at the start pose, :func:`pkmflex.plots.drawing.figure1`), every
    sample as CSV, and ``summary.md`` / ``summary.csv`` into ``out_dir``; return the summary
    as Markdown. ``dpi`` is the resolution of PNG figures.

    Beside the paper's figures: ``stiffness_d_alpha.png`` and ``stiffness_deflection.png``
    (with CSVs), the stiffness model beside Eq. 49, and ``distributions_d_alpha.png`` and
    ``distributions_payload.png`` (with CSVs), the force distributions over the redundant
    actuators side by side; ``vibration_frequency.png``, ``vibration_response.png`` and
    ``vibration_amplification.png`` (with CSVs), the elastic model's lowest natural frequency
    along the path, its dynamic against its quasi-static deflection, and the amplification
    against the jerk limit and the drive stiffness; their numbers close the summary.

    Needs matplotlib (``pip install pkmflex[plot]``, or ``pkmflex[all]``).
    """

    plot_figures.require()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    params = Parameters.paper() if params is None else params
    # one progress over the whole run: 12 passes over the samples, then the figures and the
    # six sample files, each counted as one pass

    report = progress_hook(progress)
    passes = 4 * len(CASES) + 1 + 2 * len(CASES)
    n = study.n

    def done(k):
        if report is not None:
            report(k * n, passes * n)

    runs = run(
        params,
        study,
        None if report is None else (lambda d, t: report(d, t // (4 * len(CASES)) * passes)),
    )
    payload_text = f"Fx = {study.fx:g} N at {study.at}"
    limits_text = (
        f"at {study.at}, $|d\\alpha| \\leq$ {study.d_alpha_allow:g} rad, "
        f"$|\\tau_j| \\leq$ {study.tau_max:g} N"
    )
    figures.paper_figures(
        out,
        {c: runs[c] for c in CASES},
        payload_text,
        limits_text,
        fmt=fig_format,
        dpi=dpi,
        phases=runs["trajectory"].phases,
    )
    figure1(out / f"fig1.{fig_format}", params, study.start)  # the machine, to scale
    done(4 * len(CASES) + 1)
    for c, case in enumerate(CASES):
        runs[case]["free"].to_csv(out / f"simulation_{case}_no_payload.csv", runs[case]["payload+"])
        done(4 * len(CASES) + 2 + 2 * c)
        runs[case]["loaded"].to_csv(out / f"simulation_{case}_payload.csv")
        done(4 * len(CASES) + 3 + 2 * c)

    comp = runs["stiffness"]
    figures.stiffness_figures(
        out, runs["trajectory"].t, comp, stiffness_study.finite_text(comp["finite"]), payload_text
    )

    dist = runs["distributions"]
    figures.distribution_figures(out, runs["trajectory"].t, dist, payload_text, limits_text)
    vib = runs["vibration"]
    figures.vibration_figures(
        out, runs["trajectory"].t, vib, stiffness_study.finite_text(vib["finite_parameters"])
    )
    rows, lines = summary(runs, study)
    md = summary_markdown(rows, lines, setup_text(params, study, runs["trajectory"].duration))
    md += stiffness_study.summary_markdown(comp)
    md += distribution_study.summary_markdown(dist, study)
    md += vibration_study.summary_markdown(vib)
    extra = stiffness_study.summary_columns(comp)
    more = distribution_study.summary_columns(dist)
    vibration = vibration_study.summary_columns(vib)
    rows = [
        {**row, **extra[row["case"]], **more[row["case"]], **vibration[row["case"]]} for row in rows
    ]
    (out / "summary.md").write_text(md)
    write_csv(out / "summary.csv", {k: np.array([r[k] for r in rows]) for k in rows[0]})
    return md
