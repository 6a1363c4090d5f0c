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
import warnings
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import kernels, memory
from .parameters import Parameters
from .validation import PkmflexWarning

#: The paper's path (Section 4.1): A from (-0.4, 0.4) m to (0.4, 0.4) m, alpha from -pi/10 to
#: pi/10, linear in the path length of A.
PAPER_START = (-0.4, 0.4, -math.pi / 10)
PAPER_END = (0.4, 0.4, math.pi / 10)

#: The paper's cases, in the order of the study.
CASES = ("none", "one", "two")


@dataclass(frozen=True)
class PaperStudy:
    """The settings of Section 4 (MODEL.md, "The paper's simulation"); SI units.

    Attributes
    ----------
    start, end : (3,) tuple
        End poses of the path (m, m, rad).
    n : int
        Samples along the path.
    v_max, a_max, j_max : float
        Limits of the path-length profile of A (m/s, m/s^2, m/s^3); the paper gives only
        ``v_max``, the others are MODEL.md's defaults.
    fx : float
        Payload of Section 4.2, along X (N); the paper gives no value.
    at : {"A", "B", "centre"}
        Its point of application.
    d_alpha_allow : float
        Allowable |d_alpha| of the maximum payload (rad).
    tau_max : float
        Force limit of every actuator for the maximum payload (N); an assumption.
    similar_ratio : float
        max|d_alpha|(one) / max|d_alpha|(two) up to which one branch counts as deforming
        "about as little" as two.
    """

    start: tuple = PAPER_START
    end: tuple = PAPER_END
    n: int = 1001
    v_max: float = 1.2
    a_max: float = 10.0
    j_max: float = 100.0
    fx: float = 2000.0
    at: str = "A"
    d_alpha_allow: float = 1.0e-4
    tau_max: float = 1.0e4
    similar_ratio: float = 1.25

    def __post_init__(self):
        for name in ("v_max", "a_max", "j_max", "d_alpha_allow", "tau_max", "similar_ratio"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be a positive finite number, got {v!r}")
        if not (isinstance(self.fx, (int, float)) and math.isfinite(self.fx)):
            raise ValueError(f"fx must be a finite number (N), got {self.fx!r}")
        if isinstance(self.n, bool) or not isinstance(self.n, (int, np.integer)) or self.n < 2:
            raise ValueError(f"n must be an integer >= 2, got {self.n!r}")
        if self.at not in ("A", "B", "centre"):
            raise ValueError(f"at must be 'A', 'B' or 'centre', got {self.at!r}")

    @property
    def is_paper_path(self) -> bool:
        return tuple(self.start) == PAPER_START and tuple(self.end) == PAPER_END


#: The defaults of Section 4.
STUDY = PaperStudy()


def reference_path(n: int = 201, start=PAPER_START, end=PAPER_END) -> np.ndarray:
    """Poses (n, 3) on the straight path from ``start`` to ``end`` (default: the paper's),
    alpha linear in the path length of A."""
    s = np.linspace(0.0, 1.0, n)[:, None]
    return (1.0 - s) * np.asarray(start, dtype=np.float64) + s * np.asarray(end, dtype=np.float64)


# -- consistency along the path ------------------------------------------------------------------
def consistency_findings(params: Parameters, poses=None) -> list[str]:
    """What no single value of ``params`` shows; the set is accepted, each is worth a look.

    The inertias below the parallel-axis bound (:meth:`Parameters.inertia_findings`), and over
    the poses: every pose reachable by both links; each telescopic strut no longer than its
    two parts together and no shorter than the longer part; each slider on its column
    (``0 <= q_i <= H - h``). All three struts are checked (the parameters do not say which are
    actuated).

    Parameters
    ----------
    params : Parameters
    poses : (N, 3) or (3,) array_like, optional
        Poses (m, m, rad); default :func:`reference_path`, the paper's Section 4 path.

    Returns
    -------
    list of str
        One line per finding, empty when the set is consistent.
    """
    out = params.inertia_findings()
    P = reference_path() if poses is None else np.asarray(poses, dtype=np.float64)
    P = np.atleast_2d(P)
    if P.ndim != 2 or P.shape[1] != 3 or not np.isfinite(P).all():
        raise ValueError(f"poses must be finite with shape (3,) or (N, 3), got {P.shape}")
    where = "the paper's path" if poses is None else "the given poses"
    x = P[:, 0]
    for i, L, c in ((1, params.L1, -params.d / 2), (2, params.L2, params.d / 2)):
        far = ~(np.abs(x - c) < L)
        if far.any():
            j = int(np.argmax(far))
            out.append(
                f"{int(far.sum())} of {len(P)} poses ({where}) are out of reach of link {i} "
                f"(first: p = {_fmt(P[j])}, |x - c{i}| = {abs(P[j, 0] - c):.6g} m >= "
                f"L{i} = {L:.6g} m)"
            )
    reach = (np.abs(x + params.d / 2) < params.L1) & (np.abs(x - params.d / 2) < params.L2)
    if not reach.any():
        return out
    q = joint_coordinates(params, P[reach])
    for i in (1, 2, 3):
        upper, lower = getattr(params, f"l{i}1"), getattr(params, f"l{i}2")
        lo, hi = float(q[:, 1 + i].min()), float(q[:, 1 + i].max())
        if hi > upper + lower:
            out.append(
                f"strut {i} must reach {hi:.6g} m on {where}, longer than its two parts "
                f"together (l{i}1 + l{i}2 = {upper + lower:.6g} m)"
            )
        if lo < max(upper, lower):
            longer = f"l{i}1" if upper >= lower else f"l{i}2"
            out.append(
                f"strut {i} must shorten to {lo:.6g} m on {where}, shorter than its longer "
                f"part ({longer} = {max(upper, lower):.6g} m)"
            )
    top = params.H - params.h
    for i in (1, 2):
        lo, hi = float(q[:, i - 1].min()), float(q[:, i - 1].max())
        if lo < 0.0 or hi > top:
            out.append(
                f"slider {i} is driven off its column on {where}: q{i} in [{lo:.6g}, {hi:.6g}] "
                f"m, the column allows [0, H - h] = [0, {top:.6g}] m"
            )
    return out


def joint_coordinates(params: Parameters, P: np.ndarray) -> np.ndarray:
    """Joint coordinates (N, 5) (q1, q2, l1, l2, l3) of reachable poses (N, 3), compiled."""
    Pt = np.ascontiguousarray(np.asarray(P, dtype=np.float64).T)
    n = Pt.shape[1]
    q, bsc, psc = np.empty((5, n)), np.empty((4, n)), np.empty((6, n))
    kernels.inverse_kinematics(Pt, params.to_vector(), q, bsc, psc)
    return q.T


_WARNED: set = set()


def warn_findings(params: Parameters) -> None:
    """One :class:`PkmflexWarning` line for a parameter set with consistency findings.

    Once per distinct set per process, and never for the unmodified paper set, whose findings
    are properties of the reference data (``pkmflex check-params`` lists them), nor for the
    paper set with other slider-drive and link stiffnesses, which no finding depends on.
    """
    if (
        params in _WARNED
        or params.replace(k_slider=math.inf, k_link=math.inf) == Parameters.paper()
    ):
        return
    _WARNED.add(params)
    findings = consistency_findings(params)
    if findings:
        more = f" (and {len(findings) - 1} more)" if len(findings) > 1 else ""
        warnings.warn(
            f"{len(findings)} consistency finding(s) for this parameter set: {findings[0]}"
            f"{more}; list them with `pkmflex check-params --params FILE` or "
            "pkmflex.paper.consistency_findings(params)",
            PkmflexWarning,
            stacklevel=3,
        )


def _fmt(p) -> str:
    return "(" + ", ".join(f"{v:.6g}" for v in p) + ")"


# -- the study ---------------------------------------------------------------------------------
def run(params: Parameters | None = None, study: PaperStudy = STUDY, progress=None) -> dict:
    """Sections 4.1 and 4.2 for the cases none, one and two.

    Returns ``{case: {"free", "loaded": SimulationResult, "payload+", "payload-": Payload}}``,
    the trajectory under the key ``"trajectory"``, the stiffness model beside Eq. 49
    (:func:`pkmflex.stiffness_study.run`) under ``"stiffness"`` and the force distributions
    side by side (:func:`pkmflex.distribution_study.run`) under ``"distributions"``.
    """
    # imported here: the trajectory and simulation modules take their defaults from this one
    from .manipulator import Manipulator
    from .simulation import simulate
    from .trajectory import line_trajectory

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
    from .batches import progress_hook  # here: batches' table imports this module's STUDY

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
    from . import stiffness_study

    runs["stiffness"] = stiffness_study.run(params, study, traj, runs)
    from . import distribution_study

    runs["distributions"] = distribution_study.run(params, study, traj, runs)
    return runs


def most_common(labels):
    values, counts = np.unique(labels, return_counts=True)
    order = np.argsort(-counts)
    return ", ".join(f"{values[i]} {100.0 * counts[i] / len(labels):.0f} %" for i in order)


def summary(runs: dict, study: PaperStudy = STUDY) -> tuple[list[dict], list[str]]:
    """Per-case summary rows (numbers) and the paper's conclusion checked in numbers (lines)."""
    from .manipulator import JOINTS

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

    def verdict(ok):
        if blocked:
            return "NOT CONCLUSIVE"
        return "HOLDS" if ok else "DOES NOT HOLD"

    lines.append(
        f"Conclusion (one additional branch deforms about as little as two, i.e. max |d_alpha| "
        f"one / two <= {study.similar_ratio}): {verdict(holds)} "
        f"({r_free:.3f} without, {r_load:.3f} with payload)."
    )
    lines.append(
        "Conclusion (the deformation with payload is greater than without, cases one and two): "
        f"{verdict(larger)} (one {growth['one']:.4f}, two {growth['two']:.4f})."
    )
    lines += [f"Not conclusive: {why}" for why in blocked]
    return rows, lines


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
    model's validity (:mod:`pkmflex.validity`) concludes nothing about the machine.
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
    from .validity import findings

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
    from .manipulator import JOINTS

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
    reconstructed (the machine at the start pose, :func:`pkmflex.drawing.figure1`), every
    sample as CSV, and ``summary.md`` / ``summary.csv`` into ``out_dir``; return the summary
    as Markdown. ``dpi`` is the resolution of PNG figures.

    Beside the paper's figures: ``stiffness_d_alpha.png`` and ``stiffness_deflection.png``
    (with CSVs), the stiffness model beside Eq. 49, and ``distributions_d_alpha.png`` and
    ``distributions_payload.png`` (with CSVs), the force distributions over the redundant
    actuators side by side; the maxima of both close the summary.

    Needs matplotlib (``pip install pkmflex[plot]``, or ``pkmflex[all]``).
    """
    from . import plots
    from .simulation import write_csv

    plots.require()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    params = Parameters.paper() if params is None else params
    # one progress over the whole run: 12 passes over the samples, then the figures and the
    # six sample files, each counted as one pass
    from .batches import progress_hook  # here: batches' table imports this module's STUDY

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
        f"at {study.at}, |d_alpha| <= {study.d_alpha_allow:g} rad, |tau_j| <= {study.tau_max:g} N"
    )
    plots.paper_figures(
        out,
        {c: runs[c] for c in CASES},
        payload_text,
        limits_text,
        fmt=fig_format,
        dpi=dpi,
        phases=runs["trajectory"].phases,
    )
    plots.figure1(out / f"fig1.{fig_format}", params, study.start)  # the machine, to scale
    done(4 * len(CASES) + 1)
    for c, case in enumerate(CASES):
        runs[case]["free"].to_csv(out / f"simulation_{case}_no_payload.csv", runs[case]["payload+"])
        done(4 * len(CASES) + 2 + 2 * c)
        runs[case]["loaded"].to_csv(out / f"simulation_{case}_payload.csv")
        done(4 * len(CASES) + 3 + 2 * c)
    from . import stiffness_study

    comp = runs["stiffness"]
    plots.stiffness_figures(
        out, runs["trajectory"].t, comp, stiffness_study.finite_text(comp["finite"]), payload_text
    )
    from . import distribution_study

    dist = runs["distributions"]
    plots.distribution_figures(out, runs["trajectory"].t, dist, payload_text, limits_text)
    rows, lines = summary(runs, study)
    md = summary_markdown(rows, lines, setup_text(params, study, runs["trajectory"].duration))
    md += stiffness_study.summary_markdown(comp)
    md += distribution_study.summary_markdown(dist, study)
    extra = stiffness_study.summary_columns(comp)
    more = distribution_study.summary_columns(dist)
    rows = [{**row, **extra[row["case"]], **more[row["case"]]} for row in rows]
    (out / "summary.md").write_text(md)
    write_csv(out / "summary.csv", {k: np.array([r[k] for r in rows]) for k in rows[0]})
    return md
