"""Kernels emitted by ``derive/codegen/emit.py``: do not edit; run ``make generate``."""
#: SHA-256 of the derivation's sources (derive/**/*.py) these files were emitted from.
DERIVATION_SHA256 = "0876670012bd075e464b6bc23ece0ec9e1762b04cc18e08cf3b645b6893bb9c5"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated":
    raise ImportError(f"import the kernels as pkmflex.generated, not as {__name__}")
