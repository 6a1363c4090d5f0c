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
# # Dynamics: accelerations, inertial forces and the dynamic equation (Eqs. 26-43)
#
# Section 3.1-3.3 of the paper. Printed and derived forms with the audit's verdicts, then
# numerical cross-checks of the compiled kernels: accelerations against finite differences of
# the velocities, the virtual-work generalized force `Q` against an independent Lagrange
# derivation (`derive.reference.lagrange`), and `Q = M pddot + C + G`.

# %%
import time

import matplotlib.pyplot as plt
import numpy as np

import pkmflex as pf
from notebooks import auditview

AUDIT = auditview.load()
params = pf.Parameters.paper()


auditview.verdicts(AUDIT, range(26, 44))

# %% [markdown]
# ## 3.1 Accelerations (Eqs. 26-31)

# %%
auditview.show(AUDIT, range(26, 32))

# %% [markdown]
# Along a smooth test motion `p(t)`, the joint accelerations `d/dt (J pdot)` by finite
# differences of the compiled Jacobian, against `J pddot + Jdot pdot` with `Jdot` also by
# differences; and the paper's printed Eq. 27 (`- L beta-dot cos beta` without the square)
# against the derived slider acceleration.

# %%
robot = pf.Manipulator.paper_case("two")
t = np.linspace(0.0, 1.0, 2001)
dt = t[1] - t[0]
w = 2 * np.pi
p = np.column_stack([0.3 * np.sin(w * t), 0.5 + 0.2 * np.sin(2 * w * t), 0.4 * np.sin(w * t + 1)])
pd = np.column_stack(
    [0.3 * w * np.cos(w * t), 0.4 * w * np.cos(2 * w * t), 0.4 * w * np.cos(w * t + 1)]
)
pdd = np.column_stack(
    [-0.3 * w**2 * np.sin(w * t), -0.8 * w**2 * np.sin(2 * w * t), -0.4 * w**2 * np.sin(w * t + 1)]
)
J = robot.jacobian(p)
qd = np.einsum("njk,nk->nj", J, pd)
qdd_fd = np.gradient(qd, dt, axis=0, edge_order=2)
Jdot = np.gradient(J, dt, axis=0, edge_order=2)
qdd = np.einsum("njk,nk->nj", J, pdd) + np.einsum("njk,nk->nj", Jdot, pd)
err = np.abs(qdd - qdd_fd)[5:-5].max() / np.abs(qdd).max()
print(f"relative max |qdd - d/dt(J pdot)| = {err:.1e}")
assert err < 1e-4

ik = robot.inverse_kinematics(p)
beta = ik.beta[:, 0]
bd = pd[:, 0] / (params.L1 * np.cos(beta))
bdd = pdd[:, 0] / (params.L1 * np.cos(beta)) + pd[:, 0] ** 2 * np.tan(beta) / (
    params.L1**2 * np.cos(beta) ** 2
)
qdd1_printed = pdd[:, 1] - params.L1 * bdd * np.sin(beta) - params.L1 * bd * np.cos(beta)
fig, ax = plt.subplots(figsize=(7, 3))
ax.plot(t, qdd[:, 0], label="derived $\\ddot q_1$")
ax.plot(t, qdd1_printed, "--", label="printed Eq. 27")
ax.set_xlabel("t (s)")
ax.set_ylabel("m/s$^2$")
ax.legend()
fig.tight_layout()
plt.show()

# %% [markdown]
# ## 3.2 Inertial forces and moments (Eqs. 32-41)
#
# The paper's pivots: E_i (slider, upper strut part), D_i (link), B (lower strut part), A
# (platform). Its Eqs. 34-39 use n_i and s_i reversed with respect to Eqs. 2-3; Eqs. 40-41 have
# the sign of the platform's centre-of-mass offset wrong.

# %%
auditview.show(AUDIT, range(32, 42))

# %% [markdown]
# ## 3.3 The dynamic equation (Eqs. 42-43)

# %%
auditview.show(AUDIT, (42, 43))

