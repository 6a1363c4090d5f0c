"""The force distributions of a machine of the family, run by the chunk loop, and their rows in
its table of quantities.

The family's kernels (``generated/family/struts<n>/``) give, per sample, what every balancing
force distribution needs (the redundancy chain: the minimum-norm forces, the projector onto
null(J_a^T), d_alpha = a0 + b . tau); the programs of the distributions are solved per sample
by :mod:`pkmflex.forces.general` (exact, any redundancy up to 5) and the weighted one in closed
form, ``lam = -(N^T W N)^-1 N^T W tau_mn``. The rows mirror those of the paper's machine
(:mod:`pkmflex.forces.chains`), with the same outputs and checks.
"""

from __future__ import annotations

import functools

import numpy as np

from ..engine import quantities
from . import distributions, general


def unpack_projectors(P, n):
    """(S, n, n) projectors from the kernel's upper triangles ``P`` (n (n + 1) / 2, S)."""
    S = P.shape[1]
    full = np.empty((S, n, n))
    r = 0
    for j in range(n):
        for k in range(j, n):
            full[:, j, k] = full[:, k, j] = P[r]
            r += 1
    return full


def distribute(ks, p, pd, pdd, fext, theta, w, lim, wts, strategy, out_tau, out_d_alpha, out_s):
    """The forces of ``strategy`` (a code of :data:`pkmflex.forces.distributions.CODES`) over
    a ``(3, S)`` chunk, by the redundancy kernel of the kernel set ``ks`` and the exact
    per-sample programs; writes ``out_tau`` (n_joints, S), ``out_d_alpha`` (1, S) (``a0 + b .
    tau``) and ``out_s`` (1, S) (the largest ratio ``|tau_j| / tau_max_j`` of the forces found,
    above 1 only where the solver finds no balancing force within the limits, at most 1
    elsewhere (a force on its limit may exceed it by rounding); 0 for weighted). Returns the
    condition numbers (1, S)."""
    S = p.shape[1]
    tau_mn, P, a0, b, cond = ks.empty_outputs("redundancy_chain", S)
    ks.redundancy_chain(p, pd, pdd, fext, theta, w, tau_mn, P, a0, b, cond)
    n = tau_mn.shape[0]
    act = np.flatnonzero(w > 0.0)
    na, r = act.size, act.size - 3
    full = unpack_projectors(P, n)[:, act][:, :, act]
    tmn = np.ascontiguousarray(tau_mn[act].T)
    b_all = np.zeros((S, n))
    b_all[:, n - b.shape[0] :] = b.T
    ba = np.ascontiguousarray(b_all[:, act])
    tau = np.full((S, na), np.nan)
    # the solver's verdict: within the limits (forces on a limit may exceed it by rounding)
    infeasible = np.zeros(S, dtype=bool)
    ok = np.isfinite(full).all(axis=(1, 2)) & np.isfinite(tmn).all(axis=1)
    ok &= np.isfinite(ba).all(axis=1) & np.isfinite(a0[0])
    idx = np.flatnonzero(ok)
    if idx.size:
        N = _basis(full[idx], r)
        t0 = tmn[idx]
        if strategy == distributions.CODES["weighted"]:
            W = wts[act]
            NW = N * W[None, :, None]
            A = np.einsum("sjr,sjq->srq", NW, N)
            rhs = np.einsum("sjr,sj->sr", NW, t0)
            lam = -np.linalg.solve(A, rhs[..., None])[..., 0] if r else np.zeros((idx.size, 0))
            tau[idx] = t0 + np.einsum("sjr,sr->sj", N, lam)
        elif strategy == distributions.CODES["min-deformation"]:
            tau[idx], status = general.min_deformation(t0, N, a0[0, idx], ba[idx], lim[act])
            infeasible[idx] = status == general.INFEASIBLE
        else:
            tau[idx], _, status = general.min_max_force(t0, N, lim[act])
            infeasible[idx] = status == general.INFEASIBLE
    out_tau[:] = 0.0
    out_tau[act] = tau.T
    out_d_alpha[0] = a0[0] + np.einsum("sj,sj->s", ba, tau)
    with np.errstate(invalid="ignore"):
        ratio = np.max(np.abs(tau) / lim[act], axis=1)
        ratio = np.where(infeasible, ratio, np.minimum(ratio, 1.0))
    out_s[0] = 0.0 if strategy == distributions.CODES["weighted"] else ratio
    return cond


