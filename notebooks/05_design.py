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
# # Design study: workspace maps and a design sweep
#
# The paper analyses one design along one path. This notebook asks the designer's questions
# with `pkmflex.workspace_map` and `pkmflex.sweep`: where can the paper's machine go, where is
# it weak, and which link lengths, column distance and strut parts keep the deformation and the
# forces low, with and without the additional branches. Every number below is computed here;
# the text only says where to look.

# %%
import tempfile
from pathlib import Path

import matplotlib.pyplot as plt
import numpy as np
import pandas as pd
from IPython.display import Markdown, display

import pkmflex as pf
from pkmflex.design import workspace
from pkmflex.plots import design_figures

pd.set_option("display.width", 160)
pd.set_option("display.max_columns", 20)
CASES = tuple(pf.PAPER_CASES)

# %% [markdown]
# ## 1. Maps of the paper's design
#
# The plane (x, y) at alpha = 0, static, every check on: reach, strut lengths, the sliders on
# their columns and the active struts within their telescopic range
# `[max(l_i1, l_i2), l_i1 + l_i2]`. Values are shown wherever the model is defined; the solid
# line is the reachable boundary, the dashed one the feasible workspace.

# %%
robot = {c: pf.Manipulator.paper_case(c) for c in CASES}
x, y = workspace.default_axes(pf.Parameters.paper(), "xy", (201, 161))
maps = {c: pf.workspace_map(robot[c], x, y, alpha=0.0) for c in CASES}
rows = []
for c, m in maps.items():
    feasible = m.valid
    rows.append(
        {
            "case": c,
            **{k: v for k, v in m.counts.items()},
            "feasible share": feasible.mean(),
            "max |d_alpha| feasible (urad)": np.nanmax(np.abs(m.d_alpha[feasible])) * 1e6
            if feasible.any()
            else np.nan,
            "min payload feasible (N)": np.nanmin(m.max_payload[feasible])
            if feasible.any()
            else np.nan,
        }
    )
pd.DataFrame(rows).set_index("case")

# %%
fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
for ax, (c, m) in zip(axes, maps.items()):
    X, Y = np.meshgrid(m.x, m.rows)
    im = ax.imshow(
        np.where(m.model_valid, m.d_alpha * 1e6, np.nan),
        origin="lower",
        extent=[m.x[0], m.x[-1], m.rows[0], m.rows[-1]],
        aspect="auto",
        cmap="RdBu_r",
        vmin=-80,
        vmax=80,
    )
    ax.contour(X, Y, m.valid.astype(float), levels=[0.5], colors="k", linestyles="--")
    ax.plot([-0.4, 0.4], [0.4, 0.4], color="magenta", lw=2)
    ax.set_title(f"{c}: d_alpha (urad), alpha = 0, static")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    fig.colorbar(im, ax=ax, label="urad")
fig.tight_layout()

# %% [markdown]
# In the plane of the paper's path, (x, alpha) at y = 0.4 m, the path itself is a straight line
# (magenta). Strut 3 is where case "two" fails: along the path it must be far longer than its
# two parts.

# %%
xa, al = workspace.default_axes(pf.Parameters.paper(), "x-alpha", (201, 121))
plane = {c: pf.workspace_map(robot[c], xa, 0.4, alpha=al) for c in CASES}
fig, axes = plt.subplots(1, 3, figsize=(15, 4.2))
for ax, (c, m) in zip(axes, plane.items()):
    im = ax.imshow(
        np.where(m.model_valid, m.max_payload / 1e3, np.nan),
        origin="lower",
        extent=[m.x[0], m.x[-1], m.rows[0], m.rows[-1]],
        aspect="auto",
        cmap="viridis",
        vmin=0,
        vmax=20,
    )
    ax.plot([-0.4, 0.4], [-np.pi / 10, np.pi / 10], color="magenta", lw=2)
    ax.set_title(f"{c}: max payload +X at A (kN), y = 0.4 m")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("alpha (rad)")
    fig.colorbar(im, ax=ax, label="kN")
