"""The compiled kernels of ``generated/`` (installed as ``pkmflex.generated``).

This module only imports them and checks that their parameter order is the one of
:class:`pkmflex.Parameters`; the kernels take structure-of-arrays batches, ``(3, N)`` in and
``(k, N)`` out (see each kernel's docstring).
"""
from .generated import chain, deformation, dynamics, kinematics, redundancy
from .parameters import PARAMETER_NAMES

_STALE = [m.__name__ for m in (chain, deformation, dynamics, kinematics, redundancy)
          if tuple(m.PARAMETERS) != PARAMETER_NAMES]


def require_current() -> None:
    """Refuse to run kernels emitted for another parameter order than :class:`Parameters`.

    Checked when a :class:`~pkmflex.Manipulator` is built rather than on import, so that
    ``import pkmflex`` (and the paper audit of ``make generate``) works while ``generated/`` is
    being brought up to date.
    """
    if _STALE:
        raise RuntimeError(f"{', '.join(_STALE)} emitted for another parameter order than "
                           "pkmflex.Parameters; run make generate")

inverse_kinematics = kinematics.inverse_kinematics
jacobian = kinematics.jacobian
generalized_forces = dynamics.generalized_forces
mass_matrix = dynamics.mass_matrix
bias_forces = dynamics.bias_forces
gravity_forces = dynamics.gravity_forces
deformation_kernel = deformation.deformation
full_chain = chain.full_chain
deformation_chain = chain.deformation_chain
redundancy_chain = redundancy.redundancy_chain

__all__ = ["inverse_kinematics", "jacobian", "generalized_forces", "mass_matrix", "bias_forces",
           "gravity_forces", "deformation_kernel", "full_chain", "deformation_chain",
           "redundancy_chain"]
