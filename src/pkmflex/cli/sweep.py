"""``pkmflex sweep``: many designs x cases along the paper's path (:mod:`pkmflex.design.sweeps`)."""

from __future__ import annotations

import argparse
import math
import time
from pathlib import Path

from ..design import designs, machine_designs, sweeps
from ..design.machine_sweeps import ALL
from ..model.machines import load_machine
from ..model.study import PAPER_CASES, STUDY
from ..motion.trajectory import line_trajectory
from ..plots import design_figures
from .shared import (
    UsageError,
    add_progress,
    count,
    load_parameters,
    number,
    positive,
    progress_for,
    subcommand,
)


def _cases(text):
    """``one,two`` (named cases), ``q1,q2,l1,l3`` (one actuator set) or several sets separated
    by ``;``; checked by the sweep."""
    cases = []
    for group in text.replace(" ", "").split(";"):
        names = tuple(c for c in group.split(",") if c)
        if all(n in PAPER_CASES or n == ALL for n in names):
            cases += names
        elif names:
            cases.append(names)
    if not cases:
        raise argparse.ArgumentTypeError("give at least one case")
    return tuple(cases)


def cmd_sweep(args) -> int:
    machine = None
    if args.machine is not None:
        clash = [o for o, v in (("--params", args.params), ("--k", args.k)) if v is not None]
        if clash:
            raise UsageError(
                f"--machine {args.machine} gives the base machine and its parameters: drop "
                + ", ".join(clash)
                + " (the file's [machine] table sets any parameter)"
            )
        machine = load_machine(args.machine)
        base = None
    else:
        base = load_parameters(args.params, args.k)
    if args.designs and args.grid:
        raise UsageError("give either --designs FILE or --grid axes, not both")
    if args.designs:
        table = designs.read_designs(args.designs)
    elif args.grid:
        axes = [
            designs.parse_axis(a) if machine is None else machine_designs.parse_axis(a, machine)
            for a in args.grid
        ]
        table = dict(axes)
        if len(table) != len(axes):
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
        machine=machine,
        d_alpha_allow=args.d_alpha_allow,
        tau_max=args.tau_max,
        check_columns=not args.no_column_check,
        check_struts=not args.no_strut_check,
        out=args.out,
        resume=args.resume,
        partition_size=args.partition_size,
        n_workers=args.workers,
        # the sweep reports per partition; a terminal always shows it
        progress=progress_for(math.inf, args.progress, "sweep"),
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


def add_sweep(sub):
    sw = subcommand(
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
            "pkmflex sweep --machine four.toml --grid struts=3,4 --grid strut4.at_x=-0.3:0.3:7 "
            "--out family.parquet",
        ],
    )
    sw.add_argument(
        "--grid",
        action="append",
        metavar="NAME=LO:HI:COUNT",
        help="a parameter axis (repeat for a grid): NAME=LO:HI:COUNT, NAME=V1,V2,... or "
        "NAME=VALUE; with --machine also struts=3,4 and strut4.anchor=slider1,base",
    )
    sw.add_argument(
        "--machine",
        metavar="FILE.toml",
        help="the base machine of a sweep of the family's machines (design variables struts, "
        "the [machine] names, strut<j>.anchor, strut<j>.at_x ...); not with --params, --k",
    )
    sw.add_argument(
        "--designs",
        metavar="FILE",
        help="design table, .csv or .parquet, one design per row, columns parameter names",
    )
    sw.add_argument(
        "--cases",
        type=_cases,
        default=None,
        metavar="LIST",
        help="cases: one,two, an actuator set q1,q2,l1,l3, or sets separated by ';' "
        "(default none,one,two; with --machine all)",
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
        type=number(int, lambda v: v >= 1, "at least 1", kind="an integer"),
        metavar="N",
        help="LocalCluster workers (default one per core)",
    )
    sw.add_argument(
        "--partition-size",
        type=number(int, lambda v: v >= 1, "at least 1", kind="an integer"),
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
    sw.add_argument("--k", type=positive, metavar="N/m", help="joint stiffness k of the base")
    sw.add_argument(
        "-n",
        "--n",
        type=count,
        default=STUDY.n,
        metavar="N",
        help=f"samples along the paper's path, default {STUDY.n}",
    )
    sw.add_argument("--v-max", type=positive, default=STUDY.v_max, metavar="M/S")
    sw.add_argument("--a-max", type=positive, default=STUDY.a_max, metavar="M/S2")
    sw.add_argument("--j-max", type=positive, default=STUDY.j_max, metavar="M/S3")
    sw.add_argument("--d-alpha-allow", type=positive, default=STUDY.d_alpha_allow, metavar="RAD")
    sw.add_argument("--tau-max", type=positive, default=STUDY.tau_max, metavar="N")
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
    add_progress(sw)
    sw.set_defaults(run=cmd_sweep)
