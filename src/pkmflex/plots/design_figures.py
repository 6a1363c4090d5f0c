"""Figures of the design tools (matplotlib, extra ``plot``): workspace heatmaps, and the Pareto
and sensitivity plots of a sweep's table.

Every heatmap has a colour bar with its unit, the reachable workspace's boundary (solid) and the
feasible one (every check passes, dashed) drawn over it, and the paper's path overlaid where it
lies in the map's plane.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..engine import optional
from ..model.parameters import PARAMETER_NAMES
from ..model.study import PAPER_END, PAPER_START
from .figures import CASE_COLOURS, save

#: Colour of every reason code in the validity map.
REASON_COLOURS = {
    "valid": "#4daf4a",
    "unreachable": "#ffffff",
    "zero strut length": "#000000",
    "slider off column": "#ff7f00",
    "singular": "#e41a1c",
    "non-finite result": "#999999",
    "strut out of telescopic range": "#377eb8",
    "non-finite input": "#999999",
    "alpha out of range": "#999999",
}
BINDING_COLOURS = {
    "d_alpha": "#984ea3",
    "q1": "tab:blue",
    "q2": "tab:orange",
    "l1": "tab:green",
    "l2": "tab:red",
    "l3": "tab:purple",
    "none": "#dddddd",
}

#: The maps written by :func:`workspace_figures`: file stem -> (title, unit).
MAPS = {
    "validity": ("validity (reason of every point)", ""),
    "cond": ("cond(J_a), log10", "log10 (-)"),
    "d_alpha": ("angular deformation d_alpha", "urad"),
    "peak_tau": ("largest |tau_j| over the active actuators", "kN"),
    "max_payload": ("maximum payload at A along +X", "kN"),
    "binding": ("limit binding the maximum payload along +X", ""),
}


#: The maps of the extras (:func:`pkmflex.workspace_map` with ``distributions=`` or
#: ``stiffness=``), written where the map carries them: file stem -> (title, unit).
EXTRA_MAPS = {
    **{
        f"d_alpha_{k}": (f"d_alpha under the {k.replace('_', '-')} forces", "urad")
        for k in ("weighted", "min_deformation", "min_max_force")
    },
    "force_ratio": ("least max_j |tau_j| / tau_max_j (> 1: infeasible)", "-"),
    "k_min": ("softest principal stiffness, log10", "log10 (N/m)"),
    "k_x": ("stiffness along x, 1 / C_xx, log10", "log10 (N/m)"),
    "k_y": ("stiffness along y, 1 / C_yy, log10", "log10 (N/m)"),
    "k_alpha": ("rotational stiffness, 1 / C_alpha alpha, log10", "log10 (N m/rad)"),
    "lowest_hz": ("lowest natural frequency of the elastic model", "Hz"),
}


def _extent(m):
    return [m.x[0], m.x[-1], m.rows[0], m.rows[-1]]


def _frame(ax, m, title, path=True):
    ylabel = "y (m)" if m.plane == "xy" else "alpha (rad)"
    fixed = f"alpha = {m.fixed:.4g} rad" if m.plane == "xy" else f"y = {m.fixed:.4g} m"
    ax.set_xlabel("x of A (m)")
    ax.set_ylabel(ylabel)
    ax.set_title(f"{title}\n{','.join(m.actuators)}; {fixed}", fontsize=9)
    X, R = np.meshgrid(m.x, m.rows)
    if m.reachable.any() and not m.reachable.all():
        ax.contour(X, R, m.reachable.astype(float), levels=[0.5], colors="k", linewidths=1.2)
    if m.valid.any() and not m.valid.all():
        ax.contour(
            X, R, m.valid.astype(float), levels=[0.5], colors="k", linewidths=0.9, linestyles="--"
        )
    if path:
        xs = [PAPER_START[0], PAPER_END[0]]
        if m.plane == "xy":
            ys = [PAPER_START[1], PAPER_END[1]]
            label = "paper's path of A (alpha varies along it)"
        else:
            ys = [PAPER_START[2], PAPER_END[2]]
            label = "paper's path (x, alpha)"
        lo, hi = min(m.rows[0], m.rows[-1]), max(m.rows[0], m.rows[-1])
        if m.plane == "xy" or math.isclose(m.fixed, PAPER_START[1]):
            if lo <= min(ys) and max(ys) <= hi:
                ax.plot(xs, ys, color="magenta", lw=2.0, label=label)
                ax.legend(fontsize=7, loc="lower left", framealpha=0.8)


def _heat(plt, m, values, title, unit, path, cmap="viridis", symmetric=False):
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    v = np.where(m.model_valid, values, np.nan)
    kw = {}
    finite = v[np.isfinite(v)]
    if finite.size:
        # the colours span the 1st to 99th percentile: the few points next to the reach limit
        # or a singularity would otherwise take the whole scale (the bar's arrows say so)
        lo, hi = np.percentile(finite, [1, 99])
        if symmetric:
            lim = max(abs(lo), abs(hi)) or 1.0
            lo, hi = -lim, lim
        kw = {"vmin": lo, "vmax": hi if hi > lo else lo + 1.0}
    im = ax.imshow(
        v,
        origin="lower",
        extent=_extent(m),
        aspect="auto",
        cmap=cmap,
        interpolation="nearest",
        **kw,
    )
    bar = fig.colorbar(im, ax=ax, extend="both")
    bar.set_label(unit)
    _frame(ax, m, title, path)
    return fig


def _categories(plt, m, labels, colours, title, path):
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch

    names = [n for n in colours if (labels == n).any()]
    index = np.full(labels.shape, np.nan)
    for k, n in enumerate(names):
        index[labels == n] = k
    fig, ax = plt.subplots(figsize=(6.4, 5.0))
    ax.imshow(
        index,
        origin="lower",
        extent=_extent(m),
        aspect="auto",
        cmap=ListedColormap([colours[n] for n in names] or ["white"]),
        vmin=-0.5,
        vmax=max(len(names), 1) - 0.5,
        interpolation="nearest",
    )
    _frame(ax, m, title, path)
    handles = [Patch(facecolor=colours[n], edgecolor="0.5", label=n) for n in names]
    path_legend = ax.get_legend()
    ax.legend(
        handles=handles,
        fontsize=7,
        loc="upper center",
        bbox_to_anchor=(0.5, -0.12),
        ncol=3,
        frameon=False,
    )
    if path_legend is not None:
        ax.add_artist(path_legend)
    return fig


def workspace_figures(m, out_dir, prefix: str = "ws", path: bool = True) -> list:
    """Write the heatmaps of a :class:`~pkmflex.WorkspaceMap` as PNG files into ``out_dir``:
    ``<prefix>_<map>.png`` for every map of :data:`MAPS`, and of :data:`EXTRA_MAPS` that the
    map carries (a stiffness that is infinite everywhere, e.g. ``k_x`` with rigid drives and
    links, is not drawn); returns their paths."""
    plt = optional.pyplot()
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    written = []
    figs = {
        "validity": _categories(plt, m, m.reasons, REASON_COLOURS, MAPS["validity"][0], path),
        "cond": _heat(plt, m, np.log10(m.cond), *MAPS["cond"], path, cmap="magma_r"),
        "d_alpha": _heat(
            plt, m, m.d_alpha * 1e6, *MAPS["d_alpha"], path, cmap="RdBu_r", symmetric=True
        ),
        "peak_tau": _heat(plt, m, m.peak_tau / 1e3, *MAPS["peak_tau"], path, cmap="cividis"),
        "max_payload": _heat(
            plt,
            m,
            np.where(np.isinf(m.max_payload), np.nan, m.max_payload) / 1e3,
            *MAPS["max_payload"],
            path,
            cmap="viridis",
        ),
        "binding": _categories(
            plt,
            m,
            np.where(m.model_valid, m.binding, ""),
            BINDING_COLOURS,
            MAPS["binding"][0],
            path,
        ),
    }
    extra = getattr(m, "extra", {})
    for name, (title, unit) in EXTRA_MAPS.items():
        if name not in extra:
            continue
        v = extra[name]
        if name.startswith("d_alpha"):
            figs[name] = _heat(plt, m, v * 1e6, title, unit, path, cmap="RdBu_r", symmetric=True)
        elif name in ("force_ratio", "lowest_hz"):
            figs[name] = _heat(plt, m, v, title, unit, path, cmap="cividis")
        elif np.isfinite(v).any():  # a stiffness: infinite along rigid chains, not drawn
            with np.errstate(divide="ignore"):
                logk = np.log10(np.where(np.isinf(v), np.nan, v))
            figs[name] = _heat(plt, m, logk, title, unit, path, cmap="viridis")
    for name, fig in figs.items():
        p = out / f"{prefix}_{name}.png"
        save(fig, p)
        written.append(p)
    return written


def pareto_front(x, y) -> np.ndarray:
    """(N,) bool: the points not dominated (no other point is <= in both and < in one)."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    ok = np.isfinite(x) & np.isfinite(y)
    front = np.zeros(x.shape, dtype=bool)
    idx = np.flatnonzero(ok)
    order = idx[np.lexsort((y[idx], x[idx]))]
    best = np.inf
    for i in order:
        if y[i] < best:
            front[i] = True
            best = y[i]
    return front


