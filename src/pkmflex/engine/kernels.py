"""The compiled kernels of ``generated/`` (installed as ``pkmflex.generated``).

This module only imports them and checks that their parameter order is the one of
:class:`pkmflex.Parameters`; the kernels take structure-of-arrays batches, ``(3, N)`` in and
``(k, N)`` out (see each kernel's docstring).
"""

from ..generated import (
    chain,
    deformation,
    design,
    distribution,
    dynamics,
    forward,
    kinematics,
    redundancy,
    stiffness,
)
from ..model.parameters import PARAMETER_NAMES

_STALE = [
    m.__name__
    for m in (
        chain,
        deformation,
        dynamics,
        kinematics,
        stiffness,
        design,
        forward,
        redundancy,
        distribution,
    )
    if tuple(m.PARAMETERS) != PARAMETER_NAMES
]


def require_current() -> None:
    """Refuse to run kernels emitted for another parameter order than :class:`Parameters`.

    Checked when a :class:`~pkmflex.Manipulator` is built rather than on import, so that
    ``import pkmflex`` (and the paper audit of ``make generate``) works while ``generated/`` is
    being brought up to date.
    """
    if _STALE:
        raise RuntimeError(
            f"{', '.join(_STALE)} emitted for another parameter order than "
            "pkmflex.Parameters; run make generate"
        )


inverse_kinematics = kinematics.inverse_kinematics
jacobian = kinematics.jacobian
generalized_forces = dynamics.generalized_forces
generalized_forces_checked = dynamics.generalized_forces_checked
mass_matrix = dynamics.mass_matrix
bias_forces = dynamics.bias_forces
gravity_forces = dynamics.gravity_forces
deformation_kernel = deformation.deformation
full_chain = chain.full_chain
deformation_chain = chain.deformation_chain
full_chain_checked = chain.full_chain_checked
deformation_chain_checked = chain.deformation_chain_checked

__all__ = [
    "inverse_kinematics",
    "jacobian",
    "generalized_forces",
    "mass_matrix",
    "bias_forces",
    "gravity_forces",
    "deformation_kernel",
    "full_chain",
    "deformation_chain",
    "generalized_forces_checked",
    "full_chain_checked",
    "deformation_chain_checked",
]
compliance = stiffness.compliance
stiffness_matrix = stiffness.stiffness_matrix
deflection = stiffness.deflection
weighted_deformation_chain = stiffness.weighted_deformation_chain

__all__ += ["compliance", "stiffness_matrix", "deflection", "weighted_deformation_chain"]
design_chain = design.design_chain

__all__ += ["design_chain"]
forward_dynamics = forward.forward_dynamics

__all__ += ["forward_dynamics"]
redundancy_chain = redundancy.redundancy_chain

__all__ += ["redundancy_chain"]

# The force distributions in one pass (five active actuators), keyed by lpsolve's strategy code;
# compiled with the per-sample programs (pkmflex.compilecache.SOLVERS), not with the kernels
# above: their limits and weights are (5,) vectors.
ONE_PASS_DISTRIBUTIONS = {
    distribution.WEIGHTED: distribution.weighted_chain,
    distribution.MIN_DEFORMATION: distribution.min_deformation_chain,
    distribution.MIN_MAX_FORCE: distribution.min_max_force_chain,
}
