"""The jerk-limited S-profile of one straight segment: planned by ``ruckig``, evaluated in closed
form.

Along a segment the path parameter ``sigma`` follows the time-optimal, rest-to-rest,
seven-phase (S-shaped) profile under the limits ``v_max`` (m/s), ``a_max`` (m/s^2) and
``j_max`` (m/s^3) of A, computed by the ``ruckig`` library (MODEL.md, "The paper's simulation")
and evaluated in closed form (:class:`Profile`: the jerk is constant in each phase). A segment
that only turns the platform (A fixed, alpha changes) follows the same profile in alpha under
the angular limits ``w_max`` (rad/s), ``dw_max`` (rad/s^2) and ``ddw_max`` (rad/s^3)
(:func:`plan_segment`). The motions through waypoints are built from these in
:mod:`pkmflex.motion.trajectory`.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..engine import optional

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


def plan_profile(length: float, v_max: float, a_max: float, j_max: float) -> Profile:
    """The time-optimal rest-to-rest profile from 0 to ``length`` (ruckig) under the limits."""
    ruckig = optional.require("ruckig", "the jerk-limited trajectory")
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


# -- a segment of a motion ----------------------------------------------------------------------
def plan_segment(p0, p1, limits, angular, k):
    """(profile, direction, moves A) of the straight segment from pose p0 to pose p1, the
    ``k``-th of its motion, under the limits of A (``limits``: v_max, a_max, j_max) and of alpha
    (``angular``: w_max, dw_max, ddw_max, each None where not set).

    Where A moves, the segment's parameter is A's path length and the angular limits, where
    set, bound its rates; a rotation only follows the profile in alpha under the angular limits
    (default :data:`W_MAX`, :data:`DW_MAX`, :data:`DDW_MAX`).
    """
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
