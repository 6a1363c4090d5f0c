# ---
# jupyter:
#   jupytext:
#     formats: py:percent
#   kernelspec:
#     display_name: Python 3
#     language: python
#     name: python3
# ---

# %% [markdown]
# # Redundancy: the null space, d_alpha affine in the forces, and the force distributions
#
# With one or two additional branches the machine has more actuators (4 or 5) than degrees of
# freedom (3). The balance `J_a^T tau_a = Q - Q_ext` then leaves an r-dimensional family of
# forces (r = n_a - 3), `tau = tau_mn + N lam`, `N` an orthonormal basis of null(`J_a^T`), and
# the angular deformation of Eqs. 45-49 is affine in the forces, `d_alpha = a0 + b . tau`. So the
# choice of `lam` is a design freedom: `distribution=` of `actuator_forces` and `deformation`
# spends it on the least 2-norm (`"min-norm"`, the paper's), the least weighted norm
# (`"weighted"`), the least `|d_alpha|` within the force limits (`"min-deformation"`) or the least
# largest force ratio (`"min-max-force"`). This notebook takes one pose of the paper's path,
# builds `N` and the affine map itself, draws the strategies in the `lam` plane (r = 2) and on
# the `lam` line (r = 1), and checks the two constrained strategies against
# `scipy.optimize.linprog` (HiGHS) solving the same programs independently.

# %%
import time

import matplotlib.pyplot as plt
import numpy as np
from scipy.optimize import linprog, minimize

import pkmflex as pf
from pkmflex.engine import kernels

T0 = time.perf_counter()

# %% [markdown]
# ## The pose
#
# The sample of the paper's path (Section 4, 1001 samples) where the largest minimum-norm force
# of case "two" peaks: just after the acceleration of A has reached its limit (10 m/s^2).

# %%
traj = pf.paper_trajectory()
ROBOTS = {case: pf.Manipulator.paper_case(case) for case in ("one", "two")}
peak = np.abs(ROBOTS["two"].actuator_forces(traj.p, traj.pdot, traj.pddot)).max(axis=1)
k = int(np.argmax(peak))
p, pd, pdd = traj.p[k], traj.pdot[k], traj.pddot[k]
print(f"sample {k}, t = {traj.t[k]:.4f} s")
print(f"p = {p} (m, m, rad)\npdot = {pd}\npddot = {pdd}")
print(f"largest minimum-norm force of case two: {peak[k]:.1f} N")

# %% [markdown]
# ## The null space of J_a^T
#
# `robot.jacobian(p)` is the full 5x3 Jacobian; the rows of the active actuators are `J_a`. The
# right singular vectors of `J_a^T` (3 x n_a) beyond its rank 3 are an orthonormal basis `N` of
# its null space. Every `tau_mn + N lam` balances the same generalized force `Q`
# (`robot.generalized_forces`), and `tau_mn` (the minimum-norm forces) is orthogonal to `N`. The
# library's own family (`robot.force_family`: the minimum-norm forces, a basis of the null space
# from the kernel's projector `P`, and `d_alpha = a0 + b . tau`) spans the same space: its
# projector is `N N^T`.

# %%
rng = np.random.default_rng(7)
SETUP = {}
for case, robot in ROBOTS.items():
    act = robot.active > 0
    J = robot.jacobian(p)
    Ja = J[act]
    _, sv, Vt = np.linalg.svd(Ja.T)
    r = int(act.sum()) - 3
    N = Vt[3:].T  # (n_a, r)
    Q = robot.generalized_forces(p, pd, pdd)
    tau_mn = robot.actuator_forces(p, pd, pdd)[act]
    fam = robot.force_family(p, pd, pdd)
    P = fam.null_space @ fam.null_space.T
    red = {"a0": fam.a0, "b": fam.b[2:]}
    lam = rng.normal(scale=5e3, size=(r, 20))
    family = tau_mn[:, None] + N @ lam  # 20 balancing force vectors
    balance = np.abs(Ja.T @ family - Q[:, None]).max() / np.abs(Q).max()
    print(f"case {case}: active {robot.actuators}, r = {r}, singular values of J_a^T {sv}")
    print(
        f"  |J_a^T N|_max = {np.abs(Ja.T @ N).max():.1e},  |N^T N - I|_max = "
        f"{np.abs(N.T @ N - np.eye(r)).max():.1e},  |N^T tau_mn| = "
        f"{np.abs(N.T @ tau_mn).max():.1e} N"
    )
    print(
        f"  Q = {Q};  J_a^T (tau_mn + N lam) - Q over 20 random lam (|lam| ~ 5 kN): "
        f"{balance:.1e} relative"
    )
    print(f"  |P_kernel - N N^T|_max = {np.abs(P[np.ix_(act, act)] - N @ N.T).max():.1e}")
    assert np.abs(Ja.T @ N).max() < 1e-12 and balance < 1e-12
    assert np.abs(P[np.ix_(act, act)] - N @ N.T).max() < 1e-10
    SETUP[case] = dict(robot=robot, act=act, N=N, r=r, tau_mn=tau_mn, red=red)

