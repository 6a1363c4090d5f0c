"""``pkmflex params``: a parameter set, or a commented template, as TOML."""

from __future__ import annotations

from ..model.machine import MAX_STRUTS
from ..model.machines import Machine, Strut
from ..model.parameters import Parameters
from .shared import UsageError, load_parameters, number, subcommand


def machine_template(n: int) -> Machine:
    """A machine of the family with ``n`` struts, the paper's where it has them: strut 1 on
    slider 1, strut 2 on slider 2, strut 3 on the frame at (0, H), and the others on the frame
    spread along the top of the columns (0.15 m apart), every strut with the paper's parts and
    platform point B."""
    H = Parameters.paper().H
    kinds = [Strut("slider1"), Strut("slider2"), Strut("base", at=(0.0, H))]
    extra = [Strut("base", at=(0.15 * (k // 2 + 1) * (-1) ** k, H)) for k in range(n - 3)]
    return Machine.build((kinds + extra)[:n], name=f"template, {n} struts")


def cmd_params(args) -> int:
    if args.struts is not None:
        if not args.template or args.params is not None:
            raise UsageError("--struts N goes with --template (a machine file), not --params")
        if not 1 <= args.struts <= MAX_STRUTS:
            raise UsageError(f"--struts is 1 to {MAX_STRUTS}, got {args.struts}")
        print(machine_template(args.struts).to_toml(), end="")
    elif args.template:
        if args.params is not None:
            raise UsageError("--template prints the paper's set as a template: drop --params")
        print(Parameters.template_text(), end="")
    else:
        print(load_parameters(args.params).toml_text(), end="")
    return 0


def add_params(sub):
    par = subcommand(
        sub,
        "params",
        "print a parameter set, or a commented template, as TOML",
        "Print the parameter set of --params (the fields it does not give from the paper's\n"
        "set) as TOML, or with --template a commented file with every field, its unit and\n"
        "meaning, to change only the lines you need.",
        [
            "pkmflex params --template > my.toml",
            "pkmflex params --params my.toml",
            "pkmflex params --template --struts 4 > four.toml   # a machine file, 4 struts",
        ],
    )
    par.add_argument(
        "--template",
        action="store_true",
        help="a commented template with units instead of a parameter set",
    )
    par.add_argument("--params", metavar="FILE.toml", help="parameter file (default: the paper's)")
    par.add_argument(
        "--struts",
        type=number(int, lambda v: v >= 1, "at least 1", kind="an integer"),
        metavar="N",
        help="with --template: a machine file of the family with N struts (1 to 6) instead",
    )
    par.set_defaults(run=cmd_params)
