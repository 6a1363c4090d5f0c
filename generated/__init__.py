"""Kernels emitted by ``derive/codegen/emit.py``: do not edit; run ``make generate``."""
#: SHA-256 of the derivation's sources (derive/**/*.py) these files were emitted from.
DERIVATION_SHA256 = "f95b4b5e33a607d6793ff871838658b79d5ec3d4d7a7d73b2c600bdbe039ff2b"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated":
    raise ImportError(f"import the kernels as pkmflex.generated, not as {__name__}")
