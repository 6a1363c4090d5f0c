"""Result types of the :class:`~pkmflex.Manipulator` methods that return more than one array.

Shapes write ``n_joints`` for the machine's joint count (:data:`pkmflex.model.machine.N_JOINTS`,
5 on the paper's machine: q1, q2, l1, l2, l3)."""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np


def summary_repr(result) -> str:
    """A result's repr in one short line: each array field as its shape and the range of its
    finite values (and the count of the others), every other field as its own repr.

    ``print(result)`` of a million samples is then a line, not the arrays."""
    parts = []
    for f in fields(result):
        if not f.repr:
            continue
        value = getattr(result, f.name)
        text = _array_summary(value) if isinstance(value, np.ndarray) else repr(value)
        parts.append(f"{f.name}={text}")
    return f"{type(result).__name__}({', '.join(parts)})"


def _array_summary(a: np.ndarray) -> str:
    shape = "(" + ", ".join(map(str, a.shape)) + ("," if a.ndim == 1 else "") + ")"
    if a.dtype.kind not in "biuf" or a.size == 0:
        return f"<{shape} {a.dtype}>"
    ok = a[np.isfinite(a)]
    if a.ndim == 0:
        return f"{float(a):.6g}"
    text = f"<{shape} in [{ok.min():.4g}, {ok.max():.4g}]" if ok.size else f"<{shape}"
    if ok.size < a.size:
        text += f", {a.size - ok.size} not finite"
    return text + ">"


@dataclass(frozen=True)
class InverseKinematics:
    """Inverse kinematics of a pose (Eqs. 1-8).

    q : (..., n_joints) joint coordinates (q1, q2, l1, l2, l3) (m)
    beta : (..., 2) link angles beta_1, beta_2 from the vertical (rad)
    phi : (..., 3) strut angles phi_1..phi_3 from the vertical (rad)
    """

    __repr__ = summary_repr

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
    tau : (..., n_joints) actuator forces used (N)
    """

    __repr__ = summary_repr

    d_alpha: np.ndarray
    u: np.ndarray
    u_joint: np.ndarray
    U: np.ndarray
    tau: np.ndarray


@dataclass(frozen=True)
class Deflection:
    """Deflection of the platform under the stiffness model (MODEL.md, "Stiffness").

    dp : (..., 3) displacement of the platform (dx, dy, d_alpha) (m, m, rad) at A, the springs
        taking up the load Q - Q_ext: ``dp = C (Q_ext - Q)``
    tau : (..., n_joints) actuator forces (N), joint order, 0 for inactive actuators: the
        forces of the slider drives and of the strut chains (positive pushes a slider up, a
        strut longer)
    link_force : (..., 2) tensions of the links A-D_1, A-D_2 (N)
    slider_deviation : (..., 2) actual minus commanded slider positions (m)
    """

    __repr__ = summary_repr

    dp: np.ndarray
    tau: np.ndarray
    link_force: np.ndarray
    slider_deviation: np.ndarray


@dataclass(frozen=True)
class PrincipalStiffness:
    """Principal stiffnesses of the finite part of the Cartesian stiffness.

    In the coordinates ``(x, y, length * alpha)`` (m), conjugate to ``(Fx, Fy, Mz / length)``
    (N), so every stiffness is in N/m; a direction ``(0, 0, 1)`` of stiffness ``k`` is a
    rotational stiffness ``k length^2`` (N m/rad).

    stiffness : (..., m) principal stiffnesses (N/m), ascending (softest first); m = 3 minus the
        number of rigid chains (actuated sliders with rigid drive and link)
    directions : (..., 3, m) unit vectors, column j the direction of ``stiffness[..., j]``
    length : the length scale of alpha (m)
    """

    __repr__ = summary_repr

    stiffness: np.ndarray
    directions: np.ndarray
    length: float


@dataclass(frozen=True)
class ForceFamily:
    """Every force distribution that balances a motion (MODEL.md, "Force distributions").

    With r = n_active - 3 redundant actuators the balancing forces are
    ``tau = tau_min_norm + null_space @ lam`` for every ``lam`` (r,) (N), all with the same
    ``J_a^T tau``, and the angular deformation under them is ``d_alpha = a0 + b . tau``
    (Eq. 49).

    tau_min_norm : (..., n_joints) minimum-norm forces (N), joint order, 0 for inactive actuators
    null_space : (..., 5, r) an orthonormal basis of null(J_a^T) (joint order; rows of inactive
        actuators 0); any basis: its signs and rotation within the null space are not fixed
    a0 : (...,) d_alpha at tau = 0 (rad)
    b : (..., n_joints) d d_alpha / d tau_j (rad/N); 0 for the sliders
    """

    __repr__ = summary_repr

    tau_min_norm: np.ndarray
    null_space: np.ndarray
    a0: np.ndarray
    b: np.ndarray

    def tau(self, lam) -> np.ndarray:
        """Balancing forces (..., n_joints) (N) for ``lam`` (..., r) (N)."""
        return self.tau_min_norm + np.einsum("...jr,...r->...j", self.null_space, lam)

    def d_alpha(self, tau) -> np.ndarray:
        """Angular deformation (...,) (rad) under forces ``tau`` (..., n_joints) (N) of this
        family."""
        return self.a0 + np.einsum("...j,...j->...", self.b, tau)


@dataclass(frozen=True)
class Modes:
    """Natural frequencies and mode shapes of the elastic model about a pose (MODEL.md,
    "Vibration").

    hz : (..., k) natural frequencies (Hz), ascending; k = 5 minus the number of rigid elements
        (drives of actuated sliders, links): 1 with the paper's rigid drives and links
    modes : (..., n, k) mass-normalized mode shapes (``modes^T M modes = I``, M the consistent
        mass), column j that of ``hz[..., j]``, rows named by ``coordinates`` (m, m, rad, m, m);
        the largest entry of each is positive
    coordinates : the names of the rows: ``dx``, ``dy``, ``d_alpha`` and ``s1``, ``s2`` for
        each slider whose deviation is not held at zero by a rigid drive
    """

    __repr__ = summary_repr

    hz: np.ndarray
    modes: np.ndarray
    coordinates: tuple


@dataclass(frozen=True)
class ElasticResponse:
    """The elastic model's deflection along a motion, dynamic and quasi-static (MODEL.md,
    "Vibration").

    t : (N,) sample times (s)
    dp : (N, 3) the platform's dynamic deflection (dx, dy, d_alpha) (m, m, rad)
    slider_deviation : (N, 2) the sliders' dynamic deviations s1, s2 (m)
    dp_quasi_static : (N, 3) the stiffness model's deflection at each sample, ``C (Q_ext - Q)``
    d_alpha_paper : (N,) the paper's Eq. 49 d_alpha under the force distribution (rad)
    lowest_hz : (N,) the lowest natural frequency at each sample (Hz)
    amplification : (3,) max |dp| / max |dp_quasi_static| per coordinate (NaN where the
        quasi-static one is 0: a coordinate the rigid elements hold)
    damping : the modal damping ratio
    distribution : the force distribution of ``d_alpha_paper``
    """

    __repr__ = summary_repr

    t: np.ndarray
    dp: np.ndarray
    slider_deviation: np.ndarray
    dp_quasi_static: np.ndarray
    d_alpha_paper: np.ndarray
    lowest_hz: np.ndarray
    amplification: np.ndarray
    damping: float
    distribution: str
