"""The integrator of :func:`pkmflex.motion.integration.integrate`: the forces along the
integration, the batched forward dynamics with the workspace's edges, and the two schemes.

- :class:`ForceSignal`: the actuator forces or the external wrench, as a constant, samples on
  the output times (linear in between) or a callable ``f(t, p, pdot)`` (a controller);
- :class:`BatchDynamics`: ``pddot = M^-1 (J_a^T tau_a + Q_ext - C - G)`` of a batch of states
  through the compiled kernel of :meth:`Manipulator.forward_dynamics`, with the cheap validity
  test and the diagnosis of a stop; :class:`WorkspaceMargins`: the signed distances to the
  workspace's edges, the terminal events of ``solve_ivp``;
- :func:`solve_adaptive`: one trajectory through ``scipy.integrate.solve_ivp``;
  :func:`rk4_batch`: a batch with the fixed-step classical Runge-Kutta scheme, each stage one
  call of the kernel over the batch; :func:`threads_for`: Numba's threads for a batch.
"""

from __future__ import annotations

import math
from contextlib import contextmanager

import numpy as np

from ..engine import inputs, optional, poses
from ..model import errors
from ..robot.manipulator import Manipulator

#: Batches smaller than this run on one thread: waking the thread pool costs more than the work.
SERIAL_BELOW = 4096

#: Check names, in the order of the margins of :class:`WorkspaceMargins`, as in :data:`REASONS`:
#: the reach of both links, then every strut's length.
_REACH_REASONS = (poses.UNREACHABLE, poses.UNREACHABLE)
_COLUMN_REASONS = (poses.OFF_COLUMN,) * 4


class IntegrationError(ValueError):
    """A force callable returned something that cannot drive the integration."""


# -- the forces along the integration ---------------------------------------------------------
class ForceSignal:
    """Forces (``tau``, width 5) or a wrench (``f_ext``, width 3) along the integration.

    A constant ``(width,)``; samples on the output times ``(N, width)`` (every trajectory) or
    ``(M, N, width)`` (one series per trajectory), linear between the samples; or a callable
    ``f(t, p, pdot)`` returning ``(width,)``. For a batch of M the callable gets the states of
    the m trajectories still running, ``(m, 3)`` in their order, and returns ``(width,)``,
    ``(m, width)`` or ``(M, width)`` (one row per trajectory: the running ones' are used).
    """

    def __init__(self, name, value, t, m, width, single, robot):
        self.name, self.width, self.t, self.m, self.single = name, width, t, m, single
        self.inactive = (robot.active == 0.0) if width == robot.active.size else None
        self.robot = robot
        n = t.shape[0]
        if value is None:
            value = np.zeros(width)
        if callable(value):
            self.kind, self.fn = "callable", value
            return
        a = inputs.real_array(name, value)
        shapes = [(width,), (n, width)] + ([] if single else [(m, n, width)])
        if a.shape not in shapes:
            want = " or ".join(str(s) for s in shapes)
            raise ValueError(
                f"{name} must have shape {want} (sampled on t, {n} times), got {a.shape}"
            )
        a = np.asarray(a, dtype=np.float64)
        flat = a.reshape(-1, width)
        bad = ~np.isfinite(flat).all(axis=1)
        if bad.any():
            i = int(np.argmax(bad))
            where = f"sample {i}" if a.ndim < 3 else f"trajectory {i // n}, sample {i % n}"
            raise ValueError(f"{name} is not finite at {where}: {flat[i].tolist()}")
        self._check_inactive(
            flat, lambda i: f"sample {i}" if a.ndim < 3 else f"trajectory {i // n}, sample {i % n}"
        )
        self.kind = {1: "const", 2: "shared", 3: "each"}[a.ndim]
        self.a = a

    def _check_inactive(self, flat, where):
        if self.inactive is None or not self.inactive.any():
            return
        bad = (flat[:, self.inactive] != 0.0).any(axis=1)
        if bad.any():
            i = int(np.argmax(bad))
            names = [j for j, off in zip(self.robot.joints, self.inactive) if off]
            k = int(np.argmax(flat[i, self.inactive] != 0.0))
            raise ValueError(
                f"{self.name} gives {flat[i, self.inactive][k]:.6g} N to the "
                f"inactive actuator {names[k]} at {where(i)}; an inactive "
                f"actuator carries no force (active: "
                f"{', '.join(self.robot.actuators)})"
            )

    def at(self, t, P, V, idx):
        """Values (width, len(idx)) at time ``t`` for trajectories ``idx`` in state P, V (3, m)."""
        m = idx.shape[0]
        if self.kind == "const":
            return np.repeat(self.a[:, None], m, axis=1)
        if self.kind == "callable":
            return self._call(t, P, V, m, idx)
        k = min(max(int(np.searchsorted(self.t, t, side="right")) - 1, 0), self.t.shape[0] - 2)
        w = (t - self.t[k]) / (self.t[k + 1] - self.t[k])
        if self.kind == "shared":
            row = (1.0 - w) * self.a[k] + w * self.a[k + 1]
            return np.repeat(row[:, None], m, axis=1)
        rows = (1.0 - w) * self.a[idx, k] + w * self.a[idx, k + 1]
        return np.ascontiguousarray(rows.T)

    def _call(self, t, P, V, m, idx):
        if self.single:
            out = self.fn(float(t), P[:, 0].copy(), V[:, 0].copy())
        else:
            out = self.fn(float(t), np.ascontiguousarray(P.T), np.ascontiguousarray(V.T))
        try:
            a = np.asarray(out, dtype=np.float64)
        except (TypeError, ValueError):
            raise IntegrationError(
                f"{self.name}(t, p, pdot) returned {type(out).__name__}, "
                f"not an array of numbers, at t = {t:.9g} s"
            ) from None
        ok = [(self.width,)] + ([] if self.single else [(m, self.width), (self.m, self.width)])
        if a.shape not in ok:
            want = " or ".join(dict.fromkeys(str(s) for s in ok))
            raise IntegrationError(
                f"{self.name}(t, p, pdot) returned shape {a.shape} at "
                f"t = {t:.9g} s; expected {want}"
            )
        rows = a.reshape(-1, self.width)
        if rows.shape[0] == self.m != m:  # one row per trajectory: the running ones
            rows = rows[idx]
        if not np.isfinite(rows).all():
            raise IntegrationError(
                f"{self.name}(t, p, pdot) returned a non-finite value at "
                f"t = {t:.9g} s: {a.tolist()}"
            )
        self._check_inactive(
            rows, lambda i: f"t = {t:.9g} s" + ("" if self.single else f", trajectory {i}")
        )
        if rows.shape[0] == 1:
            return np.repeat(rows[0][:, None], m, axis=1)
        return np.ascontiguousarray(rows.T)