# %% [markdown]
# The balancing forces differ by internal forces that do no work on the platform: with
# `r = 2` the family is a plane in the 5-dimensional force space, with `r = 1` a line.
#
# ## d_alpha is affine in the forces (Eqs. 45-49)
#
# Two routes, each against the coefficients `(a0, b)` that the redundancy kernel carries:
#
# 1. the deformation kernel of Eqs. 44-49 (`pkmflex.engine.kernels.deformation_kernel`, the one
#    behind `robot.deformation`) evaluated at 12 arbitrary force vectors (not balancing: the
#    model of Eqs. 45-49 takes any forces), and `d_alpha = a0 + b . tau` fitted by least squares;
# 2. through the public API only: `robot.deformation(..., distribution="weighted", weights=w)`
#    at 8 random weight vectors gives 8 balancing forces and their `d_alpha`; on the family
#    `d_alpha = d + c . lam` with `d = a0 + b . tau_mn`, `c = N^T b` (the sliders' `b` is 0:
#    the sliders are rigid in the paper's model).

# %%
for case, s in SETUP.items():
    robot, act, N, red = s["robot"], s["act"], s["N"], s["red"]
    n = 12
    taus = rng.normal(scale=5e3, size=(5, n)) * robot.active[:, None]
    cols = [np.tile(np.asarray(v, dtype=float)[:, None], (1, n)) for v in (p, pd, pdd)]
    u, uj, U, da = (np.empty((3, n)), np.empty((3, n)), np.empty((3, n)), np.empty((1, n)))
    kernels.deformation_kernel(*cols, taus, robot.theta, robot.active, u, uj, U, da)
    A = np.column_stack([np.ones(n), taus[act].T])
    coef, *_ = np.linalg.lstsq(A, da[0], rcond=None)
    b_kernel = np.concatenate([[0.0, 0.0], red["b"]])[act]
    fit_res = np.abs(A @ coef - da[0]).max() / np.abs(da).max()
    rel_a0 = abs(coef[0] - red["a0"]) / abs(red["a0"])
    rel_b = np.abs(coef[1:] - b_kernel).max() / np.abs(b_kernel).max()
    print(f"case {case}: a0 = {float(red['a0']):.6e} rad, b = {b_kernel} rad/N")
    print(
        f"  route 1 (12 forces, fit residual {fit_res:.1e}): a0 differs by {rel_a0:.1e}, "
        f"b by {rel_b:.1e} (relative)"
    )
    assert fit_res < 1e-10 and rel_a0 < 1e-9 and rel_b < 1e-9
    d0 = float(red["a0"]) + b_kernel @ s["tau_mn"]
    c = N.T @ b_kernel
    lams, ds = [], []
    for _ in range(8):
        w = np.exp(rng.normal(scale=1.5, size=5))
        dfm = robot.deformation(p, pd, pdd, distribution="weighted", weights=w)
        lams.append(N.T @ (dfm.tau[act] - s["tau_mn"]))
        ds.append(float(dfm.d_alpha))
    A2 = np.column_stack([np.ones(8), np.array(lams)])
    coef2, *_ = np.linalg.lstsq(A2, np.array(ds), rcond=None)
    rel_d = abs(coef2[0] - d0) / abs(d0)
    rel_c = np.abs(coef2[1:] - c).max() / np.abs(c).max()
    print(f"  on the family: d = {d0:.6e} rad, c = N^T b = {c} rad/N")
    print(f"  route 2 (8 weighted distributions): d differs by {rel_d:.1e}, c by {rel_c:.1e}")
    assert rel_d < 1e-9 and rel_c < 1e-9
    s.update(b=b_kernel, d0=d0, c=c)

