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
# # Motion: forward dynamics, integration, tracking under force limits, and the machine drawn
#
# The paper computes what the actuators must do for a given motion (Eqs. 42-43, 50). This
# notebook goes the other way: the forward dynamics `pddot = M^-1 (J_a^T tau_a + Q_ext - C - G)`,
# emitted from the same `M`, `C`, `G` as the inverse dynamics, integrated in time
# (`pkmflex.integrate`), a computed-torque controller with saturation at the force limits
# (`pkmflex.track`), and the machine itself drawn to scale (the paper's missing Fig. 1).

# %%

import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np

import pkmflex as pf
from pkmflex.motion import tracking
from tests.reference.bodies import state_energy  # the independent body model of the tests

FIGURES = Path(tempfile.mkdtemp(prefix="pkmflex-motion-"))  # outside the repository

# %% [markdown]
# ## Inverse, then forward dynamics
#
# At random valid states, the minimum-norm forces of the inverse dynamics fed back into the
# forward dynamics return the accelerations they were computed for; adding forces from the null
# space of `J_a^T` (internal forces of the redundant machines) changes nothing.

# %%
for case in ("none", "one", "two"):
    robot = pf.Manipulator.paper_case(case)
    p, pd, pdd = pf.random_states(1000, seed=1, robot=robot)
    tau = robot.actuator_forces(p, pd, pdd)
    back = robot.forward_dynamics(p, pd, tau)
    err = (np.abs(back - pdd).max(axis=1) / np.abs(pdd).max(axis=1)).max()
    print(f"{case}: max relative error of pddot over 1000 states {err:.1e}")
    assert err < 1e-10

# %% [markdown]
# ## The round trip along the paper's path
#
# The forces of the inverse dynamics along the planned path, taken from the jerk-limited
# profile itself at any time (`traj.at(t)`), drive the forward dynamics from the path's start;
# the integrated motion (DOP853, rtol 1e-10) stays on the path.

# %%
traj = pf.paper_trajectory()
fig, ax = plt.subplots(figsize=(7.5, 3.2))
for case in ("none", "one", "two"):
    robot = pf.Manipulator.paper_case(case)
    res = pf.integrate(
        robot,
        traj.t,
        traj.p[0],
        traj.pdot[0],
        lambda t, p, pdot: robot.actuator_forces(*traj.at(t)),
    )
    dev = np.abs(res.p - traj.p)
    ax.semilogy(res.t, np.maximum(np.hypot(dev[:, 0], dev[:, 1]), 1e-18), label=case)
    print(
        f"{case}: {res.message}; at the end |A - A_path| = {np.hypot(*dev[-1, :2]):.1e} m, "
        f"|alpha - alpha_path| = {dev[-1, 2]:.1e} rad ({res.nfev} evaluations)"
    )
    assert dev[:, :2].max() < 1e-6 and dev[:, 2].max() < 1e-6
ax.set_xlabel("t (s)")
ax.set_ylabel("|A - A_path| (m)")
ax.legend()
ax.grid(alpha=0.3)
fig.tight_layout()
plt.show()

# %% [markdown]
# ## Energy without forces
#
# With `tau = 0` and no external force the machine falls and swings; its kinetic plus potential
# energy, computed from the body positions alone (`tests/reference/bodies.py`, body velocities by
# differences of body positions along the motion), stays constant.

# %%
fig, ax = plt.subplots(figsize=(7.5, 3.2))
t = np.linspace(0.0, 1.0, 201)
for case in ("none", "one", "two"):
    robot = pf.Manipulator.paper_case(case)
    res = pf.integrate(robot, t, [-0.2, 0.5, 0.1], [0.3, 0.2, -0.5], np.zeros(5))
    E, T = state_energy(robot.params, robot.actuators, res.p, res.pdot)
    drift = (E - E[0]) / T.max()
    ax.plot(res.t, drift, label=case)
    print(
        f"{case}: kinetic energy up to {T.max() / 1e3:.1f} kJ, energy drift "
        f"{np.abs(drift).max():.1e} of it"
    )
    assert np.abs(drift).max() < 1e-9
ax.set_xlabel("t (s)")
ax.set_ylabel("(E - E0) / max T")
ax.legend()
ax.grid(alpha=0.3)
fig.tight_layout()
plt.show()