@contextmanager
def threads_for(m):
    """One Numba thread for small batches, the whole pool otherwise."""
    import numba

    before = numba.get_num_threads()
    try:
        if m < SERIAL_BELOW:
            numba.set_num_threads(1)
        yield
    finally:
        numba.set_num_threads(before)


# -- the dynamics and the workspace ------------------------------------------------------------
class BatchDynamics:
    """pddot of a batch (3, m) through the compiled kernel, with the cheap validity test."""

    def __init__(self, robot: Manipulator, tau: ForceSignal, f_ext: ForceSignal):
        self.robot, self.tau, self.f_ext = robot, tau, f_ext
        self.theta, self.w = robot._theta, robot._active
        self.kernels = robot._kernels  # the machine's own
        self.cond_max = robot.cond_max
        self.columns = robot.check_columns
        self.nfev = 0
        self.refusals = {}

    def forces(self, t, P, V, idx):
        """(tau (n_joints, m), f_ext (3, m)) at time t for the trajectories ``idx`` in state P, V.

        A force callable that raises :class:`~pkmflex.InvalidSampleError` (a controller asked
        about a state it cannot handle, e.g. a trial stage of an adaptive step beyond the
        workspace) refuses that state: its forces are NaN, and the reason is kept for the
        diagnosis. The error's ``index`` names the refused sample of a batch.
        """
        try:
            return self.tau.at(t, P, V, idx), self.f_ext.at(t, P, V, idx)
        except errors.InvalidSampleError:
            pass
        m = P.shape[1]
        T, F = np.full((self.robot.active.size, m), np.nan), np.full((3, m), np.nan)
        sel = np.arange(m)
        while sel.size:
            try:
                T[:, sel] = self.tau.at(t, P[:, sel], V[:, sel], idx[sel])
                F[:, sel] = self.f_ext.at(t, P[:, sel], V[:, sel], idx[sel])
                break
            except errors.InvalidSampleError as exc:
                j = exc.index
                gone = sel[j : j + 1] if isinstance(j, int) and 0 <= j < sel.size else sel
                text = str(exc.reason or exc)
                name = next(
                    (r for r in sorted(poses.REASONS, key=len, reverse=True) if text.startswith(r)),
                    "refused by the force callable",
                )
                for g in idx[gone]:
                    self.refusals[int(g)] = (name, f"the force callable refused the state: {exc}")
                sel = sel[~np.isin(sel, gone)]
        return T, F

    def accel(self, t, P, V, idx, strict=True):
        """(pddot (3, m), bad (m,) bool, (tau, f)) at time t for the states P, V (3, m).

        ``bad``: a non-finite pddot (a link out of reach, a strut of zero length, a state the
        force callable refused) and, if ``strict``, a singular mass matrix or a slider off its
        column. The adaptive methods find those two as events instead, where the dynamics is
        still defined.
        """
        T, F = self.forces(t, P, V, idx)
        m = P.shape[1]
        A, cond = np.empty((3, m)), np.empty((1, m))
        self.kernels.forward_dynamics(P, V, T, F, self.theta, self.w, A, cond)
        self.nfev += m
        with np.errstate(invalid="ignore"):
            bad = ~np.isfinite(A).all(axis=0)
            if not strict:
                return A, bad, (T, F)
            bad |= ~(cond[0] <= self.cond_max)
            if self.columns:
                q = self.joints(P)[0]
                top = self.robot.params.H - self.robot.params.h
                bad |= ~((q[0:2] >= 0.0) & (q[0:2] <= top)).all(axis=0)
        return A, bad, (T, F)

    def joints(self, P):
        """(q (n_joints, m), bsc (4, m)): the joint coordinates and sin, cos of the link angles
        beta_1, beta_2 at the poses P (3, m), from the inverse kinematics kernel."""
        m = P.shape[1]
        q, bsc, psc = self.kernels.empty_outputs("inverse_kinematics", m)
        self.kernels.inverse_kinematics(P, self.theta, q, bsc, psc)
        return q, bsc

    def diagnose(self, P, V, T, F, idx):
        """(reason names (m,), first message) for states P, V (3, m) of trajectories ``idx``:
        the full checks of the forward dynamics, or the reason the force callable refused."""
        m = P.shape[1]
        names = np.full(m, "integration failed", dtype=object)
        ok = np.isfinite(T).all(axis=0) & np.isfinite(F).all(axis=0)
        first = None
        if ok.any():
            r = self.robot.forward_dynamics(
                P[:, ok].T, V[:, ok].T, T[:, ok].T, F[:, ok].T, on_invalid="mask"
            )
            names[ok] = np.asarray(poses.REASONS, dtype=object)[r.report.code]
            first = r.report.first
        for j in np.flatnonzero(~ok):
            names[j], msg = self.refusals.get(int(idx[j]), ("integration failed", None))
            first = first or msg
        names[names == "valid"] = "integration failed"
        return names, first