# %% [markdown]
# ## The strategies at the pose
#
# The limits are chosen so that they shape the answer: 10 kN for the sliders (the project's
# default) and **3 kN for the struts**. At this pose the minimum-norm forces of case "two" then
# overload strut 3, the `d_alpha = 0` level line misses the feasible set, and the force
# limits bind for both constrained strategies. `"weighted"` uses its default weights
# `1 / tau_max^2` (it ignores the limits otherwise). Each strategy's forces are mapped to the
# family's coordinates, `lam = N^T (tau - tau_mn)`.

# %%
TAU_MAX = np.array([10e3, 10e3, 3e3, 3e3, 3e3])  # N, joint order
STRATS = ("min-norm", "weighted", "min-deformation", "min-max-force")
for case, s in SETUP.items():
    robot, act, N = s["robot"], s["act"], s["N"]
    res = {}
    for name in STRATS:
        tau = robot.actuator_forces(p, pd, pdd, distribution=name, tau_max=TAU_MAX)
        dfm = robot.deformation(p, pd, pdd, distribution=name, tau_max=TAU_MAX)
        assert np.allclose(dfm.tau, tau, rtol=0, atol=1e-9)
        res[name] = dict(
            tau=tau[act],
            lam=N.T @ (tau[act] - s["tau_mn"]),
            d_alpha=float(dfm.d_alpha),
            ratio=np.abs(tau[act] / TAU_MAX[act]).max(),
        )
    s["res"] = res
    print(f"case {case}:")
    for name, v in res.items():
        print(
            f"  {name:16s} lam = {np.array2string(v['lam'], precision=1):24s} d_alpha = "
            f"{v['d_alpha']:+.4e} rad  max |tau_j|/tau_max_j = {v['ratio']:.4f}  "
            f"tau = {np.array2string(v['tau'], precision=1)} N"
        )

# %% [markdown]
# ## The same programs solved by linprog
#
# With `t = tau_mn` (active rows), `m = tau_max` and the family `tau = t + N lam`:
#
# - `"min-max-force"`: minimize `s` over `(lam, s)` subject to `-s m_j <= t_j + N_j lam <= s m_j`;
# - `"min-deformation"`: the range `[v_lo, v_hi]` of `d_alpha = d + c . lam` over the feasible set
#   `{lam : |t_j + N_j lam| <= m_j}` (two programs, minimize and maximize `c . lam`), `v*` its value
#   of least magnitude; the tie break (the least `|lam|`, i.e. the least 2-norm of `tau`, on the
#   level set `d_alpha = v*`) for r = 2: the level line is `lam = lam0 + t u` with `lam0` the
#   point of the line nearest the origin and `u` a unit vector normal to `c`, two more programs
#   give the range `[t_lo, t_hi]` of `t` on the feasible set, and the least `|lam|` is at
#   `t = clip(0, t_lo, t_hi)`; where `v*` is an end of its range the level line only touches a
#   vertex of the polygon (the equality then misses it by rounding) and that vertex is the
#   answer; for r = 1 the level set is a single point.
#
# HiGHS's dual simplex returns vertices solved from their active constraints, so the answers are
# exact up to rounding. The tie break is also solved as the quadratic program it is
# (`scipy.optimize.minimize`, SLSQP), a third opinion within the solver's tolerance.
# Differences are relative: forces to `|tau|`, `s` to `s`, `d_alpha` to the width of its range.

# %%
HIGHS = dict(method="highs-ds")


def slabs(t, N, m):
    """A_ub lam <= b_ub for |t_j + N_j lam| <= m_j."""
    return np.vstack([N, -N]), np.concatenate([m - t, m + t])


