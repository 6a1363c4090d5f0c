"""The ``pkmflex`` command: reproduce the paper's Section 4, simulate one machine, parameters.

    pkmflex reproduce [--out DIR]      Figs. 1-8, their CSVs and summary.md / summary.csv
    pkmflex simulate [options]         one machine along a planned or given trajectory
    pkmflex animate --out FILE.gif     the machine moving along the path (GIF; MP4 with ffmpeg)
    pkmflex workspace [options]        maps of one machine over a grid of poses (heatmaps, data)
    pkmflex sweep [options]            many designs x cases along a path, as a Parquet table
    pkmflex check-params [--params F]  consistency findings of a parameter set
    pkmflex params [--template]        a parameter set (or a commented template) as TOML
    pkmflex warm-up                    compile every kernel into Numba's cache, ahead of use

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

from .. import __version__, compilecache, paper
from ..design import designs, sweeps, workspace
from ..design.designs import parse_axis
from ..design.metrics import case_actuators
from ..engine import consistency, validity
from ..forces import distributions
from ..forces.payload import APPLICATION_POINTS
from ..io import tables
from ..model import errors, parameters
from ..model.machine import JOINTS
from ..model.parameters import Parameters
from ..model.study import PAPER_CASES, STUDY, PaperStudy
from ..motion import streaming
from ..motion.trajectory import Trajectory, line_motion, line_trajectory
from ..paper.stiffness_study import finite_parameters
from ..plots import animation, design_figures, figures
from ..robot.manipulator import Manipulator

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


def _integer(text):
    """An integer count in any notation: ``1001``, ``1_000_000``, ``1e8`` (not ``1.5``)."""
    try:
        return int(text)
    except ValueError:
        v = float(text)  # ValueError for text that is no number at all
        if not (math.isfinite(v) and v == int(v)):
            raise ValueError(text) from None
        return int(v)


_count = _number(_integer, lambda v: v >= 2, "at least 2", kind="an integer")


def _pose(text):
    parts = text.replace(" ", "").split(",")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"a pose is x,y,alpha (m, m, rad), got {text!r}")
    return tuple(_finite(p) for p in parts)


def _tau_max(text):
    """Force limits (N): one positive number for every actuator, or five in joint order."""
    parts = text.replace(" ", "").split(",")
    if len(parts) not in (1, len(JOINTS)):
        raise argparse.ArgumentTypeError(
            f"one force limit for every actuator or {len(JOINTS)} in joint order "
            f"{','.join(JOINTS)} (N), got {len(parts)} values: {text!r}"
        )
    values = tuple(_positive(p) for p in parts)
    return values[0] if len(values) == 1 else values


def _limits_text(tau_max) -> str:
    """``10000`` for one limit, ``(q1 5000, q2 5000, ...)`` for five."""
    if isinstance(tau_max, tuple):
        return "(" + ", ".join(f"{j} {v:g}" for j, v in zip(JOINTS, tau_max)) + ")"
    return f"{tau_max:g}"


def _actuators(text):
    acts = tuple(a for a in text.replace(" ", "").split(",") if a)
    unknown = [a for a in acts if a not in JOINTS]
    if unknown:
        raise argparse.ArgumentTypeError(
            f"unknown actuator(s) {','.join(unknown)}; choose among {','.join(JOINTS)}"
        )
    return acts


def load_parameters(path=None, k=None) -> Parameters:
    """The paper's parameters, or those of a TOML file (fields it does not give from the
    paper's set); ``k`` overrides the joint stiffness."""
    if path is None:
        params = Parameters.paper()
    else:
        where = Path(path)
        if where.is_dir():
            raise UsageError(f"parameter file {path}: is a directory, expected a TOML file")
        if not where.exists():
            raise UsageError(f"parameter file {path}: no such file")
        try:
            params = Parameters.from_toml(path)
        except OSError as exc:
            raise UsageError(
                f"parameter file {path}: cannot be read ({exc.strerror or exc})"
            ) from None
        except (parameters.ParameterFileError, ValueError, TypeError, KeyError) as exc:
            text = str(exc)
            raise UsageError(
                text if str(path) in text else f"cannot read parameters from {path}: {text}"
            ) from None
    if k is not None:
        params = params.replace(k=k)
    return params


def _progress_for(n):
    """A stderr progress line for long runs on a terminal, else nothing."""
    return True if (n > 200_000 and sys.stderr.isatty()) else None


