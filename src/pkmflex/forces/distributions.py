"""Force distributions over the redundant actuators, and the payload they allow.

With r = n_active - 3 redundant actuators, the forces that balance a motion form an
r-dimensional family ``tau = tau_mn + N lambda`` (N a basis of the null space of ``J_a^T``), and
``d_alpha`` is affine in ``tau`` (Eqs. 45-49), so the redundancy can be spent on the
deformation itself. The strategies (``distribution=``):

- ``"min-norm"``: the least 2-norm (MODEL.md; the default, the paper's);
- ``"weighted"``: the least ``tau^T W tau``, ``tau = W^-1 J_a (J_a^T W^-1 J_a)^-1 (Q - Q_ext)``,
  W = diag(``weights``) (default ``1 / tau_max_j^2``: load in proportion to capacity);
- ``"min-deformation"``: among the balancing tau with ``|tau_j| <= tau_max_j``, the least
  ``|d_alpha|``, ties by the least 2-norm;
- ``"min-max-force"``: the least ``max_j |tau_j| / tau_max_j``, ties by the least 2-norm.

The first two are closed forms and ignore the limits; the last two are the exact solutions of
small linear programs, and a sample where no balancing tau fits within ``tau_max`` is
``"infeasible"`` (raised with its index, or masked). The physics (the minimum-norm forces,
the projector onto the null space, d_alpha affine in tau) comes from the emitted kernel
``pkmflex.engine.kernels.redundancy_chain``; the programs are solved per sample by
:mod:`pkmflex.forces.exact`.

For the maximum payload, ``"optimal"`` is the largest payload for which *some* balancing tau
within the limits keeps ``|d_alpha| <= allow`` (a linear program in the payload and lambda).
``"min-deformation"`` allows the same payload: it keeps the forces within the limits and the
deformation as small as any distribution can.
"""

from __future__ import annotations

import numpy as np

from ..model.errors import shown
from ..model.machine import JOINTS, N_SLIDERS
from ..model.results import ForceFamily
from ..model.study import STUDY
from . import exact

#: The force distributions, by name.
STRATEGIES = ("min-norm", "weighted", "min-deformation", "min-max-force")
#: Distributions of the maximum payload: the strategies and the best any distribution allows.
PAYLOAD_DISTRIBUTIONS = STRATEGIES + ("optimal",)
#: Strategies that keep every force within its limit, and so need the limits.
CONSTRAINED = ("min-deformation", "min-max-force")

#: Default force limit of every actuator (N); an assumption, the paper gives none.
TAU_MAX_DEFAULT = STUDY.tau_max

#: The strategies' codes in the exact solvers (:mod:`pkmflex.forces.exact`).
CODES = {
    "weighted": exact.WEIGHTED,
    "min-deformation": exact.MIN_DEFORMATION,
    "min-max-force": exact.MIN_MAX_FORCE,
}


def check_strategy(distribution, choices=STRATEGIES) -> str:
    """``distribution`` if it is one of ``choices``; a ValueError naming them otherwise."""
    if not (isinstance(distribution, str) and distribution in choices):
        raise ValueError(f"unknown distribution {distribution!r}; choose among {choices}")
    return distribution