# %% [markdown]
# ## Many initial conditions at once (RK4)
#
# A fixed-step RK4 integrates a batch of trajectories, each stage one call of the compiled
# kernel over the batch; a trajectory that leaves the workspace stops with its reason.

# %%
robot = pf.Manipulator.paper_case("two")
p0 = np.column_stack([np.linspace(-0.3, 0.3, 25), np.full(25, 0.5), np.zeros(25)])
v0 = np.column_stack([np.linspace(-3.0, 3.0, 25), np.zeros(25), np.zeros(25)])
hold = robot.actuator_forces(p0, np.zeros_like(p0), np.zeros_like(p0))
t = np.linspace(0.0, 0.5, 251)
batch = pf.integrate(robot, t, p0, v0, lambda tt, p, pdot: hold, method="RK4")
print(
    f"{batch.completed.sum()} of 25 completed; stops: "
    + ", ".join(
        f"{r} ({n})"
        for r, n in zip(*np.unique([r for r in batch.reason if r is not None], return_counts=True))
    )
)
fig, ax = plt.subplots(figsize=(7.5, 3.2))
for j in range(25):
    ax.plot(batch.t, batch.p[j, :, 0], color="tab:red" if not batch.completed[j] else "0.4", lw=0.9)
ax.axhline(robot.params.L1 - robot.params.d / 2, color="k", ls=":", lw=0.8)
ax.axhline(robot.params.d / 2 - robot.params.L2, color="k", ls=":", lw=0.8)
ax.set_xlabel("t (s)")
ax.set_ylabel("x (m)")
ax.set_title("held forces, initial x-speeds -3 .. 3 m/s (red: stopped)")
fig.tight_layout()
plt.show()

# %% [markdown]
# ## Tracking under force limits
#
# The same jerk-limited path run `s` times faster (limits `s v, s^2 a, s^3 j`) needs
# `Q = s^2 (M pddot + C) + G`, so every minimum-norm force is affine in `s^2` and the largest
# `s` within 10 kN is exact (`pkmflex.time_scale_limit`). Beyond it a computed-torque controller
# (`kp = 400 / s^2`, `kd = 40 / s`) saturates and the error grows.

# %%
robot = pf.Manipulator.paper_case("two")
s_max, binding, t_bind = pf.time_scale_limit(robot, traj, tau_max=1e4)
print(
    f"the paper's path can run {s_max:.4f} times faster before {binding} exceeds 10 kN "
    f"(at t = {t_bind:.3f} s of the original path)"
)
for factor in (0.95, 1.2):
    run = pf.track(robot, tracking.scaled(traj, factor * s_max), kp=400.0, kd=40.0)
    print(f"{factor:.2f} x s_max: {run.summary()}")
pf.plots.tracking_figure(
    FIGURES / "tracking.png",
    run,
    title=f"case two, {1.2 * s_max:.3f} times faster than the paper's path",
)
plt.figure(figsize=(9, 7.5))
plt.imshow(plt.imread(FIGURES / "tracking.png"))
plt.axis("off")
plt.show()

# %% [markdown]
# ## The machine: Fig. 1 reconstructed, and forces along the path
#
# To scale, at the paper's start pose: strut 3 must reach 2.38 m while its two parts measure
# 1.5 m together, so the drawing shows the gap between them. Below, mid-path with the forces
# of the payload case as colours and the platform deformation magnified.

# %%
pf.plots.figure1(FIGURES / "fig1.png")
k = 450
robot = pf.Manipulator.paper_case("two")
run = pf.simulate(robot, traj, f_ext=[2000.0, 0.0, 0.0])
fig, axs = plt.subplots(1, 2, figsize=(12, 7.5))
axs[0].imshow(plt.imread(FIGURES / "fig1.png"))
axs[0].axis("off")
d = pf.plots.draw(
    robot, traj.p[k], forces=run.tau[k], ax=axs[1], d_alpha=run.d_alpha[k], magnify=2000.0
)
axs[1].set_title(f"t = {traj.t[k]:.3f} s, Fx = 2 kN at A", fontsize=10)
fig.tight_layout()
plt.show()
print({name: np.round(v, 4).tolist() for name, v in d.points.items() if name != "lengths"})
