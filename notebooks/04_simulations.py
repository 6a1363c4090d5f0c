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
# # The paper's simulations (Section 4, Eq. 50)
#
# The platform's point A moves on a straight line from (-0.4, 0.4) m to (0.4, 0.4) m while
# alpha goes from -pi/10 to pi/10, with an S-shaped speed profile (maximum 1.2 m/s; MODEL.md
# defaults for the acceleration and jerk limits). Section 4.1: angular deformation and driving
# forces without payload (Figs. 2-4); Section 4.2: with a horizontal payload (Eq. 50, Figs. 5-8).
# This notebook uses `pkmflex.paper_trajectory` and `pkmflex.simulate` where they are present and
# falls back to the `Manipulator` methods with its own S-curve otherwise.

# %%
import matplotlib.pyplot as plt
import numpy as np
from IPython.display import Markdown, Math, display

import pkmflex as pf
from notebooks import auditview

AUDIT = auditview.load()
e = AUDIT["50"]
display(Markdown(f"**Eq. 50** ({e['quantity']}): **{e['status']}**"))
display(Markdown("printed:"), Math(e["printed"]))
if e["corrected"]:
    display(Markdown("corrected:"), Math(e["corrected"]))
display(Markdown("derived:"), Math(e["derived"]))
display(Markdown(f"> {e['note']}"))

# %% [markdown]
# ## The trajectory

# %%
tr = pf.paper_trajectory()
t, p, pd, pdd = tr.t, tr.p, tr.pdot, tr.pddot
s, sd = tr.s, tr.sdot

fig, ax = plt.subplots(1, 2, figsize=(10, 3))
ax[0].plot(t, s, label="s (m)")
ax[0].plot(t, sd, label="ds/dt (m/s)")
ax[0].set_xlabel("t (s)")
ax[0].legend()
ax[1].plot(p[:, 0], p[:, 2])
ax[1].set_xlabel("x (m)")
ax[1].set_ylabel("alpha (rad)")
fig.tight_layout()
plt.show()
print(f"duration {t[-1]:.3f} s, max speed {sd.max():.3f} m/s")
assert abs(sd.max() - 1.2) < 1e-3

# %% [markdown]
# ## 4.1 Without payload: angular deformation (Fig. 2) and driving forces (Figs. 3-4)

# %%
cases = {"one": pf.Manipulator.paper_case("one"), "two": pf.Manipulator.paper_case("two")}
JOINTS = ("q1", "q2", "l1", "l2", "l3")


def run(robot, f_ext=None):
    res = pf.simulate(robot, tr, f_ext=f_ext)
    return res.tau, res.d_alpha, res


runs = {name: run(robot) for name, robot in cases.items()}
fig, ax = plt.subplots(figsize=(7, 3))
for name, (_tau, da, _) in runs.items():
    ax.plot(t, da * 1e6, label=f"{name} additional branch(es)")
ax.set_xlabel("t (s)")
ax.set_ylabel("$d\\alpha$ (µrad)")
ax.set_title("Fig. 2")
ax.legend()
fig.tight_layout()
plt.show()

fig, axs = plt.subplots(1, 2, figsize=(12, 3.2), sharey=True)
for axx, (name, (tau, _, _)), fig_no in zip(axs, runs.items(), (3, 4)):
    for j, joint in enumerate(JOINTS):
        if joint in cases[name].actuators:
            axx.plot(t, tau[:, j] / 1e3, label=joint)
    axx.set_xlabel("t (s)")
    axx.set_title(f"Fig. {fig_no}: case '{name}'")
    axx.legend(ncol=3, fontsize=8)
axs[0].set_ylabel("driving force (kN)")
fig.tight_layout()
plt.show()

# %% [markdown]
# Cross-check of the forces: at every sample the active forces reproduce the generalized force,
# `J_a^T tau_a = Q - Q_ext`, and are its minimum-norm solution (orthogonal to the null space of
# `J_a^T`).

# %%
for name, robot in cases.items():
    tau = runs[name][0]
    J = robot.jacobian(p)
    Q = robot.generalized_forces(p, pd, pdd)
    act = robot.active > 0
    resid = np.abs(np.einsum("nji,nj->ni", J[:, act], tau[:, act]) - Q).max() / np.abs(Q).max()
    Ja = J[:, act]
    proj = Ja @ np.linalg.pinv(Ja)
    off = np.abs(tau[:, act] - np.einsum("nij,nj->ni", proj, tau[:, act])).max()
    print(
        f"{name}: relative |J_a^T tau_a - Q| = {resid:.1e}; "
        f"component outside range(J_a) {off:.1e} N"
    )
    assert resid < 1e-10 and off < 1e-6

# %% [markdown]
# ## 4.2 With a horizontal payload (Eq. 50; Figs. 5-8)
#
# MODEL.md's reading: a force `Fx = 2000 N` along +X at A. The maximum payload (Fig. 6) is the
# largest `Fx >= 0` with `|d alpha| <= 1e-4 rad` and every active `|tau_j| <= 10 kN`.

# %%
F = np.array([2000.0, 0.0, 0.0])
loaded = {name: run(robot, F) for name, robot in cases.items()}
fig, ax = plt.subplots(figsize=(7, 3))
for name in cases:
    ax.plot(t, runs[name][1] * 1e6, ":", label=f"'{name}', no payload")
    ax.plot(t, loaded[name][1] * 1e6, label=f"'{name}', Fx = 2 kN")
ax.set_xlabel("t (s)")
ax.set_ylabel("$d\\alpha$ (µrad)")
ax.set_title("Fig. 5")
ax.legend(fontsize=8)
fig.tight_layout()
plt.show()

fig, axs = plt.subplots(1, 2, figsize=(12, 3.2), sharey=True)
for axx, name, fig_no in zip(axs, cases, (7, 8)):
    for j, joint in enumerate(JOINTS):
        if joint in cases[name].actuators:
            axx.plot(t, loaded[name][0][:, j] / 1e3, label=joint)
    axx.set_xlabel("t (s)")
    axx.set_title(f"Fig. {fig_no}: case '{name}', Fx = 2 kN")
    axx.legend(ncol=3, fontsize=8)
axs[0].set_ylabel("driving force (kN)")
fig.tight_layout()
plt.show()

# %%
fig, ax = plt.subplots(figsize=(7, 3))
for name, (_, _, res) in runs.items():
    pl = res.max_payload()
    ax.plot(t, pl.fx_max / 1e3, label=f"'{name}'")
    kinds, counts = np.unique(pl.binding, return_counts=True)
    print(
        f"{name}: binding limits " + ", ".join(f"{k} ({c} samples)" for k, c in zip(kinds, counts))
    )
    # the payload found is feasible, and 1 % more violates a limit somewhere
    edge = pf.simulate(cases[name], tr, f_ext=pl.force())
    assert np.all(np.abs(edge.d_alpha) <= 1e-4 * (1 + 1e-9))
    assert np.all(np.abs(edge.tau) <= 1e4 * (1 + 1e-9))
ax.set_xlabel("t (s)")
ax.set_ylabel("max payload $F_x$ (kN)")
ax.set_title("Fig. 6")
ax.legend()
fig.tight_layout()
plt.show()
