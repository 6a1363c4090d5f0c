"""The per-pose fields of the workspace maps and the design sweeps: payload limits, the exact
conditioning, the force distributions' fields and the stiffness model's fields over poses.
"""

from __future__ import annotations

import math

import numpy as np

from ..engine import poses, quantities
from ..engine.batches import CHUNK
from ..forces import chains, family_chains
from ..forces.payload import largest_load
from ..model.machine import JOINTS
from ..stiffness.springs import principal_stiffness


def payload_limits(
    values, slopes, actuators_active, d_alpha_allow, tau_max, direction=+1, joints=JOINTS
):
    """Largest force along ``direction`` X at A per sample and the index of its binding limit.

    ``values`` (N, 1 + n_joints): d_alpha (rad) and tau (N) at no additional load; ``slopes``:
    their change per unit Fx (rad/N, N/N); only d_alpha and the active actuators count
    (``actuators_active`` (n_joints,) bool; ``joints`` the machine's names in order). Returns
    ``(F (N,), names (N,) str)`` from :func:`pkmflex.motion.simulation.largest_load`;
    ``"none"`` where F is infinite.
    """
    keep = np.concatenate([[True], np.asarray(actuators_active, dtype=bool)])
    names = np.array(("d_alpha",) + tuple(joints), dtype=object)[keep]
    c = np.concatenate([[float(d_alpha_allow)], np.asarray(tau_max, dtype=np.float64)])[keep]
    F, which = largest_load(values[:, keep], direction * slopes[:, keep], c)
    return F, np.where(np.isinf(F), "none", names.astype(str)[which])


#: Below this bound on cond(J_a) the closed-form eigenvalues of J_a^T J_a give cond(J_a) to
#: about eps cond^2 < 1e-9 relative; above it, an SVD of J_a.
_GRAM_COND_MAX = 1.0e3


def active_cond(robot, P, cond_gram):
    """2-norm condition number of the active Jacobian at poses P (M, 3).

    ``cond_gram`` (M,): the kernel's Frobenius condition number of N = J_a^T J_a, whose square
    root bounds cond2(J_a) from above. Where that bound is below ``_GRAM_COND_MAX``, cond2(J_a)
    is ``sqrt(lambda_max / lambda_min)`` from the closed-form (trigonometric) eigenvalues of the
    symmetric 3x3 N, vectorized; elsewhere the singular values of J_a (``numpy.linalg``), which
    stay accurate up to the singular poses. Both from the compiled Jacobian.
    """
    m = P.shape[0]
    ks = robot._kernels
    (J,) = ks.empty_outputs("jacobian", m)
    ks.jacobian(np.ascontiguousarray(P.T), robot._theta, J)
    rows = J.reshape(len(robot.joints), 3, m)[robot._active > 0]  # (k, 3, M)
    N = np.einsum("rim,rjm->ijm", rows, rows)
    a, b, c, d, e, f = N[0, 0], N[0, 1], N[0, 2], N[1, 1], N[1, 2], N[2, 2]
    q = (a + d + f) / 3.0
    p = np.sqrt(((a - q) ** 2 + (d - q) ** 2 + (f - q) ** 2 + 2.0 * (b * b + c * c + e * e)) / 6.0)
    with np.errstate(divide="ignore", invalid="ignore"):
        A, D, F = (a - q) / p, (d - q) / p, (f - q) / p
        Bn, Cn, En = b / p, c / p, e / p
        r = 0.5 * (A * (D * F - En * En) - Bn * (Bn * F - En * Cn) + Cn * (Bn * En - D * Cn))
        phi = np.arccos(np.clip(r, -1.0, 1.0)) / 3.0
        big = q + 2.0 * p * np.cos(phi)
        small = q + 2.0 * p * np.cos(phi + 2.0 * math.pi / 3.0)
        cond = np.sqrt(big / small)
    cond = np.where(p == 0.0, 1.0, cond)  # N a multiple of the identity
    hard = ~(np.sqrt(cond_gram) <= _GRAM_COND_MAX) | ~np.isfinite(cond)
    if hard.any():
        cond[hard] = poses.exact_cond(J[:, hard], robot._active)
    return cond


