"""Platform trajectories: planned jerk-limited motions, and any motion given as samples.

A planned motion (:class:`Motion`) runs through waypoints on straight segments (in the pose
space: A on a straight line, alpha linear in the path length of A) and comes to rest at each
waypoint. Along a segment the path parameter follows the time-optimal, rest-to-rest,
seven-phase (S-shaped) profile under the limits ``v_max`` (m/s), ``a_max`` (m/s^2) and
``j_max`` (m/s^3) of A, computed by the ``ruckig`` library (MODEL.md, "The paper's simulation")
and evaluated in closed form (the jerk is constant in each phase). A segment that only turns
the platform (A fixed, alpha changes) follows the same profile in alpha under the angular
limits ``w_max`` (rad/s), ``dw_max`` (rad/s^2) and ``ddw_max`` (rad/s^3).

A sampled motion (:class:`Trajectory`) is what the simulation runs on: the planned motion at
``n`` instants, or any samples given by :meth:`Trajectory.from_arrays` or read by
:meth:`Trajectory.from_csv`.
"""

from __future__ import annotations

import csv
import math
import re
from dataclasses import dataclass, field

import numpy as np

from ..engine import memory
from ..model.study import PAPER_END, PAPER_START, STUDY

#: Default angular limits of a rotation-only segment (rad/s, rad/s^2, rad/s^3): the paper's
#: own path reaches 0.94 rad/s, 7.9 rad/s^2 and 79 rad/s^3 in alpha; these round them up.
W_MAX, DW_MAX, DDW_MAX = 1.0, 10.0, 100.0

#: The seven phases of a rest-to-rest S-profile, in order.
PHASES = (
    "increasing acceleration",
    "constant acceleration",
    "decreasing acceleration",
    "constant speed",
    "increasing deceleration",
    "constant deceleration",
    "decreasing deceleration",
)

#: How the rates of a trajectory were obtained when they were not given.
DIFFERENTIATION = (
    "numpy.gradient, second order: central differences inside, one-sided "
    "second-order differences at both ends (non-uniform spacing allowed)"
)


#: The array attributes of a :class:`Trajectory`, read-only.
_SAMPLE_FIELDS = ("t", "p", "pdot", "pddot", "s", "sdot", "sddot", "sdddot", "start", "end")


