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
``pkmflex.kernels.redundancy_chain``; the programs are solved per sample by
:mod:`pkmflex.lpsolve`.

For the maximum payload, ``"optimal"`` is the largest payload for which *some* balancing tau
within the limits keeps ``|d_alpha| <= allow`` (a linear program in the payload and lambda).
``"min-deformation"`` allows the same payload: it keeps the forces within the limits and the
deformation as small as any distribution can.
"""

from __future__ import annotations

import numpy as np

from . import kernels, lpsolve
from .paper import STUDY

JOINTS = ("q1", "q2", "l1", "l2", "l3")

#: The force distributions, by name.
STRATEGIES = ("min-norm", "weighted", "min-deformation", "min-max-force")
#: Distributions of the maximum payload: the strategies and the best any distribution allows.
PAYLOAD_DISTRIBUTIONS = STRATEGIES + ("optimal",)
#: Strategies that keep every force within its limit, and so need the limits.
CONSTRAINED = ("min-deformation", "min-max-force")

#: Default force limit of every actuator (N); an assumption, the paper gives none.
TAU_MAX_DEFAULT = STUDY.tau_max

_CODES = {
    "weighted": lpsolve.WEIGHTED,
    "min-deformation": lpsolve.MIN_DEFORMATION,
    "min-max-force": lpsolve.MIN_MAX_FORCE,
}


def check_strategy(distribution, choices=STRATEGIES) -> str:
    """``distribution`` if it is one of ``choices``; a ValueError naming them otherwise."""
    if not (isinstance(distribution, str) and distribution in choices):
        raise ValueError(f"unknown distribution {distribution!r}; choose among {choices}")
    return distribution


def per_joint(name, value, default=None) -> np.ndarray:
    """(5,) positive finite values from one number, five (joint order) or a dict by name.

    Names missing from a dict take ``default`` (an error if there is none).
    """
    if type(value) in (float, int) and 0.0 < value < np.inf:  # the common case, quickly
        return np.full(5, float(value))
    if isinstance(value, dict):
        unknown = set(value) - set(JOINTS)
        if unknown:
            raise ValueError(f"unknown actuator(s) in {name}: {sorted(unknown)}")
        missing = [j for j in JOINTS if j not in value]
        if missing and default is None:
            raise ValueError(f"{name} has no value for {missing}")
        try:
            v = np.array([float(value.get(j, default)) for j in JOINTS])
        except (TypeError, ValueError):
            raise ValueError(f"{name} must hold numbers, got {value!r}") from None
    else:
        shape_ok = not isinstance(value, (bool, np.bool_, str, bytes)) and (
            np.ndim(value) == 0 or (np.ndim(value) == 1 and np.size(value) in (1, 5))
        )
        try:
            v = (
                np.broadcast_to(np.asarray(value, dtype=np.float64), (5,)).copy()
                if shape_ok
                else None
            )
        except (TypeError, ValueError):
            v = None
        if v is None:
            raise ValueError(f"{name} must be a number or 5 numbers (joint order), got {value!r}")
    if not (np.isfinite(v).all() and (v > 0).all()):
        raise ValueError(f"{name} must be positive and finite, got {v.tolist()}")
    return v


def tau_limits(tau_max) -> np.ndarray:
    """Force limits (5,) (N): None for the default, a number, 5 numbers or a dict by name."""
    if tau_max is None:
        return np.full(5, TAU_MAX_DEFAULT)
    return per_joint("tau_max", tau_max, TAU_MAX_DEFAULT)


def settings(distribution, tau_max, weights):
    """The checked settings of a strategy: (name, limits (5,) or None, weights (5,) or None).

    ``weights`` only go with ``"weighted"`` (default ``1 / tau_max^2``); the constrained
    strategies need ``tau_max``.
    """
    check_strategy(distribution)
    limits = None if tau_max is None else per_joint("tau_max", tau_max, TAU_MAX_DEFAULT)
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
            weights = per_joint("weights", weights)
    return distribution, limits, weights


def row(method: str, distribution, tau_max, weights):
    """The row of :data:`pkmflex.quantities.QUANTITIES` and its constants for ``method``
    (``"actuator_forces"`` or ``"deformation"``) under a strategy."""
    name, limits, weights = settings(distribution, tau_max, weights)
    if name == "min-norm":
        return method, ()
    limits = np.full(5, TAU_MAX_DEFAULT) if limits is None else limits
    wts = np.ones(5) if weights is None else weights
    return f"{method}:{name}", (limits, wts, np.array([float(_CODES[name])]))


# -- the chains the rows run (kernel, then the per-sample programs) -----------------------------
def forces_chain(
    p, pd, pdd, fext, theta, w, lim, wts, code, out_tau, out_d_alpha, out_cond, out_s, out_checks
):
    """Actuator forces by a strategy over a ``(3, n)`` chunk. ``out_s`` (1, n): the least max
    ratio s*; ``out_checks`` (7, n): q1, q2, l1, l2, l3, cos(beta_1), cos(beta_2).

    With five active actuators, one emitted pass (:data:`pkmflex.kernels.ONE_PASS_DISTRIBUTIONS`)
    settles almost every sample; the redundancy kernel and :func:`pkmflex.lpsolve.distribute`
    run again only for the samples it leaves (degenerate or infeasible ones). Otherwise the
    redundancy kernel, then :func:`pkmflex.lpsolve.distribute`, and the inverse kinematics for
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
            t, d, s = np.empty((5, rows.size)), np.empty((1, rows.size)), np.empty((1, rows.size))
            _distribute(*given, theta, w, lim, wts, strategy, t, d, s)
            out_tau[:, rows], out_d_alpha[:, rows], out_s[:, rows] = t, d, s
        return
    _distribute(
        p, pd, pdd, fext, theta, w, lim, wts, strategy, out_tau, out_d_alpha, out_s, out_cond
    )
    q, bsc, psc = np.empty((5, n)), np.empty((4, n)), np.empty((6, n))
    kernels.inverse_kinematics(p, theta, q, bsc, psc)
    out_checks[:5], out_checks[5:] = q, bsc[1::2]


