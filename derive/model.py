"""The whole staged derivation assembled into one program, and the quantities it exposes."""
from functools import lru_cache
from types import SimpleNamespace

import sympy as sp

from . import deformation, distribution, dynamics, geometry, kinematics
from .program import Program
from .symbols import ACCEL, ACTIVE, POSE, RATE, TAU, WRENCH


@lru_cache(maxsize=None)
def build():
    """Return a namespace with the program ``prog`` and the symbols of every stage."""
    prog = Program(inputs=POSE + RATE + ACCEL + WRENCH + TAU + ACTIVE)
    prog.rates.update(dict(zip(POSE, RATE)))
    m = SimpleNamespace(prog=prog)
    m.pos = geometry.position_analysis(prog)
    m.vel = kinematics.velocity_analysis(prog, m.pos)
    m.J = kinematics.jacobian(prog, m.vel)
    m.acc = kinematics.acceleration_analysis(prog, m.pos, m.vel)
    m.Q, m.bodies, m.HG = dynamics.generalized_force(prog, m.pos, m.vel, m.acc)
    m.deform = deformation.deformation(prog, m.pos, m.vel, m.acc, m.J)
    return m


@lru_cache(maxsize=None)
def build_chain():
    """The full chain: the model plus the minimum-norm distribution feeding the deformation.

    A separate program because here tau1..tau5 are computed, not given.
    """
    prog = Program(inputs=POSE + RATE + ACCEL + WRENCH + ACTIVE)
    prog.rates.update(dict(zip(POSE, RATE)))
    m = SimpleNamespace(prog=prog)
    m.pos = geometry.position_analysis(prog)
    m.vel = kinematics.velocity_analysis(prog, m.pos)
    m.J = kinematics.jacobian(prog, m.vel)
    m.acc = kinematics.acceleration_analysis(prog, m.pos, m.vel)
    m.Q, m.bodies, m.HG = dynamics.generalized_force(prog, m.pos, m.vel, m.acc)
    Qe = [m.Q[k] - WRENCH[k] for k in range(3)]
    m.tau, m.cond = distribution.minimum_norm_forces(prog, m.J, Qe)
    m.deform = deformation.deformation(prog, m.pos, m.vel, m.acc, m.J)
    return m
