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
# # Deformation (Eqs. 44-49)
#
# Section 3.4 of the paper: axial deformation of the struts and of the slider-strut joints,
# and the angular deformation `d alpha` of the platform about A. Printed and derived forms with
# the audit's verdicts, then numerical checks of the compiled kernels: the compatibility `U_i`
# against finite differences of the strut lengths, the least-squares `d alpha`, and the size of
# the printed errors.

# %%
import matplotlib.pyplot as plt
import numpy as np

import pkmflex as pf
from notebooks import auditview

AUDIT = auditview.load()
params = pf.Parameters.paper()

auditview.verdicts(AUDIT, range(44, 50))

# %%
auditview.show(AUDIT, range(44, 50))

# %% [markdown]
# ## U_i = d l_i / d alpha at fixed A
#
# The compiled `U` against central finite differences of the strut lengths, and against the
# printed Eq. 44 (`l0 (sin phi_i cos alpha + cos phi_i sin alpha)`).

# %%
n = 400
robot = pf.Manipulator.paper_case("two")
p, pd, pdd = pf.random_states(
    n, 3, robot, x=(-0.4, 0.4), y=(0.2, 0.8), alpha=(-0.5, 0.5), pddot_scale=10.0
)
d = robot.deformation(p, pd, pdd)
h = 1e-6
da = np.array([0.0, 0.0, h])
U_fd = (robot.inverse_kinematics(p + da).q - robot.inverse_kinematics(p - da).q)[:, 2:] / (2 * h)
err = np.abs(d.U - U_fd).max()
print(f"max |U - dl/dalpha| = {err:.1e} m/rad")
assert err < 1e-7

phi, a = robot.inverse_kinematics(p).phi, p[:, 2:3]
U_printed = params.l0 * (np.sin(phi) * np.cos(a) + np.cos(phi) * np.sin(a))
fig, ax = plt.subplots(figsize=(5, 4))
for i in range(3):
    ax.plot(d.U[:, i], U_printed[:, i], ".", ms=3, label=f"strut {i + 1}")
ax.plot([-0.3, 0.3], [-0.3, 0.3], "k:", lw=1)
ax.set_xlabel("derived $U_i$ (m/rad)")
ax.set_ylabel("printed Eq. 44 (m/rad)")
ax.legend()
fig.tight_layout()
plt.show()

# %% [markdown]
# ## The least-squares angular deformation (Eq. 49)
#
# With all three struts active, `u' = U d alpha` is overdetermined; `d alpha` is its
# least-squares solution, so the residual is orthogonal to `U`. For the non-redundant machine
# (strut 2 only) the relation holds exactly.

# %%
up = d.u + d.u_joint
da_ls = np.einsum("ni,ni->n", d.U, up) / np.einsum("ni,ni->n", d.U, d.U)
resid = up - d.U * d.d_alpha[:, None]
print(
    f"d_alpha vs least squares: {np.abs(d.d_alpha - da_ls).max():.1e} rad; "
    f"U^T residual: {np.abs(np.einsum('ni,ni->n', d.U, resid)).max():.1e}; "
    f"residual itself up to {np.abs(resid).max():.1e} m"
)
assert np.allclose(d.d_alpha, da_ls, rtol=1e-10, atol=1e-18)

none = pf.Manipulator.paper_case("none")
d0 = none.deformation(p, pd, pdd)
exact = np.abs(d0.u[:, 1] + d0.u_joint[:, 1] - d0.U[:, 1] * d0.d_alpha).max()
print(f"non-redundant machine: |u'_2 - U_2 d_alpha| <= {exact:.1e} m")
assert exact < 1e-15

# %% [markdown]
# ## Size of the printed errors in Eqs. 45 and 48
#
# The printed factor `l_i` (read by MODEL.md as the projection `s_i^T`) multiplies the inertial
# terms of the strut and joint deformation. Below: the joint deformation of strut 1 as derived
# and with the printed extra factor `l_1`, over the random states.

# %%
l1 = robot.inverse_kinematics(p).q[:, 2]
fig, ax = plt.subplots(figsize=(5, 4))
ax.plot(d.u_joint[:, 0] * 1e6, l1 * d.u_joint[:, 0] * 1e6, ".", ms=3)
ax.plot([-15, 15], [-15, 15], "k:", lw=1)
ax.set_xlabel("derived $u^J_1$ (µm)")
ax.set_ylabel("printed Eq. 48 (µm)")
fig.tight_layout()
plt.show()

# %% [markdown]
# ## Angular deformation along the paper's motion, for the three machines

# %%
tr = pf.paper_trajectory()
fig, ax = plt.subplots(figsize=(7, 3))
for case in ("none", "one", "two"):
    dd = pf.Manipulator.paper_case(case).deformation(tr.p, tr.pdot, tr.pddot)
    ax.plot(tr.t, dd.d_alpha * 1e6, label=case)
ax.set_xlabel("t (s)")
ax.set_ylabel("$d\\alpha$ (µrad)")
ax.legend()
fig.tight_layout()
plt.show()