class WorkspaceMargins:
    """Signed distances to the workspace's edges for one state (positive inside).

    Margins: the reach of links 1 and 2 (m), the length of every strut above STRUT_MIN (m),
    with the column check both ends of both columns (m), and log(cond_max / condF(M)). Each is
    a terminal event of ``solve_ivp``; the last state the events saw is the last accepted step.
    """

    def __init__(self, dyn: BatchDynamics):
        self.dyn = dyn
        par = dyn.robot.params
        self.c = np.array([-par.d / 2, par.d / 2])
        self.L = np.array([par.L1, par.L2])
        self.top = par.H - par.h
        n_struts = dyn.robot.description.N_STRUTS
        self.reasons = (
            _REACH_REASONS
            + (poses.ZERO_STRUT,) * n_struts
            + (_COLUMN_REASONS if dyn.columns else ())
        )
        if math.isfinite(dyn.cond_max):
            self.reasons += (poses.SINGULAR_MASS,)
        self._key = None
        self.last = None

    def margins(self, t, y):
        """The margins (positive inside) at time t in state y (6,), kept for a repeated call."""
        key = (t, y.tobytes())
        if key == self._key:
            return self._value
        P, V = y[:3, None].copy(), y[3:, None].copy()
        q, _ = self.dyn.joints(P)
        m = [*(self.L - np.abs(y[0] - self.c)), *(q[2:, 0] - poses.STRUT_MIN)]
        if self.dyn.columns:
            m += [q[0, 0], self.top - q[0, 0], q[1, 0], self.top - q[1, 0]]
        if math.isfinite(self.dyn.cond_max):
            T, F = self.dyn.forces(t, P, V, np.zeros(1, dtype=np.int64))
            A, cond = np.empty((3, 1)), np.empty((1, 1))
            self.dyn.kernels.forward_dynamics(P, V, T, F, self.dyn.theta, self.dyn.w, A, cond)
            with np.errstate(divide="ignore", invalid="ignore"):
                m.append(
                    math.log(self.dyn.cond_max) - math.log(cond[0, 0]) if cond[0, 0] > 0 else -1.0
                )
        self._key, self._value = key, np.asarray(m, dtype=np.float64)
        self.last = (t, y.copy())
        return self._value

    def events(self):
        """The terminal events of ``solve_ivp``, one per margin, crossing zero downwards."""

        def event(k):
            def g(t, y):
                return self.margins(t, y)[k]

            g.terminal = True
            g.direction = -1.0
            return g

        return [event(k) for k in range(len(self.reasons))]

    def describe(self, k, t, y):
        """The message for margin ``k`` crossing zero at time t in state y."""
        code = np.array([self.reasons[k]], dtype=np.int8)
        P = y[:3, None].copy()
        q, _ = self.dyn.joints(P)
        conds = {}
        if self.reasons[k] == poses.SINGULAR_MASS:
            conds = {0: self.dyn.cond_max * math.exp(-self.margins(t, y)[k])}
        text = poses.describe(
            self.dyn.robot.params,
            P,
            0,
            code,
            q,
            conds,
            self.dyn.cond_max,
            "pddot",
            desc=self.dyn.robot.description,
        )
        reach = self.L - np.abs(y[0] - self.c)
        i = int(np.argmin(reach))
        if self.reasons[k] == poses.SINGULAR_MASS and reach[i] < 1e-3 * self.L[i]:
            text += (
                f" (link {i + 1} at full extension: |x - c{i + 1}| = "
                f"{abs(y[0] - self.c[i]):.9g} m, L{i + 1} = {self.L[i]:.6g} m)"
            )
        return f"left the workspace at t = {t:.9g} s ({poses.pose_text(P, 0)}): {text}"


