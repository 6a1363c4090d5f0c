"""Random valid states of a manipulator: the one definition every test, benchmark, notebook and
the paper audit draws from.

A state is a pose ``p = (x, y, alpha)`` with its rate ``pdot`` and acceleration ``pddot``.
Poses are drawn uniformly in a box, rates and accelerations from centred normal distributions;
with a robot, poses that fail any of its checks (:meth:`Manipulator.check_poses`: reach,
strut lengths, singularity, and the columns if that check is on) are drawn again, so every
returned state is valid for that robot.
"""

from __future__ import annotations

import numpy as np

import pkmflex_states as sampler
from pkmflex_states import ALPHA_RANGE, PDDOT_SCALE, PDOT_SCALE, X_RANGE, Y_RANGE

from ..engine import memory
from .manipulator import Manipulator


def random_states(
    n: int,
    seed=None,
    robot=None,
    *,
    x=X_RANGE,
    y=Y_RANGE,
    alpha=ALPHA_RANGE,
    pdot_scale: float = PDOT_SCALE,
    pddot_scale: float = PDDOT_SCALE,
    validate: bool = True,
):
    """Random states ``(p, pdot, pddot)``, each ``(n, 3)`` float64, valid for ``robot``.

    Parameters
    ----------
    n : int
        Number of states (>= 0).
    seed : int, numpy.random.Generator or None
        Seed or generator (``numpy.random.default_rng``); the same seed gives the same states.
    robot : Manipulator, optional
        The machine the poses must be valid for (default: the paper's case ``"two"``).
    x, y, alpha : (low, high)
        Box the poses are drawn from, uniformly (m, m, rad).
    pdot_scale, pddot_scale : float
        Standard deviations of the rates (m/s, rad/s) and accelerations (m/s^2, rad/s^2).
    validate : bool
        Redraw poses that fail ``robot.check_poses`` (default). ``False`` returns the draws as
        they are and needs no compiled kernel (the paper audit, at generation time).

    Returns
    -------
    p, pdot, pddot : (n, 3) ndarray

    Raises
    ------
    ValueError
        On a bad count, range or scale, or when fewer than 1 % of the box is valid for the robot
        (the box and the machine do not fit together).
    """
    n = sampler.count(n)
    memory.require(
        n, memory.STATE_BYTES, "random_states", advice="draw the states in pieces (a smaller n)"
    )
    box = (sampler.interval("x", x), sampler.interval("y", y), sampler.interval("alpha", alpha))
    s1 = sampler.scale("pdot_scale", pdot_scale)
    s2 = sampler.scale("pddot_scale", pddot_scale)
    rng = sampler.generator(seed)

    if not validate:
        p = sampler.draw_poses(rng, n, box)
    else:
        if robot is None:
            robot = Manipulator.paper_case("two")
        kept, count, tried = [], 0, 0
        while count < n:
            m = min(max(64, 2 * (n - count)), 1 << 18)  # bounded memory for large n
            cand = sampler.draw_poses(rng, m, box)
            tried += m
            ok = robot.check_poses(cand).valid
            kept.append(cand[ok])
            count += int(ok.sum())
            if tried >= 1000 and count < 0.01 * tried:
                raise ValueError(
                    f"fewer than 1 % of the poses in x = {box[0]}, y = {box[1]}, "
                    f"alpha = {box[2]} are valid for {robot!r}; choose a box inside its workspace"
                )
        p = np.concatenate(kept)[:n] if kept else np.empty((0, 3))
    pdot, pddot = sampler.draw_motion(rng, n, s1, s2)
    return p, pdot, pddot