@dataclass(frozen=True)
class Trajectory:
    """A sampled platform trajectory; its arrays are read-only.

    Attributes
    ----------
    t : (N,) ndarray
        Sample times (s), strictly increasing (uniform for a planned motion).
    p, pdot, pddot : (N, 3) ndarray
        Pose (m, m, rad), its rate (m/s, m/s, rad/s) and acceleration (m/s^2, m/s^2, rad/s^2).
    s, sdot, sddot, sdddot : (N,) ndarray or None
        Path length of A (m) and its first three time derivatives (m/s, m/s^2, m/s^3) for a
        planned motion; None for given samples.
    start, end : (3,) ndarray
        First and last pose (m, m, rad).
    v_max, a_max, j_max : float or None
        Limits of A along the path (m/s, m/s^2, m/s^3) of a planned motion; None otherwise.
    phases : tuple of (float, float, str)
        ``(begin, end, name)`` (s, s, text) of every phase of the S-profiles of a planned
        motion, in time order (phases of zero duration left out); empty for given samples.
    rates : str
        Where ``pdot`` and ``pddot`` come from: ``"planned"``, ``"given"`` or the
        differentiation used (:data:`DIFFERENTIATION`).
    profile : Motion or None
        The planned motion the samples come from, which :meth:`at` evaluates; None for given
        samples.
    """

    t: np.ndarray
    p: np.ndarray
    pdot: np.ndarray
    pddot: np.ndarray
    s: np.ndarray | None = None
    sdot: np.ndarray | None = None
    sddot: np.ndarray | None = None
    sdddot: np.ndarray | None = None
    start: np.ndarray | None = None
    end: np.ndarray | None = None
    v_max: float | None = None
    a_max: float | None = None
    j_max: float | None = None
    phases: tuple = ()
    rates: str = "planned"
    profile: Motion | None = field(default=None, repr=False, compare=False)

    def __post_init__(self):
        # the samples are read-only (views), as the dataclass is frozen: a result that keeps
        # them (``simulate``) shares them instead of copying, and they cannot drift from
        # ``profile``
        for name in _SAMPLE_FIELDS:
            a = getattr(self, name)
            if isinstance(a, np.ndarray) and a.flags.writeable:
                view = a.view()
                view.flags.writeable = False
                object.__setattr__(self, name, view)

    def at(self, t):
        """Pose, rate and acceleration at time(s) ``t`` from the jerk-limited profile itself
        (not an interpolation of the samples).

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
            raise ValueError(
                "this trajectory holds samples only; at() needs a planned motion "
                "(line_trajectory, paper_trajectory, Trajectory.from_waypoints)"
            )
        try:
            tt = np.asarray(t, dtype=np.float64)
        except (TypeError, ValueError):
            raise ValueError(f"t must be a time or an array of times (s), got {t!r}") from None
        if not np.isfinite(tt).all():
            raise ValueError("t must be finite")
        flat = np.clip(tt.reshape(-1), 0.0, self.profile.duration)  # at rest outside
        f = self.profile.sample(flat)
        shape = tt.shape + (3,)
        return f["p"].reshape(shape), f["pdot"].reshape(shape), f["pddot"].reshape(shape)

    @property
    def duration(self) -> float:
        """Duration of the motion (s)."""
        return float(self.t[-1] - self.t[0])

    @property
    def length(self) -> float:
        """Path length of A (m): the planned one, or the sum of the chords between samples."""
        if self.s is not None:
            return float(self.s[-1] - self.s[0])
        return float(np.hypot(*np.diff(self.p[:, :2], axis=0).T).sum())

    def __len__(self) -> int:
        return int(self.t.shape[0])

    def piece(self, lo: int, hi: int) -> Trajectory:
        """Samples ``lo:hi`` as a trajectory (views, no copy); for running in pieces."""

        def cut(a):
            return None if a is None else a[lo:hi]

        return Trajectory(
            t=self.t[lo:hi],
            p=self.p[lo:hi],
            pdot=self.pdot[lo:hi],
            pddot=self.pddot[lo:hi],
            s=cut(self.s),
            sdot=cut(self.sdot),
            sddot=cut(self.sddot),
            sdddot=cut(self.sdddot),
            start=self.start,
            end=self.end,
            v_max=self.v_max,
            a_max=self.a_max,
            j_max=self.j_max,
            phases=self.phases,
            rates=self.rates,
            profile=self.profile,
        )

    # -- any motion ----------------------------------------------------------------------------
    @classmethod
    def from_arrays(cls, t, p, pdot=None, pddot=None) -> Trajectory:
        """A trajectory from samples; rates not given are obtained by differentiation.

        Parameters
        ----------
        t : (N,) array_like
            Times (s), finite and strictly increasing, N >= 3 when a rate is to be computed
            (N >= 2 otherwise); any spacing.
        p : (N, 3) array_like
            Poses (x, y, alpha) (m, m, rad).
        pdot, pddot : (N, 3) array_like, optional
            Rates (m/s, m/s, rad/s) and accelerations (m/s^2, m/s^2, rad/s^2). Omitted, ``pdot``
            is the derivative of ``p`` and ``pddot`` that of ``pdot`` (given or computed) by
            :func:`numpy.gradient` of second order (:data:`DIFFERENTIATION`): exact for
            poses quadratic in time; for smooth motions the error of ``pdot`` is O(dt^2), that
            of ``pddot`` O(dt^2) inside and O(dt) at the first and last sample.

        Returns
        -------
        Trajectory

        Raises
        ------
        ValueError
            Naming the array and the first bad sample: a wrong shape, a non-finite value,
            times that do not increase, or too few samples.
        """
        t = _times(t)
        n = t.shape[0]
        p = _samples("p", p, n)
        derived = pdot is None or pddot is None
        if derived and n < 3:
            raise ValueError(
                f"computing the rates needs at least 3 samples, got {n}; give pdot and pddot"
            )
        memory.require(n, memory.TRAJECTORY_BYTES, "the trajectory")
        if pdot is None:
            pdot = np.gradient(p, t, axis=0, edge_order=2)
        else:
            pdot = _samples("pdot", pdot, n)
        if pddot is None:
            pddot = np.gradient(pdot, t, axis=0, edge_order=2)
        else:
            pddot = _samples("pddot", pddot, n)
        return cls(
            t=t,
            p=p,
            pdot=pdot,
            pddot=pddot,
            start=p[0].copy(),
            end=p[-1].copy(),
            rates=DIFFERENTIATION if derived else "given",
        )

    @classmethod
    def from_csv(cls, path) -> Trajectory:
        """A trajectory from a CSV file with a header row.

        Columns (any order, others ignored; a unit in brackets is optional and checked):
        ``t [s]``, ``x [m]``, ``y [m]``, ``alpha [rad]``, optionally all of ``xdot [m/s]``,
        ``ydot [m/s]``, ``alphadot [rad/s]`` and all of ``xddot [m/s^2]``, ``yddot [m/s^2]``,
        ``alphaddot [rad/s^2]`` (the layout :meth:`SimulationResult.to_csv` writes). Rates
        that are not given are computed as in :meth:`from_arrays`.

        Raises
        ------
        ValueError
            Naming the file and the problem: a missing or duplicated column, a unit other
            than the expected one, a field that is not a number (with its line), and every
            check of :meth:`from_arrays`.
        OSError
            If the file cannot be read.
        """
        with open(path, newline="", encoding="utf-8") as fh:
            header = next(csv.reader(fh), None)
        if not header:
            raise ValueError(f"{path}: empty file, expected a header row with t, x, y, alpha")
        index = _columns(path, header)
        try:
            data = np.loadtxt(
                path,
                delimiter=",",
                skiprows=1,
                ndmin=2,
                usecols=sorted(index.values()),
                dtype=np.float64,
            )
        except ValueError as exc:
            raise ValueError(f"{path}: {exc}") from None
        where = {c: k for k, c in enumerate(sorted(index.values()))}

        def col(names):
            return np.column_stack([data[:, where[index[n]]] for n in names])

        rates = {}
        for key, names in (("pdot", _RATE_NAMES), ("pddot", _ACCEL_NAMES)):
            present = [n for n in names if n in index]
            if present and len(present) < 3:
                missing = [n for n in names if n not in index]
                raise ValueError(
                    f"{path}: column(s) {', '.join(missing)} missing: give all "
                    f"three of {', '.join(names)} or none"
                )
            rates[key] = col(names) if present else None
        try:
            return cls.from_arrays(col(("t",))[:, 0], col(_POSE_NAMES), **rates)
        except ValueError as exc:
            raise ValueError(f"{path}: {exc}") from None

    @classmethod
    def from_waypoints(
        cls,
        waypoints,
        v_max: float = STUDY.v_max,
        a_max: float = STUDY.a_max,
        j_max: float = STUDY.j_max,
        n: int = STUDY.n,
        *,
        w_max=None,
        dw_max=None,
        ddw_max=None,
    ) -> Trajectory:
        """A jerk-limited motion through waypoints, sampled at ``n`` uniform instants.

        Straight segments between consecutive waypoints (A on a line, alpha linear in the path
        length of A), each a time-optimal rest-to-rest S-profile: the platform stops at every
        waypoint. See :func:`waypoint_motion` for the parameters.
        """
        return waypoint_motion(
            waypoints, v_max, a_max, j_max, w_max=w_max, dw_max=dw_max, ddw_max=ddw_max
        ).trajectory(n)


_POSE_NAMES = ("x", "y", "alpha")
_RATE_NAMES = ("xdot", "ydot", "alphadot")
_ACCEL_NAMES = ("xddot", "yddot", "alphaddot")
_UNITS = {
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


def _columns(path, header):
    """{known column name: index in the file} from a header row; checks units and duplicates."""
    index = {}
    for k, raw in enumerate(header):
        m = _HEADER.match(raw)
        if not m or m.group(1) not in _UNITS:
            continue
        name, unit = m.group(1), m.group(2)
        if unit is not None and unit != _UNITS[name]:
            raise ValueError(f"{path}: column {raw!r} is in {unit}, expected {_UNITS[name]}")
        if name in index:
            raise ValueError(f"{path}: column {name} appears twice")
        index[name] = k
    missing = [n for n in ("t",) + _POSE_NAMES if n not in index]
    if missing:
        raise ValueError(
            f"{path}: column(s) {', '.join(missing)} missing; the header must "
            "name t [s], x [m], y [m], alpha [rad]"
        )
    return index


def _times(t):
    try:
        t = np.array(t, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("t must be an array of times (s)") from None
    if t.ndim != 1:
        raise ValueError(f"t must have shape (N,), got {t.shape}")
    if t.shape[0] < 2:
        raise ValueError(f"a trajectory needs at least 2 samples, got {t.shape[0]}")
    bad = ~np.isfinite(t)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"t is not finite at sample {i}: {t[i]}")
    step = np.diff(t)
    if not (step > 0).all():
        i = int(np.argmax(~(step > 0)))
        raise ValueError(
            f"t must increase strictly: t[{i}] = {t[i]!r} s, t[{i + 1}] = {t[i + 1]!r} s"
        )
    return t


def _samples(name, a, n):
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


# -- the S-profile ----------------------------------------------------------------------------
@dataclass(frozen=True)
class Profile:
    """A rest-to-rest profile of a path parameter ``sigma`` from 0 to ``length``, piecewise
    constant in jerk (seven phases, some possibly of zero duration).

    Attributes
    ----------
    durations, jerk : (7,) ndarray
        Duration (s) and jerk (unit/s^3) of each phase (:data:`PHASES`).
    a, v, s : (8,) ndarray
        Acceleration, speed and position of ``sigma`` at the phase boundaries.
    length : float
        Final value of ``sigma``.
    """

    durations: np.ndarray
    jerk: np.ndarray
    a: np.ndarray
    v: np.ndarray
    s: np.ndarray
    length: float

    @property
    def duration(self) -> float:
        return float(self.boundaries[-1])

    @property
    def boundaries(self) -> np.ndarray:
        """(8,) times of the phase boundaries (s), from 0 to the duration."""
        return np.concatenate([[0.0], np.cumsum(self.durations)])

    def __call__(self, t):
        """``sigma`` and its first three time derivatives at times ``t`` (N,) in
        ``[0, duration]``; exact at rest before 0 and after the duration."""
        t = np.asarray(t, dtype=np.float64)
        b = self.boundaries
        k = np.minimum(np.searchsorted(b[1:], t, side="right"), 6)
        tau = t - b[k]
        j, a, v, s = self.jerk[k], self.a[k], self.v[k], self.s[k]
        sig = s + tau * (v + tau * (0.5 * a + tau * j / 6.0))
        sd = v + tau * (a + 0.5 * tau * j)
        sdd = a + tau * j
        sddd = j.copy()
        done = t >= b[-1]
        sig[done], sd[done], sdd[done], sddd[done] = self.length, 0.0, 0.0, 0.0
        rest = t <= 0.0
        sig[rest], sd[rest], sdd[rest] = 0.0, 0.0, 0.0
        sddd[t < 0.0] = 0.0
        return sig, sd, sdd, sddd


def _import_ruckig():
    try:
        import ruckig
    except ImportError:
        raise ImportError(
            "the jerk-limited trajectory needs the ruckig library, a dependency "
            "of pkmflex: pip install pkmflex (or pip install ruckig)"
        ) from None
    return ruckig


def plan_profile(length: float, v_max: float, a_max: float, j_max: float) -> Profile:
    """The time-optimal rest-to-rest profile from 0 to ``length`` (ruckig) under the limits."""
    ruckig = _import_ruckig()
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.current_velocity, inp.current_acceleration = [0.0], [0.0], [0.0]
    inp.target_position, inp.target_velocity, inp.target_acceleration = [length], [0.0], [0.0]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [v_max], [a_max], [j_max]
    traj = ruckig.Trajectory(1)
    result = ruckig.Ruckig(1).calculate(inp, traj)
    if result != ruckig.Result.Working and result != ruckig.Result.Finished:
        raise ValueError(f"ruckig could not plan the profile: {result}")
    prof = traj.profiles[0][0]
    return Profile(
        durations=np.array(prof.t, dtype=np.float64),
        jerk=np.array(prof.j, dtype=np.float64),
        a=np.array(prof.a, dtype=np.float64),
        v=np.array(prof.v, dtype=np.float64),
        s=np.array(prof.p, dtype=np.float64),
        length=float(length),
    )


# -- planned motions ----------------------------------------------------------------------------
@dataclass(frozen=True)
class Motion:
    """A planned motion: straight segments through waypoints, each a rest-to-rest S-profile.

    Build it with :func:`line_motion` or :func:`waypoint_motion`; sample it with
    :meth:`trajectory` (all at once) or :meth:`piece` (a range of samples, for runs that do
    not fit in memory).

    Attributes
    ----------
    waypoints : (K + 1, 3) ndarray
        Poses the motion passes through and stops at (m, m, rad).
    profiles : tuple of Profile
        One per segment, of the segment's path parameter.
    directions : (K, 3) ndarray
        d p / d sigma per segment.
    moves_A : (K,) bool
        True where the segment moves A (sigma is its path length, m); False for a rotation
        only (sigma is the angle turned, rad).
    v_max, a_max, j_max : float
        Limits of A (m/s, m/s^2, m/s^3).
    w_max, dw_max, ddw_max : float or None
        Limits of alpha (rad/s, rad/s^2, rad/s^3); None where not set.
    """

    waypoints: np.ndarray
    profiles: tuple
    directions: np.ndarray
    moves_A: np.ndarray
    v_max: float
    a_max: float
    j_max: float
    w_max: float | None = None
    dw_max: float | None = None
    ddw_max: float | None = None
    _starts: np.ndarray = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        starts = np.concatenate([[0.0], np.cumsum([pr.duration for pr in self.profiles])])
        object.__setattr__(self, "_starts", starts)

    @property
    def duration(self) -> float:
        """Duration of the motion (s)."""
        return float(self._starts[-1])

    @property
    def starts(self) -> np.ndarray:
        """Times (s) at which the jerk switches: every phase boundary, in order."""
        b = [0.0] + [e for _, e, _ in self.phases]
        return np.unique(np.asarray(b, dtype=np.float64))

    @property
    def arrivals(self) -> np.ndarray:
        """(K + 1,) times at which the motion is at each waypoint (s)."""
        return self._starts.copy()

    @property
    def phases(self) -> tuple:
        """``(begin, end, name)`` of every phase of non-zero duration, in time order."""
        out = []
        many = len(self.profiles) > 1
        for k, (pr, t0) in enumerate(zip(self.profiles, self._starts)):
            b = t0 + pr.boundaries
            for i, name in enumerate(PHASES):
                if b[i + 1] > b[i]:
                    out.append(
                        (float(b[i]), float(b[i + 1]), f"segment {k + 1}: {name}" if many else name)
                    )
        return tuple(out)

    def times(self, n: int, lo: int = 0, hi: int | None = None) -> np.ndarray:
        """Times ``lo:hi`` of ``n`` uniform samples from 0 to the duration (s), as
        ``numpy.linspace(0, duration, n)[lo:hi]`` computes them."""
        n = _sample_count(n)
        hi = n if hi is None else hi
        t = np.arange(lo, hi, dtype=np.float64) * (self.duration / (n - 1))
        if hi == n and hi > lo:
            t[-1] = self.duration
        return t

    def sample(self, t) -> dict:
        """The motion at times ``t`` (N,): ``{"p", "pdot", "pddot": (N, 3), "s", "sdot",
        "sddot", "sdddot": (N,)}``, s being the path length of A from the start (m)."""
        t = np.asarray(t, dtype=np.float64)
        m = t.shape[0]
        out = {k: np.zeros((m, 3)) for k in ("p", "pdot", "pddot")}
        out.update({k: np.zeros(m) for k in ("s", "sdot", "sddot", "sdddot")})
        seg = np.clip(np.searchsorted(self._starts[1:], t, side="right"), 0, len(self.profiles) - 1)
        travelled = 0.0
        for k, pr in enumerate(self.profiles):
            on = np.flatnonzero(seg == k)
            if on.size:
                sig, sd, sdd, sddd = pr(t[on] - self._starts[k])
                d = self.directions[k]
                out["p"][on] = self.waypoints[k] + sig[:, None] * d
                out["pdot"][on] = sd[:, None] * d
                out["pddot"][on] = sdd[:, None] * d
                at_end = t[on] >= self._starts[k + 1]
                out["p"][on[at_end]] = self.waypoints[k + 1]
                if self.moves_A[k]:
                    out["s"][on] = travelled + sig
                    out["sdot"][on], out["sddot"][on], out["sdddot"][on] = sd, sdd, sddd
                else:
                    out["s"][on] = travelled
            if self.moves_A[k]:
                travelled += pr.length
        return out

    def piece(self, n: int, lo: int, hi: int) -> Trajectory:
        """Samples ``lo:hi`` of the motion sampled at ``n`` uniform instants."""
        t = self.times(n, lo, hi)
        f = self.sample(t)
        return Trajectory(
            t=t,
            p=f["p"],
            pdot=f["pdot"],
            pddot=f["pddot"],
            s=f["s"],
            sdot=f["sdot"],
            sddot=f["sddot"],
            sdddot=f["sdddot"],
            start=self.waypoints[0].copy(),
            end=self.waypoints[-1].copy(),
            v_max=self.v_max,
            a_max=self.a_max,
            j_max=self.j_max,
            phases=self.phases,
            rates="planned",
            profile=self,
        )

    def trajectory(self, n: int) -> Trajectory:
        """The motion at ``n`` uniform instants from 0 to the duration (``n >= 2``).

        Raises :class:`~pkmflex.memory.MemoryBudgetError` if ``n`` samples do not fit in
        the memory available (sample in pieces with :meth:`piece` then).
        """
        n = _sample_count(n)
        memory.require(n, memory.TRAJECTORY_BYTES, "the trajectory")
        return self.piece(n, 0, n)


def _positive(name, value):
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None
    if not (math.isfinite(v) and v > 0.0):
        raise ValueError(f"{name} must be a positive finite number, got {value!r}")
    return v


def _optional_positive(name, value):
    return None if value is None else _positive(name, value)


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


def _segment(p0, p1, limits, angular, k):
    """(profile, direction, moves A) of the straight segment from p0 to p1."""
    v_max, a_max, j_max = limits
    w_max, dw_max, ddw_max = angular
    length = float(np.hypot(*(p1[:2] - p0[:2])))
    turn = abs(float(p1[2] - p0[2]))
    if length > 0.0:
        # alpha = alpha0 + kappa s: the angular limits bound the rates of s by limit / kappa
        kappa = turn / length
        if kappa > 0.0:
            v_max = min(v_max, w_max / kappa) if w_max is not None else v_max
            a_max = min(a_max, dw_max / kappa) if dw_max is not None else a_max
            j_max = min(j_max, ddw_max / kappa) if ddw_max is not None else j_max
        return plan_profile(length, v_max, a_max, j_max), (p1 - p0) / length, True
    if turn > 0.0:
        lim = (
            W_MAX if w_max is None else w_max,
            DW_MAX if dw_max is None else dw_max,
            DDW_MAX if ddw_max is None else ddw_max,
        )
        return plan_profile(turn, *lim), (p1 - p0) / turn, False
    raise ValueError(
        f"waypoints {k} and {k + 1} are the same pose {p0.tolist()}: "
        "a segment must move A or turn the platform"
    )


def waypoint_motion(
    waypoints,
    v_max: float = STUDY.v_max,
    a_max: float = STUDY.a_max,
    j_max: float = STUDY.j_max,
    *,
    w_max=None,
    dw_max=None,
    ddw_max=None,
) -> Motion:
    """A jerk-limited motion through ``waypoints``, at rest at each of them.

    Parameters
    ----------
    waypoints : (K + 1, 3) array_like
        Poses (x, y, alpha) (m, m, rad), K >= 1; consecutive ones must differ.
    v_max, a_max, j_max : float
        Limits of the speed (m/s), acceleration (m/s^2) and jerk (m/s^3) of A along the path.
    w_max, dw_max, ddw_max : float, optional
        Limits of the rate (rad/s), acceleration (rad/s^2) and jerk (rad/s^3) of alpha. Where A
        moves they apply only if given (by default A's limits set the pace, as in the paper);
        a segment that only turns the platform uses them, default :data:`W_MAX`,
        :data:`DW_MAX`, :data:`DDW_MAX`.

    Returns
    -------
    Motion

    Raises
    ------
    ValueError
        On a non-positive or non-finite limit, a wrong shape, a non-finite waypoint or two
        equal consecutive waypoints.
    """
    try:
        w = np.array(waypoints, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError("waypoints must be an array of poses (x, y, alpha)") from None
    if w.ndim != 2 or w.shape[1] != 3 or w.shape[0] < 2:
        raise ValueError(f"waypoints must have shape (K + 1, 3) with K >= 1, got {w.shape}")
    bad = ~np.isfinite(w).all(axis=1)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(f"waypoint {i} is not finite: {w[i].tolist()}")
    limits = tuple(
        _positive(k, v) for k, v in (("v_max", v_max), ("a_max", a_max), ("j_max", j_max))
    )
    angular = tuple(
        _optional_positive(k, v)
        for k, v in (("w_max", w_max), ("dw_max", dw_max), ("ddw_max", ddw_max))
    )
    segs = [_segment(w[k], w[k + 1], limits, angular, k) for k in range(w.shape[0] - 1)]
    return Motion(
        waypoints=w,
        profiles=tuple(s[0] for s in segs),
        directions=np.array([s[1] for s in segs]),
        moves_A=np.array([s[2] for s in segs]),
        v_max=limits[0],
        a_max=limits[1],
        j_max=limits[2],
        w_max=angular[0],
        dw_max=angular[1],
        ddw_max=angular[2],
    )


def line_motion(
    start,
    end,
    v_max: float = STUDY.v_max,
    a_max: float = STUDY.a_max,
    j_max: float = STUDY.j_max,
    *,
    w_max=None,
    dw_max=None,
    ddw_max=None,
) -> Motion:
    """The straight-line motion from ``start`` to ``end`` (see :func:`waypoint_motion`)."""
    return waypoint_motion(
        [_pose("start", start), _pose("end", end)],
        v_max,
        a_max,
        j_max,
        w_max=w_max,
        dw_max=dw_max,
        ddw_max=ddw_max,
    )


def line_trajectory(
    start,
    end,
    v_max: float = STUDY.v_max,
    a_max: float = STUDY.a_max,
    j_max: float = STUDY.j_max,
    n: int = STUDY.n,
    *,
    w_max=None,
    dw_max=None,
    ddw_max=None,
) -> Trajectory:
    """Straight-line motion of A from ``start`` to ``end``, alpha linear in the path length.

    Parameters
    ----------
    start, end : array_like (3,)
        End poses (x, y, alpha) (m, m, rad); they must differ. With A fixed the motion is a
        rotation of the platform about A under the angular limits.
    v_max, a_max, j_max : float
        Limits of the speed (m/s), acceleration (m/s^2) and jerk (m/s^3) of A along the path.
    n : int
        Number of samples (>= 2), uniformly spaced in time.
    w_max, dw_max, ddw_max : float, optional
        Limits of alpha's rate, acceleration and jerk (rad/s, rad/s^2, rad/s^3); see
        :func:`waypoint_motion`.

    Returns
    -------
    Trajectory

    Raises
    ------
    ValueError
        On a non-positive or non-finite limit, ``n < 2``, a wrong shape or equal end poses.
    MemoryBudgetError
        If ``n`` samples do not fit in the memory available.
    """
    p0, p1 = _pose("start", start), _pose("end", end)
    n = _sample_count(n)
    if (p0 == p1).all():
        raise ValueError(
            f"start and end are the same pose {p0.tolist()}: the motion must "
            "move A or turn the platform"
        )
    return line_motion(
        p0, p1, v_max, a_max, j_max, w_max=w_max, dw_max=dw_max, ddw_max=ddw_max
    ).trajectory(n)


def paper_trajectory(
    n: int = STUDY.n,
    v_max: float = STUDY.v_max,
    a_max: float = STUDY.a_max,
    j_max: float = STUDY.j_max,
) -> Trajectory:
    """The path of the paper's Section 4 (:data:`PAPER_START` to :data:`PAPER_END`).

    The paper gives only ``v_max = 1.2 m/s``; ``a_max`` and ``j_max`` are MODEL.md defaults
    (:data:`pkmflex.paper.STUDY`).
    See :func:`line_trajectory`.
    """
    return line_trajectory(PAPER_START, PAPER_END, v_max=v_max, a_max=a_max, j_max=j_max, n=n)
