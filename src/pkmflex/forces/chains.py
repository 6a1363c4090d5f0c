"""Force distributions run by the chunk loop: the chains per strategy and their rows in the
table of quantities (:data:`pkmflex.engine.quantities.QUANTITIES`).
"""

from __future__ import annotations

import numpy as np

from ..engine import kernels, quantities
from ..model.machine import JOINTS, N_JOINTS
from . import distributions, exact


def row(method: str, distribution, tau_max, weights, joints=JOINTS):
    """The row of :data:`pkmflex.engine.quantities.QUANTITIES` and its constants for ``method``
    (``"actuator_forces"`` or ``"deformation"``) under a strategy (``joints``: the machine's
    joint names)."""
    name, limits, weights = distributions.settings(distribution, tau_max, weights, joints)
    if name == "min-norm":
        return method, ()
    n = len(joints)
    limits = np.full(n, distributions.TAU_MAX_DEFAULT) if limits is None else limits
    wts = np.ones(n) if weights is None else weights
    return f"{method}:{name}", (limits, wts, np.array([float(distributions.CODES[name])]))


# -- the chains the rows run (kernel, then the per-sample programs) -----------------------------
def forces_chain(
    p, pd, pdd, fext, theta, w, lim, wts, code, out_tau, out_d_alpha, out_cond, out_s, out_checks
):
    """Actuator forces by a strategy over a ``(3, n)`` chunk. ``out_s`` (1, n): the least max
    ratio s*; ``out_checks`` (n_joints + 2, n): the joint coordinates, cos(beta_1), cos(beta_2).

    With five active actuators, one emitted pass
    (:data:`pkmflex.engine.kernels.ONE_PASS_DISTRIBUTIONS`)
    settles almost every sample; the redundancy kernel and :func:`pkmflex.exact.distribute`
    run again only for the samples it leaves (degenerate or infeasible ones). Otherwise the
    redundancy kernel, then :func:`pkmflex.exact.distribute`, and the inverse kinematics for
    the checks.
    """
    n = p.shape[1]
    strategy = int(code[0])
    if np.all(w > 0.0):
        margin = np.empty((1, n))
        kernels.ONE_PASS_DISTRIBUTIONS[strategy](
            p,
            pd,
            pdd,
            fext,
            theta,
            w,
            lim,
            wts,
            out_tau,
            out_d_alpha,
            out_s,
            margin,
            out_cond,
            out_checks,
        )
        rows = np.flatnonzero(~(margin[0] > 0.0))
        if rows.size:
            given = [np.ascontiguousarray(a[:, rows]) for a in (p, pd, pdd, fext)]
            m = rows.size
            t, d, s = np.empty((N_JOINTS, m)), np.empty((1, m)), np.empty((1, m))
            _distribute(*given, theta, w, lim, wts, strategy, t, d, s)
            out_tau[:, rows], out_d_alpha[:, rows], out_s[:, rows] = t, d, s
        return
    _distribute(
        p, pd, pdd, fext, theta, w, lim, wts, strategy, out_tau, out_d_alpha, out_s, out_cond
    )
    q, bsc, psc = kernels.empty_outputs("inverse_kinematics", n)
    kernels.inverse_kinematics(p, theta, q, bsc, psc)
    out_checks[:N_JOINTS], out_checks[N_JOINTS:] = q, bsc[1::2]


def _distribute(
    p, pd, pdd, fext, theta, w, lim, wts, strategy, out_tau, out_d_alpha, out_s, cond=None
):
    """The redundancy kernel, then :func:`pkmflex.exact.distribute` (``cond``: (1, n) for its
    condition number, None to drop it)."""
    n = p.shape[1]
    tau_mn, P, a0, b, cond_new = kernels.empty_outputs("redundancy_chain", n)
    cond = cond_new if cond is None else cond
    kernels.redundancy_chain(p, pd, pdd, fext, theta, w, tau_mn, P, a0, b, cond)
    exact.distribute(tau_mn, P, a0, b, w, lim, wts, strategy, out_tau, out_d_alpha, out_s)


def deformation_chain(
    p,
    pd,
    pdd,
    fext,
    theta,
    w,
    lim,
    wts,
    code,
    out_tau,
    out_u,
    out_u_joint,
    out_U,
    out_d_alpha,
    out_cond,
    out_s,
    out_checks,
):
    """As :func:`forces_chain`, then Eqs. 44-49 at the forces found (the deformation kernel)."""
    forces_chain(
        p,
        pd,
        pdd,
        fext,
        theta,
        w,
        lim,
        wts,
        code,
        out_tau,
        out_d_alpha,  # overwritten below by Eq. 49 at the same forces
        out_cond,
        out_s,
        out_checks,
    )
    kernels.deformation_kernel(
        p, pd, pdd, out_tau, theta, w, out_u, out_u_joint, out_U, out_d_alpha
    )


# actuator_forces and deformation under the other force distributions (chains.row)
_RATIO = quantities.kernel_outputs("weighted_chain", "s")[0]
_DIST_CONSTANTS = ("tau_max", "weights", "strategy")
for _name in distributions.STRATEGIES[1:]:
    _feasible = "s" if _name in distributions.CONSTRAINED else None
    quantities.QUANTITIES[f"actuator_forces:{_name}"] = quantities.Quantity(
        forces_chain,
        ("pdot", "pddot", "f_ext"),
        quantities.kernel_outputs("full_chain", "tau")
        + quantities.CHAIN_TAIL
        + (_RATIO,)
        + quantities.CHECKS,
        "tau",
        uses_active=True,
        constants=_DIST_CONSTANTS,
        singular="cond",
        result=quantities.tau_result,
        keep=("tau",),
        checks=True,
        feasibility=_feasible,
    )
    quantities.QUANTITIES[f"deformation:{_name}"] = quantities.Quantity(
        deformation_chain,
        ("pdot", "pddot", "f_ext"),
        quantities.DEFORMATION_OUTPUTS + quantities.CHAIN_TAIL + (_RATIO,) + quantities.CHECKS,
        "deformation",
        uses_active=True,
        constants=_DIST_CONSTANTS,
        singular="cond",
        result=quantities.deformation_result,
        keep=("tau", "u", "u_joint", "U", "d_alpha"),
        check=quantities.warn_small_deformation,
        checks=True,
        feasibility=_feasible,
    )
