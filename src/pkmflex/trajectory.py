"""Straight-line platform trajectories with a jerk-limited (S-shaped) speed profile.

The tool point A moves on a straight line and the platform angle alpha varies linearly with
the path length ``s`` of A (MODEL.md, "The paper's simulation"). The path length follows the
time-optimal, rest-to-rest, seven-segment profile under the limits ``v_max`` (m/s), ``a_max``
(m/s^2) and ``j_max`` (m/s^3), computed by the ``ruckig`` library (extra ``trajectory``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .paper import PAPER_END, PAPER_START, STUDY


@dataclass(frozen=True)
class PathProfile:
    """The jerk-limited profile of the path length as its segments of constant jerk.

    Segment k starts at ``starts[k]`` (s) with path length ``s[k]`` (m), speed ``v[k]`` (m/s)
    and acceleration ``a[k]`` (m/s^2) and runs with jerk ``j[k]`` (m/s^3); ``duration`` (s) ends
    the last one. Before 0 the path rests at 0, after ``duration`` at ``length``.
    """

    starts: np.ndarray
    s: np.ndarray
    v: np.ndarray
    a: np.ndarray
    j: np.ndarray
    duration: float
    length: float

    def at(self, t):
        """``(s, sdot, sddot, sdddot)`` at time(s) ``t`` (s), each of the shape of ``t``.

        The cubic of the segment that holds ``t``; exactly at rest outside ``[0, duration]``.
        """
        t = np.asarray(t, dtype=np.float64)
        k = np.clip(np.searchsorted(self.starts, t, side="right") - 1, 0, len(self.j) - 1)
        tau = t - self.starts[k]
        s0, v0, a0, j = self.s[k], self.v[k], self.a[k], self.j[k]
        s = s0 + tau * (v0 + tau * (a0 / 2.0 + tau * j / 6.0))
        v = v0 + tau * (a0 + tau * j / 2.0)
        a = a0 + tau * j
        before, after = t <= 0.0, t >= self.duration
        rest = before | after
        s = np.where(before, 0.0, np.where(after, self.length, s))
        return s, np.where(rest, 0.0, v), np.where(rest, 0.0, a), np.where(rest, 0.0, j)


@dataclass(frozen=True)
class Trajectory:
    """A sampled platform trajectory.

    Attributes
    ----------
    t : (N,) ndarray
        Sample times (s), uniformly spaced from 0 to the duration.
    p, pdot, pddot : (N, 3) ndarray
        Pose (m, m, rad), its rate (m/s, m/s, rad/s) and acceleration (m/s^2, m/s^2, rad/s^2).
    s, sdot, sddot, sdddot : (N,) ndarray
        Path length of A (m) and its first three time derivatives (m/s, m/s^2, m/s^3).
    start, end : (3,) ndarray
        End poses (m, m, rad).
    v_max, a_max, j_max : float
        Limits of the path-length profile (m/s, m/s^2, m/s^3).
    profile : PathProfile or None
        The profile itself (its segments), which :meth:`at` evaluates; None for a trajectory
        made of samples only.
    """
    t: np.ndarray
    p: np.ndarray
    pdot: np.ndarray
    pddot: np.ndarray
    s: np.ndarray
    sdot: np.ndarray
    sddot: np.ndarray
    sdddot: np.ndarray
    start: np.ndarray
    end: np.ndarray
    v_max: float
    a_max: float
    j_max: float
    profile: PathProfile | None = field(default=None, repr=False, compare=False)

    def at(self, t):
        """Pose, rate and acceleration at time(s) ``t`` from the jerk-limited profile itself.

        Parameters
        ----------
        t : float or array_like (s)
            Any times; before 0 the platform rests at ``start``, after :attr:`duration` at
            ``end``.

        Returns
        -------
        p, pdot, pddot : (..., 3) ndarray
            (m, m, rad), (m/s, m/s, rad/s), (m/s^2, m/s^2, rad/s^2), ``t``'s shape plus 3.
        """
        if self.profile is None:
            raise ValueError("this trajectory holds samples only; at() needs the profile of "
                             "line_trajectory or paper_trajectory")
        try:
            tt = np.asarray(t, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"t must be a time or an array of times (s), got {t!r}") from None
        if not np.isfinite(tt).all():
            raise ValueError("t must be finite")
        s, sd, sdd, _ = self.profile.at(tt)
        direction = (self.end - self.start) / self.length
        p = self.start + s[..., None] * direction
        if np.ndim(s) == 0:
            after = tt >= self.profile.duration
        else:
            after = (tt >= self.profile.duration)[..., None]
        p = np.where(after, self.end, p)            # exactly the end pose, as the samples
        return p, sd[..., None] * direction, sdd[..., None] * direction

    @property
    def duration(self) -> float:
        """Duration of the motion (s)."""
        return float(self.t[-1])

    @property
    def length(self) -> float:
        """Path length of A (m)."""
        return float(np.hypot(*(self.end[:2] - self.start[:2])))

    def __len__(self) -> int:
        return int(self.t.shape[0])


def _import_ruckig():
    try:
        import ruckig
    except ImportError:
        raise ImportError("the jerk-limited trajectory needs the ruckig library: "
                          "pip install pkmflex[trajectory]") from None
    return ruckig


def _positive(name, value):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not (math.isfinite(v) and v > 0.0):
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return v


def _pose(name, value):
    try:
        a = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a pose (x, y, alpha), got {value!r}") from None
    if a.shape != (3,):
        raise ValueError(f"{name} must have shape (3,) (x, y, alpha), got shape {a.shape}")
    if not np.isfinite(a).all():
        raise ValueError(f"{name} must be finite, got {a.tolist()}")
    return a


def _sample_count(n):
    if isinstance(n, bool) or not isinstance(n, (int, np.integer)):
        raise ValueError(f"n must be an integer, got {n!r}")
    if n < 2:
        raise ValueError(f"n must be at least 2, got {n}")
    return int(n)


def _path_profile(length, v_max, a_max, j_max, n):
    """Time-optimal rest-to-rest profile of s from 0 to ``length``, sampled at n times."""
    ruckig = _import_ruckig()
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [0.0], [0.0], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [length], [0.0], [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [v_max], [a_max], [j_max]
    traj = ruckig.Trajectory(1)
    result = ruckig.Ruckig(1).calculate(inp, traj)
    if result != ruckig.Result.Working and result != ruckig.Result.Finished:
        raise ValueError(f"ruckig could not plan the profile: {result}")
    t = np.linspace(0.0, traj.duration, n)
    s, sd, sdd = np.empty(n), np.empty(n), np.empty(n)
    for k, tk in enumerate(t):
        (s[k],), (sd[k],), (sdd[k],) = traj.at_time(float(tk))
    # The jerk is piecewise constant: read it from the profile's seven segments.
    prof = traj.profiles[0][0]
    ends = np.cumsum(prof.t)
    seg = np.minimum(np.searchsorted(ends, t, side="right"), len(prof.j) - 1)
    sddd = np.asarray(prof.j, dtype=np.float64)[seg]
    sddd[-1] = 0.0                  # at rest after the motion
    # Exact ends: ruckig reaches the target to round-off only.
    s[0], sd[0], sdd[0] = 0.0, 0.0, 0.0
    s[-1], sd[-1], sdd[-1] = length, 0.0, 0.0
    if prof.brake.duration != 0.0 or prof.accel.duration != 0.0:   # not from rest to rest
        raise ValueError("ruckig planned a profile with a brake or acceleration phase")
    f64 = lambda v: np.asarray(v, dtype=np.float64)  # noqa: E731
    segments = PathProfile(starts=np.concatenate([[0.0], ends[:-1]]), s=f64(prof.p)[:-1],
                           v=f64(prof.v)[:-1], a=f64(prof.a)[:-1], j=f64(prof.j),
                           duration=float(traj.duration), length=float(length))
    return t, s, sd, sdd, sddd, segments


def line_trajectory(start, end, v_max: float = STUDY.v_max, a_max: float = STUDY.a_max,
                    j_max: float = STUDY.j_max, n: int = STUDY.n) -> Trajectory:
    """Straight-line motion of A from ``start`` to ``end``, alpha linear in the path length.

    Parameters
    ----------
    start, end : array_like (3,)
        End poses (x, y, alpha) (m, m, rad). The positions of A must differ.
    v_max, a_max, j_max : float
        Limits of the speed (m/s), acceleration (m/s^2) and jerk (m/s^3) of A along the path.
    n : int
        Number of samples (>= 2), uniformly spaced in time.

    Returns
    -------
    Trajectory

    Raises
    ------
    ValueError
        On a non-positive or non-finite limit, ``n < 2``, a wrong shape or coincident
        positions of A.
    ImportError
        If ruckig is not installed.
    """
    p0, p1 = _pose("start", start), _pose("end", end)
    v_max, a_max, j_max = (_positive(k, v) for k, v in
                           (("v_max", v_max), ("a_max", a_max), ("j_max", j_max)))
    n = _sample_count(n)
    length = float(np.hypot(*(p1[:2] - p0[:2])))
    if not length > 0.0:
        raise ValueError(f"start and end put A at the same point {p0[:2].tolist()}; "
                         "the path length of A must be positive")
    t, s, sd, sdd, sddd, segments = _path_profile(length, v_max, a_max, j_max, n)
    direction = (p1 - p0) / length             # dp/ds: (1, 1, rad/m)
    p = p0 + s[:, None] * direction
    p[-1] = p1
    return Trajectory(t=t, p=p, pdot=sd[:, None] * direction, pddot=sdd[:, None] * direction,
                      s=s, sdot=sd, sddot=sdd, sdddot=sddd, start=p0, end=p1,
                      v_max=v_max, a_max=a_max, j_max=j_max, profile=segments)


def paper_trajectory(n: int = STUDY.n, v_max: float = STUDY.v_max, a_max: float = STUDY.a_max,
                     j_max: float = STUDY.j_max) -> Trajectory:
    """The path of the paper's Section 4 (:data:`PAPER_START` to :data:`PAPER_END`).

    The paper gives only ``v_max = 1.2 m/s``; ``a_max`` and ``j_max`` are MODEL.md defaults
    (:data:`pkmflex.paper.STUDY`).
    See :func:`line_trajectory`.
    """
    return line_trajectory(PAPER_START, PAPER_END, v_max=v_max, a_max=a_max, j_max=j_max, n=n)
