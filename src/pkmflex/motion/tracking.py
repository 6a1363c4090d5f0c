"""Tracking a trajectory under actuator force limits: a computed-torque controller with
saturation, integrated through the forward dynamics.

The controller commands the acceleration

    pddot_cmd = pddot_ref + kd (pdot_ref - pdot) + kp (p_ref - p)

(reference from the jerk-limited profile itself, :meth:`Trajectory.at`), turns it into actuator
forces with the model (by default the minimum-norm distribution, :meth:`Manipulator.
actuator_forces`, with the known external wrench compensated) and clips every active force to
its limit. The plant is the same model (:func:`pkmflex.integrate`): without saturation the
tracking error decays as the gains dictate; where a force limit bites the error grows.

:func:`time_scale_limit` says how much faster a path may run before the minimum-norm forces
exceed the limits: along a time-scaled jerk-limited profile (every limit ``v, a, j`` times
``s, s^2, s^3``) the generalized force is ``s^2 (M pddot + C) + G - Q_ext``, so every force is
affine in ``s^2`` and the largest feasible ``s`` is exact.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..forces import distributions
from ..forces.payload import largest_load
from ..model.errors import shown
from ..model.machine import JOINTS
from ..model.results import summary_repr
from ..model.study import STUDY
from ..robot.manipulator import Manipulator
from .integration import ATOL, IntegrationResult, integrate
from .trajectory import Trajectory, line_trajectory

#: Force distributions by name; a callable ``(p, pdot, pddot, f_ext) -> tau (n_joints,)`` also
#: works.
DISTRIBUTIONS = ("min-norm",)


@dataclass(frozen=True)
class TrackingResult:
    """A tracked trajectory.

    Attributes
    ----------
    t : (K,) times (s)
    p, pdot : (K, 3) actual pose and rate (m, m, rad; m/s, m/s, rad/s)
    p_ref, pdot_ref : (K, 3) reference pose and rate
    tau_cmd : (K, n_joints) forces the controller asks for (N, joint order)
    tau : (K, n_joints) forces applied, ``tau_cmd`` clipped to the limits (N)
    saturated : (K, n_joints) bool, where an active actuator's command exceeds its limit
    error_position : (K,) distance of A from its reference (m)
    error_alpha : (K,) alpha - alpha_ref (rad)
    tau_max : (n_joints,) force limits (N)
    kp, kd : (3,) gains (1/s^2, 1/s) on x, y, alpha
    integration : IntegrationResult (``completed``, ``reason`` if it stopped early)
    """

    __repr__ = summary_repr

    t: np.ndarray
    p: np.ndarray
    pdot: np.ndarray
    p_ref: np.ndarray
    pdot_ref: np.ndarray
    tau_cmd: np.ndarray
    tau: np.ndarray
    saturated: np.ndarray
    error_position: np.ndarray
    error_alpha: np.ndarray
    tau_max: np.ndarray
    kp: np.ndarray
    kd: np.ndarray
    integration: IntegrationResult
    joints: tuple = JOINTS  # the machine's joint names, the columns of tau and saturated

    @property
    def max_error_position(self) -> float:
        """Largest distance of A from its reference (m)."""
        return float(np.max(self.error_position))

    @property
    def max_error_alpha(self) -> float:
        """Largest |alpha - alpha_ref| (rad)."""
        return float(np.max(np.abs(self.error_alpha)))

    @property
    def saturation_onset(self) -> float | None:
        """First output time at which a force limit bites (s), None if none does."""
        hit = self.saturated.any(axis=1)
        return float(self.t[np.argmax(hit)]) if hit.any() else None

    def saturation_intervals(self) -> list[tuple[float, float, tuple]]:
        """``[(t_start, t_end, actuators)]``: the runs of output samples with saturation."""
        hit = self.saturated.any(axis=1)
        out, k = [], 0
        while k < len(hit):
            if not hit[k]:
                k += 1
                continue
            j = k
            while j + 1 < len(hit) and hit[j + 1]:
                j += 1
            acts = tuple(a for n, a in enumerate(self.joints) if self.saturated[k : j + 1, n].any())
            out.append((float(self.t[k]), float(self.t[j]), acts))
            k = j + 1
        return out

    def saturated_time(self) -> dict:
        """Time (s) each actuator spends saturated, by the output samples (trapezoid-free:
        samples times the step), for the actuators that saturate."""
        dt = np.gradient(self.t) if len(self.t) > 1 else np.zeros(1)
        return {
            a: float(np.sum(dt[self.saturated[:, n]]))
            for n, a in enumerate(self.joints)
            if self.saturated[:, n].any()
        }

    def summary(self) -> str:
        """One paragraph: errors, saturation, completion."""
        onset = self.saturation_onset
        sat = (
            "no force limit bites"
            if onset is None
            else f"saturation from t = {onset:.4f} s ("
            + ", ".join(f"{a} {v * 1e3:.1f} ms" for a, v in self.saturated_time().items())
            + ")"
        )
        return (
            f"max |A - A_ref| = {self.max_error_position:.3e} m, max |alpha - alpha_ref| = "
            f"{self.max_error_alpha:.3e} rad; {sat}; {self.integration.message}"
        )


def _gains(name, value):
    try:
        g = np.broadcast_to(np.asarray(value, dtype=np.float64), (3,)).copy()
    except (TypeError, ValueError):
        raise ValueError(
            f"{name} must be a number or 3 numbers (x, y, alpha), got {shown(value)}"
        ) from None
    if not (np.isfinite(g).all() and (g >= 0).all()):
        raise ValueError(f"{name} must be finite and >= 0, got {g.tolist()}")
    return g


def _wrench(f_ext):
    if f_ext is None:
        return np.zeros(3)
    f = np.asarray(f_ext, dtype=np.float64)
    if f.shape != (3,) or not np.isfinite(f).all():
        raise ValueError(f"f_ext must be a finite wrench (Fx, Fy, Mz) at A, got {shown(f_ext)}")
    return f


def controller(
    robot: Manipulator,
    traj: Trajectory,
    kp,
    kd,
    tau_max=STUDY.tau_max,
    distribution="min-norm",
    f_ext=None,
):
    """The saturated computed-torque law as ``(tau(t, p, pdot), command(t, p, pdot))``.

    ``tau`` returns the applied forces (n_joints,) (clipped), ``command`` the unclipped ones;
    both in joint order (N). Arguments as for :func:`track`.
    """
    kp, kd = _gains("kp", kp), _gains("kd", kd)
    limits = distributions.tau_limits(tau_max, robot.joints)
    F = _wrench(f_ext)
    if isinstance(distribution, str):
        if distribution not in DISTRIBUTIONS:
            raise ValueError(
                f"unknown distribution {distribution!r}; choose among "
                f"{DISTRIBUTIONS} or pass a callable (p, pdot, pddot, f_ext)"
            )

        def distribute(p, pd, pdd, f):
            return robot.actuator_forces(p, pd, pdd, f)
    elif callable(distribution):
        distribute = distribution
    else:
        raise TypeError("distribution must be a name or a callable (p, pdot, pddot, f_ext)")
    active = robot.active > 0

    def command(t, p, pdot):
        pr, vr, ar = traj.at(t)
        a = ar + kd * (vr - pdot) + kp * (pr - p)
        cmd = np.asarray(distribute(p, pdot, a, F), dtype=np.float64)
        return np.where(active, cmd, 0.0)

    def tau(t, p, pdot):
        return np.clip(command(t, p, pdot), -limits, limits)

    return tau, command


def track(
    robot: Manipulator,
    traj: Trajectory,
    kp,
    kd,
    tau_max=STUDY.tau_max,
    distribution="min-norm",
    f_ext=None,
    t=None,
    p0=None,
    pdot0=None,
    method: str = "DOP853",
    rtol: float = 1e-9,
    atol: float = ATOL,
) -> TrackingResult:
    """Track ``traj`` with a saturated computed-torque controller.

    Parameters
    ----------
    robot : Manipulator
    traj : Trajectory
        The reference, evaluated by :meth:`Trajectory.at` (its profile, not its samples).
    kp, kd : float or (3,)
        Position (1/s^2) and rate (1/s) gains on (x, y, alpha); ``kp = w^2, kd = 2 w`` damps
        critically at ``w`` rad/s.
    tau_max : float, (n_joints,) or dict
        Force limits (N), as for :meth:`SimulationResult.max_payload` (default 10 kN each).
    distribution : "min-norm" or callable
        How the commanded generalized force becomes actuator forces: the minimum 2-norm one,
        or ``distribution(p, pdot, pddot, f_ext) -> tau (n_joints,)``.
    f_ext : None or (3,)
        A constant external wrench at A (N, N, N m), acting on the machine and known to (so
        compensated by) the controller.
    t : (N,) array_like, optional
        Output times (default the trajectory's sample times).
    p0, pdot0 : (3,), optional
        Initial state (default the reference's at ``t[0]``).
    method, rtol, atol
        As for :func:`pkmflex.integrate`.

    Returns
    -------
    TrackingResult
    """
    if not isinstance(traj, Trajectory):
        raise TypeError(f"traj must be a Trajectory, got {type(traj).__name__}")
    tau, command = controller(robot, traj, kp, kd, tau_max, distribution, f_ext)
    t = traj.t if t is None else np.asarray(t, dtype=np.float64)
    pr0, vr0, _ = traj.at(t[0]) if np.ndim(t) == 1 and len(t) else (None, None, None)
    p0 = pr0 if p0 is None else p0
    pdot0 = vr0 if pdot0 is None else pdot0
    breaks = None if traj.profile is None else traj.profile.starts  # the jerk switches
    res = integrate(
        robot,
        t,
        p0,
        pdot0,
        tau,
        f_ext=_wrench(f_ext),
        method=method,
        rtol=rtol,
        atol=atol,
        breaks=breaks,
    )
    cmd = np.array([command(tk, pk, vk) for tk, pk, vk in zip(res.t, res.p, res.pdot)])
    cmd = cmd.reshape(-1, robot.active.size)
    limits = distributions.tau_limits(tau_max, robot.joints)
    pr, vr, _ = traj.at(res.t)
    active = robot.active > 0
    return TrackingResult(
        t=res.t,
        p=res.p,
        pdot=res.pdot,
        p_ref=pr,
        pdot_ref=vr,
        tau_cmd=cmd,
        tau=res.tau,
        saturated=(np.abs(cmd) > limits) & active,
        error_position=np.hypot(*(res.p[:, :2] - pr[:, :2]).T),
        error_alpha=res.p[:, 2] - pr[:, 2],
        tau_max=limits,
        kp=_gains("kp", kp),
        kd=_gains("kd", kd),
        integration=res,
        joints=robot.joints,
    )


def time_scale_limit(robot: Manipulator, traj: Trajectory, tau_max=STUDY.tau_max, f_ext=None):
    """How much faster ``traj`` can run before a minimum-norm force exceeds its limit.

    Running the same jerk-limited profile ``s`` times faster (limits ``s v_max``,
    ``s^2 a_max``, ``s^3 j_max``) scales ``pdot`` by ``s`` and ``pddot`` by ``s^2``, so
    ``Q = s^2 (M pddot + C) + G`` and every force is affine in ``s^2``.

    Returns
    -------
    (s_max, binding, t_binding) : float, str, float
        The largest factor (``inf`` if no force grows), the actuator whose limit binds and the
        time along the original trajectory (s) where it does; ``s_max = 0`` if the forces at
        rest already exceed a limit.
    """
    limits = distributions.tau_limits(tau_max, robot.joints)
    F = _wrench(f_ext)
    zero = np.zeros_like(traj.p)
    rest = robot.actuator_forces(traj.p, zero, zero, F)
    moving = robot.actuator_forces(traj.p, traj.pdot, traj.pddot, F)
    act = robot.active > 0
    s2, which = largest_load(rest[:, act], (moving - rest)[:, act], limits[act])
    k = int(np.argmin(s2))
    names = [j for j, a in zip(robot.joints, act) if a]
    return math.sqrt(float(s2[k])), names[int(which[k])], float(traj.t[k])


def scaled(traj: Trajectory, s: float, n: int | None = None) -> Trajectory:
    """``traj``'s path ``s`` times faster (limits ``s v, s^2 a, s^3 j``), ``n`` samples."""
    return line_trajectory(
        traj.start,
        traj.end,
        v_max=traj.v_max * s,
        a_max=traj.a_max * s * s,
        j_max=traj.j_max * s**3,
        n=len(traj) if n is None else n,
    )