def lp_min_max_force(t, N, m):
    r = N.shape[1]
    A = np.vstack([np.column_stack([N, -m]), np.column_stack([-N, -m])])
    sol = linprog(
        np.r_[np.zeros(r), 1.0], A_ub=A, b_ub=np.r_[-t, t], bounds=[(None, None)] * (r + 1), **HIGHS
    )
    assert sol.status == 0, sol.message
    return sol.x[:r], sol.x[r]


def lp_min_deformation(t, N, m, d, c):
    r = N.shape[1]
    A, bu = slabs(t, N, m)
    free = [(None, None)] * r
    lo = linprog(c, A_ub=A, b_ub=bu, bounds=free, **HIGHS)
    hi = linprog(-c, A_ub=A, b_ub=bu, bounds=free, **HIGHS)
    assert lo.status == 0 and hi.status == 0
    v_lo, v_hi = d + lo.fun, d - hi.fun
    v = min(max(0.0, v_lo), v_hi)
    if r == 1:
        return np.array([(v - d) / c[0]]), v, (v_lo, v_hi), "a point (r = 1)"
    lam0 = (v - d) * c / (c @ c)
    u = np.array([-c[1], c[0]]) / np.hypot(*c)
    eq = dict(A_eq=c[None, :], b_eq=[v - d], A_ub=A, b_ub=bu, bounds=free, **HIGHS)
    t_lo, t_hi = linprog(u, **eq), linprog(-u, **eq)
    if t_lo.status == 0 and t_hi.status == 0:
        tt = min(max(0.0, u @ t_lo.x), u @ t_hi.x)
        how = f"a segment, t in [{u @ t_lo.x:.1f}, {u @ t_hi.x:.1f}] N"
    else:  # v* at an end of its range: the level line touches one vertex (found by rounding
        # to miss it by a hair); that vertex is the answer
        tt = u @ (lo.x if v == v_lo else hi.x)
        how = "one vertex of the feasible set"
    return lam0 + tt * u, v, (v_lo, v_hi), how


def qp_tie_break(t, N, m, c, target, start):
    """The least |lam| with c . lam = target inside the slabs (SLSQP, lam in kN)."""
    A, bu = slabs(t, N, m)
    cons = [
        {"type": "eq", "fun": lambda x: (c @ x * 1e3 - target) / (np.abs(c).max() * 1e3)},
        {"type": "ineq", "fun": lambda x: (bu - A @ x * 1e3) / 1e3},
    ]
    sol = minimize(
        lambda x: x @ x,
        start / 1e3,
        jac=lambda x: 2 * x,
        constraints=cons,
        method="SLSQP",
        options=dict(ftol=1e-14, maxiter=200),
    )
    return sol.x * 1e3


REL = {}
for case, s in SETUP.items():
    t, N, m, res = s["tau_mn"], s["N"], TAU_MAX[s["act"]], s["res"]
    lam_f, s_f = lp_min_max_force(t, N, m)
    lib = res["min-max-force"]
    rel_tau_f = np.linalg.norm(N @ (lib["lam"] - lam_f)) / np.linalg.norm(lib["tau"])
    rel_s = abs(lib["ratio"] - s_f) / s_f
    lam_d, v_d, (v_lo, v_hi), how = lp_min_deformation(t, N, m, s["d0"], s["c"])
    lib = res["min-deformation"]
    rel_tau_d = np.linalg.norm(N @ (lib["lam"] - lam_d)) / np.linalg.norm(lib["tau"])
    rel_v = abs(lib["d_alpha"] - v_d) / (v_hi - v_lo)
    REL[case] = dict(tau_f=rel_tau_f, s=rel_s, tau_d=rel_tau_d, v=rel_v)
    s.update(lp_f=lam_f, s_star=s_f, lp_d=lam_d, v_star=v_d, v_range=(v_lo, v_hi))
    print(f"case {case}:")
    print(
        f"  min-max-force:   linprog s* = {s_f:.12f}, lam = {lam_f};  relative difference "
        f"of tau {rel_tau_f:.1e}, of s* {rel_s:.1e}"
    )
    print(
        f"  min-deformation: d_alpha over the feasible set in [{v_lo:+.6e}, {v_hi:+.6e}] rad, "
        f"v* = {v_d:+.6e}; lam = {lam_d}"
    )
    print(f"                   the level set d_alpha = v* in the feasible set: {how}")
    print(f"                   relative difference of tau {rel_tau_d:.1e}, of d_alpha {rel_v:.1e}")
    if s["r"] == 2:
        lam_q = qp_tie_break(t, N, m, s["c"], v_d - s["d0"], res["min-norm"]["lam"])
        rel_q = np.linalg.norm(lam_q - lam_d) / np.linalg.norm(lib["tau"])
        print(f"  tie break by SLSQP: lam = {lam_q}, relative difference {rel_q:.1e}")
        assert rel_q < 1e-6
    for key, val in REL[case].items():
        assert val < 1e-9, (case, key, val)

