"""The ``pkmflex`` parser, assembled from the subcommands' modules, and its entry point."""

from __future__ import annotations

import argparse
import contextlib
import signal
import sys
import threading
import warnings

from .. import __version__
from ..engine import validity
from ..model import errors
from . import machine, paper, params, simulate, sweep, warmup, workspace
from .shared import PROG, Parser, UsageError

#: The subcommands, each registered by its module, in the order of ``pkmflex --help``.
SUBCOMMANDS = (
    paper.add_reproduce,
    paper.add_branches,
    simulate.add_simulate,
    paper.add_check_params,
    machine.add_check_machine,
    params.add_params,
    warmup.add_warm_up,
    simulate.add_animate,
    workspace.add_workspace,
    sweep.add_sweep,
)


class _CommandList(argparse.HelpFormatter):
    """Help with every command and its summary on one line (argparse sizes the column by the
    commands' names without the indentation it prints them with)."""

    def add_arguments(self, actions):
        super().add_arguments(actions)
        self._action_max_length = max(self._action_max_length, 18)


def build_parser() -> argparse.ArgumentParser:
    parser = Parser(
        prog=PROG,
        description="Deformation analysis of a 3-DOF parallel manipulator "
        "with one or two additional branches (Chen, Wu, Yu and Wang, 2013).",
        epilog="Run 'pkmflex COMMAND --help' for a command's options and examples.",
        formatter_class=_CommandList,
    )
    parser.add_argument("--version", action="version", version=f"{PROG} {__version__}")
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", parser_class=Parser)
    for add in SUBCOMMANDS:
        add(sub)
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


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised where Python next runs, so that every ``finally`` and abort path that an
    interrupt takes (partial outputs removed) runs for it too."""


def _raise_terminated(signum, frame):
    raise Terminated()


@contextlib.contextmanager
def _terminate_as_interrupt():
    """SIGTERM handled as :class:`Terminated` while the command runs (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    previous = signal.signal(signal.SIGTERM, _raise_terminated)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


def main(argv=None) -> int:
    """Run the ``pkmflex`` command; returns the exit status: 0, 2 on a user error, 130 after
    Ctrl-C (SIGINT) and 143 after SIGTERM, each interrupt reported in one line with its
    partial outputs removed."""
    try:
        with _terminate_as_interrupt():
            return _run(argv)
    except KeyboardInterrupt as exc:
        print(f"{PROG}: interrupted", file=sys.stderr)
        return 128 + (signal.SIGTERM if isinstance(exc, Terminated) else signal.SIGINT)


def _run(argv) -> int:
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
            if args.run is paper.cmd_check_params:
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
