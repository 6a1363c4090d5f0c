"""The model: symbols, the staged derivation by the paper's sections, and its assembly.

- :mod:`derive.model.symbols`      parameter, pose and rate symbols, with their fixed orders
- :mod:`derive.model.planar`       planar cross product and the rotation by +90 degrees
- :mod:`derive.model.geometry`     position analysis, Eqs. 1-8
- :mod:`derive.model.kinematics`   velocities, Jacobian, link Jacobians, accelerations, Eqs. 9-31
- :mod:`derive.model.dynamics`     inertial wrenches and the virtual-work equation, Eqs. 32-43
- :mod:`derive.model.distribution` minimum-norm force distribution over the active actuators
- :mod:`derive.model.deformation`  strut and joint deformation, Eqs. 44-49
- :mod:`derive.model.stiffness`    the position-controlled stiffness model (Cartesian compliance)
- :mod:`derive.model.elements`     the stiffness model's elements of any machine of the family
- :mod:`derive.model.vibration`    the consistent mass of the elastic model of the family
- :mod:`derive.model.layout`       where the struts are attached: the paper's machine, the family
- :mod:`derive.model.design`       payload sensitivities d tau / d Fx, d d_alpha / d Fx
- :mod:`derive.model.forward`      forward dynamics: pddot from the actuator forces (Eq. 43 solved)
- :mod:`derive.model.assemble`     the stages assembled into one program (and the full chain)
"""

from . import elements, vibration
from .assemble import build, build_chain, build_design, build_stiffness

__all__ = ["build", "build_chain", "build_design", "build_stiffness", "elements", "vibration"]
