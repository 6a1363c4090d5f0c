"""The ``pkmflex`` command: reproduce the paper's Section 4, simulate one machine, check parameters.

    pkmflex reproduce --out DIR        Figs. 2-8, their CSVs and summary.md / summary.csv
    pkmflex simulate [options]         one machine along a straight-line trajectory
    pkmflex check-params [--params F]  consistency findings of a parameter set

A user error (bad argument, invalid pose, missing file) prints one line
``pkmflex: error: ...`` to stderr and exits with status 2.
"""
from __future__ import annotations

import argparse
import math
import sys
import time
import warnings
from pathlib import Path

import numpy as np

from .manipulator import JOINTS, PAPER_CASES, Manipulator
from . import parameters, validation
from .parameters import Parameters
from .simulation import APPLICATION_POINTS, TAU_MAX_DEFAULT, simulate, write_csv
from .trajectory import PAPER_END, PAPER_START, line_trajectory

PROG = "pkmflex"

#: Default payload of Section 4.2 (MODEL.md): 2000 N along +X at A.
FX_DEFAULT = 2000.0

#: A ratio max|d_alpha|(one) / max|d_alpha|(two) up to this value counts as "about as little".
SIMILAR_RATIO = 1.25


class UsageError(Exception):
    """A mistake of the user: reported in one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise UsageError(message)


# -- argument helpers ---------------------------------------------------------------------------
def _number(convert, ok, requirement, kind="a number"):
    """An argparse type: ``convert`` the text, then require ``ok(value)``."""
    def parse(text):
        try:
            v = convert(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not {kind}: {text!r}") from None
        if not ok(v):
            raise argparse.ArgumentTypeError(f"must be {requirement}, got {text!r}")
        return v
    return parse


_positive = _number(float, lambda v: math.isfinite(v) and v > 0, "a positive finite number")
_finite = _number(float, math.isfinite, "finite")
_count = _number(int, lambda v: v >= 2, "at least 2", kind="an integer")


def _pose(text):
    parts = text.replace(" ", "").split(",")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"a pose is x,y,alpha (m, m, rad), got {text!r}")
    return tuple(_finite(p) for p in parts)


def _actuators(text):
    acts = tuple(a for a in text.replace(" ", "").split(",") if a)
    unknown = [a for a in acts if a not in JOINTS]
    if unknown:
        raise argparse.ArgumentTypeError(f"unknown actuator(s) {','.join(unknown)}; "
                                         f"choose among {','.join(JOINTS)}")
    return acts


def load_parameters(path=None, k=None) -> Parameters:
    """The paper's parameters, or those of a TOML file; ``k`` overrides the joint stiffness."""
    if path is None:
        params = Parameters.paper()
    else:
        if not Path(path).is_file():
            raise UsageError(f"parameter file not found: {path}")
        try:
            params = Parameters.from_toml(path)
        except (parameters.ParameterFileError, ValueError, TypeError, KeyError, OSError) as exc:
            text = str(exc)
            raise UsageError(text if str(path) in text
                             else f"cannot read parameters from {path}: {text}") from None
    if k is not None:
        params = params.replace(k=k)
    return params


def _progress_for(n):
    """A stderr progress line for long runs on a terminal, else nothing."""
    return True if (n > 200_000 and sys.stderr.isatty()) else None


# -- reproduce ------------------------------------------------------------------------------------
def run_paper(params: Parameters, n: int, v_max: float, a_max: float, j_max: float, fx: float,
              at: str, d_alpha_allow: float, tau_max: float, progress=None) -> dict:
    """Sections 4.1 and 4.2 for the cases none, one and two.

    Returns ``{case: {"free", "loaded": SimulationResult, "payload+", "payload-": Payload}}``
    and the trajectory under the key ``"trajectory"``.
    """
    traj = line_trajectory(PAPER_START, PAPER_END, v_max=v_max, a_max=a_max, j_max=j_max, n=n)
    runs = {"trajectory": traj}
    for case in ("none", "one", "two"):
        robot = Manipulator.paper_case(case, params)
        free = simulate(robot, traj, progress=progress)
        loaded = simulate(robot, traj, f_ext=[fx, 0.0, 0.0], at=at, progress=progress)
        runs[case] = {
            "free": free, "loaded": loaded,
            "payload+": free.max_payload(d_alpha_allow, tau_max, +1, at=at),
            "payload-": free.max_payload(d_alpha_allow, tau_max, -1, at=at),
        }
    return runs


def _most_common(labels):
    values, counts = np.unique(labels, return_counts=True)
    order = np.argsort(-counts)
    return ", ".join(f"{values[i]} {100.0 * counts[i] / len(labels):.0f} %" for i in order)


