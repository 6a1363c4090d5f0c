"""Independent derivations the staged model is checked against.

- :mod:`derive.reference.lagrange`  the dynamics by Lagrange's equations
  (``sympy.physics.mechanics``), for the tests
"""
