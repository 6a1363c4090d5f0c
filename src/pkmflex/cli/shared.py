"""What the subcommands share: the parser class and its one-line user errors, the argparse
types (numbers, counts, poses, force limits, actuators), the options of every machine run,
the parameter loader and the progress switch."""

from __future__ import annotations

import argparse
import contextlib
import math
import sys
from pathlib import Path

from ..engine.progress import ProgressLines
from ..forces.payload import APPLICATION_POINTS
from ..model import parameters
from ..model.errors import shown
from ..model.machine import JOINTS, MAX_STRUTS, family
from ..model.parameters import Parameters
from ..model.study import PAPER_CASES, STUDY
from ..robot.manipulator import Manipulator

PROG = "pkmflex"


class UsageError(Exception):
    """A mistake of the user: reported in one line, exit status 2."""


class Parser(argparse.ArgumentParser):
    """An argument parser whose errors raise :class:`UsageError` instead of exiting."""

    def error(self, message):
        raise UsageError(message)


# -- argument types -------------------------------------------------------------------------------
def number(convert, ok, requirement, kind="a number"):
    """An argparse type: ``convert`` the text, then require ``ok(value)``."""

    def parse(text):
        try:
            v = convert(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"not {kind}: {text!r}") from None
        if not ok(v):
            raise argparse.ArgumentTypeError(f"must be {requirement}, got {shown(text)}")
        return v

    return parse


positive = number(float, lambda v: math.isfinite(v) and v > 0, "a positive finite number")
finite = number(float, math.isfinite, "finite")


def integer(text):
    """An integer count in any notation: ``1001``, ``1_000_000``, ``1e8`` (not ``1.5``)."""
    try:
        return int(text)
    except ValueError:
        v = float(text)  # ValueError for text that is no number at all
        if not (math.isfinite(v) and v == int(v)):
            raise ValueError(text) from None
        return int(v)


count = number(integer, lambda v: v >= 2, "at least 2", kind="an integer")


def pose(text):
    """A pose ``x,y,alpha`` (m, m, rad)."""
    parts = text.replace(" ", "").split(",")
    if len(parts) != 3:
        raise argparse.ArgumentTypeError(f"a pose is x,y,alpha (m, m, rad), got {shown(text)}")
    return tuple(finite(p) for p in parts)


def tau_max(text):
    """Force limits (N): one positive number for every actuator, or five in joint order."""
    parts = text.replace(" ", "").split(",")
    if len(parts) not in (1, len(JOINTS)):
        raise argparse.ArgumentTypeError(
            f"one force limit for every actuator or {len(JOINTS)} in joint order "
            f"{','.join(JOINTS)} (N), got {len(parts)} values: {text!r}"
        )
    values = tuple(positive(p) for p in parts)
    return values[0] if len(values) == 1 else values


def actuators(text):
    """Active actuators, a comma-separated list of joint names."""
    acts = tuple(a for a in text.replace(" ", "").split(",") if a)
    unknown = [a for a in acts if a not in FAMILY_JOINTS]
    if unknown:
        raise argparse.ArgumentTypeError(
            f"unknown actuator(s) {','.join(unknown)}; choose among {','.join(JOINTS)}"
            + f" (or l4 ... l{MAX_STRUTS} of a machine file's struts)"
        )
    return acts


#: Every actuator name of a machine of the family (sliders, then up to six struts); which of
#: them a machine has, its description says (checked once the machine is known).
FAMILY_JOINTS = family(MAX_STRUTS).JOINTS


# -- parameters and progress ----------------------------------------------------------------------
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


def progress_for(n, asked=False, what="pkmflex"):
    """The progress of a run of ``n`` samples: on a terminal a line redrawn in place (runs of
    more than 2e5 samples, or when ``asked``); elsewhere, only when ``asked`` (``--progress``),
    a line at most every 5 s, each with the time left (:class:`ProgressLines`)."""
    tty = sys.stderr.isatty()
    if asked or (tty and n > 200_000):
        return ProgressLines(what, every=5.0, tty=tty)
    return None


# -- parsers --------------------------------------------------------------------------------------
def subcommand(sub, name, summary, description, examples):
    """A subcommand with a one-line ``summary`` (in ``pkmflex --help``), a ``description``
    and ``examples`` (in ``pkmflex NAME --help``)."""
    return sub.add_parser(
        name,
        help=summary,
        description=description,
        epilog="examples:\n" + "\n".join(f"  {e}" for e in examples),
        formatter_class=argparse.RawDescriptionHelpFormatter,
    )


def add_machine(p):
    """``--case`` or ``--actuators``: the machine, one of the paper's or any actuator set; or
    ``--machine FILE.toml``, a machine of the family (with ``--actuators`` among its own)."""
    which = p.add_mutually_exclusive_group()
    which.add_argument(
        "--case", choices=tuple(PAPER_CASES), default=None, help="paper case (default two)"
    )
    which.add_argument(
        "--actuators", type=actuators, metavar="LIST", help="active actuators, e.g. q1,q2,l1,l2"
    )
    p.add_argument(
        "--machine",
        metavar="FILE.toml",
        help="a machine of the family from its file (pkmflex check-machine FILE checks it); "
        "its [machine] table gives the parameters, so not with --case, --params or --k",
    )


