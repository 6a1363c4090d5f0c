"""Random valid states of a manipulator: the one definition every test, benchmark, notebook and
the paper audit draws from.

A state is a pose ``p = (x, y, alpha)`` with its rate ``pdot`` and acceleration ``pddot``.
Poses are drawn uniformly in a box, rates and accelerations from centred normal distributions;
with a robot, poses that fail any of its checks (:meth:`Manipulator.check_poses`: reach,
strut lengths, singularity, and the columns if that check is on) are drawn again, so every
returned state is valid for that robot.
"""

from __future__ import annotations

import math

import numpy as np

#: Default box of poses: x (m), y (m), alpha (rad); inside the reach of the paper's machine.
X_RANGE = (-0.45, 0.45)
Y_RANGE = (0.1, 0.9)
ALPHA_RANGE = (-0.6, 0.6)
#: Default standard deviations of the rates (m/s, rad/s) and accelerations (m/s^2, rad/s^2).
PDOT_SCALE = 1.0
PDDOT_SCALE = 8.0


def _interval(name, value):
    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a pair (low, high), got {value!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
        raise ValueError(f"{name} must be finite with low <= high, got {value!r}")
    return lo, hi


def _scale(name, value):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not (math.isfinite(v) and v >= 0.0):
        raise ValueError(f"{name} must be finite and >= 0, got {value!r}")
    return v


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
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
        raise ValueError(f"n must be an integer >= 0, got {n!r}")
    n = int(n)
    box = [_interval("x", x), _interval("y", y), _interval("alpha", alpha)]
    s1, s2 = _scale("pdot_scale", pdot_scale), _scale("pddot_scale", pddot_scale)
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    lo, hi = np.array([b[0] for b in box]), np.array([b[1] for b in box])

    def draw(m):
        return lo + (hi - lo) * rng.random((m, 3))

    if not validate:
        p = draw(n)
    else:
        if robot is None:
            from .manipulator import Manipulator

            robot = Manipulator.paper_case("two")
        kept, count, tried = [], 0, 0
        while count < n:
            m = min(max(64, 2 * (n - count)), 1 << 18)  # bounded memory for large n
            cand = draw(m)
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
    pdot = rng.normal(0.0, s1, (n, 3))
    pddot = rng.normal(0.0, s2, (n, 3))
    return p, pdot, pddot
