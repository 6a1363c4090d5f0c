"""The ``pkmflex`` command."""

from .commands import build_parser, main

__all__ = ["build_parser", "main"]
