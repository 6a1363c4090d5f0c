"""Forward kinematics: the pose from the actuators' coordinates, for any machine of the family.

The inverse kinematics is closed form (Eqs. 1-8); the forward problem is solved here from it.
With both sliders actuated, ``A`` is the lower intersection of the circles of radius ``L_i``
about ``D_i = (c_i, q_i)`` (the assembly mode of MODEL.md, ``D_i`` above ``A``), and ``alpha``
the root, nearest the guess, of the first active strut's length equation
``u . R(alpha) b = (|u|^2 + |b|^2 - l^2) / 2`` (``u = E_j - A``, ``b`` its platform point):
both in closed form. Gauss-Newton steps on every active coordinate, ``p <- p + J_a^+ (q_a -
q_a(p))`` with the kernels' inverse kinematics and Jacobian, then make the pose exact to
round-off and reconcile a redundant set: a set whose coordinates belong to no pose (their
residual stays above the tolerance) is refused, naming the sample.
"""

from __future__ import annotations

import numpy as np

from ..engine.inputs import real_array

#: Relative residual of the active coordinates (to their scale, m) accepted as one pose.
TOL = 1e-11
#: Gauss-Newton steps at most.
MAX_STEPS = 30


def _first_guess(robot, q, alpha0):
    """(N, 3): ``A`` from the sliders' circles and ``alpha`` from the first active strut."""
    par, desc = robot.params, robot.description
    n = q.shape[0]
    c1, c2, L1, L2 = -par.d / 2, par.d / 2, par.L1, par.L2
    D1 = np.column_stack([np.full(n, c1), q[:, 0]])
    D2 = np.column_stack([np.full(n, c2), q[:, 1]])
    dv = D2 - D1
    dist = np.hypot(dv[:, 0], dv[:, 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        a = (L1**2 - L2**2 + dist**2) / (2 * dist)
        h = np.sqrt(np.maximum(L1**2 - a**2, 0.0))
        mid = D1 + (a / dist)[:, None] * dv
        perp = np.column_stack([dv[:, 1], -dv[:, 0]]) / dist[:, None]
    A = mid + h[:, None] * perp
    below = A[:, 1] <= np.minimum(D1[:, 1], D2[:, 1])
    A = np.where(below[:, None], A, mid - h[:, None] * perp)  # D_i above A
    alpha = np.full(n, float(alpha0))
    struts = [k for k in range(desc.N_STRUTS) if robot.active[desc.N_SLIDERS + k] > 0]
    if struts:
        k = struts[0]
        machine = robot.machine
        b = np.array(machine.struts[k].platform)
        E = machine.upper_joints(q[:, 0], q[:, 1])[k].T  # (N, 2)
        u = E - A
        length = q[:, desc.N_SLIDERS + k]
        K = (np.sum(u * u, 1) + b @ b - length**2) / 2
        cc = u[:, 0] * b[0] + u[:, 1] * b[1]  # coefficient of cos(alpha)
        ss = u[:, 1] * b[0] - u[:, 0] * b[1]  # of sin(alpha)
        r = np.hypot(cc, ss)
        with np.errstate(invalid="ignore", divide="ignore"):
            base = np.arctan2(ss, cc)
            spread = np.arccos(np.clip(K / r, -1.0, 1.0))
        roots = np.stack([base + spread, base - spread])
        roots = (roots - alpha0 + np.pi) % (2 * np.pi) - np.pi + alpha0  # near the guess
        # the root the other active coordinates agree with; where both fit (no redundancy
        # beyond this strut), the one nearest the guess
        act = robot.active > 0
        misfit = []
        for root in roots:
            ik = robot.inverse_kinematics(np.column_stack([A, root]), on_invalid="mask")
            with np.errstate(invalid="ignore"):
                misfit.append(np.abs(ik.value.q[:, act] - q[:, act]).max(axis=1))
        misfit = np.nan_to_num(np.array(misfit), nan=np.inf)
        near = np.abs(roots - alpha0)
        fits = misfit <= 1e-9 * np.maximum(np.abs(q).max(axis=1), 1.0)
        pick = np.where(fits.all(axis=0), np.argmin(near, axis=0), np.argmin(misfit, axis=0))
        alpha = np.where(np.isfinite(roots[0]), roots[pick, np.arange(n)], alpha)
    return np.column_stack([A, alpha])


def forward_kinematics(robot, q, alpha0: float = 0.0):
    """The pose(s) whose active joint coordinates are ``q``.

    Parameters
    ----------
    robot : Manipulator
    q : (n_joints,) or (N, n_joints) array_like
        Joint coordinates in joint order (m); the entries of inactive actuators are ignored.
    alpha0 : float
        The platform angle (rad) the solution is sought near (the strut equation has two roots
        in alpha; the one nearest ``alpha0``).

    Returns
    -------
    (3,) or (N, 3) poses (m, m, rad).

    Raises
    ------
    ValueError
        Naming the first sample whose active coordinates belong to no pose of the model
        (redundant coordinates that disagree, a slider beyond its link's reach), or whose
        steps did not converge.
    """
    n_joints = robot.active.size
    Q = real_array("q", q)
    single = Q.ndim == 1
    Q = np.atleast_2d(Q)
    if Q.ndim != 2 or Q.shape[1] != n_joints:
        raise ValueError(
            f"q must be ({n_joints},) or (N, {n_joints}) in joint order "
            f"{', '.join(robot.joints)}, got the shape {np.shape(q)}"
        )
    if not np.isfinite(Q[:, robot.active > 0]).all():
        i = int(np.argmax(~np.isfinite(Q[:, robot.active > 0]).all(axis=1)))
        raise ValueError(f"q is not finite at sample {i}: {Q[i].tolist()}")
    if robot.active[:2].min() == 0:
        raise ValueError(
            "forward kinematics needs both sliders actuated (a passive slider's position is "
            "not given); actuators: " + ", ".join(robot.actuators)
        )
    act = robot.active > 0
    qa = Q[:, act]
    p = _first_guess(robot, Q, alpha0)
    scale = np.maximum(np.abs(qa).max(axis=1), 1.0)
    polish = 2  # steps after the tolerance is met: quadratic convergence to round-off
    for _ in range(MAX_STEPS):
        ik = robot.inverse_kinematics(p, on_invalid="mask")
        res = qa - ik.value.q[:, act]
        if np.all(np.abs(res).max(axis=1) <= TOL * scale):
            polish -= 1
            if polish < 0:
                break
        J = robot.jacobian(p, on_invalid="mask").value[:, act]
        ok = np.isfinite(J).all(axis=(1, 2)) & np.isfinite(res).all(axis=1)
        step = np.zeros_like(p)
        if ok.any():
            step[ok] = (np.linalg.pinv(J[ok]) @ res[ok][..., None])[..., 0]
        p = np.where(ok[:, None], p + step, np.nan)
    ik = robot.inverse_kinematics(p, on_invalid="mask")
    res = np.abs(qa - ik.value.q[:, act]).max(axis=1)
    bad = ~(res <= TOL * scale)
    if bad.any():
        i = int(np.argmax(bad))
        raise ValueError(
            f"q at sample {i} ({', '.join(f'{j} = {v:.6g}' for j, v in zip(robot.joints, Q[i]))}"
            f" m) belongs to no pose of the model (active coordinates {', '.join(robot.actuators)}"
            f"; residual {res[i]:.3g} m after {MAX_STEPS} steps): a link out of reach, or "
            "redundant coordinates that disagree"
        )
    return p[0] if single else p
