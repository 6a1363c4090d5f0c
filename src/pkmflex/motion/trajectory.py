"""Platform trajectories: planned jerk-limited motions, and any motion given as samples.

A planned motion (:class:`Motion`) runs through waypoints on straight segments (in the pose
space: A on a straight line, alpha linear in the path length of A) and comes to rest at each
waypoint. Along a segment the path parameter follows the time-optimal, rest-to-rest,
seven-phase (S-shaped) profile under the limits ``v_max`` (m/s), ``a_max`` (m/s^2) and
``j_max`` (m/s^3) of A, computed by the ``ruckig`` library (MODEL.md, "The paper's simulation")
and evaluated in closed form (the jerk is constant in each phase). A segment that only turns
the platform (A fixed, alpha changes) follows the same profile in alpha under the angular
limits ``w_max`` (rad/s), ``dw_max`` (rad/s^2) and ``ddw_max`` (rad/s^3). The profile of a
segment is :mod:`pkmflex.motion.profile`'s; the checks of the inputs are
:mod:`pkmflex.motion.trajectory_inputs`'.

A sampled motion (:class:`Trajectory`) is what the simulation runs on: the planned motion at
``n`` instants, or any samples given by :meth:`Trajectory.from_arrays` or read by
:meth:`Trajectory.from_csv`.
"""

from __future__ import annotations