# %% [markdown]
# ### Cross-check with an independent Lagrange derivation
#
# `derive.reference.lagrange` builds the energies of the bodies of the machine from its own
# closed-form placement (`derive.reference.placement`: no staged quantity of the virtual-work
# derivation, the absent struts left out from the actuators) and applies Lagrange's equations.
# Building it takes some seconds.

# %%
from derive.reference import lagrange

t0 = time.perf_counter()
reference = lagrange.numeric(robot.actuators)
print(f"Lagrange model built in {time.perf_counter() - t0:.0f} s")

n = 200
ps, pds, pdds = pf.random_states(
    n, 7, robot, x=(-0.4, 0.4), y=(0.2, 0.8), alpha=(-0.5, 0.5), pddot_scale=10.0
)
Q_vw = robot.generalized_forces(ps, pds, pdds)
Q_lg = reference.Q(params, ps, pds, pdds)
rel = np.abs(Q_vw - Q_lg).max() / np.abs(Q_lg).max()
print(f"virtual work vs Lagrange: relative max difference {rel:.1e}")
assert rel < 1e-9

M = robot.mass_matrix(ps)
C = robot.bias_forces(ps, pds)
G = robot.gravity_forces(ps)
rel2 = np.abs(np.einsum("nij,nj->ni", M, pdds) + C + G - Q_vw).max() / np.abs(Q_vw).max()
M_lg = reference.M(params, ps)
rel3 = np.abs(M - M_lg).max() / np.abs(M_lg).max()
print(f"Q = M pddot + C + G: {rel2:.1e};  M vs Lagrange: {rel3:.1e}")
assert rel2 < 1e-10 and rel3 < 1e-9

# %% [markdown]
# What the printed Eqs. 40-41 (wrong sign of the platform offset) would do to the generalized
# force along the test motion: the platform wrench as printed against as derived, mapped by
# `H_N^T, G_N^T` (identity on `p`).

# %%
l0, mN, IN, g = params.l0, params.mN, params.IN, params.g
a = p[:, 2]
r = l0 * np.column_stack([-np.sin(a), np.cos(a)])  # R r'_B
Er = np.column_stack([-r[:, 1], r[:, 0]])  # E R r'_B
acc = pdd[:, :2] - np.array([0.0, -g])


def platform_wrench(sign):
    F = -mN * (acc + sign * (pdd[:, 2, None] * Er / 2 - pd[:, 2, None] ** 2 * r / 2))
    M_ = -IN * pdd[:, 2] - sign * mN * (r[:, 0] * acc[:, 1] - r[:, 1] * acc[:, 0]) / 2
    return np.column_stack([F, M_])


fig, ax = plt.subplots(figsize=(7, 3))
for j, name in enumerate(("$F_x$ (N)", "$F_y$ (N)", "$M$ (N m)")):
    ax.plot(t, platform_wrench(+1)[:, j], label=f"derived {name}")
    ax.plot(t, platform_wrench(-1)[:, j], "--", label=f"printed {name}")
ax.set_xlabel("t (s)")
ax.legend(fontsize=7, ncol=3)
fig.tight_layout()
plt.show()

# %% [markdown]
# Contributions to the generalized force along the paper's Section 4 motion: inertia `M pddot`,
# velocity products `C`, gravity `G`.

# %%
tr = pf.paper_trajectory()
Mt = robot.mass_matrix(tr.p)
parts = {
    "M pddot": np.einsum("nij,nj->ni", Mt, tr.pddot),
    "C": robot.bias_forces(tr.p, tr.pdot),
    "G": robot.gravity_forces(tr.p),
}
fig, axs = plt.subplots(1, 3, figsize=(12, 3))
for k, (axx, lab) in enumerate(zip(axs, ("$Q_x$ (N)", "$Q_y$ (N)", "$Q_\\alpha$ (N m)"))):
    for name, v in parts.items():
        axx.plot(tr.t, v[:, k], label=name)
    axx.set_xlabel("t (s)")
    axx.set_title(lab)
    axx.legend(fontsize=8)
fig.tight_layout()
plt.show()