# -- reproduce ------------------------------------------------------------------------------------
def cmd_reproduce(args) -> int:
    study = PaperStudy(
        n=args.n,
        v_max=args.v_max,
        a_max=args.a_max,
        j_max=args.j_max,
        fx=args.fx,
        at=args.at,
        d_alpha_allow=args.d_alpha_allow,
        tau_max=args.tau_max,
    )
    out = Path(args.out)
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"cannot create output folder {out}: {exc.strerror}") from None
    params = load_parameters(args.params, args.k)
    figures.require()  # a missing matplotlib before any work
    compilecache.ensure(compilecache.DISTRIBUTED_SIMULATION)  # the study compares them
    t0 = time.perf_counter()
    md = paper.reproduce(
        out, params, study, _progress_for(6 * args.n), fig_format=args.format, dpi=args.dpi
    )
    print(md, end="")
    print(
        f"\nwrote fig1.{args.format} ... fig8.{args.format}, stiffness_d_alpha.png, "
        "stiffness_deflection.png, distributions_d_alpha.png, distributions_payload.png, "
        f"their CSVs, summary.md and summary.csv to {out}/ in "
        f"{time.perf_counter() - t0:.1f} s"
    )
    return 0


# -- simulate -------------------------------------------------------------------------------------
def cmd_simulate(args) -> int:
    params = load_parameters(args.params, args.k)
    actuators = args.actuators if args.actuators is not None else PAPER_CASES[args.case]
    robot = Manipulator(params, actuators=actuators, check_columns=args.check_columns)
    if args.trajectory is not None:
        given = [
            o
            for o, v in (("--start", args.start), ("--end", args.end), ("-n", args.n))
            if v is not None
        ]
        if given:
            raise UsageError(f"--trajectory gives the motion: drop {', '.join(given)}")
        motion, n = Trajectory.from_csv(args.trajectory), None
        samples = len(motion)
        what = f"the trajectory of {args.trajectory}"
    else:
        start = STUDY.start if args.start is None else args.start
        end = STUDY.end if args.end is None else args.end
        if tuple(start) == tuple(end):
            raise UsageError(
                f"--start and --end are the same pose {list(start)}: the motion "
                "must move A or turn the platform"
            )
        motion = line_motion(start, end, v_max=args.v_max, a_max=args.a_max, j_max=args.j_max)
        n = samples = STUDY.n if args.n is None else args.n
        what = "a straight line"
    force = [args.fx, 0.0, 0.0] if args.fx else None
    direction = -1 if args.fx < 0 else +1
    limits = {"d_alpha_allow": args.d_alpha_allow, "tau_max": args.tau_max, "direction": direction}
    if args.out is not None:
        tables.format_of(args.out, args.format)  # an unknown extension before any work
    compilecache.ensure(
        compilecache.SIMULATION
        if args.distribution == "min-norm"
        else compilecache.DISTRIBUTED_SIMULATION
    )
    run = streaming.stream_simulation(
        robot,
        motion,
        n,
        path=args.out,
        fmt=args.format,
        f_ext=force,
        at=args.at,
        payload=limits,
        progress=_progress_for(samples),
        distribution=args.distribution,
        tau_max=args.tau_max,
    )
    print(
        f"machine: {','.join(robot.actuators)}; {what}, {run.n} samples over "
        f"{run.duration:.4f} s; payload Fx = {args.fx:g} N at {args.at}; force "
        f"distribution {args.distribution}"
        + (
            f" (|tau_j| <= {_limits_text(args.tau_max)} N)"
            if args.distribution in distributions.CONSTRAINED
            else ""
        )
    )
    flag = ""
    if run.outside_validity:
        flag = (
            f"  OUTSIDE THE MODEL'S VALIDITY at {run.outside_validity} of {run.n} samples "
            f"(small deformation: |d_alpha| <= {validity.D_ALPHA_MAX:g} rad, strain <= "
            f"{validity.STRAIN_MAX:g}); the results are not physical"
        )
    print(f"max |d_alpha| = {run.max_abs_d_alpha:.6g} rad{flag}")
    for j, joint in enumerate(JOINTS):
        if joint in robot.actuators:
            print(f"max |tau_{joint}| = {run.max_abs_tau[j]:.6g} N")
    sign = "+X" if direction > 0 else "-X"
    binding = ", ".join(f"{k} {100.0 * v / run.n:.0f} %" for k, v in run.binding.most_common())
    print(
        f"additional payload along {sign} within |d_alpha| <= {args.d_alpha_allow:g} rad and "
        f"|tau_j| <= {_limits_text(args.tau_max)} N, forces {args.distribution}: min "
        f"{run.payload_min:.6g} N, mean "
        f"{run.payload_mean:.6g} N (binding: {binding})"
    )
    if args.out:
        print(f"wrote {args.out} ({tables.format_of(args.out, args.format)})")
    return 0


