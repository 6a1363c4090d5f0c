"""Kernels emitted by ``derive/emit.py``: do not edit; run ``make generate``."""
#: SHA-256 of the derivation's sources (derive/*.py) these files were emitted from.
DERIVATION_SHA256 = "eb90d70b73a61e61a901dadef9e7da6913c08c9805f59a4a0c0971131e8b6a54"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated":
    raise ImportError(f"import the kernels as pkmflex.generated, not as {__name__}")
