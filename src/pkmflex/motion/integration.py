"""The motion that given forces produce: the forward dynamics integrated in time.

:func:`integrate` integrates ``pddot = M^-1 (J_a^T tau_a + Q_ext - C - G)`` (the kernel of
:meth:`Manipulator.forward_dynamics`) from an initial state, with the actuator forces given as
samples on the output times (linear in between), as a constant, or as a callable
``tau(t, p, pdot)`` (a controller). One trajectory goes through ``scipy.integrate.solve_ivp``
(adaptive, ``DOP853`` by default); ``method="RK4"`` steps a whole batch of initial conditions at
once with a fixed-step classical Runge-Kutta scheme, each stage one call of the compiled kernel
over the batch.

A trajectory that leaves the workspace (a link out of reach, a strut of zero length, with the
column check a slider off its column, or a singular mass matrix) stops there: the result holds
what was integrated, the time and the reason (the reason names of :data:`pkmflex.REASONS`).

Here the public entry and its result; the forces along the integration, the batched dynamics,
the workspace's edges and the two schemes are :mod:`pkmflex.motion.integrator`'s.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..engine import inputs
from ..model.errors import shown
from ..model.results import summary_repr
from ..robot.manipulator import Manipulator
from .integrator import BatchDynamics, ForceSignal, rk4_batch, solve_adaptive, threads_for
from .trajectory_inputs import sample_times

#: Methods of ``scipy.integrate.solve_ivp``, and the batched fixed-step scheme.
IVP_METHODS = ("DOP853", "RK45", "RK23", "Radau", "BDF", "LSODA")
METHODS = IVP_METHODS + ("RK4",)

#: Default absolute tolerance of the adaptive methods, per state component (m, rad, m/s, rad/s).
ATOL = 1e-12


@dataclass(frozen=True)
class IntegrationResult:
    """The motion integrated by :func:`integrate`.

    Attributes
    ----------
    t : (K,) ndarray
        Output times (s). One trajectory: the requested times it reached (K <= N); a batch:
        every requested time (K = N).
    p, pdot : (K, 3) or (M, K, 3) ndarray
        Pose (m, m, rad) and rate (m/s, m/s, rad/s) at ``t``; for a batch of M trajectories,
        NaN after a trajectory stopped.
    pddot : (K, 3) ndarray or None
        Acceleration at ``t`` (m/s^2, m/s^2, rad/s^2); one trajectory only (None for a batch).
    tau : (K, n_joints) ndarray or None
        Actuator forces applied at ``t`` (N, joint order); one trajectory only.
    f_ext : (K, 3) ndarray or None
        External wrench at A applied at ``t`` (N, N, N m); one trajectory only.
    completed : bool or (M,) bool
        True where the integration reached the last requested time.
    t_stop : float or (M,) ndarray
        Time the integration ended (s): the last requested time, or where it stopped.
    p_stop, pdot_stop : (3,) or (M, 3) ndarray
        The state at ``t_stop``: the last state integrated (an adaptive method's event: on the
        workspace's edge; RK4: the last valid step).
    reason : str or None, or (M,) object ndarray
        Why it stopped early: a reason of :data:`pkmflex.REASONS` (``"unreachable"``,
        ``"zero strut length"``, ``"slider off column"``, ``"singular mass matrix"``, ...) or
        ``"integration failed"``; None where completed.
    message : str
        One line: "completed", or the first stop with its time, pose and numbers.
    method : str
        The integration method.
    nfev : int
        Forward-dynamics evaluations (samples; a batch counts every trajectory).
    """

    __repr__ = summary_repr

    t: np.ndarray
    p: np.ndarray
    pdot: np.ndarray
    pddot: np.ndarray | None
    tau: np.ndarray | None
    f_ext: np.ndarray | None
    completed: object
    t_stop: object
    p_stop: np.ndarray
    pdot_stop: np.ndarray
    reason: object
    message: str
    method: str
    nfev: int

    def __len__(self) -> int:
        return int(self.t.shape[0])


def _states(name, value):
    """(M, 3) float64 and single, finite (names the first bad sample)."""
    a, single = inputs.as_batch(name, value)
    return np.array(a.T, dtype=np.float64, order="C"), single  # a copy: never the caller's


def integrate(
    robot: Manipulator,
    t,
    p0,
    pdot0,
    tau,
    f_ext=None,
    method: str = "DOP853",
    rtol: float = 1e-10,
    atol: float = ATOL,
    substeps: int = 1,
    breaks=None,
) -> IntegrationResult:
    """Integrate the forward dynamics of ``robot`` from ``(p0, pdot0)`` over the times ``t``.

    Parameters
    ----------
    robot : Manipulator
    t : (N,) array_like
        Output times (s), strictly increasing; the integration starts at ``t[0]``.
    p0, pdot0 : (3,) or (M, 3) array_like
        Initial pose (m, m, rad) and rate (m/s, m/s, rad/s); (M, 3) integrates M trajectories.
    tau : (n_joints,), (N, n_joints), (M, N, n_joints) array_like or callable
        Actuator forces (N, joint order; 0 for inactive actuators): a constant, samples on
        ``t`` (linear in between; (M, N, n_joints) one series per trajectory), or a callable
        ``tau(t, p, pdot)`` returning (n_joints,), e.g. a controller. For a batch it gets the m
        trajectories still running, p and pdot (m, 3), and returns (n_joints,), (m, n_joints) or
        (M, n_joints) (one row per trajectory, of which the running ones are used).
    f_ext : None, (3,), (N, 3), (M, N, 3) array_like or callable
        External wrench (Fx, Fy, Mz) at A (N, N, N m), like ``tau``; None for none.
    method : str
        ``"DOP853"`` (default), ``"RK45"``, ``"RK23"``, ``"Radau"``, ``"BDF"``, ``"LSODA"``:
        ``scipy.integrate.solve_ivp`` per trajectory (extra ``motion``); ``"RK4"``: fixed-step
        classical Runge-Kutta on the grid ``t``, all trajectories at once.
    rtol, atol : float
        Tolerances of the adaptive methods (atol per state component: m, rad, m/s, rad/s).
    substeps : int
        RK4 steps per interval of ``t`` (>= 1).
    breaks : array_like, optional
        Times (s) where the forces are not smooth (e.g. a profile's jerk switches,
        ``traj.profile.starts``): the adaptive methods restart there instead of stepping over
        the kink. Sampled forces restart at every sample anyway.

    Returns
    -------
    IntegrationResult
        One trajectory (``p0`` of shape (3,)): ``p``, ``pdot``, ``pddot`` (K, 3) and ``tau``
        (K, n_joints) at the K requested times reached. A batch: ``p``, ``pdot`` (M, N, 3), NaN
        after a trajectory's stop.

    Raises
    ------
    ValueError
        On a bad time grid (non-increasing, non-finite), a non-finite or ill-shaped state or
        force, a force on an inactive actuator, an unknown method or tolerance, an invalid
        initial state (:class:`~pkmflex.InvalidSampleError`), or a force callable that returns
        the wrong shape or a non-finite value
        (:class:`~pkmflex.motion.integrator.IntegrationError`, naming the time).
    """
    if not isinstance(robot, Manipulator):
        raise TypeError(f"robot must be a Manipulator, got {type(robot).__name__}")
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r}; choose among {METHODS}")
    for name, v in (("rtol", rtol), ("atol", atol)):
        if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
            raise ValueError(f"{name} must be a positive finite number, got {shown(v)}")
    if isinstance(substeps, bool) or not isinstance(substeps, (int, np.integer)) or substeps < 1:
        raise ValueError(f"substeps must be an integer >= 1, got {shown(substeps)}")
    t = sample_times(t)
    breaks = np.zeros(0) if breaks is None else np.asarray(breaks, dtype=np.float64).ravel()
    if not np.isfinite(breaks).all():
        raise ValueError("breaks must be finite times (s)")
    P0, single = _states("p0", p0)
    V0, single_v = _states("pdot0", pdot0)
    if V0.shape[0] != P0.shape[0]:
        if V0.shape[0] == 1:
            V0 = np.repeat(V0, P0.shape[0], axis=0)
        else:
            raise ValueError(f"pdot0 has {V0.shape[0]} states, p0 has {P0.shape[0]}")
    single = single and single_v
    m = P0.shape[0]
    tau_s = ForceSignal("tau", tau, t, m, robot.active.size, single, robot)
    f_s = ForceSignal("f_ext", f_ext, t, m, 3, single, robot)
    dyn = BatchDynamics(robot, tau_s, f_s)
    with threads_for(m):
        # the initial states must be valid: refused with their reason, as any other input
        idx = np.arange(m)
        P, V = np.ascontiguousarray(P0.T), np.ascontiguousarray(V0.T)
        T, F = dyn.forces(t[0], P, V, idx)
        robot.forward_dynamics(P0, V0, T.T, F.T)
        if method == "RK4":
            Pout, Vout, t_stop, y_stop, reasons, first = rk4_batch(dyn, t, P0, V0, int(substeps))
        else:
            Pout, Vout = np.full((m, len(t), 3), np.nan), np.full((m, len(t), 3), np.nan)
            t_stop, reasons, first = np.empty(m), np.full(m, None, dtype=object), None
            y_stop = np.empty((m, 6))
            for j in range(m):
                tt, Pj, Vj, ts, y_stop[j], r, msg = solve_adaptive(
                    dyn, t, P0[j], V0[j], method, rtol, atol, breaks, m_index=j
                )
                Pout[j, : len(tt)], Vout[j, : len(tt)] = Pj, Vj
                t_stop[j], reasons[j] = ts, r
                if r is not None and first is None:
                    first = msg if single else f"trajectory {j}: {msg}"
        completed = np.array([r is None for r in reasons])
        message = "completed" if first is None else first
        if not single:
            return IntegrationResult(
                t=t,
                p=Pout,
                pdot=Vout,
                pddot=None,
                tau=None,
                f_ext=None,
                completed=completed,
                t_stop=t_stop,
                p_stop=y_stop[:, :3],
                pdot_stop=y_stop[:, 3:],
                reason=reasons,
                message=message,
                method=method,
                nfev=dyn.nfev,
            )
        k = int(np.isfinite(Pout[0, :, 0]).sum())
        p, v, tk = Pout[0, :k], Vout[0, :k], t[:k]
        taus, fs = np.empty((k, robot.active.size)), np.empty((k, 3))
        one = np.zeros(1, dtype=np.int64)
        for i in range(k):
            Ti, Fi = dyn.forces(tk[i], p[i][:, None].copy(), v[i][:, None].copy(), one)
            taus[i], fs[i] = Ti[:, 0], Fi[:, 0]
        pdd = robot.forward_dynamics(p, v, taus, fs, on_invalid="mask").value
    return IntegrationResult(
        t=tk.copy(),
        p=p.copy(),
        pdot=v.copy(),
        pddot=pdd,
        tau=taus,
        f_ext=fs,
        completed=bool(completed[0]),
        t_stop=float(t_stop[0]),
        p_stop=y_stop[0, :3].copy(),
        pdot_stop=y_stop[0, 3:].copy(),
        reason=reasons[0],
        message=message,
        method=method,
        nfev=dyn.nfev,
    )
