"""``pkmflex reproduce`` (the paper's Section 4) and ``pkmflex check-params`` (the consistency
findings of a parameter set)."""

from __future__ import annotations

import time

from .. import compilecache, paper
from ..engine import consistency
from ..model.study import STUDY, PaperStudy
from ..paper import branches
from ..plots import figures
from .shared import (
    add_common,
    add_parameters,
    count,
    finite,
    integer,
    load_parameters,
    number,
    output_folder,
    positive,
    progress_for,
    subcommand,
)


# -- reproduce ------------------------------------------------------------------------------------
def cmd_reproduce(args) -> int:
    t0 = time.perf_counter()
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
    with output_folder(args.out) as out:
        params = load_parameters(args.params, args.k)
        figures.require()  # a missing matplotlib before any work
        t_compile = time.perf_counter()
        # the study compares the distributions and runs the elastic model
        compilecache.ensure(compilecache.DISTRIBUTED_SIMULATION + (compilecache.VIBRATION,))
        t_compile = time.perf_counter() - t_compile
        md = paper.reproduce(
            out,
            params,
            study,
            progress_for(6 * args.n, args.progress, "reproduce"),
            fig_format=args.format,
            dpi=args.dpi,
        )
    print(md, end="")
    compiling = f", {t_compile:.1f} s of it compiling kernels" if t_compile >= 0.5 else ""
    print(
        f"\nwrote fig1.{args.format} ... fig8.{args.format}, stiffness_d_alpha.png, "
        "stiffness_deflection.png, distributions_d_alpha.png, distributions_payload.png, "
        "vibration_frequency.png, vibration_response.png, vibration_amplification.png, "
        f"their CSVs, summary.md and summary.csv to {out}/ in "
        f"{time.perf_counter() - t0:.1f} s{compiling}"
    )
    return 0


def add_reproduce(sub):
    rep = subcommand(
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
    add_common(rep, STUDY.n)
    rep.add_argument(
        "--fx",
        type=finite,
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
        type=number(integer, lambda v: 10 <= v <= 2400, "between 10 and 2400", kind="an integer"),
        default=120,
        metavar="DPI",
        help="resolution of PNG figures (default 120)",
    )
    rep.set_defaults(run=cmd_reproduce)


# -- branches -------------------------------------------------------------------------------------
def cmd_branches(args) -> int:
    t0 = time.perf_counter()
    with output_folder(args.out) as out:
        params = load_parameters(args.params, args.k)
        figures.require()  # a missing matplotlib before any work
        counts, placement = branches.run(params, n=args.n, tau_max=args.tau_max)
        written = branches.write(out, counts, placement)
    for line in branches.summary(counts, placement):
        print(line)
    print(
        f"wrote {', '.join(p.name for p in written)} to {out}/ in {time.perf_counter() - t0:.1f} s"
    )
    return 0


def add_branches(sub):
    br = subcommand(
        sub,
        "branches",
        "0-4 additional branches, and the best place for one",
        "The paper's question asked further, along its path: the machine with 0 to 4\n"
        "additional branches, and one additional branch placed over a grid of anchors and\n"
        "platform points, each under the minimum-norm and minimum-deformation forces (Eq. 49)\n"
        "and the stiffness model with finite drives and links; a table (branches.csv) and a\n"
        "figure (branches.png).",
        ["pkmflex branches --out branches", "pkmflex branches -n 5001 --params my.toml"],
    )
    br.add_argument(
        "--out", default="branches", metavar="DIR", help="output folder (default branches/)"
    )
    add_parameters(br)
    br.add_argument(
        "-n", "--n", type=count, default=STUDY.n, metavar="N", help=f"samples, default {STUDY.n}"
    )
    br.add_argument(
        "--tau-max",
        type=positive,
        default=STUDY.tau_max,
        metavar="N",
        help=f"force limit of the minimum-deformation forces (N), default {STUDY.tau_max:g}",
    )
    br.set_defaults(run=cmd_branches)


# -- check-params ---------------------------------------------------------------------------------
def cmd_check_params(args) -> int:
    params = load_parameters(args.params)
    findings = consistency.consistency_findings(params)
    for f in findings:
        print(f)
    if not findings:
        print("no findings")
    return 1 if findings else 0


def add_check_params(sub):
    chk = subcommand(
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
