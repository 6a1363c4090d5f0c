"""Hypothesis strategies that draw parameter sets as well as states.

:func:`parameter_sets` draws every field of :class:`pkmflex.Parameters` independently (so left
differs from right and every strut from every other, unless ``symmetric``), physically
consistent: every rotational inertia about its pivot is ``m r^2 (1 + e)`` with ``e > 0``, above
the parallel-axis bound, and the geometry keeps the default box of
:func:`pkmflex.random_states` largely inside the reachable workspace (links of 1.0-1.35 m,
columns 0.9-1.25 m apart), so :func:`states` draws valid states for any drawn machine.
``g``, ``E0``, ``SA`` and ``k`` vary too.
"""

import numpy as np
from hypothesis import strategies as st

import pkmflex as pf

TABLE_1 = pf.Parameters.paper()


def _real(lo, hi):
    return st.floats(lo, hi, allow_nan=False, allow_infinity=False)


@st.composite
def parameter_sets(draw, symmetric=False):
    """A physically consistent :class:`pkmflex.Parameters`; ``symmetric``: mirror-symmetric
    about X = 0 (link, slider and strut 2 equal to link, slider and strut 1)."""
    v = {}
    v["l0"], v["h"] = draw(_real(0.18, 0.32)), draw(_real(0.18, 0.32))
    v["H"] = draw(_real(2.7, 3.3))
    v["d"] = draw(_real(0.9, 1.25))
    for i in (1, 2):
        v[f"L{i}"] = draw(_real(1.0, 1.35))
        v[f"m1{i}"] = TABLE_1.m11 * draw(_real(0.8, 1.25))
        v[f"m2{i}"] = TABLE_1.m21 * draw(_real(0.8, 1.25))
    for i in (1, 2, 3):
        v[f"l{i}1"], v[f"l{i}2"] = draw(_real(0.8, 1.9)), draw(_real(0.4, 0.7))
        v[f"m3{i}"] = TABLE_1.m31 * draw(_real(0.8, 1.25))
        v[f"m4{i}"] = TABLE_1.m41 * draw(_real(0.8, 1.25))
    v["mN"] = TABLE_1.mN * draw(_real(0.8, 1.25))
    if symmetric:
        for a, b in (
            ("L2", "L1"),
            ("m12", "m11"),
            ("m22", "m21"),
            ("l21", "l11"),
            ("l22", "l12"),
            ("m32", "m31"),
            ("m42", "m41"),
        ):
            v[a] = v[b]

    def above_bound(m, r):  # about the pivot: the bound m r^2 and a central part
        return v[m] * v[r] ** 2 / 4 * (1.0 + draw(_real(0.02, 1.0)))

    for i in (1, 2):
        v[f"I2{i}"] = above_bound(f"m2{i}", f"L{i}")
    for i in (1, 2, 3):
        v[f"I3{i}"] = above_bound(f"m3{i}", f"l{i}1")
        v[f"I4{i}"] = above_bound(f"m4{i}", f"l{i}2")
    v["IN"] = above_bound("mN", "l0")
    if symmetric:
        v["I22"], v["I32"], v["I42"] = v["I21"], v["I31"], v["I41"]
    v["E0"] = draw(_real(1.8e11, 2.2e11))
    v["SA"] = draw(_real(1.2e-3, 1.8e-3))
    v["k"] = 10.0 ** draw(_real(6.5, 8.5))
    v["g"] = draw(_real(9.78, 9.83))
    return pf.Parameters(**v)


#: The machines the properties are checked on: the paper's three and two other valid ones.
ACTUATOR_SETS = tuple(pf.PAPER_CASES.values()) + (("q1", "l1", "l2", "l3"), ("q2", "l1", "l3"))
actuator_sets = st.sampled_from(ACTUATOR_SETS)
seeds = st.integers(0, 2**32 - 1)


def states(robot, seed, n=1):
    """``n`` random states valid for ``robot`` (:func:`pkmflex.random_states`), rates and
    accelerations at their default scales."""
    return pf.random_states(n, seed=seed, robot=robot)


def usable(robot, p, cond_max=1e4):
    """True when pose(s) ``p`` keep the active Jacobian well conditioned (cond < cond_max)."""
    Ja = robot.jacobian(p)[..., robot.active > 0, :]
    return bool(np.all(np.linalg.cond(Ja) < cond_max))