def summary(runs: dict) -> tuple[list[dict], list[str]]:
    """Per-case summary rows (numbers) and the paper's conclusion checked in numbers (lines)."""
    rows = []
    for case in ("none", "one", "two"):
        r = runs[case]
        row = {"case": case, "actuators": ",".join(r["free"].actuators)}
        for key, tag in (("free", "no_payload"), ("loaded", "payload")):
            row[f"max_abs_d_alpha_{tag} [rad]"] = float(np.max(np.abs(r[key].d_alpha)))
        for key, tag in (("free", "no_payload"), ("loaded", "payload")):
            for j, joint in enumerate(JOINTS):
                active = joint in r[key].actuators
                row[f"max_abs_tau_{joint}_{tag} [N]"] = (
                    float(np.max(np.abs(r[key].tau[:, j]))) if active else math.nan)
        for key, tag in (("payload+", "+X"), ("payload-", "-X")):
            row[f"payload_min_{tag} [N]"] = float(np.min(r[key].fx_max))
            row[f"payload_mean_{tag} [N]"] = float(np.mean(r[key].fx_max))
            row[f"binding_{tag}"] = _most_common(r[key].binding)
        rows.append(row)

    by = {row["case"]: row for row in rows}

    def ratio(key):
        return by["one"][key] / by["two"][key]

    def rms_difference(key):
        diff = runs["one"][key].d_alpha - runs["two"][key].d_alpha
        return float(np.sqrt(np.mean(np.square(diff))))

    lines = []
    for key, tag, what in (("free", "no_payload", "Without payload (Section 4.1)"),
                           ("loaded", "payload", "With payload (Section 4.2)")):
        col = f"max_abs_d_alpha_{tag} [rad]"
        lines.append(f"{what}: max |d_alpha| one / two = {by['one'][col] * 1e6:.2f} / "
                     f"{by['two'][col] * 1e6:.2f} urad = {ratio(col):.3f}; RMS of "
                     f"d_alpha(one) - d_alpha(two) = {rms_difference(key) * 1e6:.2f} urad.")
    free_col, load_col = "max_abs_d_alpha_no_payload [rad]", "max_abs_d_alpha_payload [rad]"
    growth = {c: by[c][load_col] / by[c][free_col] for c in ("none", "one", "two")}
    lines.append("Effect of the payload on the deformation (max |d_alpha| with / without payload): "
                 + ", ".join(f"{c} {g:.4f}" for c, g in growth.items()) + ".")
    lines.append("Maximum payload one / two: min "
                 f"{ratio('payload_min_+X [N]'):.3f} (+X), {ratio('payload_min_-X [N]'):.3f} (-X); "
                 f"mean {ratio('payload_mean_+X [N]'):.3f} (+X), "
                 f"{ratio('payload_mean_-X [N]'):.3f} (-X).")
    forces = [f"{j} {ratio(f'max_abs_tau_{j}_no_payload [N]'):.3f}; "
              f"{ratio(f'max_abs_tau_{j}_payload [N]'):.3f}" for j in ("q1", "q2", "l1", "l2")]
    lines.append("Driving forces one / two (max |tau_j|, no payload; with payload): "
                 + ", ".join(forces) + ".")
    r_free, r_load = ratio(free_col), ratio(load_col)
    holds = r_free <= SIMILAR_RATIO and r_load <= SIMILAR_RATIO
    lines.append(
        f"Conclusion (one additional branch deforms about as little as two, i.e. max |d_alpha| "
        f"one / two <= {SIMILAR_RATIO}): {'HOLDS' if holds else 'DOES NOT HOLD'} "
        f"({r_free:.3f} without, {r_load:.3f} with payload).")
    larger = all(growth[c] > 1.0 for c in ("one", "two"))
    lines.append(
        "Conclusion (the deformation with payload is greater than without, cases one and two): "
        f"{'HOLDS' if larger else 'DOES NOT HOLD'} (one {growth['one']:.4f}, two "
        f"{growth['two']:.4f}).")
    return rows, lines


def _fmt(v, scale=1.0, digits=1):
    return "-" if isinstance(v, float) and math.isnan(v) else f"{v * scale:.{digits}f}"


