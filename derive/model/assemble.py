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
from .symbols import ACCEL, ACTIVE, PARAMETERS, POSE, RATE, TAU, WRENCH


def _stages(inputs):
    """Eqs. 1-43: positions, rates, Jacobian, accelerations and the generalized force."""
    prog = Program(inputs=inputs, parameters=PARAMETERS)
    prog.rates.update(dict(zip(POSE, RATE)))
    m = SimpleNamespace(prog=prog)
    m.pos = geometry.position_analysis(prog)
    m.vel = kinematics.velocity_analysis(prog, m.pos)
    m.J = kinematics.jacobian(prog, m.vel)
    m.acc = kinematics.acceleration_analysis(prog, m.pos, m.vel)
    m.Q, m.bodies, m.HG = dynamics.generalized_force(prog, m.pos, m.vel, m.acc)
    return m


@cache
def build():
    """The model with the actuator forces tau1..tau5 as inputs of the deformation (Eqs. 1-49).

    Returns a namespace with the program ``prog`` and the symbols of every stage.
    """
    m = _stages(POSE + RATE + ACCEL + WRENCH + TAU + ACTIVE)
    m.deform = deformation.deformation(m.prog, m.pos, m.vel, m.acc, m.J, TAU)
    return m


def _chain():
    m = _stages(POSE + RATE + ACCEL + WRENCH + ACTIVE)
    Qe = [m.Q[k] - WRENCH[k] for k in range(3)]
    m.tau, m.cond = distribution.minimum_norm_forces(m.prog, m.J, Qe)
    m.deform = deformation.deformation(m.prog, m.pos, m.vel, m.acc, m.J, m.tau)
    return m


@cache
def build_chain():
    """The full chain: the model plus the minimum-norm distribution feeding the deformation.

    A separate program because here tau1..tau5 are computed, not given.
    """
    return _chain()


@cache
def build_design():
    """The full chain with the payload sensitivities d tau / d Fx and d d_alpha / d Fx
    (:mod:`derive.model.design`), for the workspace maps and the design sweeps."""
    m = _chain()
    m.tau_fx, m.d_alpha_fx = design.payload_sensitivity(m.prog, m.tau, m.deform["d_alpha"])
    return m


@cache
def build_stiffness():
    """The stiffness model (MODEL.md, "Stiffness") beside the paper's deformation.

    One program: the stages, the minimum-norm distribution and Eqs. 44-49 (for Eq. 49 weighted
    by the strut chain stiffnesses), and the Cartesian compliance, the deflection under
    ``Q_ext - Q`` and the element forces of the stiffness model.
    """
    m = _stages(POSE + RATE + ACCEL + WRENCH + ACTIVE)
    Qe = [m.Q[k] - WRENCH[k] for k in range(3)]
    m.tau, m.cond = distribution.minimum_norm_forces(m.prog, m.J, Qe)
    m.deform = deformation.deformation(m.prog, m.pos, m.vel, m.acc, m.J, m.tau)
    m.stiff = stiffness.stiffness_model(m.prog, m.pos, m.J, [-e for e in Qe], m.deform)
    return m


@cache
def build_redundancy():
    """The full chain plus what every other balancing force distribution needs.

    The minimum-norm forces and their deformation as in :func:`build_chain`, the projector
    onto the null space of J_a^T, and the coefficients of d_alpha = a0 + b . tau
    (:mod:`derive.model.redundancy`).
    """
    m = _chain()
    m.P = redundancy.null_space_projector(m.prog, m.J)
    m.a0, m.b = redundancy.deformation_affine_in_tau(m.prog, m.deform, m.tau)
    return m
