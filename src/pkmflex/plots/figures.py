"""Figures 2-8 of the paper from simulation results (matplotlib, extra ``plot``).

Each figure is written as an image (PNG, SVG or PDF) together with a CSV of the data it shows
(same name, ``.csv``). matplotlib is imported on first use, with the non-interactive Agg
backend. Every time axis marks the phases of the S-profile (numbered bands, named in a line
under the axes).
"""

from __future__ import annotations

import textwrap
from collections import Counter
from pathlib import Path

import numpy as np

from .drawing import MachineDrawing, draw, figure1  # noqa: F401  (pf.plots.draw)
from .manipulator import JOINTS
from .simulation import write_csv

#: Line colour per actuator, shared by every force figure.
ACTUATOR_COLOURS = {
    "q1": "tab:blue",
    "q2": "tab:orange",
    "l1": "tab:green",
    "l2": "tab:red",
    "l3": "tab:purple",
}
#: Line colour per paper case.
CASE_COLOURS = {"none": "0.45", "one": "tab:blue", "two": "tab:red"}
CASE_LABELS = {
    "none": "none (q1, q2, l2)",
    "one": "one additional branch (+ l1)",
    "two": "two additional branches (+ l1, l3)",
}
#: Colour per binding limit of the maximum payload.
BINDING_COLOURS = {"d_alpha": "black", "none": "white", **ACTUATOR_COLOURS}
#: What each actuator is, for the figures.
ACTUATOR_NAMES = {
    "q1": "slider 1",
    "q2": "slider 2",
    "l1": "strut 1",
    "l2": "strut 2",
    "l3": "strut 3",
}

FORMATS = ("png", "svg", "pdf")


def _pyplot():
    try:
        import matplotlib
    except ImportError:
        raise ImportError(
            "the figures need matplotlib: pip install pkmflex[plot] (or pkmflex[all])"
        ) from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def require() -> None:
    """Raise the ImportError naming the extra if matplotlib is missing (before a long run)."""
    _pyplot()


def _legend(ax, ncol=2):
    """A legend below the axes, so that no curve is hidden."""
    ax.legend(fontsize=8, ncol=ncol, loc="upper center", bbox_to_anchor=(0.5, -0.16), frameon=False)


def _save(fig, path, dpi=120):
    fig.savefig(path, dpi=dpi, bbox_inches="tight")
    import matplotlib.pyplot as plt

    plt.close(fig)


def _label(case):
    return CASE_LABELS.get(case, case)


def mark_phases(axes, phases, caption_fig=None):
    """Shade every other phase of the S-profile on each of ``axes`` and number the phases at
    the top of the first; with ``caption_fig``, name them in a line under the figure."""
    if not phases:
        return
    for ax in axes:
        for k, (t0, t1, _) in enumerate(phases):
            if k % 2 == 0:
                ax.axvspan(t0, t1, color="0.93", zorder=0, lw=0)
    top = axes[0]
    for k, (t0, t1, _) in enumerate(phases):
        top.text(
            0.5 * (t0 + t1),
            1.0,
            str(k + 1),
            transform=top.get_xaxis_transform(),
            ha="center",
            va="bottom",
            fontsize=7,
            color="0.35",
        )
    if caption_fig is not None:
        names = "; ".join(f"{k + 1} {name}" for k, (_, _, name) in enumerate(phases))
        caption_fig.text(
            0.5,
            -0.01,
            textwrap.fill(f"phases of the S-profile: {names}", 130),
            ha="center",
            va="top",
            fontsize=7,
            color="0.35",
        )


def _time_axis(ax):
    ax.set_xlabel("time t (s)")
    ax.grid(alpha=0.3)


