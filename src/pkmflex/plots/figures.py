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

from ..engine import optional
from ..io.tables import write_csv
from ..model.machine import JOINTS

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


def require() -> None:
    """Raise the ImportError naming the extra if matplotlib is missing (before a long run)."""
    optional.pyplot()


def legend_below(ax, ncol=2):
    """A legend below the axes, so that no curve is hidden."""
    ax.legend(fontsize=8, ncol=ncol, loc="upper center", bbox_to_anchor=(0.5, -0.16), frameon=False)


def save(fig, path, dpi=120):
    """Write ``fig`` to ``path`` (its extent fitted to what it holds) and close it."""
    fig.savefig(path, dpi=dpi, bbox_inches="tight")
    import matplotlib.pyplot as plt

    plt.close(fig)


def case_label(case):
    """A paper case's name in the figures' legends."""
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
    plt = optional.pyplot()
    if reference:
        fig, (ax, dx) = plt.subplots(
            2, 1, figsize=(10.0, 6.4), sharex=True, gridspec_kw={"height_ratios": [3, 2]}
        )
    else:
        fig, ax = plt.subplots(figsize=(10.0, 4.6))
        dx = None
    for case, y in curves.items():
        ax.plot(
            t,
            1e6 * np.asarray(y),
            color=CASE_COLOURS.get(case),
            lw=1.6,
            label=case_label(case) + (", with payload" if reference else ""),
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
    # beside the axes, not on them: "best" still covers a curve (case two near t = 0.2-0.35 s)
    ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
    axes = [ax]
    if dx is not None:
        for case, y in curves.items():
            diff = np.asarray(y) - np.asarray(reference[case])
            dx.plot(t, 1e9 * diff, color=CASE_COLOURS.get(case), lw=1.4, label=case)
        dx.axhline(0.0, color="k", lw=0.5)
        dx.set_ylabel("with - without payload\n(nrad)")
        dx.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), frameon=False)
        axes.append(dx)
        _time_axis(dx)
    else:
        _time_axis(ax)
    mark_phases(axes, phases, fig)
    fig.tight_layout()
    save(fig, path, dpi)


def _pair_legend(ax, handles, ref_handles):
    """A legend of two columns that reads in pairs: a curve beside its reference."""
    plt = optional.pyplot()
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
    tau : (N, n_joints) actuator forces (N), joint order
    actuators : active actuators of ``tau``
    title : figure title
    reference : (tau (N, n_joints), actuators, label) or None, drawn dashed in the same colours
    phases : the trajectory's phases, marked on the time axis
    dpi : resolution of a PNG
    case : name of the machine of ``tau``, for the legend
    """
    plt = optional.pyplot()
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
    save(fig, path, dpi)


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
    plt = optional.pyplot()
    if bindings:
        fig, (ax, bx) = plt.subplots(
            2, 1, figsize=(8.5, 7.0), sharex=True, gridspec_kw={"height_ratios": [4, 1.5]}
        )
    else:
        fig, ax = plt.subplots(figsize=(7.5, 5.0))
        bx = None
    for case, (pos, neg) in curves.items():
        c = CASE_COLOURS.get(case)
        ax.plot(t, np.asarray(pos) / 1e3, color=c, lw=1.6, label=f"{case_label(case)}, +X")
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
    save(fig, path, dpi)


def tracking_figure(path, result, title: str = "Tracking under force limits"):
    """Tracking error and actuator forces of a :class:`~pkmflex.motion.tracking.TrackingResult`,
    with the intervals where a force limit bites shaded; PNG with its data as CSV.

    Parameters
    ----------
    path : PNG to write (the CSV takes the same name)
    result : TrackingResult
    title : figure title
    """
    plt = optional.pyplot()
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
    legend_below(ax_f, ncol=5)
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
    save(fig, path)
