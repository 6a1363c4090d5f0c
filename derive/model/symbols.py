"""Symbols of the model, in the fixed orders every emitted kernel uses.

The order of :data:`PARAMETER_NAMES` is the order of the parameter vector ``theta`` passed to
every kernel; it follows Table 1 of the paper, then the joint stiffness ``k``, gravity ``g``
(MODEL.md) and the stiffnesses of the slider drives and of the links, ``k_slider`` and ``k_link``
(``inf`` where rigid; MODEL.md, "Stiffness").
"""

import sympy as sp

#: Parameter vector order (Table 1, then k, g, k_slider and k_link). SI units.
PARAMETER_NAMES = (
    "l0",
    "L1",
    "L2",
    "h",
    "H",
    "d",
    "l11",
    "l21",
    "l31",
    "l12",
    "l22",
    "l32",
    "I21",
    "I22",
    "I31",
    "I32",
    "I33",
    "I41",
    "I42",
    "I43",
    "IN",
    "m11",
    "m12",
    "m21",
    "m22",
    "m31",
    "m32",
    "m33",
    "m41",
    "m42",
    "m43",
    "mN",
    "E0",
    "SA",
    "k",
    "g",
    "k_slider",
    "k_link",
)

PARAMETERS = tuple(sp.Symbol(n, positive=True) for n in PARAMETER_NAMES)
P = dict(zip(PARAMETER_NAMES, PARAMETERS))

#: Platform pose, rates and accelerations: p = (x, y, alpha).
x, y, alpha = sp.symbols("x y alpha", real=True)
xd, yd, alphad = sp.symbols("xd yd alphad", real=True)
xdd, ydd, alphadd = sp.symbols("xdd ydd alphadd", real=True)
POSE = (x, y, alpha)
RATE = (xd, yd, alphad)
ACCEL = (xdd, ydd, alphadd)

#: External wrench on the platform at A (Eq. 50): (Fx, Fy, Mz).
Fx, Fy, Mz = sp.symbols("Fx Fy Mz", real=True)
WRENCH = (Fx, Fy, Mz)

#: Actuator forces in joint order (q1, q2, l1, l2, l3).
TAU = sp.symbols("tau1:6", real=True)

#: Activity weights of the five actuators (1 active, 0 inactive), joint order.
ACTIVE = sp.symbols("w1:6", nonnegative=True)

JOINT_NAMES = ("q1", "q2", "l1", "l2", "l3")


def column_x(i):
    """X position of column i (i = 1, 2): c1 = -d/2, c2 = +d/2 (MODEL.md)."""
    return -P["d"] / 2 if i == 1 else P["d"] / 2


GRAVITY = sp.Matrix([0, -P["g"]])  # g = [0, -g] (Eq. 32)
