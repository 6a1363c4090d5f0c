"""Code generation: straight-line programs and the Numba kernels emitted from them.

Backend-independent:

- :mod:`derive.codegen.program`      straight-line programs of named intermediate quantities
- :mod:`derive.codegen.catalog`      what is emitted: every kernel, its inputs and outputs
- :mod:`derive.codegen.cse`          a kernel body as a schedule with CSE; operation counts
- :mod:`derive.codegen.description`  the machine description written to ``generated/machine.py``
- :mod:`derive.codegen.emit`         writes ``generated/`` and the derivation digest

The text of one language, ``derive/codegen/backends/<name>/`` (``backends/README.md``):

- :mod:`derive.codegen.backends.numba`  the Numba CPU kernels: printer, module templates, pose
  checks, force-distribution programs

"""
