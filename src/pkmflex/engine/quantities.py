"""The table of quantities: what each :class:`~pkmflex.Manipulator` method computes.

One row per public method: the kernel of :mod:`pkmflex.engine.kernels` that computes it, the named
inputs after the pose, the arrays the kernel writes (rows per sample and the shape each sample
takes in the result), which checks apply beyond the pose checks every method runs, and how the
result is assembled. :mod:`pkmflex.engine.batches` runs any row over a batch; adding a quantity is
one kernel plus one row here (and a one-line method).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace

import numpy as np

from ..model import machine
from ..model.results import Deflection, Deformation, InverseKinematics
from . import validity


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
        Name of the kernel in :mod:`pkmflex.engine.kernels` (or a function with its signature); it
        is called as ``kernel(p, *inputs, theta, [w], *constants, *outputs)`` on ``(3, n)``
        chunks (on record views of ``(n, 3)`` rows with ``rows``).
    inputs : tuple of str
        Batched inputs after ``p``, each ``(3,)`` or ``(N, 3)``: ``"pdot"``, ``"pddot"``,
        ``"f_ext"`` (``f_ext`` may be omitted: no external wrench).
    outputs : tuple of Output
        The arrays the kernel writes, in its argument order.
    what : str
        The quantity's name in error messages.
    uses_active : bool
        The kernel takes the activity weights ``w`` (n_joints,) after ``theta``.
    constants : tuple of str
        Per-call vectors passed after ``w`` (given by the method, not batched).
    singular : None, "cond", "jacobian" or "mass"
        Refuse poses with ``cond2(J_a) > cond_max``: from the kernel's ``cond`` output
        (``condF(J_a^T J_a)``), or from its ``J`` output; None where ``J_a`` is not inverted.
        ``"mass"``: refuse ``condF(M) > cond_max`` from the kernel's ``cond_M`` output, where
        the mass matrix is inverted.
    validate : callable or None
        ``validate(robot, inputs)`` with ``{name: (1 or N, width) array}``, run once on the
        whole batch before any chunk; raises ``ValueError`` on a bad argument.
    result : callable or None
        ``result(arrays) -> value`` from ``{output name: (N, *shape) array}``; None returns the
        single output (or the first, if there are more).
    checks : bool
        The kernel's last output ``checks`` (7 rows: q1, q2, l1, l2, l3, cos(beta_1),
        cos(beta_2)) is what the pose checks need, so no inverse kinematics runs before it.
    rows : bool
        The kernel reads and writes the users' rows, ``(n, k)`` arrays viewed as records
        (:func:`pkmflex.engine.layout.records`), instead of ``(3, n)`` / ``(k, n)`` columns, so its
        outputs are written straight into the result, with no copy; it also takes the limits
        of the pose checks after the constants and writes every sample's reason code of the
        pose checks (and of a non-finite input) into an int8 array after its outputs.
    keep : tuple of str or None
        The outputs the result is built from (kept for the whole batch); the others live only
        as long as their chunk. None keeps every output.
    optional : tuple of str
        Batched inputs that may be omitted (None): they are zero.
    free : bool
        Report a singular ``J_a`` as ``"free direction"`` (the stiffness model: the platform is
        not held in every direction) instead of ``"singular"``.
    check : callable or None
        ``check(robot, arrays)`` on the whole batch's kept outputs before the result is
        built, e.g. a warning where a model leaves its validity; None for no check.
    flags_check : bool
        The row kernel flags every sample ``check`` would find (its code
        :data:`pkmflex.engine.poses.TO_CONFIRM`), so ``check`` runs only on a batch where a
        sample was flagged.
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
    keep: tuple | None = None
    checks: bool = False
    rows: bool = False
    optional: tuple = ("f_ext",)
    free: bool = False
    validate: Callable | None = None
    check: Callable | None = None
    flags_check: bool = False
    feasibility: str | None = None


#: Samples of a batched input that are not 3-vectors (the actuator forces, joint order).
INPUT_WIDTH = {"tau": machine.width("tau")}


def kernel_outputs(kernel: str, *names: str, desc=machine.PAPER) -> tuple:
    """The float64 :class:`Output` s of ``kernel`` in its argument order, from the machine
    description ``desc`` (only ``names``, in that order, if given)."""
    outs = {
        n: Output(n, rows, tuple(shape))
        for n, rows, shape, _ in desc.KERNELS[kernel]["outputs"]
        if n not in desc.INT8_OUTPUTS
    }
    return tuple(outs[n] for n in names) if names else tuple(outs.values())


def _no_inactive_force(robot, inputs):
    """Refuse a nonzero force for an inactive actuator (it is passive or absent)."""
    tau = inputs["tau"]
    inactive = robot.active == 0.0
    bad = ((tau[:, inactive] != 0.0) & np.isfinite(tau[:, inactive])).any(axis=1)
    if bad.any():
        i = int(np.argmax(bad))
        names = [j for j, a in zip(robot.joints, robot.active) if a == 0.0]
        k = int(np.argmax(tau[i, inactive] != 0.0))
        raise ValueError(
            f"tau gives {tau[i, inactive][k]:.6g} N to the inactive actuator "
            f"{names[k]} at sample {i}; an inactive actuator carries no force "
            f"(active: {', '.join(robot.actuators)})"
        )


def _inverse_kinematics(o):
    with np.errstate(invalid="ignore"):
        beta = np.arctan2(o["beta_sc"][..., 0::2], o["beta_sc"][..., 1::2])
        phi = np.arctan2(o["phi_sc"][..., 0::2], o["phi_sc"][..., 1::2])
    return InverseKinematics(o["q"], beta, phi)


def tau_result(o):
    return o["tau"]


def deformation_result(o):
    return Deformation(o["d_alpha"], o["u"], o["u_joint"], o["U"], o["tau"])


def _deflection(o):
    return Deflection(o["dp"], tau_result(o), o["link_force"], o["slider_deviation"])


def _design(o):
    tau_result(o)
    return o


def warn_small_deformation(robot, o):
    # warn_outside -> here -> batches.evaluate -> Manipulator.deformation -> the caller
    validity.warn_outside(
        robot.params,
        o["d_alpha"],
        o["u"],
        o["u_joint"],
        stacklevel=5,
        struts=robot.description.STRUTS,
    )


IK_OUTPUTS = kernel_outputs("inverse_kinematics")
CHAIN_TAIL = kernel_outputs("full_chain", "d_alpha", "cond")
#: The joint coordinates and the cosines of the link angles, what the pose checks read.
CHECKS = kernel_outputs("weighted_chain", "checks")
#: The minimum-norm forces and the deformation of Eqs. 44-49 at them.
DEFORMATION_OUTPUTS = kernel_outputs("deformation_chain", "tau", "u", "u_joint", "U")

QUANTITIES = {
    "inverse_kinematics": Quantity(
        "inverse_kinematics", (), IK_OUTPUTS, "q", result=_inverse_kinematics
    ),
    "jacobian": Quantity("jacobian", (), kernel_outputs("jacobian"), "J"),
    "check_poses": Quantity(
        "jacobian", (), kernel_outputs("jacobian"), "J", singular="jacobian", keep=()
    ),
    "generalized_forces": Quantity(
        "generalized_forces_checked",
        ("pdot", "pddot"),
        kernel_outputs("generalized_forces_checked"),
        "Q",
        keep=("Q",),
        rows=True,
    ),
    "mass_matrix": Quantity("mass_matrix", (), kernel_outputs("mass_matrix"), "M"),
    "bias_forces": Quantity("bias_forces", ("pdot",), kernel_outputs("bias_forces"), "C"),
    "gravity_forces": Quantity("gravity_forces", (), kernel_outputs("gravity_forces"), "G"),
    "actuator_forces": Quantity(
        "full_chain_checked",
        ("pdot", "pddot", "f_ext"),
        kernel_outputs("full_chain_checked"),
        "tau",
        uses_active=True,
        singular="cond",
        result=tau_result,
        keep=("tau",),
        rows=True,
    ),
    "forward_dynamics": Quantity(
        "forward_dynamics",
        ("pdot", "tau", "f_ext"),
        kernel_outputs("forward_dynamics"),
        "pddot",
        uses_active=True,
        singular="mass",
        validate=_no_inactive_force,
        keep=("pdd",),
    ),
    "deformation": Quantity(
        "deformation_chain_checked",
        ("pdot", "pddot", "f_ext"),
        DEFORMATION_OUTPUTS + CHAIN_TAIL,
        "deformation",
        uses_active=True,
        singular="cond",
        result=deformation_result,
        keep=("tau", "u", "u_joint", "U", "d_alpha"),
        rows=True,
        check=warn_small_deformation,
        flags_check=True,
    ),
    # the stiffness model (MODEL.md, "Stiffness"; pkmflex.stiffness)
    "compliance": Quantity(
        "compliance",
        (),
        kernel_outputs("compliance"),
        "compliance",
        uses_active=True,
        singular="cond",
        free=True,
    ),
    "stiffness": Quantity(
        "stiffness_matrix",
        (),
        kernel_outputs("stiffness_matrix"),
        "stiffness",
        uses_active=True,
    ),
    "deflection": Quantity(
        "deflection",
        ("pdot", "pddot", "f_ext"),
        kernel_outputs("deflection"),
        "deflection",
        uses_active=True,
        singular="cond",
        result=_deflection,
        optional=("pdot", "pddot", "f_ext"),
        free=True,
    ),
    "weighted_deformation": Quantity(
        "weighted_deformation_chain",
        ("pdot", "pddot", "f_ext"),
        DEFORMATION_OUTPUTS + CHAIN_TAIL,
        "deformation",
        uses_active=True,
        singular="cond",
        result=deformation_result,
        keep=("tau", "u", "u_joint", "U", "d_alpha"),
        check=warn_small_deformation,
    ),
    # the workspace maps and the design sweeps' exact path (pkmflex.workspace, pkmflex.metrics)
    "design": Quantity(
        "design_chain",
        ("pdot", "pddot", "f_ext"),
        kernel_outputs("design_chain"),
        "design quantities",
        uses_active=True,
        singular="cond",
        result=_design,
    ),
}

# the stiffness model's forces: the deflection kernel, only tau kept (pdot, pddot required)
QUANTITIES["stiffness_forces"] = replace(
    QUANTITIES["deflection"], what="tau", result=tau_result, keep=("tau",), optional=("f_ext",)
)


def _raw(o):
    return o


#: Outputs of the redundancy kernel: the minimum-norm forces, the projector onto null(J_a^T),
#: d_alpha = a0 + b . tau and the condition number (for
#: :func:`pkmflex.forces.payload.distributed_payload`).
REDUNDANCY_OUTPUTS = kernel_outputs("redundancy_chain")
QUANTITIES["redundancy"] = Quantity(
    "redundancy_chain",
    ("pdot", "pddot", "f_ext"),
    REDUNDANCY_OUTPUTS,
    "tau",
    uses_active=True,
    singular="cond",
    result=_raw,
)


def family_table(desc) -> dict:
    """The table of quantities of a machine of the family (``desc``: its description): the
    rows of :data:`QUANTITIES` its kernels provide, on the column kernels (the family has no
    row twins) and without the stiffness model (derived for the paper's machine only)."""

    def outs(kernel, *names):
        return kernel_outputs(kernel, *names, desc=desc)

    chain_tail = outs("full_chain", "d_alpha", "cond")
    keep = ("tau", "u", "u_joint", "U", "d_alpha")
    table = {
        name: QUANTITIES[name]
        for name in ("inverse_kinematics", "jacobian", "check_poses")
        + ("mass_matrix", "bias_forces", "gravity_forces", "forward_dynamics", "design")
    }
    table = {
        name: replace(q, outputs=outs(q.kernel, *(o.name for o in q.outputs)))
        for name, q in table.items()
    }
    table["generalized_forces"] = Quantity(
        "generalized_forces", ("pdot", "pddot"), outs("generalized_forces"), "Q"
    )
    table["actuator_forces"] = Quantity(
        "full_chain",
        ("pdot", "pddot", "f_ext"),
        outs("full_chain"),
        "tau",
        uses_active=True,
        singular="cond",
        result=tau_result,
        keep=("tau",),
    )
    table["deformation"] = Quantity(
        "deformation_chain",
        ("pdot", "pddot", "f_ext"),
        outs("deformation_chain", "tau", "u", "u_joint", "U") + chain_tail,
        "deformation",
        uses_active=True,
        singular="cond",
        result=deformation_result,
        keep=keep,
        check=warn_small_deformation,
    )
    table["redundancy"] = replace(QUANTITIES["redundancy"], outputs=outs("redundancy_chain"))
    return table
