"""The facade over one machine: :class:`~pkmflex.Manipulator` (a parameter set, a choice of
actuators and the compiled quantities as methods) and the random valid states it takes."""
