"""Symbolic derivation of the pkmflex model (requires SymPy; never imported at run time).

Modules, in the order of the paper:

- :mod:`derive.symbols`      parameter, pose and rate symbols, with their fixed orders
- :mod:`derive.program`      straight-line programs of named intermediate quantities
- :mod:`derive.geometry`     position analysis, Eqs. 1-8
- :mod:`derive.kinematics`   velocities, Jacobian, link Jacobians, accelerations, Eqs. 9-31
- :mod:`derive.dynamics`     inertial wrenches and the virtual-work equation, Eqs. 32-43, 50
- :mod:`derive.distribution` minimum-norm force distribution over the active actuators
- :mod:`derive.deformation`  strut and joint deformation, Eqs. 44-49
- :mod:`derive.model`        the stages assembled into one program (and the full chain)
- :mod:`derive.lagrange`     independent second derivation with ``sympy.physics.mechanics``
- :mod:`derive.printed`      the paper's equations as printed, typos included
- :mod:`derive.audit`        printed against derived: ``generated/paper_audit.json``, ``AUDIT.md``
- :mod:`derive.emit`         the code emitter that writes ``generated/``
"""