def distribution_fields(robot, P, pdot, pddot, f_ext, strategy, limits, weights=None):
    """Actuator forces and d_alpha under a force distribution at poses where the model is
    defined, and the least force ratio.

    Parameters
    ----------
    robot : Manipulator
    P : (M, 3) array
        Poses (m, m, rad), every one reachable and regular (the map's ``model_valid``).
    pdot, pddot, f_ext : (3,) or (M, 3) array
        Motion and external wrench at A (SI units).
    strategy : {"weighted", "min-deformation", "min-max-force"}
    limits : (n_joints,) array
        Force limits (N), joint order.
    weights : None or (n_joints,) array
        Weights of ``"weighted"`` (1/N^2); None: ``1 / limits^2``.

    Returns
    -------
    tau : (M, n_joints) float
        The distribution's forces (N), 0 for inactive actuators.
    d_alpha : (M,) float
        d_alpha = a0 + b . tau under those forces (rad), Eq. 49.
    ratio : (M,) float
        ``max_j |tau_j| / tau_max_j``: for ``"min-max-force"`` the least over every balancing
        distribution, s*; for ``"min-deformation"`` that of its own forces (at most 1); where
        no distribution fits (both, > 1: infeasible) s*; 0 for ``"weighted"``.
    """
    joints = robot.joints
    n_joints = len(joints)
    _, (lim, wts, code) = chains.row("actuator_forces", strategy, limits, weights, joints)
    m = P.shape[0]
    tau, d_alpha, ratio = np.empty((m, n_joints)), np.empty(m), np.empty(m)
    given = [np.broadcast_to(np.asarray(a, dtype=np.float64), (m, 3)) for a in (pdot, pddot, f_ext)]
    for lo in range(0, m, CHUNK):
        hi = min(m, lo + CHUNK)
        n = hi - lo
        pc, pd, pdd, fe = (np.ascontiguousarray(a[lo:hi].T) for a in (P, *given))
        t, da, c, r = np.empty((n_joints, n)), np.empty((1, n)), np.empty((1, n)), np.empty((1, n))
        if not robot.is_paper_layout:  # the family's redundancy kernel and exact programs
            family_chains.distribute(
                robot._kernels,
                pc,
                pd,
                pdd,
                fe,
                robot._theta,
                robot._active,
                lim,
                wts,
                int(code[0]),
                t,
                da,
                r,
            )
            tau[lo:hi], d_alpha[lo:hi], ratio[lo:hi] = t.T, da[0], r[0]
            continue
        (checks,) = quantities.CHECKS
        chains.forces_chain(
            pc,
            pd,
            pdd,
            fe,
            robot._theta,
            robot._active,
            lim,
            wts,
            code,
            t,
            da,
            c,
            r,
            np.empty((checks.rows, n)),
        )
        tau[lo:hi], d_alpha[lo:hi], ratio[lo:hi] = t.T, da[0], r[0]
    return tau, d_alpha, ratio


def stiffness_fields(robot, P, length=None) -> dict:
    """Principal and coordinate stiffnesses of the stiffness model at regular poses.

    Parameters
    ----------
    robot : Manipulator
        Its parameters' ``k_slider``, ``k_link`` (and the strut chains) set the stiffness.
    P : (M, 3) array
        Poses (m, m, rad) where the model is defined.
    length : float, optional
        Length scale of alpha for the principal stiffnesses (m), default ``params.l0``.

    Returns
    -------
    dict
        ``k_principal`` (3, M) N/m, ascending, ``inf`` for the directions of rigid chains;
        ``k_min`` (M,) N/m, the softest; ``k_x``, ``k_y`` (M,) N/m and ``k_alpha`` (M,) N m/rad,
        ``1 / C_ii`` of the compliance C (inf where C_ii = 0), all from
        :meth:`~pkmflex.Manipulator.principal_stiffness`: ``C = V diag(1 / k) V^T`` in
        ``(x, y, length alpha)``, the rigid directions adding no compliance.
    """

    if P.shape[0] == 0:
        empty = np.empty(0)
        return {
            "k_principal": np.empty((3, 0)),
            "k_min": empty,
            "k_x": empty,
            "k_y": empty,
            "k_alpha": empty,
        }
    res = principal_stiffness(robot, P, length, on_invalid="mask")
    ps = res.value
    k = np.atleast_2d(ps.stiffness)  # (M, m)
    V = ps.directions.reshape(k.shape[0], 3, -1)  # (M, 3, m)
    mm = k.shape[1]
    kp = np.full((3, k.shape[0]), np.inf)
    kp[:mm] = k.T
    kp[:, ~res.valid] = np.nan
    with np.errstate(divide="ignore"):
        diag = np.einsum("mij,mj->im", V**2, 1.0 / k)  # (3, M) compliances, scaled
        kd = 1.0 / diag
    return {
        "k_principal": kp,
        "k_min": kp[0].copy(),
        "k_x": kd[0],
        "k_y": kd[1],
        "k_alpha": kd[2] * ps.length**2,
    }