def deformation_figure(
    path, t, curves: dict, title: str, reference: dict | None = None, phases=(), dpi=120
):
    """Angular deformation d_alpha over time, one line per case.

    With ``reference`` (e.g. the deformation without payload) a second panel shows the
    difference ``curves - reference`` per case, which is what the payload changes.

    Parameters
    ----------
    path : str or Path, image to write
    t : (N,) times (s)
    curves : {case: (N,) d_alpha (rad)}, solid lines
    title : figure title
    reference : {case: (N,) d_alpha (rad)} or None, thin dotted lines in the first panel
    phases : the trajectory's phases ``(begin, end, name)``, marked on the time axis
    dpi : resolution of a PNG
    """
    plt = _pyplot()
    if reference:
        fig, (ax, dx) = plt.subplots(
            2, 1, figsize=(7.5, 6.4), sharex=True, gridspec_kw={"height_ratios": [3, 2]}
        )
    else:
        fig, ax = plt.subplots(figsize=(7.5, 4.6))
        dx = None
    for case, y in curves.items():
        ax.plot(
            t,
            1e6 * np.asarray(y),
            color=CASE_COLOURS.get(case),
            lw=1.6,
            label=_label(case) + (", with payload" if reference else ""),
        )
    for case, y in (reference or {}).items():
        ax.plot(
            t,
            1e6 * np.asarray(y),
            color=CASE_COLOURS.get(case),
            lw=0.9,
            ls=":",
            label=f"{case}, without payload",
        )
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_ylabel(r"$d\alpha$ ($\mu$rad)")
    ax.set_title(title, fontsize=10, pad=12)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=7, ncol=2 if reference else 1, loc="best", framealpha=0.85)
    axes = [ax]
    if dx is not None:
        for case, y in curves.items():
            diff = np.asarray(y) - np.asarray(reference[case])
            dx.plot(t, 1e9 * diff, color=CASE_COLOURS.get(case), lw=1.4, label=case)
        dx.axhline(0.0, color="k", lw=0.5)
        dx.set_ylabel("with - without payload\n(nrad)")
        dx.legend(fontsize=7, ncol=3, loc="best", framealpha=0.85)
        axes.append(dx)
        _time_axis(dx)
    else:
        _time_axis(ax)
    mark_phases(axes, phases, fig)
    fig.tight_layout()
    _save(fig, path, dpi)


def _pair_legend(ax, handles, ref_handles):
    """A legend of two columns that reads in pairs: a curve beside its reference."""
    plt = _pyplot()
    blank = plt.Line2D([], [], color="none")
    left, right = [], []
    for joint, h in handles.items():
        left.append((h, h.get_label()))
        r = ref_handles.get(joint)
        right.append((r, r.get_label()) if r is not None else (blank, ""))
    for joint, r in ref_handles.items():
        if joint not in handles:
            left.append((blank, ""))
            right.append((r, r.get_label()))
    # matplotlib fills a legend column by column: first every curve, then every reference
    items = left + right
    ax.legend(
        [h for h, _ in items],
        [lab for _, lab in items],
        ncol=2,
        fontsize=7,
        loc="best",
        framealpha=0.85,
    )


def forces_figure(
    path, t, tau, actuators, title: str, reference=None, phases=(), dpi=120, case: str = ""
):
    """Driving forces of the active actuators over time: sliders and struts in two panels.

    The slider forces (several kN) and the strut forces (below 1 kN in the paper's study) get
    a panel and a scale each; a reference machine is drawn dashed in the same colours, its
    legend entry beside the curve it compares with.

    Parameters
    ----------
    path : image to write
    t : (N,) times (s)
    tau : (N, 5) actuator forces (N), joint order
    actuators : active actuators of ``tau``
    title : figure title
    reference : (tau (N, 5), actuators, label) or None, drawn dashed in the same colours
    phases : the trajectory's phases, marked on the time axis
    dpi : resolution of a PNG
    case : name of the machine of ``tau``, for the legend
    """
    plt = _pyplot()
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(7.5, 6.6), sharex=True)
    tau = np.asarray(tau)
    who = f" ({case})" if case else ""
    for ax, group, unit, scale in (
        (top, ("q1", "q2"), "kN", 1e-3),
        (bottom, ("l1", "l2", "l3"), "N", 1.0),
    ):
        handles, refs = {}, {}
        for j, joint in enumerate(JOINTS):
            if joint in group and joint in actuators:
                (handles[joint],) = ax.plot(
                    t,
                    tau[:, j] * scale,
                    color=ACTUATOR_COLOURS[joint],
                    lw=1.6,
                    label=f"$\\tau$ {joint}{who}",
                )
        if reference is not None:
            rtau, racts, rlabel = reference
            for j, joint in enumerate(JOINTS):
                if joint in group and joint in racts:
                    (refs[joint],) = ax.plot(
                        t,
                        np.asarray(rtau)[:, j] * scale,
                        color=ACTUATOR_COLOURS[joint],
                        lw=0.9,
                        ls="--",
                        label=f"$\\tau$ {joint} ({rlabel})",
                    )
        ax.axhline(0.0, color="k", lw=0.5)
        kind = "slider" if group[0].startswith("q") else "strut"
        ax.set_ylabel(f"{kind} force ({unit})")
        ax.grid(alpha=0.3)
        if handles or refs:
            _pair_legend(ax, handles, refs)
    top.set_title(title, fontsize=10, pad=12)
    _time_axis(bottom)
    mark_phases([top, bottom], phases, fig)
    fig.tight_layout()
    _save(fig, path, dpi)


