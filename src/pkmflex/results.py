"""Result types of the :class:`~pkmflex.Manipulator` methods that return more than one array."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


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