fig.tight_layout()
two = plane["two"]
display(
    Markdown(
        f"Case two in this plane: {two.counts.get('strut out of telescopic range', 0)} of "
        f"{two.valid.size} points have a strut outside its telescopic range; strut 3 there spans "
        f"{np.nanmin(two.q[4]):.3f} to {np.nanmax(two.q[4]):.3f} m against "
        f"l31 + l32 = {pf.Parameters.paper().l31 + pf.Parameters.paper().l32:.2f} m."
    )
)

# %% [markdown]
# The same maps as files, as `pkmflex workspace` writes them (heatmaps with colour bars, the
# reachable and feasible boundaries and the paper's path; data as `.npz`):

# %%
out = Path(tempfile.mkdtemp(prefix="pkmflex-design-"))  # the figures, outside the repository
written = workspace.write(maps["one"], out / "maps_one", prefix="one")
[p.name for p in written]

# %% [markdown]
# ## 2. A sweep over the link lengths, the column distance and strut 3's parts
#
# 5 x 5 x 5 values of `L1`, `L2`, `d` (Table 1's values among them), and 3 x 3 of strut 3's
# parts `l31`, `l32` (the other parameters from Table 1), for the three cases along the
# paper's path (1001 samples), every
# check on. The rest of Table 1 is kept, including strut 3's masses, so a longer strut 3 is
# only a geometric change here.

# %%
grid = {
    "L1": np.linspace(1.05, 1.25, 5),
    "L2": np.linspace(1.05, 1.25, 5),
    "d": np.linspace(1.07, 1.27, 5),
    "l31": [1.0, 1.5, 2.0],
    "l32": [0.5, 1.0, 1.4],
}
traj = pf.paper_trajectory()
df = pf.sweep(grid, trajectory=traj)
display(
    Markdown(
        f"{len(df)} rows, {df.design.nunique()} designs x {df.case.nunique()} "
        f"cases, {len(df) * len(traj):.3g} kernel samples."
    )
)
df.groupby("case").status.value_counts().unstack(fill_value=0)

# %%
# the paper's L1, L2 and d, with every pair of strut 3's parts
near = df[np.isclose(df.L1, 1.15) & np.isclose(df.L2, 1.15) & np.isclose(df.d, 1.17)]
cols = [
    "case",
    "l31",
    "l32",
    "status",
    "max_abs_d_alpha",
    "peak_tau",
    "min_max_payload",
    "l3_min",
    "l3_max",
]
near[cols].sort_values(["case", "l31", "l32"])

# %% [markdown]
# The Pareto plot (max |d_alpha| against the peak actuator force, feasible designs only) and
# the sensitivity of the metrics to each swept parameter:

# %%
front = design_figures.pareto_plot(df, out / "pareto.png")
design_figures.sensitivity_plot(df, out / "sensitivity.png")
display(Markdown(f"![Pareto]({out / 'pareto.png'})"))
display(Markdown(f"![sensitivity]({out / 'sensitivity.png'})"))

# %% [markdown]
# ## 3. What the sweep recommends, in numbers
#
# Per case, the feasible design (status ok) with the least max |d_alpha|, and the one with the
# largest minimum payload; then, design by design, what the additional branches change.

# %%
ok = df[df.status == "ok"]
best = []
for c in CASES:
    r = ok[ok.case == c]
    if r.empty:
        continue
    for goal, row in (
        ("least max |d_alpha|", r.loc[r.max_abs_d_alpha.idxmin()]),
        ("largest min payload", r.loc[r.min_max_payload.idxmax()]),
    ):
        best.append(
            {
                "case": c,
                "goal": goal,
                "design": int(row.design),
                **{k: row[k] for k in grid},
                "max |d_alpha| (urad)": row.max_abs_d_alpha * 1e6,
                "peak tau (N)": row.peak_tau,
                "min payload (N)": row.min_max_payload,
            }
        )
best = pd.DataFrame(best)
best

