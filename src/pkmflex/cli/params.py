"""``pkmflex params``: a parameter set, or a commented template, as TOML."""

from __future__ import annotations

from ..model.parameters import Parameters
from .shared import UsageError, load_parameters, subcommand


def cmd_params(args) -> int:
    if args.template:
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
        ["pkmflex params --template > my.toml", "pkmflex params --params my.toml"],
    )
    par.add_argument(
        "--template",
        action="store_true",
        help="a commented template with units instead of a parameter set",
    )
    par.add_argument("--params", metavar="FILE.toml", help="parameter file (default: the paper's)")
    par.set_defaults(run=cmd_params)
