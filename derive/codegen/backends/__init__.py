"""Backends: the text of ``generated/`` in one language, one subpackage each
(``derive/codegen/backends/<name>/``; what one provides: ``README.md`` here).

- :mod:`derive.codegen.backends.numba`  Python kernels compiled by Numba for the CPU (the one
  the runtime runs)
"""
