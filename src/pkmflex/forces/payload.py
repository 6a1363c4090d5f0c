"""The payload a machine can carry: the largest load within the force and deformation limits.

The load is applied at A, at B or at the platform's centre (:func:`wrench_at_A`); forces and
deformation are affine in it, so the largest one within limits is exact (:func:`largest_load`,
and :func:`payload` under a force distribution that solves a linear program).
"""

from __future__ import annotations

import numpy as np

from ..engine.batches import evaluate
from ..model.errors import shown
from ..model.machine import JOINTS
from . import exact_payload, general
from .family_chains import unpack_projectors

#: Points of the platform at which a payload may act.
APPLICATION_POINTS = ("A", "B", "centre")


def lever(robot, p: np.ndarray, at: str) -> np.ndarray:
    """Vector (N, 2) from A to the point of application (m)."""
    if at not in APPLICATION_POINTS:
        raise ValueError(
            f"point of application must be one of {APPLICATION_POINTS}, got {shown(at)}"
        )
    frac = {"A": 0.0, "B": 1.0, "centre": 0.5}[at]
    l0 = robot.params.l0
    alpha = p[:, 2]
    return frac * l0 * np.column_stack([-np.sin(alpha), np.cos(alpha)])


def wrench_at_A(robot, p, force, at: str = "A") -> np.ndarray:
    """The wrench about A (Fx, Fy, Mz) (N, 3) of a load applied at point ``at`` of the platform.

    Parameters
    ----------
    robot : Manipulator
    p : (N, 3) poses (m, m, rad)
    force : (3,) or (N, 3)
        (Fx, Fy, Mz) applied at ``at`` (N, N, N m); Mz is a pure couple.
    at : {"A", "B", "centre"}
        Point of application; "centre" is the midpoint of A-B.
    """
    p = np.asarray(p, dtype=np.float64)
    F = np.broadcast_to(np.asarray(force, dtype=np.float64), p.shape).copy()
    r = lever(robot, p, at)
    F[:, 2] += r[:, 0] * F[:, 1] - r[:, 1] * F[:, 0]
    return F


def largest_load(offset, slope, limit):
    """Largest ``F >= 0`` with ``|offset_k + slope_k F| <= limit_k`` for every k, per row.

    Parameters
    ----------
    offset, slope : (N, K) values of the limited quantities at no load and their change per
        unit load
    limit : (K,) positive limits

    Returns
    -------
    F : (N,) the largest load; 0 where a quantity is already beyond its limit at no load,
        ``inf`` where no quantity changes with the load
    which : (N,) int, index k of the limit that binds (the first exceeded one where F = 0)
    """
    a, b = np.asarray(offset, dtype=np.float64), np.asarray(slope, dtype=np.float64)
    c = np.asarray(limit, dtype=np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        # |a + b F| reaches c where b F = c sign(b) - a, on the side b moves towards
        f = np.where(b != 0.0, (c - a * np.sign(b)) / np.abs(b), np.inf)
    exceeded = np.abs(a) > c
    f = np.where(exceeded, 0.0, np.maximum(f, 0.0))
    which = np.where(exceeded.any(axis=1), np.argmax(exceeded, axis=1), np.argmin(f, axis=1))
    return f[np.arange(f.shape[0]), which], which


# -- the maximum payload -----------------------------------------------------------------------
def binding_names(mask, fx, joints=JOINTS) -> np.ndarray:
    """(N,) str: the limits of a bit mask (bit 0 d_alpha, bit 1 + j actuator j of ``joints``)
    joined by '+'; ``"none"`` where the payload is unbounded."""
    names = ("d_alpha",) + tuple(joints)
    out = []
    for m, f in zip(np.asarray(mask).tolist(), np.asarray(fx).tolist()):
        parts = [names[k] for k in range(len(names)) if m >> k & 1]
        out.append("none" if (not parts or f == np.inf) else "+".join(parts))
    return np.array(out, dtype=str)


def distributed_payload(
    robot, p, pdot, pddot, f_ext, unit, limits, allow, distribution, progress=None
):
    """Largest multiple F >= 0 of the load ``unit`` (N, 3) on top of ``f_ext`` (N, 3), per
    sample, with a strategy that solves a linear program (``"optimal"``,
    ``"min-deformation"`` or ``"min-max-force"``).

    Returns (F (N,), binding (N,) str). With ``"optimal"`` (and ``"min-deformation"``, which
    allows the same payload) the binding limits are those of the set of r + 1 limits that
    cannot all be met beyond F, joined by '+'; with ``"min-max-force"``, ``"d_alpha"`` or the
    force limits at which no distribution fits any more.
    """
    if distribution == "min-max-force":
        mode = exact_payload.MIN_MAX_PAYLOAD
    else:
        mode = exact_payload.OPTIMAL
    base = evaluate(robot, "redundancy", p, "raise", progress, pdot=pdot, pddot=pddot, f_ext=f_ext)
    loaded = evaluate(
        robot, "redundancy", p, "raise", progress, pdot=pdot, pddot=pddot, f_ext=f_ext + unit
    )
    if not robot.is_paper_layout:
        return _family_payload(robot, base, loaded, limits, allow, distribution)

    def soa(a):
        return np.ascontiguousarray(a.reshape(a.shape[0], -1).T)

    n = base["tau"].shape[0]
    fx, mask = np.empty(n), np.empty(n, dtype=np.int64)
    exact_payload.payload(
        soa(base["tau"]),
        soa(loaded["tau"]),
        soa(base["P"]),
        soa(base["a0"]),
        soa(base["b"]),
        robot.active,
        np.asarray(limits, dtype=np.float64),
        float(allow),
        mode,
        fx,
        mask,
    )
    return fx, binding_names(mask, fx)


def _family_payload(robot, base, loaded, limits, allow, distribution):
    """:func:`distributed_payload` of a machine of the family, by the exact linear program of
    :func:`pkmflex.forces.general.optimal_payload` (any redundancy up to 5)."""
    if distribution == "min-max-force":
        raise ValueError(
            "the payload under 'min-max-force' is computed for the paper's machine only; use "
            "'optimal' (or 'min-deformation', which allows the same payload)"
        )
    act = np.flatnonzero(robot.active > 0)
    r = act.size - 3
    tau0, tau1 = base["tau"], loaded["tau"]
    n = tau0.shape[0]
    n_joints = robot.active.size
    full = unpack_projectors(np.asarray(base["P"]).reshape(n, -1).T, n_joints)
    N = general.null_basis(full[:, act][:, :, act], r)
    b = np.zeros((n, n_joints))
    b[:, n_joints - base["b"].shape[1] :] = base["b"]
    fx, _, mask, _ = general.optimal_payload(
        tau0[:, act],
        tau1[:, act] - tau0[:, act],
        N,
        base["a0"],
        loaded["a0"] - base["a0"],
        b[:, act],
        np.asarray(limits, dtype=np.float64)[act],
        float(allow),
    )
    # bit 1 + k of the k-th active actuator -> bit 1 + its joint index
    joint_mask = mask & 1
    for k, j in enumerate(act.tolist()):
        joint_mask |= ((mask >> (1 + k)) & 1) << (1 + j)
    return fx, binding_names(joint_mask, fx, robot.joints)
