"""Kernels emitted by ``derive/codegen/emit.py``: do not edit; run ``make generate``."""
#: SHA-256 of the derivation's sources (derive/**/*.py) these files were emitted from.
DERIVATION_SHA256 = "6c8ba6f0217dd6b2c1584baf1e1c3be02e9e96586e362825c16e7e5895ba90dd"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated":
    raise ImportError(f"import the kernels as pkmflex.generated, not as {__name__}")