def pareto_plot(df, path, only_ok: bool = True):
    """max |d_alpha| against the peak actuator force, one colour per case, the Pareto front of
    each case drawn as a line; writes ``path`` (PNG) and returns the front rows."""
    plt = optional.pyplot()
    fig, ax = plt.subplots(figsize=(7.0, 5.0))
    rows = df[df.status == "ok"] if only_ok else df
    fronts = []
    for case in dict.fromkeys(rows.case):
        r = rows[rows.case == case]
        x, y = r.peak_tau.to_numpy() / 1e3, r.max_abs_d_alpha.to_numpy() * 1e6
        colour = CASE_COLOURS.get(case)
        ax.scatter(x, y, s=8, alpha=0.4, color=colour, label=f"{case} ({len(r)} designs)")
        f = pareto_front(x, y)
        o = np.argsort(x[f])
        ax.plot(x[f][o], y[f][o], "-o", ms=3, color=colour, lw=1.2)
        fronts.append(r[f])
    ax.set_xlabel("peak actuator force max_j max_t |tau_j| (kN)")
    ax.set_ylabel("max |d_alpha| along the path (urad)")
    ax.set_title(
        "Designs: deformation against actuator force (lines: Pareto fronts)"
        + ("; status ok only" if only_ok else ""),
        fontsize=9,
    )
    ax.legend(fontsize=8)
    ax.grid(alpha=0.3)
    save(fig, path)
    import pandas as pd

    return pd.concat(fronts) if fronts else rows.iloc[:0]