def binding_text(bindings: dict) -> str:
    """What limits the maximum payload, in words: ``bindings`` is ``{(case, "+X"): (N,)
    labels}``."""
    limits = {key: Counter(v.tolist()) for key, v in bindings.items()}
    alone = {key: next(iter(c)) for key, c in limits.items() if len(c) == 1}
    if len(alone) == len(limits):
        by_direction = {}
        for (_case, sign), label in alone.items():
            by_direction.setdefault(sign, set()).add(label)
        if all(len(v) == 1 for v in by_direction.values()):
            parts = [
                f"{sign}: the {ACTUATOR_NAMES.get(lab, lab)} force ({lab})"
                if lab in ACTUATOR_NAMES
                else f"{sign}: {lab}"
                for sign, (lab,) in sorted(by_direction.items())
            ]
            forces = all(lab in ACTUATOR_NAMES for v in by_direction.values() for lab in v)
            tail = (
                " - the payload is set by the assumed actuator force limit, not by the deformation"
                if forces
                else ""
            )
            return "binding limit at every sample of every case, " + "; ".join(parts) + tail
    parts = []
    for (case, sign), c in limits.items():
        total = sum(c.values())
        parts.append(
            f"{case} {sign}: "
            + ", ".join(f"{lab} {100.0 * k / total:.0f} %" for lab, k in c.most_common())
        )
    return "binding limit: " + "; ".join(parts)


def payload_figure(
    path, t, curves: dict, title: str, bindings: dict | None = None, phases=(), dpi=120
):
    """Maximum horizontal payload over time, and which limit binds.

    Parameters
    ----------
    path : image to write
    t : (N,) times (s)
    curves : {case: (fx_max along +X (N,), fx_max along -X (N,))} (N)
    title : figure title
    bindings : {case: (binding +X (N,), binding -X (N,))} or None: drawn as a strip per case
        and direction under the curves, and summed up in words on the figure
    phases : the trajectory's phases, marked on the time axis
    dpi : resolution of a PNG
    """
    plt = _pyplot()
    if bindings:
        fig, (ax, bx) = plt.subplots(
            2, 1, figsize=(8.5, 7.0), sharex=True, gridspec_kw={"height_ratios": [4, 1.5]}
        )
    else:
        fig, ax = plt.subplots(figsize=(7.5, 5.0))
        bx = None
    for case, (pos, neg) in curves.items():
        c = CASE_COLOURS.get(case)
        ax.plot(t, np.asarray(pos) / 1e3, color=c, lw=1.6, label=f"{_label(case)}, +X")
        ax.plot(t, np.asarray(neg) / 1e3, color=c, lw=1.0, ls="--", label=f"{case}, -X")
    ax.set_ylabel("maximum horizontal payload |Fx| (kN)")
    ax.set_ylim(bottom=0.0)
    ax.set_title(title, fontsize=10, pad=12)
    ax.grid(alpha=0.3)
    if bx is not None:
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    else:
        ax.legend(fontsize=7, ncol=2, loc="best", framealpha=0.85)
    axes = [ax]
    if bx is not None:
        rows = [
            (case, sign, labels)
            for case, pair in bindings.items()
            for sign, labels in zip(("+X", "-X"), pair)
        ]
        names = sorted({lab for _, _, labels in rows for lab in np.asarray(labels).tolist()})
        edges = np.concatenate([[t[0]], 0.5 * (t[1:] + t[:-1]), [t[-1]]])
        for r, (_case, _sign, labels) in enumerate(rows):
            labels = np.asarray(labels)
            for name in names:
                on = labels == name
                if on.any():
                    # one bar per run of equal labels
                    starts = np.flatnonzero(on & ~np.r_[False, on[:-1]])
                    stops = np.flatnonzero(on & ~np.r_[on[1:], False])
                    bx.broken_barh(
                        [(edges[a], edges[b + 1] - edges[a]) for a, b in zip(starts, stops)],
                        (r - 0.4, 0.8),
                        color=BINDING_COLOURS.get(name, "0.6"),
                        edgecolor="none",
                    )
        bx.set_yticks(range(len(rows)), [f"{case} {sign}" for case, sign, _ in rows], fontsize=7)
        bx.set_ylim(len(rows) - 0.5, -0.5)
        handles = [
            plt.Rectangle((0, 0), 1, 1, color=BINDING_COLOURS.get(n, "0.6"), ec="0.5", lw=0.5)
            for n in names
        ]
        bx.legend(
            handles,
            [f"{n} ({ACTUATOR_NAMES[n]} force)" if n in ACTUATOR_NAMES else n for n in names],
            title="binding limit",
            title_fontsize=7,
            fontsize=7,
            loc="center left",
            bbox_to_anchor=(1.01, 0.5),
            frameon=False,
        )
        text = binding_text({(case, sign): np.asarray(labels) for case, sign, labels in rows})
        bx.set_title(textwrap.fill(text, 110), fontsize=8, loc="left")
        axes.append(bx)
        _time_axis(bx)
        bx.grid(False)
    else:
        _time_axis(ax)
    mark_phases(axes, phases, fig)
    fig.tight_layout()
    _save(fig, path, dpi)


