"""The Numba backend's kernel-module template, under its old name
(``derive/codegen/backends/numba/kernel_module.py``; kept for the imports of ``tests/`` and
``benchmarks/``), with the backend-independent operation count of :mod:`derive.codegen.cse`."""

from .backends.numba.kernel_module import (
    HEADER,
    SINCOS,
    column_store,
    render_kernel,
    render_module,
    row_store,
)
from .backends.numba.package import INIT
from .catalog import INPUT_ARRAYS
from .cse import count_ops

__all__ = [
    "HEADER",
    "INIT",
    "INPUT_ARRAYS",
    "SINCOS",
    "column_store",
    "count_ops",
    "render_kernel",
    "render_module",
    "row_store",
]
