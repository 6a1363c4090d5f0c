"""Kernels emitted by ``derive/codegen/emit.py``: do not edit; run ``make generate``."""
#: SHA-256 of the derivation's sources (derive/**/*.py) these files were emitted from.
DERIVATION_SHA256 = "62b30e25ff7e4668008df513e2da4d50de0ee0c00d16aefe5e8c5c5a28bb5b69"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated":
    raise ImportError(f"import the kernels as pkmflex.generated, not as {__name__}")
