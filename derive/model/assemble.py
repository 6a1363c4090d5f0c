"""The whole staged derivation assembled into one program, and the quantities it exposes."""

from functools import cache
from types import SimpleNamespace

from ..codegen.program import Program
from . import (
    deformation,
    design,
    distribution,
    dynamics,
    geometry,
    kinematics,
    redundancy,
    stiffness,
)
from .layout import PAPER
from .symbols import ACCEL, POSE, RATE, WRENCH


def _stages(layout, with_tau=False):
    """Eqs. 1-43 for the struts of ``layout``: positions, rates, Jacobian, accelerations and the
    generalized force (the actuator forces an input when ``with_tau``)."""
    tau = layout.tau if with_tau else ()
    inputs = POSE + RATE + ACCEL + WRENCH + tau + layout.active
    prog = Program(inputs=inputs, parameters=layout.parameters)
    prog.rates.update(dict(zip(POSE, RATE)))
    m = SimpleNamespace(prog=prog, layout=layout)
    m.pos = geometry.position_analysis(prog, layout)
    m.vel = kinematics.velocity_analysis(prog, m.pos)
    m.J = kinematics.jacobian(prog, m.vel)
    m.acc = kinematics.acceleration_analysis(prog, m.pos, m.vel)
    m.Q, m.bodies, m.HG = dynamics.generalized_force(prog, m.pos, m.vel, m.acc)
    return m


@cache
def build(layout=PAPER):
    """The model with the actuator forces tau1..tau(n+2) as inputs of the deformation
    (Eqs. 1-49).

    Returns a namespace with the program ``prog`` and the symbols of every stage.
    """
    m = _stages(layout, with_tau=True)
    m.deform = deformation.deformation(m.prog, m.pos, m.vel, m.acc, m.J, layout.tau)
    return m


def _chain(layout):
    m = _stages(layout)
    Qe = [m.Q[k] - WRENCH[k] for k in range(3)]
    m.tau, m.cond = distribution.minimum_norm_forces(m.prog, m.J, Qe, layout)
    m.deform = deformation.deformation(m.prog, m.pos, m.vel, m.acc, m.J, m.tau)
    return m


@cache
def build_chain(layout=PAPER):
    """The full chain: the model plus the minimum-norm distribution feeding the deformation.

    A separate program because here the actuator forces are computed, not given.
    """
    return _chain(layout)


@cache
def build_design(layout=PAPER):
    """The full chain with the payload sensitivities d tau / d Fx and d d_alpha / d Fx
    (:mod:`derive.model.design`), for the workspace maps and the design sweeps."""
    m = _chain(layout)
    m.tau_fx, m.d_alpha_fx = design.payload_sensitivity(m.prog, m.tau, m.deform["d_alpha"], layout)
    return m


@cache
def build_stiffness():
    """The stiffness model (MODEL.md, "Stiffness") beside the paper's deformation.

    One program: the stages, the minimum-norm distribution and Eqs. 44-49 (for Eq. 49 weighted
    by the strut chain stiffnesses), and the Cartesian compliance, the deflection under
    ``Q_ext - Q`` and the element forces of the stiffness model.
    """
    m = _stages(PAPER)
    Qe = [m.Q[k] - WRENCH[k] for k in range(3)]
    m.tau, m.cond = distribution.minimum_norm_forces(m.prog, m.J, Qe)
    m.deform = deformation.deformation(m.prog, m.pos, m.vel, m.acc, m.J, m.tau)
    m.stiff = stiffness.stiffness_model(m.prog, m.pos, m.J, [-e for e in Qe], m.deform)
    return m


@cache
def build_redundancy(layout=PAPER):
    """The full chain plus what every other balancing force distribution needs.

    The minimum-norm forces and their deformation as in :func:`build_chain`, the projector
    onto the null space of J_a^T, and the coefficients of d_alpha = a0 + b . tau
    (:mod:`derive.model.redundancy`).
    """
    m = _chain(layout)
    m.P = redundancy.null_space_projector(m.prog, m.J, layout)
    m.a0, m.b = redundancy.deformation_affine_in_tau(m.prog, m.deform, m.tau, layout)
    return m


@cache
def build_family_chain(layout):
    """For a machine of the family (``layout.generic``): :func:`build_chain`,
    :func:`build_design` and :func:`build_redundancy` in one program, derived once (their
    definitions have distinct names, and each kernel takes only those its outputs need)."""
    m = _chain(layout)
    m.tau_fx, m.d_alpha_fx = design.payload_sensitivity(m.prog, m.tau, m.deform["d_alpha"], layout)
    m.P = redundancy.null_space_projector(m.prog, m.J, layout)
    m.a0, m.b = redundancy.deformation_affine_in_tau(m.prog, m.deform, m.tau, layout)
    return m
