"""The Numba backend's printer, under its old name (``derive/codegen/backends/numba/printer.py``;
kept for the imports of ``tests/`` and ``benchmarks/``)."""

from .backends.numba.printer import KernelPrinter, code

__all__ = ["KernelPrinter", "code"]