# %% [markdown]
# At this pose the tie break of `"min-deformation"` has nothing to choose in case "two" (one
# vertex). Under the project's default limits (10 kN for every actuator) the level line
# `d_alpha = 0` crosses the polygon, and the least 2-norm on it decides:

# %%
s = SETUP["two"]
t, N, m10 = s["tau_mn"], s["N"], np.full(int(s["act"].sum()), 10e3)
tau_lib = s["robot"].actuator_forces(p, pd, pdd, distribution="min-deformation", tau_max=10e3)[
    s["act"]
]
lam_d, v_d, _, how = lp_min_deformation(t, N, m10, s["d0"], s["c"])
lam_q = qp_tie_break(t, N, m10, s["c"], v_d - s["d0"], np.zeros(2))
rel = np.linalg.norm(tau_lib - (t + N @ lam_d)) / np.linalg.norm(tau_lib)
rel_q = np.linalg.norm(N @ lam_q - N @ lam_d) / np.linalg.norm(tau_lib)
print(f"tau_max = 10 kN: v* = {v_d:.1e} rad, the level set is {how}")
print(f"  library lam = {N.T @ (tau_lib - t)}, linprog lam = {lam_d}, SLSQP lam = {lam_q}")
print(f"  relative difference of tau to linprog {rel:.1e}, SLSQP to linprog {rel_q:.1e}")
assert rel < 1e-9 and rel_q < 1e-6
REL["two, 10 kN"] = dict(tau_d=rel)

# %% [markdown]
# ## r = 2: the lam plane of case "two"
#
# Each active actuator `j` confines `lam` to a slab `|t_j + N_j lam| <= m_j` between two parallel
# lines (one colour per actuator); the slabs intersect in the feasible polygon (grey). The thin
# lines are the level lines of `d_alpha` (labelled in microradians), the thick one `d_alpha = 0`.
# The markers are the library's strategies, the crosses linprog's answers. The sliders' slabs
# (10 kN) lie outside the frame: at this pose only the struts' limits bind.

# %%
COLORS = dict(zip(pf.Manipulator.paper_case("two").actuators, plt.cm.tab10.colors))
MARKERS = {"min-norm": "o", "weighted": "s", "min-deformation": "D", "min-max-force": "^"}


def polygon(t, N, m):
    """Vertices of {lam : |t_j + N_j lam| <= m_j} (r = 2), counter-clockwise."""
    A, bu = slabs(t, N, m)
    pts = []
    for i in range(len(A)):
        for j in range(i + 1, len(A)):
            M = A[[i, j]]
            if abs(np.linalg.det(M)) > 1e-12 * np.abs(M).max() ** 2:
                x = np.linalg.solve(M, bu[[i, j]])
                if (A @ x <= bu + 1e-9 * np.abs(bu).max()).all():
                    pts.append(x)
    pts = np.array(pts)
    ctr = pts.mean(axis=0)
    return pts[np.argsort(np.arctan2(*(pts - ctr).T[::-1]))]


