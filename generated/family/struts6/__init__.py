"""Kernels emitted by ``derive/codegen/emit.py``: do not edit; run ``make generate``.

Template: derive/codegen/backends/numba/package.py
"""
#: SHA-256 of the derivation's sources (derive/**/*.py) these files were emitted from.
DERIVATION_SHA256 = "98b51a06080dde588283fef08401d5fd4318fc0ed699a010ce8c81fe6cea7a36"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "pkmflex.generated.family.struts6":
    raise ImportError(f"import the kernels as pkmflex.generated.family.struts6, not as {__name__}")