def summary_markdown(rows, lines, setup: str) -> str:
    """The summary as a Markdown document (the table printed by ``pkmflex reproduce``)."""
    head = ["case", "actuators", "max abs d_alpha (urad) no payload / payload"]
    head += [f"max abs tau {j} (N) no payload / payload" for j in JOINTS]
    head += ["max payload +X (N) min / mean", "max payload -X (N) min / mean", "binding +X"]
    out = ["# pkmflex reproduce: summary", "", setup, "",
           "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for r in rows:
        cells = [r["case"], r["actuators"],
                 f"{_fmt(r['max_abs_d_alpha_no_payload [rad]'], 1e6, 2)} / "
                 f"{_fmt(r['max_abs_d_alpha_payload [rad]'], 1e6, 2)}"]
        for j in JOINTS:
            a, b = r[f"max_abs_tau_{j}_no_payload [N]"], r[f"max_abs_tau_{j}_payload [N]"]
            cells.append("-" if math.isnan(a) else f"{_fmt(a)} / {_fmt(b)}")
        for tag in ("+X", "-X"):
            low, mean = r[f"payload_min_{tag} [N]"], r[f"payload_mean_{tag} [N]"]
            cells.append(f"{_fmt(low)} / {_fmt(mean)}")
        cells.append(r["binding_+X"])
        out.append("| " + " | ".join(cells) + " |")
    out += ["", "## The paper's conclusion, in numbers", ""] + [f"- {line}" for line in lines]
    return "\n".join(out) + "\n"


def cmd_reproduce(args) -> int:
    from . import plots

    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"cannot create output folder {out}: {exc.strerror}") from None
    params = load_parameters(args.params, args.k)
    t0 = time.perf_counter()
    runs = run_paper(params, args.n, args.v_max, args.a_max, args.j_max, args.fx, args.at,
                     args.d_alpha_allow, args.tau_max, _progress_for(args.n))
    traj = runs["trajectory"]
    payload_text = f"Fx = {args.fx:g} N at {args.at}"
    limits_text = f"|d_alpha| <= {args.d_alpha_allow:g} rad, |tau_j| <= {args.tau_max:g} N"
    plots.paper_figures(out, {c: runs[c] for c in ("none", "one", "two")}, payload_text,
                        limits_text)
    for case in ("none", "one", "two"):
        runs[case]["free"].to_csv(out / f"simulation_{case}_no_payload.csv", runs[case]["payload+"])
        runs[case]["loaded"].to_csv(out / f"simulation_{case}_payload.csv")
    rows, lines = summary(runs)
    setup = (f"Section 4: A from {PAPER_START[:2]} m to {PAPER_END[:2]} m, alpha "
             f"{PAPER_START[2]:.4f} to {PAPER_END[2]:.4f} rad; v_max = {args.v_max:g} m/s, "
             f"a_max = {args.a_max:g} m/s^2, j_max = {args.j_max:g} m/s^3, duration "
             f"{traj.duration:.4f} s, {args.n} samples; joint stiffness k = {params.k:g} N/m; "
             f"payload (Section 4.2) {payload_text}; maximum payload within {limits_text}.")
    md = summary_markdown(rows, lines, setup)
    (out / "summary.md").write_text(md)
    write_csv(out / "summary.csv", {k: np.array([r[k] for r in rows]) for k in rows[0]})
    print(md, end="")
    print(f"\nwrote fig2.png ... fig8.png, their CSVs, summary.md and summary.csv to {out} "
          f"in {time.perf_counter() - t0:.1f} s")
    return 0


# -- simulate ---------------------------------------------------------------------------------
def cmd_simulate(args) -> int:
    params = load_parameters(args.params, args.k)
    actuators = args.actuators if args.actuators is not None else PAPER_CASES[args.case]
    robot = Manipulator(params, actuators=actuators)
    traj = line_trajectory(args.start, args.end, v_max=args.v_max, a_max=args.a_max,
                           j_max=args.j_max, n=args.n)
    progress = _progress_for(args.n)
    force = [args.fx, 0.0, 0.0] if args.fx else None
    res = simulate(robot, traj, f_ext=force, at=args.at, progress=progress)
    direction = -1 if args.fx < 0 else +1
    pay = res.max_payload(args.d_alpha_allow, args.tau_max, direction, at=args.at)
    if args.out:
        res.to_csv(args.out, pay)
    print(f"machine: {','.join(robot.actuators)}; {len(traj)} samples over {traj.duration:.4f} s; "
          f"payload Fx = {args.fx:g} N at {args.at}")
    print(f"max |d_alpha| = {np.max(np.abs(res.d_alpha)):.6g} rad")
    for j, joint in enumerate(JOINTS):
        if joint in robot.actuators:
            print(f"max |tau_{joint}| = {np.max(np.abs(res.tau[:, j])):.6g} N")
    sign = "+X" if direction > 0 else "-X"
    print(f"additional payload along {sign} within |d_alpha| <= {args.d_alpha_allow:g} rad and "
          f"|tau_j| <= {args.tau_max:g} N: min {np.min(pay.fx_max):.6g} N, mean "
          f"{np.mean(pay.fx_max):.6g} N (binding: {_most_common(pay.binding)})")
    if args.out:
        print(f"wrote {args.out}")
    return 0


# -- check-params -----------------------------------------------------------------------------
def cmd_check_params(args) -> int:
    params = load_parameters(args.params)
    findings = list(params.consistency_findings())
    for f in findings:
        print(f)
    if not findings:
        print("no findings")
    return 1 if findings else 0


