"""The ``pkmflex`` command: reproduce the paper's Section 4, simulate one machine, check parameters.

    pkmflex reproduce --out DIR        Figs. 1-8, their CSVs and summary.md / summary.csv
    pkmflex simulate [options]         one machine along a straight-line trajectory
    pkmflex animate --out FILE.gif     the machine moving along the path (GIF; MP4 with ffmpeg)
    pkmflex check-params [--params F]  consistency findings of a parameter set
    pkmflex workspace [options]        maps of one machine over a grid of poses (heatmaps, data)
    pkmflex sweep [options]            many designs x cases along a path, as a Parquet table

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

from . import paper, parameters, validation
from .manipulator import JOINTS, PAPER_CASES, Manipulator
from .paper import STUDY, PaperStudy
from .parameters import Parameters
from .simulation import APPLICATION_POINTS, simulate
from .trajectory import line_trajectory

PROG = "pkmflex"


class UsageError(Exception):
    """A mistake of the user: reported in one line, exit status 2."""


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        raise UsageError(message)


# -- argument helpers -----------------------------------------------------------------------------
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
def cmd_reproduce(args) -> int:
    study = PaperStudy(n=args.n, v_max=args.v_max, a_max=args.a_max, j_max=args.j_max,
                       fx=args.fx, at=args.at, d_alpha_allow=args.d_alpha_allow,
                       tau_max=args.tau_max)
    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"cannot create output folder {out}: {exc.strerror}") from None
    params = load_parameters(args.params, args.k)
    t0 = time.perf_counter()
    md = paper.reproduce(out, params, study, _progress_for(args.n))
    print(md, end="")
    print(f"\nwrote fig1.png ... fig8.png, stiffness_d_alpha.png, stiffness_deflection.png, "
          f"their CSVs, summary.md and summary.csv to {out} in {time.perf_counter() - t0:.1f} s")
    return 0


# -- simulate -------------------------------------------------------------------------------------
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
          f"{np.mean(pay.fx_max):.6g} N (binding: {paper.most_common(pay.binding)})")
    if args.out:
        print(f"wrote {args.out}")
    return 0


# -- animate ----------------------------------------------------------------------------------
def cmd_animate(args) -> int:
    from . import animation

    suffix = Path(args.out).suffix.lower()
    if suffix not in animation.FORMATS:           # before the simulation, not after it
        raise UsageError(f"unknown output format {suffix or '(none)'!r} for {args.out}; "
                         f"choose among {', '.join(animation.FORMATS)}")
    params = load_parameters(args.params, args.k)
    actuators = args.actuators if args.actuators is not None else PAPER_CASES[args.case]
    robot = Manipulator(params, actuators=actuators)
    traj = line_trajectory(args.start, args.end, v_max=args.v_max, a_max=args.a_max,
                           j_max=args.j_max, n=args.n)
    force = [args.fx, 0.0, 0.0] if args.fx else None
    t0 = time.perf_counter()
    info = animation.animate(robot, traj, args.out, f_ext=force, at=args.at,
                             frames=args.frames, fps=args.fps, magnify=args.magnify,
                             dpi=args.dpi)
    w, h = info["size"]
    print(f"wrote {info['path']}: {info['frames']} frames ({w} x {h} px) of {len(traj)} samples "
          f"over {traj.duration:.4f} s, d_alpha magnified x {info['magnify']:g}, in "
          f"{time.perf_counter() - t0:.1f} s")
    return 0


# -- check-params -----------------------------------------------------------------------------
def cmd_check_params(args) -> int:
    params = load_parameters(args.params)
    findings = paper.consistency_findings(params)
    for f in findings:
        print(f)
    if not findings:
        print("no findings")
    return 1 if findings else 0


# -- workspace and sweep (pkmflex.workspace, pkmflex.sweeps) --------------------------------------
def _range(text):
    parts = text.replace(" ", "").split(":")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"a range is LOW:HIGH, got {text!r}")
    lo, hi = (_finite(v) for v in parts)
    return lo, hi


def _shape(text):
    parts = text.lower().split("x")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"a grid is NXxNY, e.g. 401x401, got {text!r}")
    return tuple(_number(int, lambda v: v >= 2, "at least 2", kind="an integer")(v)
                 for v in parts)


def _vector(text):
    parts = text.replace(" ", "").split(",")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"a rate or acceleration is x,y,alpha, got {text!r}")
    return tuple(_finite(p) for p in parts)


def _axis(text):
    from .designs import parse_axis
    try:
        return parse_axis(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def cmd_workspace(args) -> int:
    from . import workspace

    params = load_parameters(args.params, args.k)
    actuators = args.actuators if args.actuators is not None else PAPER_CASES[args.case]
    robot = Manipulator(params, actuators=actuators)
    x, rows = workspace.default_axes(params, args.plane, args.grid)
    if args.x_range:
        x = np.linspace(*args.x_range, args.grid[0])
    second = args.y_range if args.plane == "xy" else args.alpha_range
    if second:
        rows = np.linspace(*second, args.grid[1])
    y, alpha = (rows, args.alpha) if args.plane == "xy" else (args.y, rows)
    t0 = time.perf_counter()
    m = workspace.workspace_map(robot, x, y, alpha, pdot=args.pdot, pddot=args.pddot,
                                f_ext=[args.fx, 0.0, 0.0], d_alpha_allow=args.d_alpha_allow,
                                tau_max=args.tau_max)
    elapsed = time.perf_counter() - t0
    formats = ("npz", "parquet") if args.format == "both" else (args.format,)
    written = workspace.write(m, args.out, formats, figures=not args.no_figures)
    for line in workspace.summary(m):
        print(line)
    print(f"map computed in {elapsed:.3f} s; wrote {len(written)} files to {args.out}")
    return 0


def cmd_sweep(args) -> int:
    from . import designs, sweeps

    base = load_parameters(args.params, args.k)
    if args.designs and args.grid:
        raise UsageError("give either --designs FILE or --grid axes, not both")
    if args.designs:
        table = designs.read_designs(args.designs)
    elif args.grid:
        table = dict(args.grid)
        if len(table) != len(args.grid):
            raise UsageError("a parameter is given twice in --grid")
    else:
        raise UsageError("give the designs: --grid NAME=LOW:HIGH:COUNT (repeated) or "
                         "--designs FILE.csv|.parquet")
    traj = line_trajectory(STUDY.start, STUDY.end, v_max=args.v_max, a_max=args.a_max,
                           j_max=args.j_max, n=args.n)
    t0 = time.perf_counter()
    df = sweeps.sweep(table, cases=args.cases, trajectory=traj,
                      metrics=args.metrics, engine=args.engine, scheduler=args.scheduler,
                      base=base, d_alpha_allow=args.d_alpha_allow, tau_max=args.tau_max,
                      check_columns=not args.no_column_check,
                      check_struts=not args.no_strut_check, out=args.out, resume=args.resume,
                      partition_size=args.partition_size, n_workers=args.workers,
                      progress=True if sys.stderr.isatty() else None)
    elapsed = time.perf_counter() - t0
    for line in sweeps.summary(df):
        print(line)
    samples = len(df) * args.n
    print(f"{samples:.3g} kernel samples in {elapsed:.2f} s ({samples / elapsed:.3g} "
          f"samples/s, engine {args.engine}); wrote {args.out}")
    if args.plots:
        from . import design_plots

        plots = Path(args.plots)
        plots.mkdir(parents=True, exist_ok=True)
        design_plots.pareto_plot(df, plots / "pareto.png")
        design_plots.sensitivity_plot(df, plots / "sensitivity.png")
        print(f"wrote pareto.png and sensitivity.png to {plots}")
    return 0


def _cases(text):
    from .metrics import case_actuators

    cases = tuple(c for c in text.replace(" ", "").split(",") if c)
    if not cases:
        raise argparse.ArgumentTypeError("give at least one case")
    for c in cases:
        try:
            case_actuators(c)
        except ValueError as exc:
            raise argparse.ArgumentTypeError(str(exc)) from None
    return cases


def _add_design_tools(sub):
    ws = sub.add_parser("workspace", help="maps of one machine over a grid of poses")
    which = ws.add_mutually_exclusive_group()
    which.add_argument("--case", choices=tuple(PAPER_CASES), default="two",
                       help="paper case (default two)")
    which.add_argument("--actuators", type=_actuators, metavar="LIST",
                       help="active actuators, e.g. q1,q2,l1,l2")
    ws.add_argument("--plane", choices=("xy", "x-alpha"), default="xy",
                    help="map (x, y) at a fixed alpha, or (x, alpha) at a fixed y (default xy)")
    ws.add_argument("--alpha", type=_finite, default=0.0, metavar="RAD",
                    help="alpha of the plane xy (rad), default 0")
    ws.add_argument("--y", type=_finite, default=STUDY.start[1], metavar="M",
                    help=f"y of the plane x-alpha (m), default {STUDY.start[1]:g}")
    ws.add_argument("--grid", type=_shape, default=(401, 401), metavar="NXxNY",
                    help="grid points along x and along y (or alpha), default 401x401")
    ws.add_argument("--x-range", type=_range, metavar="LO:HI",
                    help="x range (m), default the reach of both links")
    ws.add_argument("--y-range", type=_range, metavar="LO:HI",
                    help="y range (m), default [0, H - h]")
    ws.add_argument("--alpha-range", type=_range, metavar="LO:HI",
                    help="alpha range (rad), default [-pi/4, pi/4]")
    ws.add_argument("--pdot", type=_vector, metavar="X,Y,A",
                    help="platform rate (m/s, m/s, rad/s) at every point, default at rest")
    ws.add_argument("--pddot", type=_vector, metavar="X,Y,A",
                    help="platform acceleration (m/s^2, m/s^2, rad/s^2), default 0")
    ws.add_argument("--fx", type=_finite, default=0.0, metavar="N",
                    help="horizontal load at A on top of which the payload is computed (N)")
    ws.add_argument("--d-alpha-allow", type=_positive, default=STUDY.d_alpha_allow,
                    metavar="RAD", help="allowable |d_alpha| of the payload (rad), default "
                    f"{STUDY.d_alpha_allow:g}")
    ws.add_argument("--tau-max", type=_positive, default=STUDY.tau_max, metavar="N",
                    help=f"force limit of every actuator (N), default {STUDY.tau_max:g}")
    ws.add_argument("--params", metavar="FILE.toml", help="parameter file (default: Table 1)")
    ws.add_argument("--k", type=_positive, metavar="N/m", help="joint stiffness k")
    ws.add_argument("--format", choices=("npz", "parquet", "both"), default="npz",
                    help="data file format (default npz; parquet needs pkmflex[sweep])")
    ws.add_argument("--no-figures", action="store_true", help="write the data only")
    ws.add_argument("--out", required=True, metavar="DIR", help="output folder")
    ws.set_defaults(run=cmd_workspace)

    sw = sub.add_parser("sweep", help="many designs x cases along the paper's path")
    sw.add_argument("--grid", type=_axis, action="append", metavar="NAME=LO:HI:COUNT",
                    help="a parameter axis (repeat for a grid): NAME=LO:HI:COUNT, "
                    "NAME=V1,V2,... or NAME=VALUE")
    sw.add_argument("--designs", metavar="FILE", help="design table, .csv or .parquet, one "
                    "design per row, columns parameter names")
    sw.add_argument("--cases", type=_cases, default=("none", "one", "two"), metavar="LIST",
                    help="cases, e.g. one,two or q1,q2,l1,l3 (default none,one,two)")
    sw.add_argument("--out", required=True, metavar="FILE.parquet", help="the table")
    sw.add_argument("--resume", action="store_true",
                    help="reuse the partitions an interrupted sweep wrote next to --out")
    sw.add_argument("--engine", choices=("local", "dask"), default="local")
    sw.add_argument("--scheduler", metavar="ADDR", help="Dask scheduler, e.g. tcp://host:8786 "
                    "(default: a LocalCluster on this machine)")
    sw.add_argument("--workers", type=_number(int, lambda v: v >= 1, "at least 1",
                                              kind="an integer"),
                    metavar="N", help="LocalCluster workers (default one per core)")
    sw.add_argument("--partition-size", type=_number(int, lambda v: v >= 1, "at least 1",
                                                     kind="an integer"),
                    metavar="N", help="designs per task (default about 2e6 kernel samples)")
    sw.add_argument("--metrics", type=lambda t: tuple(m for m in t.split(",") if m),
                    metavar="LIST", help="registered metrics (default every built-in one)")
    sw.add_argument("--params", metavar="FILE.toml", help="base parameters (default Table 1)")
    sw.add_argument("--k", type=_positive, metavar="N/m", help="joint stiffness k of the base")
    sw.add_argument("-n", "--n", type=_count, default=STUDY.n, metavar="N",
                    help=f"samples along the paper's path, default {STUDY.n}")
    sw.add_argument("--v-max", type=_positive, default=STUDY.v_max, metavar="M/S")
    sw.add_argument("--a-max", type=_positive, default=STUDY.a_max, metavar="M/S2")
    sw.add_argument("--j-max", type=_positive, default=STUDY.j_max, metavar="M/S3")
    sw.add_argument("--d-alpha-allow", type=_positive, default=STUDY.d_alpha_allow,
                    metavar="RAD")
    sw.add_argument("--tau-max", type=_positive, default=STUDY.tau_max, metavar="N")
    sw.add_argument("--no-strut-check", action="store_true",
                    help="do not count struts outside their telescopic range as invalid")
    sw.add_argument("--no-column-check", action="store_true",
                    help="do not count sliders off their columns as invalid")
    sw.add_argument("--plots", metavar="DIR", help="also write the Pareto and sensitivity plots")
    sw.set_defaults(run=cmd_sweep)


# -- parser and entry point -----------------------------------------------------------------------
def _common(p, n_default):
    p.add_argument("--params", metavar="FILE.toml",
                   help="parameter file (default: the paper's Table 1)")
    p.add_argument("--k", type=_positive, metavar="N/m", help="joint stiffness k (default 1e8 N/m)")
    p.add_argument("--v-max", type=_positive, default=STUDY.v_max, metavar="M/S",
                   help=f"speed limit of A (m/s), default {STUDY.v_max:g}")
    p.add_argument("--a-max", type=_positive, default=STUDY.a_max, metavar="M/S2",
                   help=f"acceleration limit of A (m/s^2), default {STUDY.a_max:g}")
    p.add_argument("--j-max", type=_positive, default=STUDY.j_max, metavar="M/S3",
                   help=f"jerk limit of A (m/s^3), default {STUDY.j_max:g}")
    p.add_argument("-n", "--n", type=_count, default=n_default, metavar="N",
                   help=f"samples, default {n_default}")
    p.add_argument("--at", choices=APPLICATION_POINTS, default=STUDY.at,
                   help=f"point of application of the payload (default {STUDY.at})")
    p.add_argument("--d-alpha-allow", type=_positive, default=STUDY.d_alpha_allow,
                   metavar="RAD", help="allowable |d_alpha| for the maximum payload (rad), "
                   f"default {STUDY.d_alpha_allow:g}")
    p.add_argument("--tau-max", type=_positive, default=STUDY.tau_max, metavar="N",
                   help="force limit of every actuator for the maximum payload (N), "
                   f"default {STUDY.tau_max:g}")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog=PROG, description="Deformation analysis of a 3-DOF parallel manipulator "
                     "with one or two additional branches.")
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    rep = sub.add_parser("reproduce", help="the paper's Section 4: Figs. 2-8 and a summary")
    rep.add_argument("--out", required=True, metavar="DIR", help="output folder")
    _common(rep, STUDY.n)
    rep.add_argument("--fx", type=_finite, default=STUDY.fx, metavar="N",
                     help=f"payload of Section 4.2, along X (N), default {STUDY.fx:g}")
    rep.set_defaults(run=cmd_reproduce)

    sim = sub.add_parser("simulate", help="one machine along a straight-line trajectory")
    which = sim.add_mutually_exclusive_group()
    which.add_argument("--case", choices=tuple(PAPER_CASES), default="two",
                       help="paper case (default two)")
    which.add_argument("--actuators", type=_actuators, metavar="LIST",
                       help="active actuators, e.g. q1,q2,l1,l2")
    sim.add_argument("--start", type=_pose, default=STUDY.start, metavar="X,Y,ALPHA",
                     help="start pose (m, m, rad), default the paper's")
    sim.add_argument("--end", type=_pose, default=STUDY.end, metavar="X,Y,ALPHA",
                     help="end pose (m, m, rad), default the paper's")
    _common(sim, STUDY.n)
    sim.add_argument("--fx", type=_finite, default=0.0, metavar="N",
                     help="horizontal payload (N), default 0")
    sim.add_argument("--out", metavar="FILE.csv", help="write the samples as CSV")
    sim.set_defaults(run=cmd_simulate)

    ani = sub.add_parser("animate", help="the machine moving along a straight-line trajectory")
    which = ani.add_mutually_exclusive_group()
    which.add_argument("--case", choices=tuple(PAPER_CASES), default="two",
                       help="paper case (default two)")
    which.add_argument("--actuators", type=_actuators, metavar="LIST",
                       help="active actuators, e.g. q1,q2,l1,l2")
    ani.add_argument("--start", type=_pose, default=STUDY.start, metavar="X,Y,ALPHA",
                     help="start pose (m, m, rad), default the paper's")
    ani.add_argument("--end", type=_pose, default=STUDY.end, metavar="X,Y,ALPHA",
                     help="end pose (m, m, rad), default the paper's")
    _common(ani, STUDY.n)
    ani.add_argument("--fx", type=_finite, default=0.0, metavar="N",
                     help="horizontal payload (N), default 0")
    ani.add_argument("--out", required=True, metavar="FILE.gif",
                     help="output file: .gif (pillow) or .mp4 (ffmpeg)")
    ani.add_argument("--frames", type=_count, default=120, metavar="N",
                     help="frames drawn, spread over the samples (default 120)")
    ani.add_argument("--fps", type=_count, default=24, metavar="N",
                     help="frames per second (default 24)")
    ani.add_argument("--magnify", type=_positive, metavar="FACTOR",
                     help="magnification of d_alpha (default: max |d_alpha| shown as 0.15 rad)")
    ani.add_argument("--dpi", type=_count, default=90, metavar="N", help="resolution (default 90)")
    ani.set_defaults(run=cmd_animate)

    chk = sub.add_parser("check-params", help="consistency findings of a parameter set")
    chk.add_argument("--params", metavar="FILE.toml", help="parameter file (default: the paper's)")
    chk.set_defaults(run=cmd_check_params)
    _add_design_tools(sub)
    return parser


def _show_warning(message, category, filename, lineno, file=None, line=None):
    print(f"{PROG}: warning: {' '.join(str(message).split())}", file=sys.stderr)


def _join_option_values(parser, argv):
    """``--fx -1e3`` -> ``--fx=-1e3``: argparse takes a value that starts with '-' for an
    option of its own unless it is joined with '='; every option that takes a value is joined."""
    takes_value = set()
    actions = list(parser._actions)
    for action in parser._actions:
        if isinstance(action, argparse._SubParsersAction):
            for sub in action.choices.values():
                actions += sub._actions
    for action in actions:
        if action.option_strings and action.nargs is None and not isinstance(
                action, (argparse._StoreConstAction, argparse._HelpAction)):
            takes_value.update(action.option_strings)
    out, i = [], 0
    while i < len(argv):
        if argv[i] in takes_value and i + 1 < len(argv):
            out.append(f"{argv[i]}={argv[i + 1]}")
            i += 2
        else:
            out.append(argv[i])
            i += 1
    return out


def main(argv=None) -> int:
    """Run the ``pkmflex`` command; returns the exit status (2 on a user error)."""
    parser = build_parser()
    argv = _join_option_values(parser, list(sys.argv[1:] if argv is None else argv))
    try:
        args = parser.parse_args(argv)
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