# %%
wide = ok.pivot_table(index="design", columns="case", values="max_abs_d_alpha")
both = wide.dropna()
ratio_one = (both["one"] / both["none"]).describe()
ratio_two = (both["two"] / both["one"]).describe() if "two" in both else None
lines = [f"Designs feasible in all three cases: {len(both)} of {df.design.nunique()}."]
if len(both):
    lines.append(
        f"One additional branch: max |d_alpha| one / none = {ratio_one['min']:.3f} to "
        f"{ratio_one['max']:.3f} (median {ratio_one['50%']:.3f})."
    )
    lines.append(
        f"Two additional branches: max |d_alpha| two / one = {ratio_two['min']:.3f} "
        f"to {ratio_two['max']:.3f} (median {ratio_two['50%']:.3f})."
    )
    b1 = best[(best.case == "one") & (best.goal == "least max |d_alpha|")].iloc[0]
    b2 = best[(best.case == "two") & (best.goal == "least max |d_alpha|")]
    lines.append(
        f"Least deformation with one branch: {b1['max |d_alpha| (urad)']:.2f} urad at L1 = "
        f"{b1.L1:.3g} m, L2 = {b1.L2:.3g} m, d = {b1.d:.3g} m (peak force "
        f"{b1['peak tau (N)']:.0f} N)."
    )
    if len(b2):
        b2 = b2.iloc[0]
        lines.append(
            f"With two branches: {b2['max |d_alpha| (urad)']:.2f} urad at L1 = {b2.L1:.3g} m, "
            f"L2 = {b2.L2:.3g} m, d = {b2.d:.3g} m, l31 = {b2.l31:.3g} m, l32 = {b2.l32:.3g} m "
            f"(peak force {b2['peak tau (N)']:.0f} N)."
        )
display(Markdown("\n\n".join(lines)))

# %% [markdown]
# Strut 3 needs parts that together span its whole range along the path: the designs of case
# two with status ok are exactly those whose `l31 + l32` covers `l3_max` and whose longer part
# is at most `l3_min`. The check, from the table itself:

# %%
two_rows = df[df.case == "two"]
fits = (two_rows.l31 + two_rows.l32 >= two_rows.l3_max) & (
    np.maximum(two_rows.l31, two_rows.l32) <= two_rows.l3_min
)
pd.crosstab(two_rows.status, fits.rename("strut 3 fits"))

# %% [markdown]
# The recommendation, computed from the table above (minimum-norm force distribution, the
# paper's path, Table 1 for every parameter not swept):

# %%
text = []
if len(both):
    b1 = best[(best.case == "one") & (best.goal == "least max |d_alpha|")].iloc[0]
    # strut 3's parts do not enter case one
    edge = [k for k in ("L1", "L2", "d") if b1[k] in (np.min(grid[k]), np.max(grid[k]))]
    better = (both["one"] < both["none"]).mean()
    worse = (both["two"] > both["one"]).mean()
    text.append(
        f"- One additional branch (actuated strut 1) lowers max |d_alpha| below the "
        f"non-redundant machine's in {better:.0%} of the {len(both)} designs feasible in every "
        f"case, by a factor {1 / ratio_one['50%']:.2f} (median)."
    )
    text.append(
        f"- The second additional branch (strut 3) raises it again in {worse:.0%} of them, by "
        f"a factor {ratio_two['50%']:.2f} (median): under the minimum-norm distribution strut 3 "
        "takes load it then deforms under, so it is not worth adding for deformation."
    )
    text.append(
        f"- Best one-branch design of this grid: L1 = {b1.L1:.3g} m, L2 = {b1.L2:.3g} m, "
        f"d = {b1.d:.3g} m, max |d_alpha| {b1['max |d_alpha| (urad)']:.2f} urad against "
        f"{near[near.case == 'one'].max_abs_d_alpha.iloc[0] * 1e6:.2f} urad "
        "for Table 1's lengths"
        + (
            f"; it lies on the edge of the grid in {', '.join(edge)}, so the next sweep should "
            "extend those axes."
            if edge
            else "."
        )
    )
display(Markdown("\n".join(text)))