# -- the integrators -----------------------------------------------------------------------------
def solve_adaptive(dyn, t, p0, v0, method, rtol, atol, breaks, m_index=0):
    """One trajectory with solve_ivp: (t, P (K, 3), V (K, 3), t_stop, y_stop (6,), reason,
    message).

    Sampled forces are linear between their samples, so their derivative jumps at every sample:
    the integration restarts there instead of letting the step control find the kinks (about
    four times fewer evaluations on the paper's path); so it does at the given ``breaks``.
    """
    solve_ivp = optional.require(
        "scipy.integrate",
        "integrating one trajectory with an adaptive method",
        alternative=' (or use method="RK4")',
    ).solve_ivp
    idx = np.array([m_index], dtype=np.int64)
    invalid = {}

    def rhs(tt, y):
        P, V = y[:3, None].copy(), y[3:, None].copy()
        A, bad, (T, F) = dyn.accel(tt, P, V, idx, strict=False)
        if bad[0]:
            if np.isfinite(y).all():  # the latest state the solver tried beyond the edge
                invalid["state"] = (tt, P, V, T, F)
            return np.full(6, np.nan)
        return np.concatenate([y[3:], A[:, 0]])

    space = WorkspaceMargins(dyn)
    events = space.events()
    sampled = dyn.tau.kind in ("shared", "each") or dyn.f_ext.kind in ("shared", "each")
    cuts = t if sampled else t[[0, -1]]
    cuts = np.union1d(cuts, breaks[(breaks > t[0]) & (breaks < t[-1])])
    y = np.concatenate([p0, v0])
    ts, ys = [t[:1]], [y[:, None]]
    for a, b in zip(cuts[:-1], cuts[1:]):
        inner = t[(t > a) & (t <= b)]
        sol = solve_ivp(
            rhs,
            (a, b),
            y,
            method=method,
            t_eval=np.union1d(inner, [b]),
            rtol=rtol,
            atol=atol,
            events=events,
        )
        keep = np.isin(sol.t, inner)  # a break between samples is not an output
        ts.append(sol.t[keep])
        ys.append(sol.y[:, keep])
        if sol.status != 0:
            break
        y = sol.y[:, -1]  # the state at b
    tt, Y = np.concatenate(ts), np.hstack(ys)
    P, V = Y[:3].T.copy(), Y[3:].T.copy()
    if sol.status == 0:
        return tt, P, V, float(t[-1]), sol.y[:, -1], None, "completed"
    if sol.status == 1:
        k = next(i for i, te in enumerate(sol.t_events) if len(te))
        t_stop, y_stop = float(sol.t_events[k][0]), sol.y_events[k][0]
        reason = poses.REASONS[space.reasons[k]]
        return tt, P, V, t_stop, y_stop, reason, space.describe(k, t_stop, y_stop)
    t_last, y_last = space.last if space.last is not None else (float(t[0]), Y[:, 0])
    t_last = float(t_last)
    if "state" in invalid:
        _, Pb, Vb, Tb, Fb = invalid["state"]
        names, first = dyn.diagnose(Pb, Vb, Tb, Fb, idx)
        reason = str(names[0])
        return (
            tt,
            P,
            V,
            t_last,
            y_last,
            reason,
            f"stopped at t = {t_last:.9g} s, the next step leaves the workspace: {first}",
        )
    return (
        tt,
        P,
        V,
        t_last,
        y_last,
        "integration failed",
        f"integration failed at t = {t_last:.9g} s: {sol.message}",
    )


