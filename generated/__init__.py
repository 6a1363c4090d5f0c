"""Kernels emitted by ``derive/emit.py``: do not edit; run ``make generate``."""
#: SHA-256 of the derivation's sources (derive/*.py) these files were emitted from.
DERIVATION_SHA256 = "9fb69a38a207d5a680c04d3b85ebd651727e6979e5c3c7bc4aea34075ae1d3bb"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated":
    raise ImportError(f"import the kernels as pkmflex.generated, not as {__name__}")
