"""The checks of a trajectory's inputs: sample times and arrays, the columns of a CSV file of
samples, poses, limits and sample counts.

Each returns the input as the trajectory keeps it (float64 arrays, floats, ints) or raises
:class:`ValueError` naming the input and, for samples, the first bad one.
"""

from __future__ import annotations

import math
import re

import numpy as np

from ..model.errors import shown

#: The columns of a CSV file of samples (:meth:`Trajectory.from_csv`): the pose, its rate,
#: its acceleration, and the unit of each (and of the time ``t``).
POSE_COLUMNS = ("x", "y", "alpha")
RATE_COLUMNS = ("xdot", "ydot", "alphadot")
ACCELERATION_COLUMNS = ("xddot", "yddot", "alphaddot")
COLUMN_UNITS = {
    "t": "s",
    "x": "m",
    "y": "m",
    "alpha": "rad",
    "xdot": "m/s",
    "ydot": "m/s",
    "alphadot": "rad/s",
    "xddot": "m/s^2",
    "yddot": "m/s^2",
    "alphaddot": "rad/s^2",
}
_HEADER = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*(?:\[\s*([^\]]*?)\s*\])?\s*$")


def csv_columns(path, header):
    """{known column name: index in the file} from a header row; checks units and duplicates."""
    index = {}
    for k, raw in enumerate(header):
        m = _HEADER.match(raw)
        if not m or m.group(1) not in COLUMN_UNITS:
            continue
        name, unit = m.group(1), m.group(2)
        if unit is not None and unit != COLUMN_UNITS[name]:
            raise ValueError(f"{path}: column {raw!r} is in {unit}, expected {COLUMN_UNITS[name]}")
        if name in index:
            raise ValueError(f"{path}: column {name} appears twice")
        index[name] = k
    missing = [n for n in ("t",) + POSE_COLUMNS if n not in index]
    if missing:
        raise ValueError(
            f"{path}: column(s) {', '.join(missing)} missing; the header must "
            "name t [s], x [m], y [m], alpha [rad]"
        )
    return index


def sample_times(t):
    """The sample times ``t`` (s) as a (N,) float64 copy: finite, strictly increasing, N >= 2.

    The one check of a time axis, for the trajectories and the integration alike.
    """
    try:
        t = np.array(t, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"t must be an array of times (s), got {shown(t)}") from None
    if t.ndim != 1:
        raise ValueError(f"t must have shape (N,), got {t.shape}")
    if t.shape[0] < 2:
        raise ValueError(f"t must hold at least 2 times, got {t.shape[0]}")
    bad = ~np.isfinite(t)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"t is not finite at sample {i}: {t[i]}")
    step = np.diff(t)
    if not (step > 0).all():
        i = int(np.argmax(~(step > 0))) + 1
        raise ValueError(
            f"t must be strictly increasing: t[{i}] = {float(t[i])!r} s <= "
            f"t[{i - 1}] = {float(t[i - 1])!r} s"
        )
    return t


def pose_samples(name, a, n):
    """The array ``name`` of ``n`` samples (poses, rates or accelerations) as a finite (n, 3)
    float64 copy."""
    try:
        a = np.array(a, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an array of real numbers") from None
    if a.shape != (n, 3):
        raise ValueError(f"{name} must have shape ({n}, 3) like t, got {a.shape}")
    bad = ~np.isfinite(a).all(axis=1)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"{name} is not finite at sample {i}: {a[i].tolist()}")
    return a


def positive_limit(name, value):
    """The limit ``name`` as a positive finite float."""
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {shown(value)}") from None
    if not (math.isfinite(v) and v > 0.0):
        raise ValueError(f"{name} must be a positive finite number, got {shown(value)}")
    return v


def optional_limit(name, value):
    """The limit ``name`` as a positive finite float, or None if not given."""
    return None if value is None else positive_limit(name, value)


def single_pose(name, value):
    """The pose ``name`` (x, y, alpha) (m, m, rad) as a finite (3,) float64 array."""
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a pose (x, y, alpha), got {shown(value)}") from None
    if a.shape != (3,):
        raise ValueError(f"{name} must have shape (3,) (x, y, alpha), got shape {a.shape}")
    if not np.isfinite(a).all():
        raise ValueError(f"{name} must be finite, got {a.tolist()}")
    return a


def sample_count(n):
    """The number of samples ``n`` as an int, at least 2."""
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise ValueError(f"n must be an integer, got {shown(n)}")
    if n < 2:
        raise ValueError(f"n must be at least 2, got {n}")
    return int(n)
