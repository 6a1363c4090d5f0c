"""The table of quantities: what each :class:`~pkmflex.Manipulator` method computes.

One row per public method: the kernel of :mod:`pkmflex.kernels` that computes it, the named
inputs after the pose, the arrays the kernel writes (rows per sample and the shape each sample
takes in the result), which checks apply beyond the pose checks every method runs, and how the
result is assembled. :mod:`pkmflex.batches` runs any row over a batch; adding a quantity is one
kernel plus one row here (and a one-line method).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from . import distributions
from .results import Deformation, InverseKinematics


@dataclass(frozen=True)
class Output:
    """An array a kernel writes: ``rows`` per sample, ``shape`` per sample in the result."""

    name: str
    rows: int
    shape: tuple


@dataclass(frozen=True)
class Quantity:
    """How one public method maps onto its kernel.

    Attributes
    ----------
    kernel : str or callable
        Name of the kernel in :mod:`pkmflex.kernels` (or a function with its signature); it is
        called as ``kernel(p, *inputs, theta, [w], *constants, *outputs)`` on ``(3, n)``
        chunks.
    inputs : tuple of str
        Batched inputs after ``p``, each ``(3,)`` or ``(N, 3)``: ``"pdot"``, ``"pddot"``,
        ``"f_ext"`` (``f_ext`` may be omitted: no external wrench).
    outputs : tuple of Output
        The arrays the kernel writes, in its argument order.
    what : str
        The quantity's name in error messages.
    uses_active : bool
        The kernel takes the activity weights ``w`` (5,) after ``theta``.
    constants : tuple of str
        Per-call vectors passed after ``w`` (given by the method, not batched).
    singular : None, "cond" or "jacobian"
        Refuse poses with ``cond2(J_a) > cond_max``: from the kernel's ``cond`` output
        (``condF(J_a^T J_a)``), or from its ``J`` output; None where ``J_a`` is not inverted.
    result : callable or None
        ``result(arrays) -> value`` from ``{output name: (N, *shape) array}``; None returns the
        single output (or the first, if there are more).
    feasibility : str or None
        Name of an output holding, per sample, the least ratio ``max_j |tau_j| / tau_max_j``
        any balancing force reaches; above 1 the sample is ``"infeasible"``.
    """

    kernel: str
    inputs: tuple
    outputs: tuple
    what: str
    uses_active: bool = False
    constants: tuple = ()
    singular: str | None = None
    result: Callable | None = None
    feasibility: str | None = None


def _inverse_kinematics(o):
    with np.errstate(invalid="ignore"):
        beta = np.arctan2(o["beta_sc"][..., 0::2], o["beta_sc"][..., 1::2])
        phi = np.arctan2(o["phi_sc"][..., 0::2], o["phi_sc"][..., 1::2])
    return InverseKinematics(o["q"], beta, phi)


def _tau(o):
    o["tau"] += 0.0  # an inactive actuator's -0.0 reads 0.0
    return o["tau"]


def _deformation(o):
    return Deformation(o["d_alpha"], o["u"], o["u_joint"], o["U"], _tau(o))


_V3 = (3,)
IK_OUTPUTS = (Output("q", 5, (5,)), Output("beta_sc", 4, (4,)), Output("phi_sc", 6, (6,)))
CHAIN_TAIL = (Output("d_alpha", 1, ()), Output("cond", 1, ()))

QUANTITIES = {
    "inverse_kinematics": Quantity(
        "inverse_kinematics", (), IK_OUTPUTS, "q", result=_inverse_kinematics
    ),
    "jacobian": Quantity("jacobian", (), (Output("J", 15, (5, 3)),), "J"),
    "check_poses": Quantity("jacobian", (), (Output("J", 15, (5, 3)),), "J", singular="jacobian"),
    "generalized_forces": Quantity(
        "generalized_forces", ("pdot", "pddot"), (Output("Q", 3, _V3),), "Q"
    ),
    "mass_matrix": Quantity("mass_matrix", (), (Output("M", 9, (3, 3)),), "M"),
    "bias_forces": Quantity("bias_forces", ("pdot",), (Output("C", 3, _V3),), "C"),
    "gravity_forces": Quantity("gravity_forces", (), (Output("G", 3, _V3),), "G"),
    "actuator_forces": Quantity(
        "full_chain",
        ("pdot", "pddot", "f_ext"),
        (Output("tau", 5, (5,)),) + CHAIN_TAIL,
        "tau",
        uses_active=True,
        singular="cond",
        result=_tau,
    ),
    "deformation": Quantity(
        "deformation_chain",
        ("pdot", "pddot", "f_ext"),
        (
            Output("tau", 5, (5,)),
            Output("u", 3, _V3),
            Output("u_joint", 3, _V3),
            Output("U", 3, _V3),
        )
        + CHAIN_TAIL,
        "deformation",
        uses_active=True,
        singular="cond",
        result=_deformation,
    ),
}


def _raw(o):
    return o


#: Outputs of the redundancy kernel: the minimum-norm forces, the projector onto null(J_a^T),
#: d_alpha = a0 + b . tau and the condition number (for :func:`distributions.payload`).
REDUNDANCY_OUTPUTS = (Output("tau", 5, (5,)), Output("P", 15, (15,)), Output("a0", 1, ()),
                      Output("b", 3, _V3), Output("cond", 1, ()))
QUANTITIES["redundancy"] = Quantity(
    "redundancy_chain", ("pdot", "pddot", "f_ext"), REDUNDANCY_OUTPUTS, "tau",
    uses_active=True, singular="cond", result=_raw,
)

# actuator_forces and deformation under the other force distributions (distributions.row)
_RATIO = Output("s", 1, ())
_DIST_CONSTANTS = ("tau_max", "weights", "strategy")
for _name in distributions.STRATEGIES[1:]:
    _feasible = "s" if _name in distributions.CONSTRAINED else None
    QUANTITIES[f"actuator_forces:{_name}"] = Quantity(
        distributions.forces_chain, ("pdot", "pddot", "f_ext"),
        (Output("tau", 5, (5,)),) + CHAIN_TAIL + (_RATIO,), "tau", uses_active=True,
        constants=_DIST_CONSTANTS, singular="cond", result=_tau, feasibility=_feasible,
    )
    QUANTITIES[f"deformation:{_name}"] = Quantity(
        distributions.deformation_chain, ("pdot", "pddot", "f_ext"),
        (Output("tau", 5, (5,)), Output("u", 3, _V3), Output("u_joint", 3, _V3),
         Output("U", 3, _V3)) + CHAIN_TAIL + (_RATIO,),
        "deformation", uses_active=True, constants=_DIST_CONSTANTS, singular="cond",
        result=_deformation, feasibility=_feasible,
    )