s = SETUP["two"]
t, N, m, res = s["tau_mn"], s["N"], TAU_MAX[s["act"]], s["res"]
poly = polygon(t, N, m)
pts = np.vstack([poly, [v["lam"] for v in res.values()]])
lo, hi = pts.min(axis=0), pts.max(axis=0)
pad = 0.25 * (hi - lo).max()
lo, hi = lo - pad, hi + pad
fig, ax = plt.subplots(figsize=(7.5, 6.5))
ax.fill(*poly.T, color="0.85", zorder=0, label="feasible set")
g = np.linspace(-1, 1, 2)
for j, name in enumerate(s["robot"].actuators):
    nj = N[j]
    for side in (-1, 1):  # the line nj . lam = side m_j - t_j
        rhs = side * m[j] - t[j]
        if abs(nj[1]) > abs(nj[0]):
            xs = np.array([lo[0], hi[0]])
            ax.plot(
                xs,
                (rhs - nj[0] * xs) / nj[1],
                color=COLORS[name],
                lw=1.3,
                label=f"|tau_{name}| = {m[j] / 1e3:g} kN" if side == 1 else None,
            )
        else:
            ys = np.array([lo[1], hi[1]])
            ax.plot(
                (rhs - nj[1] * ys) / nj[0],
                ys,
                color=COLORS[name],
                lw=1.3,
                label=f"|tau_{name}| = {m[j] / 1e3:g} kN" if side == 1 else None,
            )
X, Y = np.meshgrid(np.linspace(lo[0], hi[0], 200), np.linspace(lo[1], hi[1], 200))
D = (s["d0"] + s["c"][0] * X + s["c"][1] * Y) * 1e6
cs = ax.contour(X, Y, D, levels=15, colors="0.4", linewidths=0.6)
ax.clabel(cs, fmt="%.0f", fontsize=7)
ax.contour(X, Y, D, levels=[0.0], colors="k", linewidths=1.8)
for name, v in res.items():
    ax.plot(
        *v["lam"],
        MARKERS[name],
        ms=9,
        mfc="w",
        mec="k",
        mew=1.5,
        label=f"{name}: d_alpha = {v['d_alpha'] * 1e6:+.2f} urad, max ratio {v['ratio']:.3f}",
    )
ax.plot(*s["lp_f"], "x", color="crimson", ms=12, mew=2, label="linprog")
ax.plot(*s["lp_d"], "x", color="crimson", ms=12, mew=2)
ax.set_xlim(lo[0], hi[0])
ax.set_ylim(lo[1], hi[1])
ax.set_aspect("equal")
ax.set_xlabel("lam_1 (N)")
ax.set_ylabel("lam_2 (N)")
ax.set_title(f'case "two", t = {traj.t[k]:.3f} s: tau = tau_mn + N lam')
ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
ax.grid(alpha=0.3)
plt.show()

# %% [markdown]
# The minimum-norm point (the origin) lies outside the polygon: it overloads strut 3. The
# weighted distribution, which penalizes the weaker struts, lands inside but ignores the
# deformation. The least `|d_alpha|` is the polygon's vertex nearest the `d_alpha = 0` line;
# the least largest ratio is a vertex of the polygon shrunk by `s*`, where `r + 1 = 3` forces are
# at the same ratio.
#
# ## r = 1: the lam line of case "one"
#
# With one redundant actuator the slabs are intervals of `lam`, the feasible set their
# intersection (grey); `d_alpha` is a straight line over it and each force ratio
# `|tau_j| / m_j` a V.

# %%
s = SETUP["one"]
t, N, m, res = s["tau_mn"], s["N"], TAU_MAX[s["act"]], s["res"]
A, bu = slabs(t, N, m)
up = bu[A[:, 0] > 0] / A[A[:, 0] > 0, 0]
dn = bu[A[:, 0] < 0] / A[A[:, 0] < 0, 0]
feas = (dn.max(), up.min())
lam_all = np.array([v["lam"][0] for v in res.values()])
span = max(feas[1], lam_all.max()) - min(feas[0], lam_all.min())
L = np.linspace(
    min(feas[0], lam_all.min()) - 0.3 * span, max(feas[1], lam_all.max()) + 0.3 * span, 400
)
fig, (a1, a2) = plt.subplots(2, 1, figsize=(7.5, 6), sharex=True)
for ax in (a1, a2):
    ax.axvspan(*feas, color="0.88", zorder=0)
    ax.grid(alpha=0.3)
a1.plot(L, (s["d0"] + s["c"][0] * L) * 1e6, "k", lw=1.2)
a1.axhline(0.0, color="0.5", lw=0.8)
for j, name in enumerate(s["robot"].actuators):
    a2.plot(L, np.abs(t[j] + N[j, 0] * L) / m[j], color=COLORS[name], label=name)
