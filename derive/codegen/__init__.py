"""Code generation: straight-line programs and the Numba kernels emitted from them.

- :mod:`derive.codegen.program`  straight-line programs of named intermediate quantities
- :mod:`derive.codegen.printer`  the SymPy printer of scalar Numba code (``KernelPrinter``)
- :mod:`derive.codegen.catalog`  what is emitted: every kernel, its inputs and outputs
- :mod:`derive.codegen.render`   how a kernel is written: module header, loop, CSE, comments
- :mod:`derive.codegen.emit`     writes ``generated/`` and the derivation digest
"""