def machine_robot(args, **kw) -> Manipulator:
    """The machine of ``--machine`` (its actuators all, or ``--actuators``), else the paper's
    of ``--case`` / ``--actuators`` with ``--params`` and ``--k``; ``kw`` for the
    :class:`Manipulator` (``check_columns``). A conflict is a :class:`UsageError`."""
    if args.machine is not None:
        clash = [
            o
            for o, v in (("--case", args.case), ("--params", args.params), ("--k", args.k))
            if v is not None
        ]
        if clash:
            raise UsageError(
                f"--machine {args.machine} gives the machine and its parameters: drop "
                + ", ".join(clash)
                + " (the file's [machine] table sets any parameter)"
            )
        return Manipulator.from_file(args.machine, actuators=args.actuators, **kw)
    if args.actuators is not None:
        unknown = [a for a in args.actuators if a not in JOINTS]
        if unknown:
            raise UsageError(
                f"unknown actuator(s) {','.join(unknown)} of the paper's machine; choose "
                f"among {','.join(JOINTS)}, or give a machine file with --machine"
            )
    params = load_parameters(args.params, args.k)
    case = "two" if args.case is None else args.case
    acts = args.actuators if args.actuators is not None else PAPER_CASES[case]
    return Manipulator(params, actuators=acts, **kw)


def add_progress(p):
    """``--progress``: progress lines also where stderr is no terminal (:func:`progress_for`)."""
    p.add_argument(
        "--progress",
        action="store_true",
        help="report progress on stderr also when it is no terminal: a line at most every "
        "5 s, with the time left",
    )


def add_parameters(p):
    """``--params FILE.toml`` and ``--k``: the parameter set (:func:`load_parameters`)."""
    p.add_argument(
        "--params", metavar="FILE.toml", help="parameter file (default: the paper's Table 1)"
    )
    p.add_argument("--k", type=positive, metavar="N/m", help="joint stiffness k (default 1e8 N/m)")


@contextlib.contextmanager
def output_folder(path):
    """The folder ``path``, made if need be (a :class:`UsageError` if it cannot be); if the
    block fails (an interrupt included) and the folder is new and still empty, it goes again."""
    out = Path(path)
    created = not out.exists()
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"cannot create output folder {out}: {exc.strerror}") from None
    try:
        yield out
    except BaseException:
        if created:
            with contextlib.suppress(OSError):
                out.rmdir()
        raise


def add_common(p, n_default, per_joint_limits=False, progress=True):
    """The options of a run along a straight line: parameters, limits of the motion, samples,
    the payload's point of application and the limits of the maximum payload."""
    add_parameters(p)
    p.add_argument(
        "--v-max",
        type=positive,
        default=STUDY.v_max,
        metavar="M/S",
        help=f"speed limit of A (m/s), default {STUDY.v_max:g}",
    )
    p.add_argument(
        "--a-max",
        type=positive,
        default=STUDY.a_max,
        metavar="M/S2",
        help=f"acceleration limit of A (m/s^2), default {STUDY.a_max:g}",
    )
    p.add_argument(
        "--j-max",
        type=positive,
        default=STUDY.j_max,
        metavar="M/S3",
        help=f"jerk limit of A (m/s^3), default {STUDY.j_max:g}",
    )
    p.add_argument(
        "-n",
        "--n",
        type=count,
        default=n_default,
        metavar="N",
        help=f"samples (e.g. 1001, 1e6), default {n_default or STUDY.n}",
    )
    if progress:
        add_progress(p)
    p.add_argument(
        "--at",
        choices=APPLICATION_POINTS,
        default=STUDY.at,
        help=f"point of application of the payload (default {STUDY.at})",
    )
    p.add_argument(
        "--d-alpha-allow",
        type=positive,
        default=STUDY.d_alpha_allow,
        metavar="RAD",
        help=f"allowable |d_alpha| for the maximum payload (rad), default {STUDY.d_alpha_allow:g}",
    )
    if per_joint_limits:
        p.add_argument(
            "--tau-max",
            type=tau_max,
            default=STUDY.tau_max,
            metavar="N[,N,N,N,N]",
            help="force limits of the actuators (N): one for all or five in joint order "
            f"{','.join(JOINTS)}; kept by the constrained distributions and by the maximum "
            f"payload, default {STUDY.tau_max:g}",
        )
        return
    p.add_argument(
        "--tau-max",
        type=positive,
        default=STUDY.tau_max,
        metavar="N",
        help="force limit of every actuator for the maximum payload (N), "
        f"default {STUDY.tau_max:g}",
    )