import csv
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..engine import memory
from ..model.errors import shown
from ..model.study import PAPER_END, PAPER_START, STUDY
from .profile import PHASES, plan_segment
from .sampling import sample_motion
from .trajectory_inputs import (
    ACCELERATION_COLUMNS,
    POSE_COLUMNS,
    RATE_COLUMNS,
    csv_columns,
    optional_limit,
    pose_samples,
    positive_limit,
    sample_count,
    sample_times,
    single_pose,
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
            raise ValueError(f"t must be a time or an array of times (s), got {shown(t)}") from None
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
        t = sample_times(t)
        n = t.shape[0]
        p = pose_samples("p", p, n)
        derived = pdot is None or pddot is None
        if derived and n < 3:
            raise ValueError(
                f"computing the rates needs at least 3 samples, got {n}; give pdot and pddot"
            )
        memory.require(n, memory.TRAJECTORY_BYTES, "the trajectory")
        if pdot is None:
            pdot = np.gradient(p, t, axis=0, edge_order=2)
        else:
            pdot = pose_samples("pdot", pdot, n)
        if pddot is None:
            pddot = np.gradient(pdot, t, axis=0, edge_order=2)
        else:
            pddot = pose_samples("pddot", pddot, n)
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
            reader = csv.reader(fh)
            header = next(reader, None)
            has_rows = any(any(f.strip() for f in row) for row in reader)
        if not header:
            raise ValueError(f"{path}: empty file, expected a header row with t, x, y, alpha")
        if len(header) == 1 and ";" in header[0]:
            raise ValueError(
                f"{path}: the header {header[0]!r} is one field: the file seems separated by "
                "';'; pkmflex reads comma-separated CSV (a ',' between fields, '.' for decimals)"
            )
        index = csv_columns(path, header)
        if not has_rows:
            raise ValueError(f"{path}: a header row but no samples")
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")  # NumPy's own warnings: the checks below say it
                data = np.loadtxt(
                    path,
                    delimiter=",",
                    skiprows=1,
                    ndmin=2,
                    usecols=sorted(index.values()),
                    dtype=np.float64,
                )
        except ValueError:
            raise ValueError(_first_bad_field(path, header, sorted(index.values()))) from None
        where = {c: k for k, c in enumerate(sorted(index.values()))}

        def col(names):
            return np.column_stack([data[:, where[index[n]]] for n in names])

        rates = {}
        for key, names in (("pdot", RATE_COLUMNS), ("pddot", ACCELERATION_COLUMNS)):
            present = [n for n in names if n in index]
            if present and len(present) < 3:
                missing = [n for n in names if n not in index]
                raise ValueError(
                    f"{path}: column(s) {', '.join(missing)} missing: give all "
                    f"three of {', '.join(names)} or none"
                )
            rates[key] = col(names) if present else None
        try:
            return cls.from_arrays(col(("t",))[:, 0], col(POSE_COLUMNS), **rates)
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


def _first_bad_field(path, header, columns) -> str:
    """The first row of a CSV trajectory that NumPy could not read, as one line naming the
    file, the line and the field."""
    with open(path, newline="", encoding="utf-8") as fh:
        for line, row in enumerate(csv.reader(fh), start=1):
            if line == 1 or not any(f.strip() for f in row):
                continue
            if len(row) <= columns[-1]:
                return (
                    f"{path}, line {line}: {len(row)} field(s), but the header has "
                    f"{len(header)} and column {header[columns[-1]]!r} is field {columns[-1] + 1}"
                )
            for c in columns:
                try:
                    float(row[c])
                except ValueError:
                    return f"{path}, line {line}, column {header[c]!r}: {row[c]!r} is not a number"
    return f"{path}: not a table of numbers under its header"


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
    profiles : tuple of :class:`~pkmflex.motion.profile.Profile`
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
        n = sample_count(n)
        hi = n if hi is None else hi
        t = np.arange(lo, hi, dtype=np.float64) * (self.duration / (n - 1))
        if hi == n and hi > lo:
            t[-1] = self.duration
        return t

    def sample(self, t) -> dict:
        """The motion at times ``t`` (N,): ``{"p", "pdot", "pddot": (N, 3), "s", "sdot",
        "sddot", "sdddot": (N,)}``, s being the path length of A from the start (m). Compiled
        (:func:`pkmflex.motion.sampling.sample_motion`), the profiles' closed form as
        :meth:`Profile.__call__` writes it."""
        t = np.ascontiguousarray(t, dtype=np.float64)
        m = t.shape[0]
        out = {k: np.empty((m, 3)) for k in ("p", "pdot", "pddot")}
        out.update({k: np.empty(m) for k in ("s", "sdot", "sddot", "sdddot")})
        sample_motion(t, *self._tables, *out.values())
        return out

    @property
    def _tables(self) -> tuple:
        """The arrays :func:`~pkmflex.motion.sampling.sample_motion` takes: segment starts
        (K + 1,), per segment its phase boundaries (K, 8), jerk (K, 7), a, v, s at the
        boundaries (K, 8), length (K,), the path length travelled before it (K,), waypoints
        (K + 1, 3), directions (K, 3), moves_A (K,)."""
        cached = self.__dict__.get("_sample_tables")
        if cached is None:
            pr = self.profiles
            travelled = np.cumsum(
                [0.0] + [p.length if m else 0.0 for p, m in zip(pr, self.moves_A)]
            )
            cached = (
                np.ascontiguousarray(self._starts, dtype=np.float64),
                np.array([p.boundaries for p in pr], dtype=np.float64),
                np.array([p.jerk for p in pr], dtype=np.float64),
                np.array([p.a for p in pr], dtype=np.float64),
                np.array([p.v for p in pr], dtype=np.float64),
                np.array([p.s for p in pr], dtype=np.float64),
                np.array([p.length for p in pr], dtype=np.float64),
                np.ascontiguousarray(travelled[:-1], dtype=np.float64),
                np.ascontiguousarray(self.waypoints, dtype=np.float64),
                np.ascontiguousarray(self.directions, dtype=np.float64),
                np.ascontiguousarray(self.moves_A, dtype=np.bool_),
            )
            object.__setattr__(self, "_sample_tables", cached)
        return cached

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

        Raises :class:`~pkmflex.engine.memory.MemoryBudgetError` if ``n`` samples do not fit in
        the memory available (sample in pieces with :meth:`piece` then).
        """
        n = sample_count(n)
        memory.require(n, memory.TRAJECTORY_BYTES, "the trajectory")
        return self.piece(n, 0, n)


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
        a segment that only turns the platform uses them, default
        :data:`~pkmflex.motion.profile.W_MAX`, :data:`~pkmflex.motion.profile.DW_MAX`,
        :data:`~pkmflex.motion.profile.DDW_MAX`.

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
        positive_limit(k, v) for k, v in (("v_max", v_max), ("a_max", a_max), ("j_max", j_max))
    )
    angular = tuple(
        optional_limit(k, v)
        for k, v in (("w_max", w_max), ("dw_max", dw_max), ("ddw_max", ddw_max))
    )
    segs = [plan_segment(w[k], w[k + 1], limits, angular, k) for k in range(w.shape[0] - 1)]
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
        [single_pose("start", start), single_pose("end", end)],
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
    p0, p1 = single_pose("start", start), single_pose("end", end)
    n = sample_count(n)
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
