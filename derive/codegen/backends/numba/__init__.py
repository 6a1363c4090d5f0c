"""The Numba CPU backend: the kernels of ``generated/`` as Python compiled by Numba.

- :mod:`.printer`        SymPy expressions as scalar Numba code (``KernelPrinter``, ``code``)
- :mod:`.kernel_module`  the template of a kernel module: header, sin/cos, loop, body, stores
- :mod:`.helpers`        the hand-written code the kernels call, from the template files
  ``pose_checks.py`` (the pose checks) and ``vector_programs.py`` (the force distributions)
- :mod:`.package`        the templates of ``__init__.py`` and ``machine.py``

The interface :mod:`derive.codegen.emit` uses (``derive/codegen/backends/README.md``):
:func:`render_module`, :func:`render_init`, :func:`render_machine`.
"""

from .kernel_module import render_catalog_module as render_module
from .package import render_family_init, render_init, render_machine

__all__ = ["render_module", "render_init", "render_family_init", "render_machine"]
