"""Symbolic derivation of the pkmflex model (requires SymPy; never imported at run time).

``python -m derive OUTDIR`` (``make generate``) emits the kernels and the paper audit.
Subpackages by role:

- :mod:`derive.model`: the derivation, in the order of the paper

  - :mod:`derive.model.symbols`      parameter, pose and rate symbols, with their fixed orders
  - :mod:`derive.model.planar`       planar cross product and the rotation by +90 degrees
  - :mod:`derive.model.geometry`     position analysis, Eqs. 1-8
  - :mod:`derive.model.kinematics`   velocities, Jacobian, link Jacobians, accelerations, Eqs. 9-31
  - :mod:`derive.model.dynamics`     inertial wrenches and the virtual-work equation, Eqs. 32-43
  - :mod:`derive.model.distribution` minimum-norm force distribution over the active actuators
  - :mod:`derive.model.deformation`  strut and joint deformation, Eqs. 44-49
  - :mod:`derive.model.stiffness`    the position-controlled stiffness model (Cartesian compliance)
  - :mod:`derive.model.assemble`     the stages assembled into one program (and the full chain)

- :mod:`derive.reference`: the independent reference, sharing no code with :mod:`derive.model`

  - :mod:`derive.reference.placement`  closed-form placement of the points and bodies
  - :mod:`derive.reference.lagrange`   Lagrange's equations from the energies that
    ``sympy.physics.mechanics`` computes
- :mod:`derive.codegen`: from the derivation to ``generated/``

  - :mod:`derive.codegen.program`      straight-line programs of named intermediate quantities
  - :mod:`derive.codegen.catalog`      what is emitted: the kernels, their inputs and outputs
  - :mod:`derive.codegen.cse`          a kernel body as a schedule with shared subexpressions
  - :mod:`derive.codegen.description`  the machine description (``generated/machine.py``)
  - :mod:`derive.codegen.backends`     the text in one language: ``backends/numba/`` (printer,
    templates of the modules, pose checks, force-distribution programs)
  - :mod:`derive.codegen.emit`         writes ``generated/`` and the digest of these sources

- :mod:`derive.audit`: the paper audit

  - :mod:`derive.audit.printed`      the paper's equations as printed, typos included
  - :mod:`derive.audit.independent`  their independent counterparts, and what holds by construction
  - :mod:`derive.audit.compare`      printed against derived: ``paper_audit.json``, ``AUDIT.md``
"""
