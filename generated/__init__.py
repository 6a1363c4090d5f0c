"""Kernels emitted by ``derive/emit.py``: do not edit; run ``make generate``."""