# -- animate ----------------------------------------------------------------------------------
def cmd_animate(args) -> int:

    suffix = Path(args.out).suffix.lower()
    if suffix not in animation.FORMATS:  # before the simulation, not after it
        raise UsageError(
            f"unknown output format {suffix or '(none)'!r} for {args.out}; "
            f"choose among {', '.join(animation.FORMATS)}"
        )
    params = load_parameters(args.params, args.k)
    actuators = args.actuators if args.actuators is not None else PAPER_CASES[args.case]
    robot = Manipulator(params, actuators=actuators)
    traj = line_trajectory(
        args.start, args.end, v_max=args.v_max, a_max=args.a_max, j_max=args.j_max, n=args.n
    )
    force = [args.fx, 0.0, 0.0] if args.fx else None
    t0 = time.perf_counter()
    info = animation.animate(
        robot,
        traj,
        args.out,
        f_ext=force,
        at=args.at,
        frames=args.frames,
        fps=args.fps,
        magnify=args.magnify,
        dpi=args.dpi,
    )
    w, h = info["size"]
    print(
        f"wrote {info['path']}: {info['frames']} frames ({w} x {h} px) of {len(traj)} samples "
        f"over {traj.duration:.4f} s, d_alpha magnified x {info['magnify']:g}, in "
        f"{time.perf_counter() - t0:.1f} s"
    )
    return 0


# -- check-params -----------------------------------------------------------------------------
def cmd_check_params(args) -> int:
    params = load_parameters(args.params)
    findings = consistency.consistency_findings(params)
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
    return tuple(_number(int, lambda v: v >= 2, "at least 2", kind="an integer")(v) for v in parts)


def _vector(text):
    parts = text.replace(" ", "").split(",")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"a rate or acceleration is x,y,alpha, got {text!r}")
    return tuple(_finite(p) for p in parts)


