"""Kernels emitted by ``derive/codegen/emit.py``: do not edit; run ``make generate``.

Template: derive/codegen/backends/numba/package.py
"""
#: SHA-256 of the derivation's sources (derive/**/*.py) these files were emitted from.
DERIVATION_SHA256 = "c6b15c9e832c3ba9310f85d2b2c3ffeb50851ed8a0395f5f1b5dd05373345ff8"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated":
    raise ImportError(f"import the kernels as pkmflex.generated, not as {__name__}")