def _tau_columns(prefix, res):
    return {
        f"tau_{prefix}_{j} [N]": res.tau[:, k] for k, j in enumerate(JOINTS) if j in res.actuators
    }


def paper_figures(
    out_dir,
    runs: dict,
    payload_text: str,
    limits_text: str,
    fmt: str = "png",
    dpi: int = 120,
    phases=(),
) -> list:
    """Write Figs. 2-8 (``fig2.<fmt>`` ... ``fig8.<fmt>``) and their data (``figN.csv``).

    Parameters
    ----------
    out_dir : folder to write into (must exist)
    runs : {case: {"free": SimulationResult, "loaded": SimulationResult,
                   "payload+": Payload, "payload-": Payload}}; cases among "none", "one",
        "two" ("none" is drawn as the reference where present)
    payload_text : description of the applied payload, for the titles
    limits_text : description of the limits of the maximum payload, for the title of Fig. 6
    fmt : {"png", "svg", "pdf"}, the image format
    dpi : resolution of PNG images
    phases : the trajectory's S-profile phases ``(begin, end, name)``, marked on every figure

    Returns
    -------
    list of Path, the images written
    """
    if fmt not in FORMATS:
        raise ValueError(f"unknown figure format {fmt!r}; choose among {', '.join(FORMATS)}")
    out = Path(out_dir)
    cases = [c for c in ("none", "one", "two") if c in runs]
    t = runs[cases[0]]["free"].t
    written = []

    def emit(name, columns, render):
        write_csv(out / f"{name}.csv", {"t [s]": t, **columns})
        render(out / f"{name}.{fmt}")
        written.append(out / f"{name}.{fmt}")

    free = {c: runs[c]["free"].d_alpha for c in cases}
    loaded = {c: runs[c]["loaded"].d_alpha for c in cases}
    emit(
        "fig2",
        {f"d_alpha_{c} [rad]": v for c, v in free.items()},
        lambda p: deformation_figure(
            p,
            t,
            free,
            "Fig. 2  Angular deformation of the platform about A, no payload",
            phases=phases,
            dpi=dpi,
        ),
    )

    def forces(name, case, key, what):
        if case not in runs:
            return
        res = runs[case][key]
        ref = runs["none"][key] if "none" in runs else None
        cols = _tau_columns(case, res)
        if ref is not None:
            cols.update(_tau_columns("none", ref))
        emit(
            name,
            cols,
            lambda p: forces_figure(
                p,
                t,
                res.tau,
                res.actuators,
                what,
                None if ref is None else (ref.tau, ref.actuators, "none"),
                phases=phases,
                dpi=dpi,
                case=case,
            ),
        )

    forces(
        "fig3",
        "one",
        "free",
        "Fig. 3  Driving forces without payload: one additional "
        "branch (solid) against none (dashed)",
    )
    forces(
        "fig4",
        "two",
        "free",
        "Fig. 4  Driving forces without payload: two additional "
        "branches (solid) against none (dashed)",
    )
    emit(
        "fig5",
        {
            **{f"d_alpha_{c}_payload [rad]": v for c, v in loaded.items()},
            **{f"d_alpha_{c}_no_payload [rad]": v for c, v in free.items()},
            **{f"d_alpha_{c}_difference [rad]": loaded[c] - free[c] for c in cases},
        },
        lambda p: deformation_figure(
            p,
            t,
            loaded,
            f"Fig. 5  Angular deformation with payload ({payload_text}) and "
            "its change by the payload",
            reference=free,
            phases=phases,
            dpi=dpi,
        ),
    )
    pay = {c: (runs[c]["payload+"].fx_max, runs[c]["payload-"].fx_max) for c in cases}
    bind = {c: (runs[c]["payload+"].binding, runs[c]["payload-"].binding) for c in cases}
    cols = {}
    for c in cases:
        cols[f"fx_max_{c}_+X [N]"] = runs[c]["payload+"].fx_max
        cols[f"binding_{c}_+X"] = runs[c]["payload+"].binding
        cols[f"fx_max_{c}_-X [N]"] = runs[c]["payload-"].fx_max
        cols[f"binding_{c}_-X"] = runs[c]["payload-"].binding
    emit(
        "fig6",
        cols,
        lambda p: payload_figure(
            p,
            t,
            pay,
            f"Fig. 6  Maximum horizontal payload and the limit that binds ({limits_text})",
            bindings=bind,
            phases=phases,
            dpi=dpi,
        ),
    )
    forces(
        "fig7",
        "one",
        "loaded",
        f"Fig. 7  Driving forces with payload ({payload_text}): "
        "one additional branch (solid) against none (dashed)",
    )
    forces(
        "fig8",
        "two",
        "loaded",
        f"Fig. 8  Driving forces with payload ({payload_text}): "
        "two additional branches (solid) against none (dashed)",
    )
    return written