# -- parser and entry point ---------------------------------------------------------------------
def _common(p, n_default):
    p.add_argument("--params", metavar="FILE.toml",
                   help="parameter file (default: the paper's Table 1)")
    p.add_argument("--k", type=_positive, metavar="N/m", help="joint stiffness k (default 1e8 N/m)")
    p.add_argument("--v-max", type=_positive, default=1.2, metavar="M/S",
                   help="speed limit of A (m/s), default 1.2")
    p.add_argument("--a-max", type=_positive, default=10.0, metavar="M/S2",
                   help="acceleration limit of A (m/s^2), default 10")
    p.add_argument("--j-max", type=_positive, default=100.0, metavar="M/S3",
                   help="jerk limit of A (m/s^3), default 100")
    p.add_argument("-n", "--n", type=_count, default=n_default, metavar="N",
                   help=f"samples, default {n_default}")
    p.add_argument("--at", choices=APPLICATION_POINTS, default="A",
                   help="point of application of the payload (default A)")
    p.add_argument("--d-alpha-allow", type=_positive, default=1.0e-4, metavar="RAD",
                   help="allowable |d_alpha| for the maximum payload (rad), default 1e-4")
    p.add_argument("--tau-max", type=_positive, default=TAU_MAX_DEFAULT, metavar="N",
                   help="force limit of every actuator for the maximum payload (N), default 1e4")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=PROG, description="Deformation analysis of a 3-DOF parallel manipulator "
                     "with one or two additional branches.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    rep = sub.add_parser("reproduce", help="the paper's Section 4: Figs. 2-8 and a summary")
    rep.add_argument("--out", required=True, metavar="DIR", help="output folder")
    _common(rep, 1001)
    rep.add_argument("--fx", type=_finite, default=FX_DEFAULT, metavar="N",
                     help="payload of Section 4.2, along X (N), default 2000")
    rep.set_defaults(run=cmd_reproduce)

    sim = sub.add_parser("simulate", help="one machine along a straight-line trajectory")
    which = sim.add_mutually_exclusive_group()
    which.add_argument("--case", choices=tuple(PAPER_CASES), default="two",
                       help="paper case (default two)")
    which.add_argument("--actuators", type=_actuators, metavar="LIST",
                       help="active actuators, e.g. q1,q2,l1,l2")
    sim.add_argument("--start", type=_pose, default=PAPER_START, metavar="X,Y,ALPHA",
                     help="start pose (m, m, rad), default the paper's")
    sim.add_argument("--end", type=_pose, default=PAPER_END, metavar="X,Y,ALPHA",
                     help="end pose (m, m, rad), default the paper's")
    _common(sim, 1001)
    sim.add_argument("--fx", type=_finite, default=0.0, metavar="N",
                     help="horizontal payload (N), default 0")
    sim.add_argument("--out", metavar="FILE.csv", help="write the samples as CSV")
    sim.set_defaults(run=cmd_simulate)

    chk = sub.add_parser("check-params", help="consistency findings of a parameter set")
    chk.add_argument("--params", metavar="FILE.toml", help="parameter file (default: the paper's)")
    chk.set_defaults(run=cmd_check_params)
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None):
    print(f"{PROG}: warning: {' '.join(str(message).split())}", file=sys.stderr)


#: Options whose value is a pose, which may start with a minus sign.
POSE_OPTIONS = ("--start", "--end")


def _join_pose_values(argv):
    """``--start -0.4,0.4,0`` -> ``--start=-0.4,0.4,0``: argparse takes a value starting with
    '-' for an option unless it is joined with '='."""
    out, i = [], 0
    while i < len(argv):
        if argv[i] in POSE_OPTIONS and i + 1 < len(argv):
            out.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
        else:
            out.append(argv[i])
            i += 1
    return out


def main(argv=None) -> int:
    """Run the ``pkmflex`` command; returns the exit status (2 on a user error)."""
    argv = _join_pose_values(list(sys.argv[1:] if argv is None else argv))
    try:
        args = build_parser().parse_args(argv)
        with warnings.catch_warnings():
            warnings.showwarning = _show_warning
            if args.run is cmd_check_params:
                # the findings are printed as the result; do not repeat them as warnings
                warnings.simplefilter("ignore", validation.PkmflexWarning)
            return args.run(args)
    except (UsageError, ValueError, ImportError) as exc:
        if isinstance(exc, ImportError) and "pip install pkmflex[" not in str(exc):
            raise                           # a broken installation, not a missing extra
        message = " ".join(str(exc).split()) or type(exc).__name__
        print(f"{PROG}: error: {message}", file=sys.stderr)
        return 2
    except OSError as exc:
        where = f": {exc.filename}" if exc.filename else ""
        print(f"{PROG}: error: {exc.strerror or exc}{where}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