def per_joint(name, value, default=None, joints=JOINTS) -> np.ndarray:
    """(n_joints,) positive finite values from one number, n_joints (joint order) or a dict by name.

    Names missing from a dict take ``default`` (an error if there is none); ``joints``: the
    machine's joint names (the paper's by default).
    """
    n_joints = len(joints)
    if type(value) in (float, int) and 0.0 < value < np.inf:  # the common case, quickly
        return np.full(n_joints, float(value))
    if isinstance(value, dict):
        unknown = set(value) - set(joints)
        if unknown:
            raise ValueError(f"unknown actuator(s) in {name}: {sorted(unknown)}")
        missing = [j for j in joints if j not in value]
        if missing and default is None:
            raise ValueError(f"{name} has no value for {missing}")
        try:
            v = np.array([float(value.get(j, default)) for j in joints])
        except (TypeError, ValueError):
            raise ValueError(f"{name} must hold numbers, got {shown(value)}") from None
    else:
        shape_ok = not isinstance(value, (bool, np.bool_, str, bytes)) and (
            np.ndim(value) == 0 or (np.ndim(value) == 1 and np.size(value) in (1, n_joints))
        )
        try:
            v = (
                np.broadcast_to(np.asarray(value, dtype=np.float64), (n_joints,)).copy()
                if shape_ok
                else None
            )
        except (TypeError, ValueError):
            v = None
        if v is None:
            raise ValueError(
                f"{name} must be a number or {n_joints} numbers (joint order), got {shown(value)}"
            )
    if not (np.isfinite(v).all() and (v > 0).all()):
        raise ValueError(f"{name} must be positive and finite, got {v.tolist()}")
    return v


def tau_limits(tau_max, joints=JOINTS) -> np.ndarray:
    """Force limits (n_joints,) (N): None for the default, a number, n_joints numbers or a dict by
    name (``joints``: the machine's joint names)."""
    if tau_max is None:
        return np.full(len(joints), TAU_MAX_DEFAULT)
    return per_joint("tau_max", tau_max, TAU_MAX_DEFAULT, joints)


def settings(distribution, tau_max, weights, joints=JOINTS):
    """The checked settings of a strategy: (name, limits (n_joints,) or None, weights (n_joints,)
    or None).

    ``weights`` only go with ``"weighted"`` (default ``1 / tau_max^2``); the constrained
    strategies need ``tau_max``.
    """
    check_strategy(distribution)
    limits = None if tau_max is None else per_joint("tau_max", tau_max, TAU_MAX_DEFAULT, joints)
    if distribution in CONSTRAINED and limits is None:
        raise ValueError(
            f"distribution {distribution!r} keeps the forces within their limits: give tau_max (N)"
        )
    if weights is not None and distribution != "weighted":
        raise ValueError(f"weights apply to distribution='weighted', not {distribution!r}")
    if distribution == "weighted":
        if weights is None:
            if limits is None:
                raise ValueError(
                    "distribution 'weighted' needs weights or tau_max (the default "
                    "weights are 1 / tau_max^2)"
                )
            weights = 1.0 / limits**2
        else:
            weights = per_joint("weights", weights, None, joints)
    return distribution, limits, weights


# -- the family itself -------------------------------------------------------------------------
def family(robot, o: dict):
    """:class:`~pkmflex.model.results.ForceFamily` from the redundancy kernel's outputs ``o`` (the
    ``"redundancy"`` row: tau, P, a0, b, for one sample or (N, ...)); the basis of the null
    space is the eigenvectors of the projector P with eigenvalue 1 (NaN where masked)."""

    single = np.ndim(o["a0"]) == 0
    tau = np.atleast_2d(o["tau"])
    n = tau.shape[0]
    r = int(np.count_nonzero(robot.active)) - 3
    m = len(robot.active)
    iu = np.triu_indices(m)
    P = np.zeros((n, m, m))
    P[:, iu[0], iu[1]] = np.asarray(o["P"]).reshape(n, iu[0].size)
    P = P + np.triu(P, 1).transpose(0, 2, 1)
    basis = np.full((n, m, r), np.nan)
    ok = np.isfinite(P).all(axis=(1, 2))
    if r and ok.any():
        _, vec = np.linalg.eigh(P[ok])  # ascending: the r eigenvalues 1 last
        basis[ok] = vec[:, :, m - r :]
        basis[ok] *= robot.active[None, :, None] > 0  # exact zeros for inactive actuators
    b = np.zeros((n, m))
    b[:, N_SLIDERS:] = np.asarray(o["b"]).reshape(n, m - N_SLIDERS)  # every machine: 2 sliders
    a0 = np.asarray(o["a0"]).reshape(n)
    if single:
        return ForceFamily(tau[0], basis[0], a0[0], b[0])
    return ForceFamily(tau, basis, a0, b)