#: Line style per model of the stiffness comparison (pkmflex.stiffness_study.MODELS).
MODEL_STYLES = {
    "paper": ("0.35", "-", 1.6),
    "weighted": ("tab:green", "--", 1.4),
    "stiffness_rigid": ("tab:blue", ":", 1.8),
    "stiffness_finite": ("tab:red", "-", 1.2),
}


def stiffness_figures(out_dir, t, comp: dict, finite_text: str, payload_text: str) -> list:
    """The stiffness model beside Eq. 49: ``stiffness_d_alpha.png`` and
    ``stiffness_deflection.png``, each with its CSV.

    Parameters
    ----------
    out_dir : folder to write into (must exist)
    t : (N,) times (s)
    comp : the result of :func:`pkmflex.stiffness_study.run`
    finite_text : where the finite stiffnesses come from, for the titles
    payload_text : description of the payload, for the titles

    Returns
    -------
    list of Path, the PNG files written
    """
    from .stiffness_study import MODEL_LABELS, MODELS

    plt = _pyplot()
    out = Path(out_dir)
    cases = [c for c in ("none", "one", "two") if c in comp]
    loads = (("free", "no payload"), ("loaded", f"payload {payload_text}"))
    cols = {"t [s]": t}
    fig, axes = plt.subplots(2, len(cases), figsize=(12.5, 7.2), sharex=True, squeeze=False)
    for r, (key, what) in enumerate(loads):
        for c, case in enumerate(cases):
            ax = axes[r, c]
            for model in MODELS:
                y = comp[case][key][model]
                cols[f"d_alpha_{model}_{case}_{'no_payload' if r == 0 else 'payload'} [rad]"] = y
                colour, ls, lw = MODEL_STYLES[model]
                ax.plot(
                    t, 1e6 * np.asarray(y), color=colour, ls=ls, lw=lw, label=MODEL_LABELS[model]
                )
            ax.axhline(0.0, color="k", lw=0.5)
            ax.set_title(f"{_label(case)}, {what}", fontsize=8)
            ax.grid(alpha=0.3)
            if c == 0:
                ax.set_ylabel(r"$d\alpha$ ($\mu$rad)")
            if r == 1:
                ax.set_xlabel("time t (s)")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=8, frameon=False)
    fig.suptitle(
        f"Angular deformation: Eq. 49 and the stiffness model\n(finite: {finite_text})", fontsize=9
    )
    fig.tight_layout(rect=(0, 0.07, 1, 0.96))
    png = out / "stiffness_d_alpha.png"
    write_csv(png.with_suffix(".csv"), cols)
    fig.savefig(png, dpi=120)
    plt.close(fig)
    written = [png]

    cols = {"t [s]": t}
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    for case in cases:
        for key, ls, tag in (("free", "-", "no_payload"), ("loaded", "--", "payload")):
            res = comp[case][key]
            for name in ("dx", "dy", "dA"):
                cols[f"{name}_finite_{case}_{tag} [m]"] = res[f"{name}_finite"]
            ax.plot(
                t,
                1e6 * res["dA_finite"],
                color=CASE_COLOURS.get(case),
                ls=ls,
                lw=1.6 if key == "free" else 1.0,
                label=f"{_label(case)}, {'no payload' if key == 'free' else 'payload'}",
            )
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(r"displacement of A, $|dA| = \sqrt{dx^2 + dy^2}$ ($\mu$m)")
    ax.set_ylim(bottom=0.0)
    ax.set_title(f"Displacement of the tool point A, stiffness model\n({finite_text})", fontsize=8)
    ax.grid(alpha=0.3)
    _legend(ax)
    png = out / "stiffness_deflection.png"
    write_csv(png.with_suffix(".csv"), cols)
    _save(fig, png)
    written.append(png)
    return written


