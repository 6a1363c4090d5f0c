"""Kernels emitted by ``derive/codegen/emit.py``: do not edit; run ``make generate``.

Template: derive/codegen/backends/numba/package.py
"""
#: SHA-256 of the derivation's sources (derive/**/*.py) these files were emitted from.
DERIVATION_SHA256 = "6818e7d0976d9e67ee3854289d162830ecb53e46b8f9d2f512f0f46ad1dc8565"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated.family.struts6":
    raise ImportError(f"import the kernels as pkmflex.generated.family.struts6, not as {__name__}")