def _distribute(
    p, pd, pdd, fext, theta, w, lim, wts, strategy, out_tau, out_d_alpha, out_s, cond=None
):
    """The redundancy kernel, then :func:`pkmflex.lpsolve.distribute` (``cond``: (1, n) for its
    condition number, None to drop it)."""
    n = p.shape[1]
    tau_mn, P, a0, b = np.empty((5, n)), np.empty((15, n)), np.empty((1, n)), np.empty((3, n))
    cond = np.empty((1, n)) if cond is None else cond
    kernels.redundancy_chain(p, pd, pdd, fext, theta, w, tau_mn, P, a0, b, cond)
    lpsolve.distribute(tau_mn, P, a0, b, w, lim, wts, strategy, out_tau, out_d_alpha, out_s)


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


# -- the maximum payload -----------------------------------------------------------------------
def binding_names(mask, fx) -> np.ndarray:
    """(N,) str: the limits of a bit mask (bit 0 d_alpha, bit 1 + j actuator j) joined by '+';
    ``"none"`` where the payload is unbounded."""
    names = ("d_alpha",) + JOINTS
    out = []
    for m, f in zip(np.asarray(mask).tolist(), np.asarray(fx).tolist()):
        parts = [names[k] for k in range(6) if m >> k & 1]
        out.append("none" if (not parts or f == np.inf) else "+".join(parts))
    return np.array(out, dtype=str)


def payload(robot, p, pdot, pddot, f_ext, unit, limits, allow, distribution, progress=None):
    """Largest multiple F >= 0 of the load ``unit`` (N, 3) on top of ``f_ext`` (N, 3), per
    sample, with a strategy that solves a linear program (``"optimal"``,
    ``"min-deformation"`` or ``"min-max-force"``).

    Returns (F (N,), binding (N,) str). With ``"optimal"`` (and ``"min-deformation"``, which
    allows the same payload) the binding limits are those of the set of r + 1 limits that
    cannot all be met beyond F, joined by '+'; with ``"min-max-force"``, ``"d_alpha"`` or the
    force limits at which no distribution fits any more.
    """
    from .batches import evaluate

    mode = lpsolve.MIN_MAX_PAYLOAD if distribution == "min-max-force" else lpsolve.OPTIMAL
    base = evaluate(robot, "redundancy", p, "raise", progress, pdot=pdot, pddot=pddot, f_ext=f_ext)
    loaded = evaluate(
        robot, "redundancy", p, "raise", progress, pdot=pdot, pddot=pddot, f_ext=f_ext + unit
    )

    def soa(a):
        return np.ascontiguousarray(a.reshape(a.shape[0], -1).T)

    n = base["tau"].shape[0]
    fx, mask = np.empty(n), np.empty(n, dtype=np.int64)
    lpsolve.payload(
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


# -- the family itself -------------------------------------------------------------------------
def family(robot, o: dict):
    """:class:`~pkmflex.results.ForceFamily` from the redundancy kernel's outputs ``o`` (the
    ``"redundancy"`` row: tau, P, a0, b, for one sample or (N, ...)); the basis of the null
    space is the eigenvectors of the projector P with eigenvalue 1 (NaN where masked)."""
    from .results import ForceFamily

    single = np.ndim(o["a0"]) == 0
    tau = np.atleast_2d(o["tau"])
    n = tau.shape[0]
    r = int(np.count_nonzero(robot.active)) - 3
    iu = np.triu_indices(5)
    P = np.zeros((n, 5, 5))
    P[:, iu[0], iu[1]] = np.asarray(o["P"]).reshape(n, 15)
    P = P + np.triu(P, 1).transpose(0, 2, 1)
    basis = np.full((n, 5, r), np.nan)
    ok = np.isfinite(P).all(axis=(1, 2))
    if r and ok.any():
        _, vec = np.linalg.eigh(P[ok])  # ascending: the r eigenvalues 1 last
        basis[ok] = vec[:, :, 5 - r :]
        basis[ok] *= robot.active[None, :, None] > 0  # exact zeros for inactive actuators
    b = np.zeros((n, 5))
    b[:, 2:] = np.asarray(o["b"]).reshape(n, 3)
    a0 = np.asarray(o["a0"]).reshape(n)
    if single:
        return ForceFamily(tau[0], basis[0], a0[0], b[0])
    return ForceFamily(tau, basis, a0, b)