def _axis(text):

    try:
        return parse_axis(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(str(exc)) from None


def _distributions(text):

    names = tuple(n for n in text.replace(" ", "").split(",") if n)
    bad = [n for n in names if n not in workspace.MAP_DISTRIBUTIONS]
    if bad or not names:
        choices = ", ".join(workspace.MAP_DISTRIBUTIONS)
        raise argparse.ArgumentTypeError(
            f"distributions are a comma-separated list among {choices}, got {text!r}"
        )
    return names


def _map_stiffness(choice, params):
    """``--stiffness``: None (off), "own" (the parameters' k_slider, k_link) or "realistic"."""
    if choice is None:
        return False
    if choice == "own":
        return True

    return finite_parameters(params)


def cmd_workspace(args) -> int:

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
    m = workspace.workspace_map(
        robot,
        x,
        y,
        alpha,
        pdot=args.pdot,
        pddot=args.pddot,
        f_ext=[args.fx, 0.0, 0.0],
        d_alpha_allow=args.d_alpha_allow,
        tau_max=args.tau_max,
        distributions=args.distributions,
        stiffness=_map_stiffness(args.stiffness, params),
    )
    elapsed = time.perf_counter() - t0
    formats = ("npz", "parquet") if args.format == "both" else (args.format,)
    written = workspace.write(m, args.out, formats, figures=not args.no_figures)
    for line in workspace.summary(m):
        print(line)
    print(f"map computed in {elapsed:.3f} s; wrote {len(written)} files to {args.out}")
    return 0


def cmd_sweep(args) -> int:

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
        raise UsageError(
            "give the designs: --grid NAME=LOW:HIGH:COUNT (repeated) or --designs FILE.csv|.parquet"
        )
    traj = line_trajectory(
        STUDY.start, STUDY.end, v_max=args.v_max, a_max=args.a_max, j_max=args.j_max, n=args.n
    )
    t0 = time.perf_counter()
    df = sweeps.sweep(
        table,
        cases=args.cases,
        trajectory=traj,
        metrics=args.metrics,
        engine=args.engine,
        scheduler=args.scheduler,
        base=base,
        d_alpha_allow=args.d_alpha_allow,
        tau_max=args.tau_max,
        check_columns=not args.no_column_check,
        check_struts=not args.no_strut_check,
        out=args.out,
        resume=args.resume,
        partition_size=args.partition_size,
        n_workers=args.workers,
        progress=True if sys.stderr.isatty() else None,
    )
    elapsed = time.perf_counter() - t0
    for line in sweeps.summary(df):
        print(line)
    samples = len(df) * args.n
    print(
        f"{samples:.3g} kernel samples in {elapsed:.2f} s ({samples / elapsed:.3g} "
        f"samples/s, engine {args.engine}); wrote {args.out}"
    )
    if args.plots:
        plots = Path(args.plots)
        plots.mkdir(parents=True, exist_ok=True)
        design_figures.pareto_plot(df, plots / "pareto.png")
        design_figures.sensitivity_plot(df, plots / "sensitivity.png")
        print(f"wrote pareto.png and sensitivity.png to {plots}")
    return 0


def _cases(text):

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
    ws = _subcommand(
        sub,
        "workspace",
        "maps of one machine over a grid of poses",
        "Map one machine over an (x, y) grid at a fixed alpha, or an (x, alpha) grid at a\n"
        "fixed y: validity and its reason at every point, cond(J_a), d_alpha, the forces and\n"
        "the maximum static payload with its binding limit; heatmaps (PNG) and the data\n"
        "(.npz or Parquet, with units).",
        [
            "pkmflex workspace --case two --alpha 0.1 --grid 401x401 --out ws/",
            "pkmflex workspace --case one --plane x-alpha --y 0.5 --format parquet --out ws1/",
        ],
    )
    which = ws.add_mutually_exclusive_group()
    which.add_argument(
        "--case", choices=tuple(PAPER_CASES), default="two", help="paper case (default two)"
    )
    which.add_argument(
        "--actuators", type=_actuators, metavar="LIST", help="active actuators, e.g. q1,q2,l1,l2"
    )
    ws.add_argument(
        "--plane",
        choices=("xy", "x-alpha"),
        default="xy",
        help="map (x, y) at a fixed alpha, or (x, alpha) at a fixed y (default xy)",
    )
    ws.add_argument(
        "--alpha",
        type=_finite,
        default=0.0,
        metavar="RAD",
        help="alpha of the plane xy (rad), default 0",
    )
    ws.add_argument(
        "--y",
        type=_finite,
        default=STUDY.start[1],
        metavar="M",
        help=f"y of the plane x-alpha (m), default {STUDY.start[1]:g}",
    )
    ws.add_argument(
        "--grid",
        type=_shape,
        default=(401, 401),
        metavar="NXxNY",
        help="grid points along x and along y (or alpha), default 401x401",
    )
    ws.add_argument(
        "--x-range",
        type=_range,
        metavar="LO:HI",
        help="x range (m), default the reach of both links",
    )
    ws.add_argument(
        "--y-range", type=_range, metavar="LO:HI", help="y range (m), default [0, H - h]"
    )
    ws.add_argument(
        "--alpha-range",
        type=_range,
        metavar="LO:HI",
        help="alpha range (rad), default [-pi/4, pi/4]",
    )
    ws.add_argument(
        "--pdot",
        type=_vector,
        metavar="X,Y,A",
        help="platform rate (m/s, m/s, rad/s) at every point, default at rest",
    )
    ws.add_argument(
        "--pddot",
        type=_vector,
        metavar="X,Y,A",
        help="platform acceleration (m/s^2, m/s^2, rad/s^2), default 0",
    )
    ws.add_argument(
        "--fx",
        type=_finite,
        default=0.0,
        metavar="N",
        help="horizontal load at A on top of which the payload is computed (N)",
    )
    ws.add_argument(
        "--d-alpha-allow",
        type=_positive,
        default=STUDY.d_alpha_allow,
        metavar="RAD",
        help=f"allowable |d_alpha| of the payload (rad), default {STUDY.d_alpha_allow:g}",
    )
    ws.add_argument(
        "--tau-max",
        type=_positive,
        default=STUDY.tau_max,
        metavar="N",
        help=f"force limit of every actuator (N), default {STUDY.tau_max:g}",
    )
    ws.add_argument(
        "--distributions",
        type=_distributions,
        default=(),
        metavar="LIST",
        help="also map d_alpha under these force distributions (within --tau-max), e.g. "
        "min-deformation,min-max-force, with the least force ratio",
    )
    ws.add_argument(
        "--stiffness",
        nargs="?",
        const="own",
        choices=("own", "realistic"),
        help="also map the principal stiffnesses: of the parameters' own k_slider, k_link "
        "(own, the default; rigid ones are infinitely stiff) or, where those are rigid, of "
        "ball-screw drives and links of the struts' section (realistic)",
    )
    ws.add_argument("--params", metavar="FILE.toml", help="parameter file (default: Table 1)")
    ws.add_argument("--k", type=_positive, metavar="N/m", help="joint stiffness k")
    ws.add_argument(
        "--format",
        choices=("npz", "parquet", "both"),
        default="npz",
        help="data file format (default npz; parquet needs pkmflex[sweep])",
    )
    ws.add_argument("--no-figures", action="store_true", help="write the data only")
    ws.add_argument("--out", required=True, metavar="DIR", help="output folder")
    ws.set_defaults(run=cmd_workspace)

    sw = _subcommand(
        sub,
        "sweep",
        "many designs x cases along the paper's path",
        "Run a table of designs (a grid of parameter axes or a CSV/Parquet file) for the\n"
        "cases along the paper's path, locally or on a Dask cluster, and write one row per\n"
        "design and case (status, max |d_alpha|, max |tau_j|, payload, ranges) as Parquet;\n"
        "an interrupted sweep resumes with --resume. Needs pkmflex[sweep].",
        [
            "pkmflex sweep --grid L1=0.9:1.4:11 --grid d=1.0:1.4:9 --cases one,two "
            "--out sweep.parquet",
            "pkmflex sweep --designs designs.csv --engine dask --scheduler tcp://host:8786 "
            "--out s.parquet",
        ],
    )
    sw.add_argument(
        "--grid",
        type=_axis,
        action="append",
        metavar="NAME=LO:HI:COUNT",
        help="a parameter axis (repeat for a grid): NAME=LO:HI:COUNT, NAME=V1,V2,... or NAME=VALUE",
    )
    sw.add_argument(
        "--designs",
        metavar="FILE",
        help="design table, .csv or .parquet, one design per row, columns parameter names",
    )
    sw.add_argument(
        "--cases",
        type=_cases,
        default=("none", "one", "two"),
        metavar="LIST",
        help="cases, e.g. one,two or q1,q2,l1,l3 (default none,one,two)",
    )
    sw.add_argument("--out", required=True, metavar="FILE.parquet", help="the table")
    sw.add_argument(
        "--resume",
        action="store_true",
        help="reuse the partitions an interrupted sweep wrote next to --out",
    )
    sw.add_argument("--engine", choices=("local", "dask"), default="local")
    sw.add_argument(
        "--scheduler",
        metavar="ADDR",
        help="Dask scheduler, e.g. tcp://host:8786 (default: a LocalCluster on this machine)",
    )
    sw.add_argument(
        "--workers",
        type=_number(int, lambda v: v >= 1, "at least 1", kind="an integer"),
        metavar="N",
        help="LocalCluster workers (default one per core)",
    )
    sw.add_argument(
        "--partition-size",
        type=_number(int, lambda v: v >= 1, "at least 1", kind="an integer"),
        metavar="N",
        help="designs per task (default about 2e6 kernel samples)",
    )
    sw.add_argument(
        "--metrics",
        type=lambda t: tuple(m for m in t.split(",") if m),
        metavar="LIST",
        help="registered metrics (default every built-in one)",
    )
    sw.add_argument("--params", metavar="FILE.toml", help="base parameters (default Table 1)")
    sw.add_argument("--k", type=_positive, metavar="N/m", help="joint stiffness k of the base")
    sw.add_argument(
        "-n",
        "--n",
        type=_count,
        default=STUDY.n,
        metavar="N",
        help=f"samples along the paper's path, default {STUDY.n}",
    )
    sw.add_argument("--v-max", type=_positive, default=STUDY.v_max, metavar="M/S")
    sw.add_argument("--a-max", type=_positive, default=STUDY.a_max, metavar="M/S2")
    sw.add_argument("--j-max", type=_positive, default=STUDY.j_max, metavar="M/S3")
    sw.add_argument("--d-alpha-allow", type=_positive, default=STUDY.d_alpha_allow, metavar="RAD")
    sw.add_argument("--tau-max", type=_positive, default=STUDY.tau_max, metavar="N")
    sw.add_argument(
        "--no-strut-check",
        action="store_true",
        help="do not count struts outside their telescopic range as invalid",
    )
    sw.add_argument(
        "--no-column-check",
        action="store_true",
        help="do not count sliders off their columns as invalid",
    )
    sw.add_argument("--plots", metavar="DIR", help="also write the Pareto and sensitivity plots")
    sw.set_defaults(run=cmd_sweep)


# -- params ---------------------------------------------------------------------------------
def cmd_params(args) -> int:
    if args.template:
        if args.params is not None:
            raise UsageError("--template prints the paper's set as a template: drop --params")
        print(Parameters.template_text(), end="")
    else:
        print(load_parameters(args.params).toml_text(), end="")
    return 0


# -- warm-up --------------------------------------------------------------------------------
def cmd_warm_up(args) -> int:
    t0 = time.perf_counter()
    done = compilecache.warm_up(processes=args.processes, log=lambda m: print(m, flush=True))
    print(f"{len(done)} kernels ready in Numba's cache in {time.perf_counter() - t0:.1f} s")
    return 0


# -- parser and entry point ---------------------------------------------------------------------
def _common(p, n_default, per_joint_limits=False):
    p.add_argument(
        "--params", metavar="FILE.toml", help="parameter file (default: the paper's Table 1)"
    )
    p.add_argument("--k", type=_positive, metavar="N/m", help="joint stiffness k (default 1e8 N/m)")
    p.add_argument(
        "--v-max",
        type=_positive,
        default=STUDY.v_max,
        metavar="M/S",
        help=f"speed limit of A (m/s), default {STUDY.v_max:g}",
    )
    p.add_argument(
        "--a-max",
        type=_positive,
        default=STUDY.a_max,
        metavar="M/S2",
        help=f"acceleration limit of A (m/s^2), default {STUDY.a_max:g}",
    )
    p.add_argument(
        "--j-max",
        type=_positive,
        default=STUDY.j_max,
        metavar="M/S3",
        help=f"jerk limit of A (m/s^3), default {STUDY.j_max:g}",
    )
    p.add_argument(
        "-n",
        "--n",
        type=_count,
        default=n_default,
        metavar="N",
        help=f"samples (e.g. 1001, 1e6), default {n_default or STUDY.n}",
    )
    p.add_argument(
        "--at",
        choices=APPLICATION_POINTS,
        default=STUDY.at,
        help=f"point of application of the payload (default {STUDY.at})",
    )
    p.add_argument(
        "--d-alpha-allow",
        type=_positive,
        default=STUDY.d_alpha_allow,
        metavar="RAD",
        help=f"allowable |d_alpha| for the maximum payload (rad), default {STUDY.d_alpha_allow:g}",
    )
    if per_joint_limits:
        p.add_argument(
            "--tau-max",
            type=_tau_max,
            default=STUDY.tau_max,
            metavar="N[,N,N,N,N]",
            help="force limits of the actuators (N): one for all or five in joint order "
            f"{','.join(JOINTS)}; kept by the constrained distributions and by the maximum "
            f"payload, default {STUDY.tau_max:g}",
        )
        return
    p.add_argument(
        "--tau-max",
        type=_positive,
        default=STUDY.tau_max,
        metavar="N",
        help="force limit of every actuator for the maximum payload (N), "
        f"default {STUDY.tau_max:g}",
    )


class _CommandList(argparse.HelpFormatter):
    """Help with every command and its summary on one line (argparse sizes the column by the
    commands' names without the indentation it prints them with)."""

    def add_arguments(self, actions):
        super().add_arguments(actions)
        self._action_max_length = max(self._action_max_length, 18)


def _subcommand(sub, name, summary, description, examples):
    """A subcommand with a one-line ``summary`` (in ``pkmflex --help``), a ``description``
    and ``examples`` (in ``pkmflex NAME --help``)."""
    return sub.add_parser(
        name,
        help=summary,
        description=description,
        epilog="examples:\n" + "\n".join(f"  {e}" for e in examples),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(
        prog=PROG,
        description="Deformation analysis of a 3-DOF parallel manipulator "
        "with one or two additional branches (Chen, Wu, Yu and Wang, 2013).",
        epilog="Run 'pkmflex COMMAND --help' for a command's options and examples.",
        formatter_class=_CommandList,
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=_Parser)

    rep = _subcommand(
        sub,
        "reproduce",
        "the paper's Section 4: Figs. 2-8 and a summary",
        "Run Sections 4.1 (no payload) and 4.2 (payload) for the machines none, one and two\n"
        "along the paper's path; write Figs. 2-8, the data of each figure (figN.csv), every\n"
        "sample (simulation_*.csv) and the summary with the paper's conclusion checked in\n"
        "numbers (summary.md, summary.csv).",
        [
            "pkmflex reproduce                       # into out/",
            "pkmflex reproduce --out results --format svg --dpi 200",
            "pkmflex reproduce -n 5001 --fx 3000 --at centre --params my.toml",
        ],
    )
    rep.add_argument("--out", default="out", metavar="DIR", help="output folder (default out/)")
    _common(rep, STUDY.n)
    rep.add_argument(
        "--fx",
        type=_finite,
        default=STUDY.fx,
        metavar="N",
        help=f"payload of Section 4.2, along X (N), default {STUDY.fx:g}",
    )
    rep.add_argument(
        "--format",
        choices=("png", "svg", "pdf"),
        default="png",
        help="file format of the figures (default png)",
    )
    rep.add_argument(
        "--dpi",
        type=_number(_integer, lambda v: 10 <= v <= 2400, "between 10 and 2400", kind="an integer"),
        default=120,
        metavar="DPI",
        help="resolution of PNG figures (default 120)",
    )
    rep.set_defaults(run=cmd_reproduce)

    sim = _subcommand(
        sub,
        "simulate",
        "one machine along a planned or given trajectory",
        "Simulate one machine along a straight line (jerk-limited S-profile, as in the paper)\n"
        "or along a trajectory read from a CSV file; print max |d_alpha|, max |tau_j| and the\n"
        "additional payload the machine can carry, and write every sample (--out). The run\n"
        "goes piece by piece, so any number of samples fits in memory.",
        [
            "pkmflex simulate --case one --fx 1500 --at centre --out one.csv",
            "pkmflex simulate --actuators q1,q2,l1,l3 --start -0.3,0.5,0 --end 0.3,0.6,0.2 -n 5001",
            "pkmflex simulate --start 0,0.4,-0.3 --end 0,0.4,0.3      # rotation only",
            "pkmflex simulate --trajectory motion.csv --out run.parquet",
            "pkmflex simulate -n 1e7 --out big.npz",
            "pkmflex simulate --case two --distribution min-deformation --tau-max 8000",
            "pkmflex simulate --distribution min-max-force --tau-max 5000,5000,3000,3000,3000",
        ],
    )
    which = sim.add_mutually_exclusive_group()
    which.add_argument(
        "--case", choices=tuple(PAPER_CASES), default="two", help="paper case (default two)"
    )
    which.add_argument(
        "--actuators", type=_actuators, metavar="LIST", help="active actuators, e.g. q1,q2,l1,l2"
    )
    sim.add_argument(
        "--start",
        type=_pose,
        metavar="X,Y,ALPHA",
        help="start pose (m, m, rad), default the paper's",
    )
    sim.add_argument(
        "--end", type=_pose, metavar="X,Y,ALPHA", help="end pose (m, m, rad), default the paper's"
    )
    sim.add_argument(
        "--trajectory",
        metavar="FILE.csv",
        help="motion from a CSV file (columns t [s], x [m], y [m], alpha [rad], "
        "optionally the rates) instead of --start/--end/-n",
    )
    _common(sim, None, per_joint_limits=True)
    sim.add_argument(
        "--distribution",
        choices=distributions.STRATEGIES,
        default="min-norm",
        help="force distribution over the redundant actuators, also the one that carries the "
        "maximum payload (default min-norm; min-deformation and min-max-force keep "
        "|tau_j| <= --tau-max)",
    )
    sim.add_argument(
        "--fx", type=_finite, default=0.0, metavar="N", help="horizontal payload (N), default 0"
    )
    sim.add_argument(
        "--check-columns",
        action="store_true",
        help="also refuse poses that drive a slider off its column",
    )
    sim.add_argument("--out", metavar="FILE", help="write every sample (.csv, .parquet, .npz)")
    sim.add_argument(
        "--format",
        choices=tables.FORMATS,
        help="format of --out (default: from its extension, else csv)",
    )
    sim.set_defaults(run=cmd_simulate)

    chk = _subcommand(
        sub,
        "check-params",
        "consistency findings of a parameter set",
        "List what no single value of a parameter set shows (inertias below m r^2, struts\n"
        "too short or too long for the paper's path, sliders off their columns); exit status\n"
        "1 if there are any (as for the paper's own set), 0 if none.",
        ["pkmflex check-params", "pkmflex check-params --params my.toml"],
    )
    chk.add_argument("--params", metavar="FILE.toml", help="parameter file (default: the paper's)")
    chk.set_defaults(run=cmd_check_params)

    par = _subcommand(
        sub,
        "params",
        "print a parameter set, or a commented template, as TOML",
        "Print the parameter set of --params (the fields it does not give from the paper's\n"
        "set) as TOML, or with --template a commented file with every field, its unit and\n"
        "meaning, to change only the lines you need.",
        ["pkmflex params --template > my.toml", "pkmflex params --params my.toml"],
    )
    par.add_argument(
        "--template",
        action="store_true",
        help="a commented template with units instead of a parameter set",
    )
    par.add_argument("--params", metavar="FILE.toml", help="parameter file (default: the paper's)")
    par.set_defaults(run=cmd_params)

    warm = _subcommand(
        sub,
        "warm-up",
        "compile all kernels into Numba's cache ahead of first use",
        "Compile every kernel for this machine, and the force distributions' per-sample\n"
        "programs, and store them in Numba's cache, in parallel processes; later runs load\n"
        "them instead of compiling them on first use.",
        ["pkmflex warm-up", "pkmflex warm-up --processes 1"],
    )
    warm.add_argument(
        "--processes",
        type=_number(_integer, lambda v: v >= 1, "at least 1", kind="an integer"),
        metavar="N",
        help="compiling processes (default: one per core)",
    )
    warm.set_defaults(run=cmd_warm_up)
    ani = _subcommand(
        sub,
        "animate",
        "the machine moving along a straight-line trajectory",
        "Simulate one machine along a straight line and draw it moving: forces as colours,\n"
        "the deformation magnified (the factor printed on every frame), a time stamp, and the\n"
        "d_alpha and tau traces below. GIF through pillow; MP4 when ffmpeg is installed.",
        [
            "pkmflex animate --case two --out two.gif",
            "pkmflex animate --case one --fx 2000 --frames 200 --out one.mp4",
        ],
    )
    which = ani.add_mutually_exclusive_group()
    which.add_argument(
        "--case", choices=tuple(PAPER_CASES), default="two", help="paper case (default two)"
    )
    which.add_argument(
        "--actuators", type=_actuators, metavar="LIST", help="active actuators, e.g. q1,q2,l1,l2"
    )
    ani.add_argument(
        "--start",
        type=_pose,
        default=STUDY.start,
        metavar="X,Y,ALPHA",
        help="start pose (m, m, rad), default the paper's",
    )
    ani.add_argument(
        "--end",
        type=_pose,
        default=STUDY.end,
        metavar="X,Y,ALPHA",
        help="end pose (m, m, rad), default the paper's",
    )
    _common(ani, STUDY.n)
    ani.add_argument(
        "--fx", type=_finite, default=0.0, metavar="N", help="horizontal payload (N), default 0"
    )
    ani.add_argument(
        "--out",
        required=True,
        metavar="FILE.gif",
        help="output file: .gif (pillow) or .mp4 (ffmpeg)",
    )
    ani.add_argument(
        "--frames",
        type=_count,
        default=120,
        metavar="N",
        help="frames drawn, spread over the samples (default 120)",
    )
    ani.add_argument(
        "--fps", type=_count, default=24, metavar="N", help="frames per second (default 24)"
    )
    ani.add_argument(
        "--magnify",
        type=_positive,
        metavar="FACTOR",
        help="magnification of d_alpha (default: max |d_alpha| shown as 0.15 rad)",
    )
    ani.add_argument("--dpi", type=_count, default=90, metavar="N", help="resolution (default 90)")
    ani.set_defaults(run=cmd_animate)

    _add_design_tools(sub)
    return parser


_SHOWN: set = set()


def _show_warning(message, category, filename, lineno, file=None, line=None):
    # every validity warning of a run has one cause (the parameters): show the first only
    if issubclass(category, validity.ValidityWarning):
        if category in _SHOWN:
            return
        _SHOWN.add(category)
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
        if (
            action.option_strings
            and action.nargs is None
            and not isinstance(action, (argparse._StoreConstAction, argparse._HelpAction))
        ):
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
    _SHOWN.clear()
    try:
        if not argv:
            parser.print_help()
            return 0
        args = parser.parse_args(argv)
        if args.command is None:
            raise UsageError(
                "a command is required: reproduce, simulate, check-params, "
                "params or warm-up (pkmflex --help)"
            )
        with warnings.catch_warnings():
            warnings.showwarning = _show_warning
            if args.run is cmd_check_params:
                # the findings are printed as the result; do not repeat them as warnings
                warnings.simplefilter("ignore", errors.PkmflexWarning)
            return args.run(args)
    except (UsageError, ValueError, ImportError, MemoryError) as exc:
        if isinstance(exc, ImportError) and "pip install pkmflex" not in str(exc):
            raise  # a broken installation, not a missing extra
        message = " ".join(str(exc).split()) or type(exc).__name__
        print(f"{PROG}: error: {message}", file=sys.stderr)
        return 2
    except OSError as exc:
        where = f": {exc.filename}" if exc.filename else ""
        print(f"{PROG}: error: {exc.strerror or exc}{where}", file=sys.stderr)
        return 2


if __name__ == "__main__":
    sys.exit(main())