#: Colour, line style and width of each force distribution in the distribution figures.
DISTRIBUTION_STYLES = {
    "min-norm": ("black", "-", 1.8),
    "weighted": ("tab:orange", "--", 1.2),
    "min-deformation": ("tab:green", "-", 1.4),
    "min-max-force": ("tab:purple", ":", 1.6),
    "optimal": ("tab:red", "--", 1.0),
}


def distribution_figures(out_dir, t, dist: dict, payload_text: str, limits_text: str) -> list:
    """The force distributions side by side: ``distributions_d_alpha.png`` (d_alpha per
    strategy, cases one and two, without and with payload) and ``distributions_payload.png``
    (maximum payload +X per distribution, every case), each with its CSV (every case).

    Parameters
    ----------
    out_dir : folder to write into (must exist)
    t : (N,) times (s)
    dist : the result of :func:`pkmflex.distribution_study.run`
    payload_text : description of the payload, for the titles
    limits_text : the limits of the maximum payload, for the titles

    Returns
    -------
    list of Path, the PNG files written
    """
    from .distribution_study import LOADS
    from .distributions import PAYLOAD_DISTRIBUTIONS, STRATEGIES

    plt = _pyplot()
    out = Path(out_dir)
    cases = [c for c in ("none", "one", "two") if c in dist]
    shown = [c for c in cases if c != "none"] or cases
    cols = {"t [s]": t}
    for case in cases:
        for key, tag in LOADS:
            for s in STRATEGIES:
                cols[f"d_alpha_{s}_{case}_{tag} [rad]"] = dist[case]["forces"][s][key]["d_alpha"]
    fig, axes = plt.subplots(2, len(shown), figsize=(11.5, 7.2), sharex=True, squeeze=False)
    for r, (key, tag) in enumerate(LOADS):
        what = "no payload" if key == "free" else f"payload {payload_text}"
        for c, case in enumerate(shown):
            ax = axes[r, c]
            for s in STRATEGIES:
                colour, ls, lw = DISTRIBUTION_STYLES[s]
                y = cols[f"d_alpha_{s}_{case}_{tag} [rad]"]
                ax.plot(t, 1e6 * np.asarray(y), color=colour, ls=ls, lw=lw, label=s)
            ax.axhline(0.0, color="k", lw=0.5)
            ax.set_title(f"{_label(case)}, {what}", fontsize=8)
            ax.grid(alpha=0.3)
            if c == 0:
                ax.set_ylabel(r"$d\alpha$ ($\mu$rad)")
            if r == 1:
                ax.set_xlabel("time t (s)")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=4, fontsize=8, frameon=False)
    note = " (none: no redundancy, every strategy the same)" if "none" in cases else ""
    fig.suptitle(f"Angular deformation under each force distribution{note}", fontsize=9)
    fig.tight_layout(rect=(0, 0.05, 1, 0.96))
    png = out / "distributions_d_alpha.png"
    write_csv(png.with_suffix(".csv"), cols)
    fig.savefig(png, dpi=120)
    plt.close(fig)
    written = [png]

    cols = {"t [s]": t}
    fig, axes = plt.subplots(1, len(cases), figsize=(12.5, 4.4), squeeze=False)
    for c, case in enumerate(cases):
        ax = axes[0, c]
        for d in PAYLOAD_DISTRIBUTIONS:
            fx = dist[case]["payload"][d].fx_max
            cols[f"fx_max_{d}_{case}_+X [N]"] = fx
            colour, ls, lw = DISTRIBUTION_STYLES[d]
            ax.plot(t, np.asarray(fx), color=colour, ls=ls, lw=lw, label=d)
        ax.set_title(_label(case), fontsize=8)
        ax.set_xlabel("time t (s)")
        ax.set_ylim(bottom=0.0)
        ax.grid(alpha=0.3)
        if c == 0:
            ax.set_ylabel("maximum payload +X (N)")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=5, fontsize=8, frameon=False)
    fig.suptitle(f"Maximum payload +X under each force distribution ({limits_text})", fontsize=9)
    fig.tight_layout(rect=(0, 0.08, 1, 0.94))
    png = out / "distributions_payload.png"
    write_csv(png.with_suffix(".csv"), cols)
    fig.savefig(png, dpi=120)
    plt.close(fig)
    written.append(png)
    return written


