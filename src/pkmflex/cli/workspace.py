"""``pkmflex workspace``: maps of one machine over a grid of poses
(:mod:`pkmflex.design.workspace`)."""

from __future__ import annotations

import argparse
import time

import numpy as np

from ..design import workspace
from ..model.errors import shown
from ..model.study import STUDY
from ..paper.stiffness_study import finite_parameters
from .shared import (
    UsageError,
    add_machine,
    add_progress,
    finite,
    machine_robot,
    number,
    positive,
    progress_for,
    subcommand,
)


def _range(text):
    parts = text.replace(" ", "").split(":")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"a range is LOW:HIGH, got {shown(text)}")
    lo, hi = (finite(v) for v in parts)
    if not lo < hi:
        raise argparse.ArgumentTypeError(f"a range is LOW:HIGH with LOW < HIGH, got {shown(text)}")
    return lo, hi


def _shape(text):
    parts = text.lower().split("x")
    if len(parts) != 2:
        raise argparse.ArgumentTypeError(f"a grid is NXxNY, e.g. 401x401, got {shown(text)}")
    return tuple(number(int, lambda v: v >= 2, "at least 2", kind="an integer")(v) for v in parts)


def _vector(text):
    parts = text.replace(" ", "").split(",")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"a rate or acceleration is x,y,alpha, got {shown(text)}")
    return tuple(finite(p) for p in parts)


def _distributions(text):
    names = tuple(n for n in text.replace(" ", "").split(",") if n)
    bad = [n for n in names if n not in workspace.MAP_DISTRIBUTIONS]
    if bad or not names:
        choices = ", ".join(workspace.MAP_DISTRIBUTIONS)
        raise argparse.ArgumentTypeError(
            f"distributions are a comma-separated list among {choices}, got {shown(text)}"
        )
    return names


def _map_stiffness(choice, robot):
    """``--stiffness``: None (off), "own" (the parameters' k_slider, k_link) or "realistic"."""
    if choice is None:
        return False
    if choice == "own":
        return True
    if not robot.is_paper_layout:
        raise UsageError(
            f"--stiffness realistic is the paper's layout's; for machine {robot.machine.name!r} "
            "give k_slider and k_link in its file's [machine] table and use --stiffness own"
        )
    return finite_parameters(robot.params)


def cmd_workspace(args) -> int:
    robot = machine_robot(args)
    params = robot.params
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
        stiffness=_map_stiffness(args.stiffness, robot),
        frequencies=args.frequencies,
        progress=progress_for(x.size * rows.size, args.progress, "workspace"),
    )
    elapsed = time.perf_counter() - t0
    formats = ("npz", "parquet") if args.format == "both" else (args.format,)
    written = workspace.write(m, args.out, formats, figures=not args.no_figures)
    for line in workspace.summary(m):
        print(line)
    print(f"map computed in {elapsed:.3f} s; wrote {len(written)} files to {args.out}")
    return 0


def add_workspace(sub):
    ws = subcommand(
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
    add_machine(ws)
    ws.add_argument(
        "--plane",
        choices=("xy", "x-alpha"),
        default="xy",
        help="map (x, y) at a fixed alpha, or (x, alpha) at a fixed y (default xy)",
    )
    ws.add_argument(
        "--alpha",
        type=finite,
        default=0.0,
        metavar="RAD",
        help="alpha of the plane xy (rad), default 0",
    )
    ws.add_argument(
        "--y",
        type=finite,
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
        type=finite,
        default=0.0,
        metavar="N",
        help="horizontal load at A on top of which the payload is computed (N)",
    )
    ws.add_argument(
        "--d-alpha-allow",
        type=positive,
        default=STUDY.d_alpha_allow,
        metavar="RAD",
        help=f"allowable |d_alpha| of the payload (rad), default {STUDY.d_alpha_allow:g}",
    )
    ws.add_argument(
        "--tau-max",
        type=positive,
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
    ws.add_argument(
        "--frequencies",
        action="store_true",
        help="also map the natural frequencies of the elastic model (its k_slider, k_link): "
        "the lowest as a heatmap, all in the tables",
    )
    ws.add_argument("--k", type=positive, metavar="N/m", help="joint stiffness k")
    ws.add_argument(
        "--format",
        choices=("npz", "parquet", "both"),
        default="npz",
        help="data file format (default npz; parquet needs pkmflex[sweep])",
    )
    ws.add_argument("--no-figures", action="store_true", help="write the data only")
    ws.add_argument("--out", required=True, metavar="DIR", help="output folder")
    add_progress(ws)
    ws.set_defaults(run=cmd_workspace)