def _basis(P, r):
    """Orthonormal bases (S, n_a, r) of the projectors ``P`` (S, n_a, n_a) of rank r, NaN for
    a sample whose P is not one (rounding at a near-singular J_a, refused there by the
    checks)."""
    try:
        return general.null_basis(P, r)
    except ValueError:
        out = np.full(P.shape[:2] + (r,), np.nan)
        for i in range(P.shape[0]):
            try:
                out[i] = general.null_basis(P[i], r)
            except ValueError:
                pass
        return out


def forces_chain(
    ks, p, pd, pdd, fext, theta, w, lim, wts, code, out_tau, out_d_alpha, out_cond, out_s, out_q
):
    """Actuator forces by a strategy over a ``(3, S)`` chunk (the family's twin of
    :func:`pkmflex.forces.chains.forces_chain`); ``out_q`` (n_joints + 2, S): the joint
    coordinates, cos(beta_1), cos(beta_2), for the pose checks."""
    out_cond[:] = distribute(
        ks, p, pd, pdd, fext, theta, w, lim, wts, int(code[0]), out_tau, out_d_alpha, out_s
    )
    q, bsc, _ = ks.empty_outputs("inverse_kinematics", p.shape[1])
    ks.inverse_kinematics(p, theta, q, bsc, _)
    n = q.shape[0]
    out_q[:n], out_q[n:] = q, bsc[1::2]


def deformation_chain(
    ks,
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
    out_q,
):
    """As :func:`forces_chain`, then Eqs. 44-49 at the forces found (the deformation kernel)."""
    forces_chain(
        ks, p, pd, pdd, fext, theta, w, lim, wts, code, out_tau, out_d_alpha, out_cond, out_s, out_q
    )
    ks.deformation_kernel(p, pd, pdd, out_tau, theta, w, out_u, out_u_joint, out_U, out_d_alpha)


def distribution_rows(ks) -> dict:
    """The rows of the force distributions beyond min-norm for the family's machines with the
    kernels ``ks`` (:func:`pkmflex.engine.kernels.family`), keyed as in
    :data:`pkmflex.engine.quantities.QUANTITIES`."""
    desc = ks.description
    n = desc.N_JOINTS
    table = {}

    def outs(kernel, *names):
        return quantities.kernel_outputs(kernel, *names, desc=desc)

    tail = outs("full_chain", "d_alpha", "cond")
    ratio = quantities.Output("s", 1, ())
    checks = (quantities.Output("checks", n + 2, (n + 2,)),)
    constants = ("tau_max", "weights", "strategy")
    for name in distributions.STRATEGIES[1:]:
        feasible = "s" if name in distributions.CONSTRAINED else None
        table[f"actuator_forces:{name}"] = quantities.Quantity(
            functools.partial(forces_chain, ks),
            ("pdot", "pddot", "f_ext"),
            outs("full_chain", "tau") + tail + (ratio,) + checks,
            "tau",
            uses_active=True,
            constants=constants,
            singular="cond",
            result=quantities.tau_result,
            keep=("tau",),
            checks=True,
            feasibility=feasible,
        )
        table[f"deformation:{name}"] = quantities.Quantity(
            functools.partial(deformation_chain, ks),
            ("pdot", "pddot", "f_ext"),
            outs("deformation_chain", "tau", "u", "u_joint", "U") + tail + (ratio,) + checks,
            "deformation",
            uses_active=True,
            constants=constants,
            singular="cond",
            result=quantities.deformation_result,
            keep=("tau", "u", "u_joint", "U", "d_alpha"),
            check=quantities.warn_small_deformation,
            checks=True,
            feasibility=feasible,
        )
    return table