a2.axhline(1.0, color="k", lw=0.8, ls="--")
for name, v in res.items():
    a1.plot(
        v["lam"][0],
        v["d_alpha"] * 1e6,
        MARKERS[name],
        ms=9,
        mfc="w",
        mec="k",
        mew=1.5,
        label=f"{name}: {v['d_alpha'] * 1e6:+.2f} urad",
    )
    a2.plot(v["lam"][0], v["ratio"], MARKERS[name], ms=9, mfc="w", mec="k", mew=1.5)
a1.plot(s["lp_d"][0], s["v_star"] * 1e6, "x", color="crimson", ms=12, mew=2, label="linprog")
a2.plot(s["lp_f"][0], s["s_star"], "x", color="crimson", ms=12, mew=2)
a1.set_ylabel("d_alpha (urad)")
a1.legend(fontsize=8)
a1.set_title(f'case "one", t = {traj.t[k]:.3f} s: feasible lam in [{feas[0]:.0f}, {feas[1]:.0f}] N')
a2.set_ylabel("|tau_j| / tau_max_j")
a2.set_xlabel("lam (N)")
a2.legend(fontsize=8, ncol=4)
plt.show()

# %% [markdown]
# ## The numbers at the pose
#
# The table repeats what the cells above computed (t = 0.100 s, sample 113 of the paper's path,
# limits 10 kN for the sliders and 3 kN for the struts):
#
# | case | strategy | d_alpha (urad) | max \|tau_j\| / tau_max_j |
# |---|---|---|---|
# | two | min-norm | +4.15 | 1.056 (strut 3 overloaded) |
# | two | weighted | +15.18 | 0.817 |
# | two | min-deformation | +2.36 | 1.000 |
# | two | min-max-force | +8.99 | 0.770 |
# | one | min-norm | +25.86 | 0.813 |
# | one | weighted | +25.75 | 0.814 |
# | one | min-deformation | +23.20 | 1.000 |
# | one | min-max-force | +27.71 | 0.797 |
#
# With two additional branches the redundancy buys a great deal: the deformation can be cut to
# 57 % of the minimum-norm value while every force respects a limit the minimum-norm forces
# break, or the largest force ratio lowered to 0.770. Over the feasible set `d_alpha` spans
# 2.36 to 31.6 urad: the choice of the internal forces moves it by more than its minimum-norm
# value. With one branch the feasible interval of `lam` is [-4170, 3696] N, `d_alpha` spans
# 23.2 to 28.2 urad over it, and the minimum-norm forces are already within the limits. The
# library's two constrained strategies agree with linprog to the relative differences printed
# above (all below 1e-14); the last cell checks the table against the values computed here.

# %%
print(f"{'case':5s} {'strategy':16s} {'d_alpha (urad)':>15s} {'max ratio':>10s}")
for case in ("two", "one"):
    for name, v in SETUP[case]["res"].items():
        print(f"{case:5s} {name:16s} {v['d_alpha'] * 1e6:+15.3f} {v['ratio']:10.4f}")
TABLE = {  # the table above: d_alpha (urad), max ratio
    ("two", "min-norm"): (4.15, 1.056),
    ("two", "weighted"): (15.18, 0.817),
    ("two", "min-deformation"): (2.36, 1.000),
    ("two", "min-max-force"): (8.99, 0.770),
    ("one", "min-norm"): (25.86, 0.813),
    ("one", "weighted"): (25.75, 0.814),
    ("one", "min-deformation"): (23.20, 1.000),
    ("one", "min-max-force"): (27.71, 0.797),
}
for (case, name), (d_tab, r_tab) in TABLE.items():
    v = SETUP[case]["res"][name]
    assert abs(v["d_alpha"] * 1e6 - d_tab) < 0.006 and abs(v["ratio"] - r_tab) < 6e-4, (case, name)
print(
    "largest relative difference to linprog:", f"{max(max(d.values()) for d in REL.values()):.1e}"
)
print(f"notebook run time {time.perf_counter() - T0:.1f} s")
