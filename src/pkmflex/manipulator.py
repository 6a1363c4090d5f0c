"""The manipulator: a parameter set, a choice of actuators, and the compiled dynamics.

Arrays in and out: a pose ``p = (x, y, alpha)`` (m, m, rad) is ``(3,)`` for one sample or
``(N, 3)`` for a batch, and so are ``pdot`` (m/s, m/s, rad/s), ``pddot`` (m/s^2, m/s^2,
rad/s^2) and the external wrench ``f_ext = (Fx, Fy, Mz)`` at A (N, N, N m). Outputs follow
the batch shape of ``p``. Joint order is ``(q1, q2, l1, l2, l3)`` everywhere.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import kernels, validation
from .parameters import Parameters

JOINTS = ("q1", "q2", "l1", "l2", "l3")

#: The paper's cases (MODEL.md): non-redundant, one and two additional branches.
PAPER_CASES = {
    "none": ("q1", "q2", "l2"),
    "one": ("q1", "q2", "l1", "l2"),
    "two": ("q1", "q2", "l1", "l2", "l3"),
}

_STRUT_FIELDS = {i: (f"m3{i}", f"m4{i}", f"I3{i}", f"I4{i}") for i in (1, 2, 3)}


@dataclass(frozen=True)
class InverseKinematics:
    """Inverse kinematics of a pose (Eqs. 1-8).

    q : (..., 5) joint coordinates (q1, q2, l1, l2, l3) (m)
    beta : (..., 2) link angles beta_1, beta_2 from the vertical (rad)
    phi : (..., 3) strut angles phi_1..phi_3 from the vertical (rad)
    """
    q: np.ndarray
    beta: np.ndarray
    phi: np.ndarray


@dataclass(frozen=True)
class Deformation:
    """Flexible deformation along a batch (Eqs. 44-49).

    d_alpha : (...,) angular deformation of the platform about A (rad)
    u : (..., 3) axial deformations of struts 1-3 (m; 0 for an absent strut)
    u_joint : (..., 3) deformations of the slider-strut joints (m)
    U : (..., 3) compatibility, d l_i / d alpha at fixed A (m/rad)
    tau : (..., 5) actuator forces used (N)
    """
    d_alpha: np.ndarray
    u: np.ndarray
    u_joint: np.ndarray
    U: np.ndarray
    tau: np.ndarray


class Manipulator:
    """The planar 3-DOF manipulator with a chosen set of actuators.

    Parameters
    ----------
    params : Parameters
        Geometry, inertia and stiffness (default: :meth:`Parameters.paper`).
    actuators : sequence of str
        Active actuators among ``("q1", "q2", "l1", "l2", "l3")``; the active Jacobian must have
        rank 3. Sliders and links are always present (an unactuated slider is passive); a strut
        that is not actuated is absent from the model.
    cond_max : float
        Threshold on cond(J_a) above which a pose is refused as singular.
    """

    def __init__(self, params: Parameters | None = None, actuators=PAPER_CASES["two"],
                 cond_max: float = validation.COND_MAX):
        params = Parameters.paper() if params is None else params
        if not isinstance(params, Parameters):
            raise TypeError(f"params must be a Parameters, got {type(params).__name__}")
        if isinstance(actuators, str):
            actuators = (actuators,)
        acts = tuple(actuators)
        unknown = [a for a in acts if a not in JOINTS]
        if unknown:
            raise ValueError(f"unknown actuator(s) {unknown}; choose among {JOINTS}")
        if len(set(acts)) != len(acts):
            raise ValueError(f"actuators listed twice: {acts}")
        if len(acts) < 3:
            raise ValueError(f"at least 3 actuators are needed for 3 DOF, got {acts}")
        if not (np.isfinite(cond_max) and cond_max > 1):
            raise ValueError(f"cond_max must be a finite number > 1, got {cond_max}")
        self.params = params
        self.actuators = tuple(j for j in JOINTS if j in acts)
        self.cond_max = float(cond_max)
        self.active = np.array([1.0 if j in acts else 0.0 for j in JOINTS])
        present = dict(params.as_dict())
        for i in (1, 2, 3):
            if self.active[1 + i] == 0.0:
                for f in _STRUT_FIELDS[i]:
                    present[f] = 0.0        # an absent strut carries no inertia or weight
        self._theta_geom = params.to_vector()
        self._theta = np.array([present[n] for n in params.as_dict()], dtype=np.float64)

    @classmethod
    def paper_case(cls, case: str, params: Parameters | None = None, **kw) -> "Manipulator":
        """The paper's machines: ``"none"`` (q1, q2, l2), ``"one"`` (+ l1), ``"two"`` (+ l1, l3)."""
        if case not in PAPER_CASES:
            raise ValueError(f"unknown case {case!r}; choose among {tuple(PAPER_CASES)}")
        return cls(params, actuators=PAPER_CASES[case], **kw)

    def __repr__(self):
        return f"Manipulator(actuators={self.actuators})"

    @property
    def theta(self) -> np.ndarray:
        """Parameter vector passed to the kernels, absent struts' inertia set to zero (36,)."""
        return self._theta.copy()

    # -- helpers ----------------------------------------------------------------------------
    def _poses(self, p):
        P, single = validation.as_batch("p", p)
        validation.raise_first("p", P, validation.pose_problems(self.params, P))
        q = np.empty((5, P.shape[1]))
        bsc = np.empty((4, P.shape[1]))
        psc = np.empty((6, P.shape[1]))
        kernels.inverse_kinematics(P, self._theta_geom, q, bsc, psc)
        validation.raise_first("p", P, validation.pose_problems(self.params, P, q))
        return P, single, (q, bsc, psc)

    def _rates(self, name, value, n):
        a, _ = validation.as_batch(name, value)
        return validation.match_batch(name, a, n)

    @staticmethod
    def _out(a, single, shape):
        """(k, N) kernel output -> (N, *shape) or (*shape,) for a single sample."""
        r = np.ascontiguousarray(a.T).reshape((a.shape[1],) + shape)
        return r[0] if single else r

    # -- kinematics -------------------------------------------------------------------------
    def inverse_kinematics(self, p) -> InverseKinematics:
        """Joint coordinates and angles of pose(s) ``p`` (Eqs. 1-8)."""
        P, single, (q, bsc, psc) = self._poses(p)
        beta = np.arctan2(bsc[0::2], bsc[1::2])
        phi = np.arctan2(psc[0::2], psc[1::2])
        return InverseKinematics(self._out(q, single, (5,)), self._out(beta, single, (2,)),
                                 self._out(phi, single, (3,)))

    def jacobian(self, p) -> np.ndarray:
        """Jacobian ``J`` (..., 5, 3) with qdot = J pdot, rows (q1, q2, l1, l2, l3) (Eq. 15)."""
        P, single, _ = self._poses(p)
        J = np.empty((15, P.shape[1]))
        kernels.jacobian(P, self._theta_geom, J)
        validation.check_finite_output("J", P, J)
        return self._out(J, single, (5, 3))

    # -- dynamics ---------------------------------------------------------------------------
    def generalized_forces(self, p, pdot, pddot) -> np.ndarray:
        """Generalized force ``Q`` (..., 3) (N, N, N m), with J_a^T tau_a = Q - Q_ext (Eq. 43)."""
        P, single, _ = self._poses(p)
        n = P.shape[1]
        Pd, Pdd = self._rates("pdot", pdot, n), self._rates("pddot", pddot, n)
        Q = np.empty((3, n))
        kernels.generalized_forces(P, Pd, Pdd, self._theta, Q)
        validation.check_finite_output("Q", P, Q)
        return self._out(Q, single, (3,))

    def mass_matrix(self, p) -> np.ndarray:
        """Mass matrix ``M(p)`` (..., 3, 3) of Q = M pddot + C + G (kg, kg m, kg m^2)."""
        P, single, _ = self._poses(p)
        M = np.empty((9, P.shape[1]))
        kernels.mass_matrix(P, self._theta, M)
        validation.check_finite_output("M", P, M)
        return self._out(M, single, (3, 3))

    def bias_forces(self, p, pdot) -> np.ndarray:
        """Velocity-product forces ``C(p, pdot)`` (..., 3) (N, N, N m)."""
        P, single, _ = self._poses(p)
        Pd = self._rates("pdot", pdot, P.shape[1])
        C = np.empty((3, P.shape[1]))
        kernels.bias_forces(P, Pd, self._theta, C)
        validation.check_finite_output("C", P, C)
        return self._out(C, single, (3,))

    def gravity_forces(self, p) -> np.ndarray:
        """Gravity forces ``G(p)`` (..., 3) (N, N, N m)."""
        P, single, _ = self._poses(p)
        G = np.empty((3, P.shape[1]))
        kernels.gravity_forces(P, self._theta, G)
        validation.check_finite_output("G", P, G)
        return self._out(G, single, (3,))

    def _chain(self, p, pdot, pddot, f_ext):
        P, single, ik = self._poses(p)
        n = P.shape[1]
        Pd, Pdd = self._rates("pdot", pdot, n), self._rates("pddot", pddot, n)
        F = np.zeros((3, n)) if f_ext is None else self._rates("f_ext", f_ext, n)
        tau = np.empty((5, n))
        da = np.empty((1, n))
        cond = np.empty((1, n))
        kernels.full_chain(P, Pd, Pdd, F, self._theta, self.active, tau, da, cond)
        self._check_singular(P, cond[0])
        validation.check_finite_output("tau", P, tau, da)
        tau += 0.0                          # inactive actuators: -0.0 -> 0.0
        return P, Pd, Pdd, single, tau, da

    def _check_singular(self, P, cond_est):
        # cond_est >= cond2(J_a) >= cond_est / sqrt(3): confirm flagged samples exactly
        suspect = np.flatnonzero(~(cond_est <= self.cond_max))
        if suspect.size == 0:
            return
        J = np.empty((15, suspect.size))
        kernels.jacobian(np.ascontiguousarray(P[:, suspect]), self._theta_geom, J)
        Ja = J.T.reshape(-1, 5, 3)[:, self.active > 0, :]
        with np.errstate(all="ignore"):
            c = np.linalg.cond(Ja)
        bad = ~(c <= self.cond_max)
        if bad.any():
            j = int(np.argmax(bad))
            i = int(suspect[j])
            x, y, a = P[:, i]
            reason = f"singular active Jacobian: cond(J_a) = {c[j]:.3g} > {self.cond_max:.3g}"
            raise validation.InvalidSampleError(
                f"invalid pose at sample {i} (p = ({x:.6g}, {y:.6g}, {a:.6g})): {reason}",
                index=i, reason=reason)

    def actuator_forces(self, p, pdot, pddot, f_ext=None) -> np.ndarray:
        """Minimum-norm actuator forces ``tau`` (..., 5) (N), 0 for inactive actuators.

        Solves J_a^T tau_a = Q - Q_ext with the least 2-norm tau_a; ``f_ext`` = (Fx, Fy, Mz)
        at A, ``(3,)`` or ``(N, 3)``.
        """
        _, _, _, single, tau, _ = self._chain(p, pdot, pddot, f_ext)
        return self._out(tau, single, (5,))

    # -- deformation ------------------------------------------------------------------------
    def deformation(self, p, pdot, pddot, f_ext=None) -> Deformation:
        """Strut, joint and platform deformation under the minimum-norm forces (Eqs. 44-49)."""
        P, Pd, Pdd, single, tau, da = self._chain(p, pdot, pddot, f_ext)
        n = P.shape[1]
        u, uJ, U, da2 = (np.empty((3, n)), np.empty((3, n)), np.empty((3, n)), np.empty((1, n)))
        kernels.deformation_kernel(P, Pd, Pdd, tau, self._theta, self.active, u, uJ, U, da2)
        validation.check_finite_output("deformation", P, u, uJ, U, da2)
        return Deformation(self._out(da2, single, ()), self._out(u, single, (3,)), self._out(uJ, single, (3,)),
                           self._out(U, single, (3,)), self._out(tau, single, (5,)))
