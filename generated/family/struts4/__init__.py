"""Kernels emitted by ``derive/codegen/emit.py``: do not edit; run ``make generate``.

Template: derive/codegen/backends/numba/package.py
"""
#: SHA-256 of the derivation's sources (derive/**/*.py) these files were emitted from.
DERIVATION_SHA256 = "564a17d9206f9a49b5aef0c40aa7bd86196e3a489575008d326e7542d31eaa6d"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated.family.struts4":
    raise ImportError(f"import the kernels as pkmflex.generated.family.struts4, not as {__name__}")
