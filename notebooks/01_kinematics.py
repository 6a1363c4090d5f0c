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
# # Kinematics: position, velocity and the Jacobian (Eqs. 1-25)
#
# Section 2 of the paper. For every printed equation this notebook shows the printed form, the
# project's derived form and the audit's verdict (read from `generated/paper_audit.json`, which
# `make generate` writes), then checks the compiled kernels numerically: loop closure of the
# inverse kinematics, the Jacobian against finite differences, and the printed strut length
# (Eq. 6) against the derived one.

# %%
import matplotlib.pyplot as plt
import numpy as np

import pkmflex as pf
from notebooks import auditview

AUDIT = auditview.load()
params = pf.Parameters.paper()


auditview.verdicts(AUDIT, range(1, 26))

# %% [markdown]
# ## 2.1 Position analysis (Eqs. 1-8)

# %%
auditview.show(AUDIT, range(1, 9))

# %% [markdown]
# Loop closure of the compiled inverse kinematics at random poses of the workspace:
# `|D_i - A| = L_i`, `|E_i - B| = l_i` and `E_i - B = l_i s_i`.

# %%
n = 500
robot = pf.Manipulator.paper_case("two")
p, _, _ = pf.random_states(n, 1, robot, x=(-0.4, 0.4), y=(0.2, 0.8), alpha=(-0.5, 0.5))
ik = robot.inverse_kinematics(p)
x, y, a = p.T
B = np.column_stack([x - params.l0 * np.sin(a), y + params.l0 * np.cos(a)])
c = np.array([-params.d / 2, params.d / 2])
E = [
    np.column_stack([np.full(n, c[0]), ik.q[:, 0] + params.h]),
    np.column_stack([np.full(n, c[1]), ik.q[:, 1] + params.h]),
    np.column_stack([np.zeros(n), np.full(n, params.H)]),
]
err_link = max(
    np.abs(np.hypot(c[i] - x, ik.q[:, i] - y) - (params.L1, params.L2)[i]).max() for i in range(2)
)
err_strut = max(np.abs(np.hypot(*(E[i] - B).T) - ik.q[:, 2 + i]).max() for i in range(3))
s = np.stack([-np.sin(ik.phi), np.cos(ik.phi)], axis=-1)
err_dir = max(np.abs(E[i] - B - ik.q[:, 2 + i, None] * s[:, i]).max() for i in range(3))
print(
    f"link closure {err_link:.1e} m, strut length {err_strut:.1e} m, "
    f"strut direction {err_dir:.1e} m"
)
assert max(err_link, err_strut, err_dir) < 1e-12

# %% [markdown]
# The printed Eq. 6 (with '-' between the squares) against the derived strut length along the
# line y = 0.4 m, alpha = 0: the printed radicand is negative almost everywhere (NaN, not drawn).

# %%
xs = np.linspace(-0.4, 0.4, 201)
pl = np.column_stack([xs, np.full_like(xs, 0.4), np.zeros_like(xs)])
q = robot.inverse_kinematics(pl).q
with np.errstate(invalid="ignore"):
    l1_printed = np.sqrt((xs + params.d / 2) ** 2 - (0.4 + params.l0 - q[:, 0] - params.h) ** 2)
l1_corrected = np.sqrt((xs + params.d / 2) ** 2 + (0.4 + params.l0 - q[:, 0] - params.h) ** 2)
assert np.allclose(l1_corrected, q[:, 2], rtol=1e-12)
fig, ax = plt.subplots(figsize=(6, 3))
ax.plot(xs, q[:, 2], label="derived $l_1$ (kernel)")
ax.plot(xs, l1_printed, "--", label="printed Eq. 6")
ax.set_xlabel("x (m)")
ax.set_ylabel("$l_1$ (m)")
ax.legend()
fig.tight_layout()
plt.show()

# %% [markdown]
# ## 2.2 Velocity analysis (Eqs. 9-13) and 2.3 the Jacobian (Eqs. 14-15)

# %%
auditview.show(AUDIT, range(9, 16))

# %% [markdown]
# The compiled Jacobian against central finite differences of the compiled inverse kinematics.

# %%
h = 1e-6
J = robot.jacobian(p)
J_fd = np.empty_like(J)
for k in range(3):
    dp = np.zeros(3)
    dp[k] = h
    J_fd[:, :, k] = (robot.inverse_kinematics(p + dp).q - robot.inverse_kinematics(p - dp).q) / (
        2 * h
    )
err = np.abs(J - J_fd).max()
print(f"max |J - J_fd| = {err:.2e}")
assert err < 1e-6

# %% [markdown]
# Size of the errors of the printed Jacobian (Eq. 15) along the paper's line: the printed
# `J_13 = sin phi_1 - cos phi_1 - tan beta_1 cos phi_1` and `J_25 = 0`.

# %%
ikl = robot.inverse_kinematics(pl)
Jl = robot.jacobian(pl)
b1, ph1, ph3 = ikl.beta[:, 0], ikl.phi[:, 0], ikl.phi[:, 2]
J13_printed = np.sin(ph1) - np.cos(ph1) - np.tan(b1) * np.cos(ph1)
fig, ax = plt.subplots(1, 2, figsize=(9, 3))
ax[0].plot(xs, Jl[:, 2, 0], label="derived $J_{l_1,x}$")
ax[0].plot(xs, J13_printed, "--", label="printed $J_{13}$")
ax[1].plot(xs, Jl[:, 4, 1], label="derived $J_{l_3,y} = -\\cos\\varphi_3$")
ax[1].plot(xs, 0 * xs, "--", label="printed $J_{25} = 0$")
for a_ in ax:
    a_.set_xlabel("x (m)")
    a_.legend(fontsize=8)
fig.tight_layout()
plt.show()

# %% [markdown]
# Condition number of the active Jacobian over the workspace (alpha = 0) for the paper's three
# machines.

# %%
gx, gy = np.meshgrid(np.linspace(-0.4, 0.4, 41), np.linspace(0.2, 0.8, 31))
grid = np.column_stack([gx.ravel(), gy.ravel(), np.zeros(gx.size)])
Jg = robot.jacobian(grid)
fig, axs = plt.subplots(1, 3, figsize=(12, 3.2), sharey=True)
for axx, case in zip(axs, ("none", "one", "two")):
    act = [pf.robot.manipulator.JOINTS.index(j) for j in pf.PAPER_CASES[case]]
    cond = np.linalg.cond(Jg[:, act, :]).reshape(gx.shape)
    cs = axx.contourf(gx, gy, cond, levels=20)
    fig.colorbar(cs, ax=axx)
    axx.set_title(f"cond($J_a$), case '{case}'")
    axx.set_xlabel("x (m)")
axs[0].set_ylabel("y (m)")
fig.tight_layout()
plt.show()

# %% [markdown]
# ## Link Jacobians (Eqs. 16-25)
#
# `H` maps pdot to the velocity of the body's pivot, `G` to its angular velocity.

# %%
auditview.show(AUDIT, range(16, 26))
