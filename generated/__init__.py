"""Kernels emitted by ``derive/emit.py``: do not edit; run ``make generate``."""
#: SHA-256 of the derivation's sources (derive/*.py) these files were emitted from.
DERIVATION_SHA256 = "7c72caf860f880fa4d542deb25b0c42db26d8abb0fa1823a8c1e61fd73e79c5a"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated":
    raise ImportError(f"import the kernels as pkmflex.generated, not as {__name__}")
