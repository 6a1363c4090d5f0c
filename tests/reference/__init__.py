"""The tests' independent references: NumPy models of the bodies and of the statics, the NumPy
pose checks, the force distributions by another solver, the stiffness model assembled by hand,
the parameter sets and the hypothesis strategies. None of them imports the runtime's engine
(``tests/test_audit.py`` checks ``bodies``)."""