def tracking_figure(path, result, title: str = "Tracking under force limits"):
    """Tracking error and actuator forces of a :class:`~pkmflex.tracking.TrackingResult`,
    with the intervals where a force limit bites shaded; PNG with its data as CSV.

    Parameters
    ----------
    path : PNG to write (the CSV takes the same name)
    result : TrackingResult
    title : figure title
    """
    plt = _pyplot()
    r = result
    t = r.t
    fig, (ax_e, ax_f) = plt.subplots(2, 1, figsize=(7.5, 6.4), sharex=True)
    ax_e.plot(t, r.error_position * 1e3, color="tab:blue", lw=1.5, label="|A - A_ref| (mm)")
    ax_e.plot(
        t, np.abs(r.error_alpha) * 1e3, color="tab:red", lw=1.2, label="|alpha - alpha_ref| (mrad)"
    )
    ax_e.set_ylabel("tracking error")
    ax_e.grid(alpha=0.3)
    ax_e.legend(fontsize=8, frameon=False)
    active = [j for j in JOINTS if np.any(r.tau[:, JOINTS.index(j)] != 0.0)]
    cols = {"t [s]": t, "error_A [m]": r.error_position, "error_alpha [rad]": r.error_alpha}
    for joint in active:
        k = JOINTS.index(joint)
        c = ACTUATOR_COLOURS[joint]
        ax_f.plot(t, r.tau[:, k] / 1e3, color=c, lw=1.5, label=f"{joint} applied")
        ax_f.plot(t, r.tau_cmd[:, k] / 1e3, color=c, lw=0.9, ls="--")
        cols[f"tau_{joint} [N]"] = r.tau[:, k]
        cols[f"tau_cmd_{joint} [N]"] = r.tau_cmd[:, k]
        cols[f"saturated_{joint}"] = r.saturated[:, k].astype(float)
    for lim in np.unique(r.tau_max[[JOINTS.index(j) for j in active]]):
        for sign in (1, -1):
            ax_f.axhline(sign * lim / 1e3, color="k", lw=0.8, ls=":")
    for t0, t1, _ in r.saturation_intervals():
        for a in (ax_e, ax_f):
            a.axvspan(t0, t1, color="0.85", zorder=0)
    ax_f.set_ylabel("force (kN); dashed: commanded")
    ax_f.set_xlabel("time t (s)")
    ax_f.grid(alpha=0.3)
    _legend(ax_f, ncol=5)
    onset = r.saturation_onset
    ax_e.set_title(
        f"{title}\n"
        + (
            "no force limit bites"
            if onset is None
            else f"saturation (shaded) from t = {onset:.3f} s; max error "
            f"{r.max_error_position * 1e3:.2f} mm"
        ),
        fontsize=10,
    )
    write_csv(Path(path).with_suffix(".csv"), cols)
    _save(fig, path)
