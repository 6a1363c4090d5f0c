"""Random draws of manipulator states, shared by the runtime and the derivation.

A state is a pose ``p = (x, y, alpha)`` with its rate ``pdot`` and acceleration ``pddot``.
Poses are drawn uniformly in a box, rates and accelerations from centred normal distributions.
This package depends on NumPy only, so that ``derive/`` (the paper audit, run while
``generated/`` is being rebuilt) draws the same states as the runtime without importing it;
:func:`pkmflex.random_states` draws through :func:`draw_poses` and :func:`draw_motion` and
redraws the poses a machine cannot take.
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


def interval(name, value) -> tuple[float, float]:
    """``(low, high)`` as floats; a ValueError naming ``name`` unless finite with low <= high."""
    try:
        lo, hi = (float(v) for v in value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a pair (low, high), got {value!r}") from None
    if not (math.isfinite(lo) and math.isfinite(hi) and lo <= hi):
        raise ValueError(f"{name} must be finite with low <= high, got {value!r}")
    return lo, hi


def scale(name, value) -> float:
    """``value`` as a float; a ValueError naming ``name`` unless finite and >= 0."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not (math.isfinite(v) and v >= 0.0):
        raise ValueError(f"{name} must be finite and >= 0, got {value!r}")
    return v


def count(n) -> int:
    """``n`` as an int; a ValueError unless it is an integer >= 0."""
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 0:
        shown = n.item() if isinstance(n, np.generic) else n
        raise ValueError(f"n must be an integer >= 0, got {shown!r}")
    return int(n)


def generator(seed) -> np.random.Generator:
    """``seed`` itself if it is a Generator, else ``numpy.random.default_rng(seed)``."""
    return seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)


def draw_poses(rng: np.random.Generator, m: int, box) -> np.ndarray:
    """(m, 3) poses uniform in ``box`` = ((x lo, hi), (y lo, hi), (alpha lo, hi)) (m, m, rad)."""
    lo, hi = np.array([b[0] for b in box]), np.array([b[1] for b in box])
    return lo + (hi - lo) * rng.random((m, 3))


def draw_motion(rng: np.random.Generator, n: int, pdot_scale: float, pddot_scale: float):
    """(n, 3) rates and (n, 3) accelerations, centred normal with these standard deviations."""
    return rng.normal(0.0, pdot_scale, (n, 3)), rng.normal(0.0, pddot_scale, (n, 3))


def draw_states(
    n: int,
    seed=None,
    *,
    x=X_RANGE,
    y=Y_RANGE,
    alpha=ALPHA_RANGE,
    pdot_scale: float = PDOT_SCALE,
    pddot_scale: float = PDDOT_SCALE,
):
    """States ``(p, pdot, pddot)``, each ``(n, 3)`` float64, drawn with no check of the poses.

    The same draws as ``pkmflex.random_states(n, seed, validate=False, ...)``: poses first, then
    the rates, then the accelerations, from one generator.

    Parameters
    ----------
    n : int
        Number of states (>= 0).
    seed : int, numpy.random.Generator or None
        Seed or generator; the same seed gives the same states.
    x, y, alpha : (low, high)
        Box the poses are drawn from, uniformly (m, m, rad).
    pdot_scale, pddot_scale : float
        Standard deviations of the rates (m/s, rad/s) and accelerations (m/s^2, rad/s^2).
    """
    n = count(n)
    box = (interval("x", x), interval("y", y), interval("alpha", alpha))
    s1, s2 = scale("pdot_scale", pdot_scale), scale("pddot_scale", pddot_scale)
    rng = generator(seed)
    p = draw_poses(rng, n, box)
    pdot, pddot = draw_motion(rng, n, s1, s2)
    return p, pdot, pddot


__all__ = [
    "X_RANGE",
    "Y_RANGE",
    "ALPHA_RANGE",
    "PDOT_SCALE",
    "PDDOT_SCALE",
    "draw_states",
    "draw_poses",
    "draw_motion",
    "interval",
    "scale",
    "count",
    "generator",
]
