"""Forces and deformation along a trajectory, and the maximum horizontal payload (Section 4).

:func:`simulate` evaluates the actuator forces and the flexible deformation of a
:class:`~pkmflex.Manipulator` at every sample of a :class:`~pkmflex.motion.trajectory.Trajectory`.
:meth:`SimulationResult.max_payload` gives, per instant, the largest horizontal force the
machine can carry within an allowable angular deformation and actuator force limits
(MODEL.md, last paragraph), in closed form: the forces and the deformation are affine in the
external force, so two evaluations give slope and offset exactly.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field

import numpy as np

from ..engine import inputs, memory, validity
from ..forces import distributions
from ..forces.payload import distributed_payload, largest_load, lever, wrench_at_A
from ..io import tables
from ..model.errors import shown
from ..model.results import summary_repr
from ..model.study import STUDY
from ..robot.manipulator import Manipulator
from .trajectory import Trajectory

#: Default force limit of every actuator (N); an assumption, the paper gives none.
TAU_MAX_DEFAULT = distributions.TAU_MAX_DEFAULT


@dataclass(frozen=True)
class Payload:
    """Maximum horizontal payload per instant.

    Attributes
    ----------
    t : (N,) times (s)
    fx_max : (N,) largest force magnitude (N) along ``direction`` within every limit; 0 where a
        limit is exceeded without payload, ``inf`` where no limit depends on the force
    binding : (N,) str, the limit that binds: ``"d_alpha"``, an actuator name, or ``"none"``
    direction : +1 (along +X) or -1 (along -X)
    at : point of application ("A", "B" or "centre")
    d_alpha_allow : allowable |d_alpha| (rad)
    tau_max : (n_joints,) force limits (N), joint order; only active actuators count
    distribution : the force distribution under which the payload is carried
        (:data:`pkmflex.forces.distributions.PAYLOAD_DISTRIBUTIONS`); with ``"optimal"`` and
        ``"min-deformation"``, ``binding`` names the limits that bind together, joined by '+'
    """

    t: np.ndarray
    fx_max: np.ndarray
    binding: np.ndarray
    direction: int
    at: str
    d_alpha_allow: float
    tau_max: np.ndarray
    distribution: str = "min-norm"

    def force(self) -> np.ndarray:
        """The maximum payload as a force (Fx, Fy, Mz) at the point of application (N, 3)."""
        F = np.zeros((self.fx_max.shape[0], 3))
        F[:, 0] = self.direction * self.fx_max
        return F


@dataclass(frozen=True)
class SimulationResult:
    """Forces and deformation along a trajectory.

    Attributes
    ----------
    t : (N,) times (s)
    p, pdot, pddot : (N, 3) pose, rate and acceleration (m, rad; per s, per s^2); from
        :func:`simulate`, these four are the trajectory's own read-only arrays
    f_ext : (N, 3) external wrench about A (Fx, Fy, Mz) (N, N, N m)
    tau : (N, n_joints) actuator forces (N), joint order (q1, q2, l1, l2, l3), 0 for inactive ones
    d_alpha : (N,) angular deformation of the platform about A (rad)
    u, u_joint : (N, 3) axial strut and joint deformations (m), 0 for absent struts
    U : (N, 3) compatibility d l_i / d alpha (m/rad)
    actuators : the active actuators
    robot : the machine simulated (used by :meth:`max_payload`)
    distribution : the force distribution of ``tau``
    (:data:`pkmflex.forces.distributions.STRATEGIES`)
    tau_max : (n_joints,) the force limits it was given (N), or None
    weights : (n_joints,) the weights of ``"weighted"``, or None
    """

    __repr__ = summary_repr

    t: np.ndarray
    p: np.ndarray
    pdot: np.ndarray
    pddot: np.ndarray
    f_ext: np.ndarray
    tau: np.ndarray
    d_alpha: np.ndarray
    u: np.ndarray
    u_joint: np.ndarray
    U: np.ndarray
    actuators: tuple
    robot: Manipulator = field(repr=False, compare=False)
    distribution: str = "min-norm"
    tau_max: np.ndarray | None = None
    weights: np.ndarray | None = None

    def __len__(self) -> int:
        return int(self.t.shape[0])

    def max_payload(
        self,
        d_alpha_allow: float = STUDY.d_alpha_allow,
        tau_max=None,
        direction: int = +1,
        at: str = "A",
        progress=None,
        distribution=None,
        weights=None,
    ) -> Payload:
        """Largest horizontal force at each instant within the deformation and force limits.

        The payload ``Fx >= 0`` (magnitude, along ``direction``) acts at point ``at`` on top of
        this result's own external wrench, carried by the force distribution
        ``distribution``. Under ``"min-norm"`` and ``"weighted"`` ``tau`` and ``d_alpha`` are
        affine in the external force, so the largest ``Fx`` with
        ``|d_alpha| <= d_alpha_allow`` and ``|tau_j| <= tau_max_j`` for every active ``j`` is
        found in closed form. ``"optimal"`` is the largest ``Fx`` for which some balancing
        force within the limits keeps ``|d_alpha| <= d_alpha_allow`` (a linear program in
        ``Fx`` and the null-space coordinates, solved exactly); ``"min-deformation"`` allows
        the same. Under ``"min-max-force"`` the forces are piecewise affine in ``Fx``; the
        payload is where its deformation or its forces first reach a limit.

        Parameters
        ----------
        d_alpha_allow : float
            Allowable angular deformation (rad), > 0.
        tau_max : float, (n_joints,) array_like, dict or None
            Force limits (N): one for all, one per joint (joint order), or a dict by actuator
            name (missing names take the default); default 10 kN each. They are also the
            limits of the constrained distributions and set the default weights of
            ``"weighted"`` (``1 / tau_max^2``).
        direction : {+1, -1}
            Payload along +X or -X.
        at : {"A", "B", "centre"}
            Point of application; off A, the force also exerts a moment about A.
        progress : callable(done, total), True or None
            Progress report, see :func:`simulate`.
        distribution : str or None
            One of :data:`pkmflex.forces.distributions.PAYLOAD_DISTRIBUTIONS`; None (default): the
            distribution this result was simulated with, its weights included
            (``"min-norm"`` unless :func:`simulate` was told otherwise).
        weights : float, (n_joints,) array_like, dict or None
            Weights of ``"weighted"`` (1/N^2); default ``1 / tau_max^2``.

        Returns
        -------
        Payload
        """
        allow = float(d_alpha_allow)
        if not (math.isfinite(allow) and allow > 0.0):
            raise ValueError(
                f"d_alpha_allow must be a positive finite angle (rad), got {shown(d_alpha_allow)}"
            )
        if direction not in (1, -1):
            raise ValueError(f"direction must be +1 or -1, got {shown(direction)}")
        limits = distributions.tau_limits(tau_max, self.robot.joints)
        memory.require(len(self), memory.PAYLOAD_BYTES, "the maximum payload")
        dist = (
            self.distribution
            if distribution is None
            else distributions.check_strategy(distribution, distributions.PAYLOAD_DISTRIBUTIONS)
        )
        if distribution is None and dist == "weighted" and weights is None:
            weights = self.weights  # the result's own distribution
        unit = wrench_at_A(self.robot, self.p, [float(direction), 0.0, 0.0], at)
        if dist in ("min-norm", "weighted"):
            fx, binding = self._affine_payload(dist, limits, weights, unit, allow, progress)
        else:
            if weights is not None:
                raise ValueError(f"weights apply to distribution='weighted', not {dist!r}")
            fx, binding = distributed_payload(
                self.robot,
                self.p,
                self.pdot,
                self.pddot,
                self.f_ext,
                unit,
                limits,
                allow,
                dist,
                progress,
            )
        return Payload(
            t=self.t.copy(),
            fx_max=fx,
            binding=binding,
            direction=int(direction),
            at=at,
            d_alpha_allow=allow,
            tau_max=limits,
            distribution=dist,
        )

    def _affine_payload(self, dist, limits, weights, unit, allow, progress):
        """The payload of a distribution affine in the load: two evaluations, closed form."""
        kw = {}
        if dist != "min-norm":
            kw = dict(distribution=dist, tau_max=limits, weights=weights)
        if dist == "min-norm" == self.distribution:
            tau0, da0 = self.tau, self.d_alpha
        else:
            base = self.robot.deformation(
                self.p, self.pdot, self.pddot, self.f_ext, progress=progress, **kw
            )
            tau0, da0 = base.tau, base.d_alpha
        with warnings.catch_warnings():
            # 1 N more than this result, which has warned already if it is outside validity
            warnings.simplefilter("ignore", validity.ValidityWarning)
            loaded = self.robot.deformation(
                self.p, self.pdot, self.pddot, self.f_ext + unit, progress=progress, **kw
            )
        tau1, da1 = loaded.tau, loaded.d_alpha
        # Offset a and slope b of every limited quantity, rows: d_alpha, then the 5 actuators.
        a = np.column_stack([da0, tau0])
        b = np.column_stack([da1 - da0, tau1 - tau0])
        c = np.concatenate([[allow], limits])
        names = np.array(("d_alpha",) + self.robot.joints, dtype=object)
        counts = np.concatenate([[True], self.robot.active > 0])
        a, b, c, names = a[:, counts], b[:, counts], c[counts], names[counts]
        fx, k = largest_load(a, b, c)
        return fx, np.where(np.isinf(fx), "none", names[k]).astype(str)

    @property
    def validity(self) -> list[str]:
        """Where the result leaves the small-deformation model's validity, one line per
        limit exceeded (:mod:`pkmflex.engine.validity`); empty when it holds everywhere."""
        return validity.findings(
            self.robot.params,
            self.d_alpha,
            self.u,
            self.u_joint,
            struts=self.robot.description.STRUTS,
        )

    def columns(self, payload: Payload | None = None) -> dict:
        """The result as named columns ``{"t [s]": (N,), ...}`` (the layout of :meth:`to_csv`)."""
        cols = {"t [s]": self.t}
        for j, name in enumerate(("x [m]", "y [m]", "alpha [rad]")):
            cols[name] = self.p[:, j]
        for j, name in enumerate(("xdot [m/s]", "ydot [m/s]", "alphadot [rad/s]")):
            cols[name] = self.pdot[:, j]
        for j, name in enumerate(("xddot [m/s^2]", "yddot [m/s^2]", "alphaddot [rad/s^2]")):
            cols[name] = self.pddot[:, j]
        for j, name in enumerate(("Fx [N]", "Fy [N]", "Mz [N m]")):
            cols[name] = self.f_ext[:, j]
        for j, joint in enumerate(self.robot.joints):
            cols[f"tau_{joint} [N]"] = self.tau[:, j]
        cols["d_alpha [rad]"] = self.d_alpha
        n_struts = self.robot.description.N_STRUTS
        for i in range(n_struts):
            cols[f"u{i + 1} [m]"] = self.u[:, i]
        for i in range(n_struts):
            cols[f"uJ{i + 1} [m]"] = self.u_joint[:, i]
        if payload is not None:
            cols["fx_max [N]"] = payload.fx_max
            cols["binding"] = payload.binding
        return cols

    def to_csv(self, path, payload: Payload | None = None) -> None:
        """Write the result (and optionally a :class:`Payload`) as CSV, one row per sample.

        The header names every column with its unit; numbers are written in their shortest
        exact decimal form, so :func:`read_csv` returns them bit for bit.
        """
        tables.write_csv(path, self.columns(payload))

    def write(self, path, payload: Payload | None = None, fmt: str | None = None) -> None:
        """Write the result as CSV, Parquet or ``.npz`` (``fmt`` or the extension of
        ``path``; see :mod:`pkmflex.io.tables`), one row per sample."""
        tables.write(path, self.columns(payload), fmt)


def _kept(a):
    """``a`` itself if nobody can write to it through the trajectory (a read-only trajectory
    array, shared), else a copy."""
    return a if not a.flags.writeable else a.copy()


def simulate(
    robot: Manipulator,
    traj: Trajectory,
    f_ext=None,
    at: str = "A",
    progress=None,
    distribution: str = "min-norm",
    tau_max=TAU_MAX_DEFAULT,
    weights=None,
    *,
    out=None,
) -> SimulationResult:
    """Actuator forces and flexible deformation of ``robot`` along ``traj``.

    Parameters
    ----------
    robot : Manipulator
    traj : Trajectory
    f_ext : None, (3,) or (N, 3) array_like
        External load (Fx, Fy, Mz) (N, N, N m) applied at point ``at`` of the platform;
        None for no load.
    at : {"A", "B", "centre"}
        Point of application of ``f_ext``; off A the force also exerts a moment about A.
    progress : callable(done, total), True or None
        Called after every chunk of samples; ``True`` writes a progress line to stderr.
    distribution, tau_max, weights
        The force distribution over the redundant actuators and its settings, as in
        :meth:`Manipulator.actuator_forces` (default: the minimum-norm forces).
    out : SimulationResult, optional
        An earlier result of the same size whose force and deformation arrays (``tau``,
        ``d_alpha``, ``u``, ``u_joint``, ``U``) are overwritten and returned in the new result,
        instead of new arrays (as ``out`` of :meth:`Manipulator.deformation`): runs over
        trajectories of one length skip the cost of fresh memory. ``out`` itself then holds
        the new forces beside its old trajectory; use the returned result.

    Returns
    -------
    SimulationResult
        Its ``t``, ``p``, ``pdot`` and ``pddot`` are the trajectory's own (read-only) arrays.

    Raises
    ------
    ValueError
        On a wrong shape, an unreachable or singular pose, or (under a constrained
        distribution) a sample with no forces within ``tau_max`` (naming the first bad sample).
    """
    if not isinstance(robot, Manipulator):
        raise TypeError(f"robot must be a Manipulator, got {type(robot).__name__}")
    if not isinstance(traj, Trajectory):
        raise TypeError(f"traj must be a Trajectory, got {type(traj).__name__}")
    p = np.ascontiguousarray(traj.p, dtype=np.float64)
    n = p.shape[0]
    if f_ext is None:
        F = np.zeros((n, 3))  # for the result; the kernels are told there is no load
        load = None
    else:
        F, single = inputs.as_batch("f_ext", f_ext)  # names the first non-finite sample
        F = inputs.match_batch("f_ext", F, n).T
        F = wrench_at_A(robot, p, F, at)
        load = F
    lever(robot, p[:1], at)  # validates ``at`` when f_ext is None
    memory.require(n, memory.SIMULATION_BYTES, "simulate")
    dist, limits, wts = distributions.settings(distribution, tau_max, weights, robot.joints)
    d = robot.deformation(
        p,
        traj.pdot,
        traj.pddot,
        load,
        progress=progress,
        distribution=dist,
        tau_max=tau_max,
        weights=weights,
        out=out,
    )
    return SimulationResult(
        t=_kept(traj.t),
        p=_kept(p) if p is traj.p else p,  # else converted: already a copy
        pdot=_kept(traj.pdot),
        pddot=_kept(traj.pddot),
        f_ext=F,
        tau=d.tau,
        d_alpha=d.d_alpha,
        u=d.u,
        u_joint=d.u_joint,
        U=d.U,
        actuators=robot.actuators,
        robot=robot,
        distribution=dist,
        tau_max=limits,
        weights=wts,
    )
