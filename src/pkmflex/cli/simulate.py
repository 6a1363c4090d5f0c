"""``pkmflex simulate`` (one machine along a planned or given trajectory) and ``pkmflex
animate`` (the machine drawn moving along a straight line)."""

from __future__ import annotations

import time
from pathlib import Path

from .. import compilecache
from ..engine import validity
from ..forces import distributions
from ..io import tables
from ..model.machine import JOINTS
from ..model.study import STUDY
from ..motion import streaming
from ..motion.trajectory import Trajectory, line_motion, line_trajectory
from ..plots import animation
from .shared import (
    UsageError,
    add_common,
    add_machine,
    count,
    finite,
    machine_robot,
    pose,
    positive,
    progress_for,
    subcommand,
)


def _limits_text(tau_max) -> str:
    """``10000`` for one limit, ``(q1 5000, q2 5000, ...)`` for five."""
    if isinstance(tau_max, tuple):
        return "(" + ", ".join(f"{j} {v:g}" for j, v in zip(JOINTS, tau_max)) + ")"
    return f"{tau_max:g}"


# -- simulate -------------------------------------------------------------------------------------
def cmd_simulate(args) -> int:
    robot = machine_robot(args, check_columns=args.check_columns)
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
        progress=progress_for(samples, args.progress, "simulate"),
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
    for j, joint in enumerate(robot.joints):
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


def add_simulate(sub):
    sim = subcommand(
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
    add_machine(sim)
    sim.add_argument(
        "--start",
        type=pose,
        metavar="X,Y,ALPHA",
        help="start pose (m, m, rad), default the paper's",
    )
    sim.add_argument(
        "--end", type=pose, metavar="X,Y,ALPHA", help="end pose (m, m, rad), default the paper's"
    )
    sim.add_argument(
        "--trajectory",
        metavar="FILE.csv",
        help="motion from a CSV file (columns t [s], x [m], y [m], alpha [rad], "
        "optionally the rates) instead of --start/--end/-n",
    )
    add_common(sim, None, per_joint_limits=True)
    sim.add_argument(
        "--distribution",
        choices=distributions.STRATEGIES,
        default="min-norm",
        help="force distribution over the redundant actuators, also the one that carries the "
        "maximum payload (default min-norm; min-deformation and min-max-force keep "
        "|tau_j| <= --tau-max)",
    )
    sim.add_argument(
        "--fx", type=finite, default=0.0, metavar="N", help="horizontal payload (N), default 0"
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


# -- animate --------------------------------------------------------------------------------------
def cmd_animate(args) -> int:
    suffix = Path(args.out).suffix.lower()
    if suffix not in animation.FORMATS:  # before the simulation, not after it
        raise UsageError(
            f"unknown output format {suffix or '(none)'!r} for {args.out}; "
            f"choose among {', '.join(animation.FORMATS)}"
        )
    robot = machine_robot(args)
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


def add_animate(sub):
    ani = subcommand(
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
    add_machine(ani)
    ani.add_argument(
        "--start",
        type=pose,
        default=STUDY.start,
        metavar="X,Y,ALPHA",
        help="start pose (m, m, rad), default the paper's",
    )
    ani.add_argument(
        "--end",
        type=pose,
        default=STUDY.end,
        metavar="X,Y,ALPHA",
        help="end pose (m, m, rad), default the paper's",
    )
    add_common(ani, STUDY.n, progress=False)
    ani.add_argument(
        "--fx", type=finite, default=0.0, metavar="N", help="horizontal payload (N), default 0"
    )
    ani.add_argument(
        "--out",
        required=True,
        metavar="FILE.gif",
        help="output file: .gif (pillow) or .mp4 (ffmpeg)",
    )
    ani.add_argument(
        "--frames",
        type=count,
        default=120,
        metavar="N",
        help="frames drawn, spread over the samples (default 120)",
    )
    ani.add_argument(
        "--fps", type=count, default=24, metavar="N", help="frames per second (default 24)"
    )
    ani.add_argument(
        "--magnify",
        type=positive,
        metavar="FACTOR",
        help="magnification of d_alpha (default: max |d_alpha| shown as 0.15 rad)",
    )
    ani.add_argument("--dpi", type=count, default=90, metavar="N", help="resolution (default 90)")
    ani.set_defaults(run=cmd_animate)