def sensitivity_plot(
    df, path, parameters=None, metrics=("max_abs_d_alpha", "peak_tau", "min_max_payload")
):
    """Per swept parameter (columns) and metric (rows): the metric against the parameter's
    value, median over the other parameters with their min-max band, one colour per case."""
    plt = optional.pyplot()
    if parameters is None:
        given = df.attrs.get("varied", PARAMETER_NAMES)
        parameters = [n for n in given if n in df.columns and df[n].nunique() > 1]
    if not parameters:
        raise ValueError("no parameter varies in the table: nothing to plot")
    scale = {
        "max_abs_d_alpha": (1e6, "urad"),
        "peak_tau": (1e-3, "kN"),
        "min_max_payload": (1e-3, "kN"),
        "mean_max_payload": (1e-3, "kN"),
    }
    fig, axes = plt.subplots(
        len(metrics),
        len(parameters),
        squeeze=False,
        figsize=(3.2 * len(parameters), 2.6 * len(metrics)),
    )
    ok = df[df.status == "ok"]
    units = df.attrs.get("units", {})
    for c, name in enumerate(parameters):
        for r, metric in enumerate(metrics):
            ax = axes[r][c]
            k, unit = scale.get(metric, (1.0, units.get(metric, "")))
            for case in dict.fromkeys(ok.case):
                rows = ok[(ok.case == case) & ok[name].notna() & (ok[name] != "")]
                g = rows.groupby(name)[metric]
                v = g.median().index.to_numpy()
                ax.plot(
                    v,
                    g.median().to_numpy() * k,
                    "-o",
                    ms=3,
                    color=CASE_COLOURS.get(case),
                    label=case,
                )
                ax.fill_between(
                    v,
                    g.min().to_numpy() * k,
                    g.max().to_numpy() * k,
                    color=CASE_COLOURS.get(case),
                    alpha=0.15,
                )
            if r == len(metrics) - 1:
                ax.set_xlabel(f"{name} ({units.get(name, '')})")
            if c == 0:
                ax.set_ylabel(f"{metric} ({unit})", fontsize=8)
            ax.grid(alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.suptitle(
        "Sensitivity: median over the other parameters, band = min to max (status ok)", fontsize=9
    )
    save(fig, path)


__all__ = [
    "workspace_figures",
    "pareto_plot",
    "pareto_front",
    "sensitivity_plot",
    "MAPS",
    "REASON_COLOURS",
]