def rk4_batch(dyn, t, P0, V0, substeps):
    """Classical RK4 on the grid t (``substeps`` steps per interval) for a batch (M, 3).

    Returns (P (M, N, 3), V (M, N, 3), t_stop (M,), y_stop (M, 6), reasons (M,), first
    message). A trajectory stops at the last step whose four stages were all valid. While
    every trajectory runs, the stages work on the state arrays themselves (no gather).
    """
    m, n = P0.shape[0], t.shape[0]
    Pout = np.full((m, n, 3), np.nan)
    Vout = np.full((m, n, 3), np.nan)
    Pout[:, 0], Vout[:, 0] = P0, V0
    P, V = np.ascontiguousarray(P0.T), np.ascontiguousarray(V0.T)
    alive = np.ones(m, dtype=bool)
    t_stop = np.full(m, t[-1])
    y_stop = np.full((m, 6), np.nan)
    reasons = np.full(m, None, dtype=object)
    first = None
    everyone = np.arange(m)
    for k in range(n - 1):
        h = (t[k + 1] - t[k]) / substeps
        for sub in range(substeps):
            all_alive = bool(alive.all())
            idx = everyone if all_alive else np.flatnonzero(alive)
            if idx.size == 0:
                break
            ts = t[k] + sub * h
            p, v = (P, V) if all_alive else (P[:, idx], V[:, idx])
            a1, b1, f1 = dyn.accel(ts, p, v, idx)
            p2, v2 = p + 0.5 * h * v, v + 0.5 * h * a1
            a2, b2, f2 = dyn.accel(ts + 0.5 * h, p2, v2, idx)
            p3, v3 = p + 0.5 * h * v2, v + 0.5 * h * a2
            a3, b3, f3 = dyn.accel(ts + 0.5 * h, p3, v3, idx)
            p4, v4 = p + h * v3, v + h * a3
            a4, b4, f4 = dyn.accel(ts + h, p4, v4, idx)
            bad = b1 | b2 | b3 | b4
            if bad.any():
                stages = ((p, v, f1), (p2, v2, f2), (p3, v3, f3), (p4, v4, f4))
                which = np.argmax(np.vstack([b1, b2, b3, b4]), axis=0)  # first bad stage
                for s, (ps, vs, (Ts, Fs)) in enumerate(stages):
                    sel = np.flatnonzero(bad & (which == s))
                    if sel.size == 0:
                        continue
                    gone = idx[sel]
                    names, msg = dyn.diagnose(ps[:, sel], vs[:, sel], Ts[:, sel], Fs[:, sel], gone)
                    reasons[gone] = [str(r) for r in names]
                    t_stop[gone] = ts
                    y_stop[gone] = np.vstack([p[:, sel], v[:, sel]]).T
                    if first is None:
                        first = (
                            f"trajectory {gone[0]} stopped at t = {ts:.9g} s, the next "
                            f"step leaves the workspace: {msg}"
                        )
                alive[idx[bad]] = False
            dp = v + 2.0 * v2 + 2.0 * v3 + v4
            dv = a1 + 2.0 * a2 + 2.0 * a3 + a4
            if all_alive and not bad.any():
                P += (h / 6.0) * dp  # p and v are P and V themselves
                V += (h / 6.0) * dv
            else:
                ok = ~bad
                go = idx[ok]
                P[:, go] = (p + (h / 6.0) * dp)[:, ok]
                V[:, go] = (v + (h / 6.0) * dv)[:, ok]
        if alive.all():
            Pout[:, k + 1] = P.T
            Vout[:, k + 1] = V.T
            continue
        live = np.flatnonzero(alive)
        if live.size == 0:
            break
        Pout[live, k + 1] = P[:, live].T
        Vout[live, k + 1] = V[:, live].T
    done = np.flatnonzero(alive)
    y_stop[done] = np.vstack([P[:, done], V[:, done]]).T
    return Pout, Vout, t_stop, y_stop, reasons, first
