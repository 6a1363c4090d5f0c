"""The kernels of the family's machines (MODEL.md, "A family of machines"),
one package per strut count: ``struts<n>`` runs every machine with n struts, its anchors and
platform points in ``theta``. Emitted by ``derive/codegen/emit.py``: do not edit; run
``make generate``.

Template: derive/codegen/backends/numba/package.py
"""
