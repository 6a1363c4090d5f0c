"""The compiled kernels of ``generated/`` (installed as ``pkmflex.generated``).

This module only imports them and checks that their parameter order is the one of
:class:`pkmflex.Parameters`; the kernels take structure-of-arrays batches, ``(3, N)`` in and
``(k, N)`` out (see each kernel's docstring).
"""
from .generated import chain, deformation, dynamics, kinematics
from .parameters import PARAMETER_NAMES

for _mod in (chain, deformation, dynamics, kinematics):
    if tuple(_mod.PARAMETERS) != PARAMETER_NAMES:
        raise ImportError(f"{_mod.__name__} was emitted for another parameter order; run make generate")

inverse_kinematics = kinematics.inverse_kinematics
jacobian = kinematics.jacobian
generalized_forces = dynamics.generalized_forces
mass_matrix = dynamics.mass_matrix
bias_forces = dynamics.bias_forces
gravity_forces = dynamics.gravity_forces
deformation_kernel = deformation.deformation
full_chain = chain.full_chain
deformation_chain = chain.deformation_chain

__all__ = ["inverse_kinematics", "jacobian", "generalized_forces", "mass_matrix", "bias_forces",
           "gravity_forces", "deformation_kernel", "full_chain", "deformation_chain"]
