"""Figures 2-8 of the paper from simulation results (matplotlib, extra ``plot``).

Each figure is written as a PNG together with a CSV of the data it shows (same name, ``.csv``).
matplotlib is imported on first use, with the non-interactive Agg backend.
"""
from __future__ import annotations

from pathlib import Path

import numpy as np

from .drawing import MachineDrawing, draw, figure1  # noqa: F401  (pf.plots.draw)
from .manipulator import JOINTS
from .simulation import write_csv

#: Line colour per actuator, shared by every force figure.
ACTUATOR_COLOURS = {"q1": "tab:blue", "q2": "tab:orange", "l1": "tab:green", "l2": "tab:red",
                    "l3": "tab:purple"}
#: Line colour per paper case.
CASE_COLOURS = {"none": "0.45", "one": "tab:blue", "two": "tab:red"}
CASE_LABELS = {"none": "none (q1, q2, l2)", "one": "one additional branch (+ l1)",
               "two": "two additional branches (+ l1, l3)"}


def _pyplot():
    try:
        import matplotlib
    except ImportError:
        raise ImportError("the figures need matplotlib: pip install pkmflex[plot]") from None
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def _legend(ax, ncol=2):
    # below the axes, so that no curve is hidden
    ax.legend(fontsize=8, ncol=ncol, loc="upper center", bbox_to_anchor=(0.5, -0.16),
              frameon=False)


def _save(fig, path):
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    import matplotlib.pyplot as plt
    plt.close(fig)


def _label(case):
    return CASE_LABELS.get(case, case)


def deformation_figure(path, t, curves: dict, title: str, reference: dict | None = None):
    """Angular deformation d_alpha over time, one line per case.

    Parameters
    ----------
    path : str or Path, PNG to write
    t : (N,) times (s)
    curves : {case: (N,) d_alpha (rad)}, solid lines
    title : figure title
    reference : {case: (N,) d_alpha (rad)} or None, thin dotted lines (e.g. without payload)
    """
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    for case, y in curves.items():
        ax.plot(t, 1e6 * np.asarray(y), color=CASE_COLOURS.get(case), lw=1.6, label=_label(case))
    for case, y in (reference or {}).items():
        ax.plot(t, 1e6 * np.asarray(y), color=CASE_COLOURS.get(case), lw=0.9, ls=":",
                label=f"{case}, without payload")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(r"angular deformation $d\alpha$ ($\mu$rad)")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    _legend(ax)
    _save(fig, path)


def forces_figure(path, t, tau, actuators, title: str, reference=None):
    """Driving forces of the active actuators over time.

    Parameters
    ----------
    path : PNG to write
    t : (N,) times (s)
    tau : (N, 5) actuator forces (N), joint order
    actuators : active actuators of ``tau``
    title : figure title
    reference : (tau (N, 5), actuators, label) or None, drawn dashed in the same colours
    """
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    tau = np.asarray(tau)
    for j, joint in enumerate(JOINTS):
        if joint in actuators:
            ax.plot(t, tau[:, j] / 1e3, color=ACTUATOR_COLOURS[joint], lw=1.6,
                    label=f"$\\tau$ {joint}")
    if reference is not None:
        rtau, racts, rlabel = reference
        for j, joint in enumerate(JOINTS):
            if joint in racts:
                ax.plot(t, np.asarray(rtau)[:, j] / 1e3, color=ACTUATOR_COLOURS[joint], lw=0.9,
                        ls="--", label=f"$\\tau$ {joint}, {rlabel}")
    ax.axhline(0.0, color="k", lw=0.5)
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("driving force (kN)")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    _legend(ax, ncol=3)
    _save(fig, path)


def payload_figure(path, t, curves: dict, title: str):
    """Maximum horizontal payload over time.

    Parameters
    ----------
    path : PNG to write
    t : (N,) times (s)
    curves : {case: (fx_max along +X (N,), fx_max along -X (N,))} (N)
    title : figure title
    """
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7.5, 5.2))
    for case, (pos, neg) in curves.items():
        c = CASE_COLOURS.get(case)
        ax.plot(t, np.asarray(pos) / 1e3, color=c, lw=1.6, label=f"{_label(case)}, +X")
        ax.plot(t, np.asarray(neg) / 1e3, color=c, lw=1.0, ls="--", label=f"{case}, -X")
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("maximum horizontal payload |Fx| (kN)")
    ax.set_ylim(bottom=0.0)
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    _legend(ax)
    _save(fig, path)


def _tau_columns(prefix, res):
    return {f"tau_{prefix}_{j} [N]": res.tau[:, k] for k, j in enumerate(JOINTS)
            if j in res.actuators}


def paper_figures(out_dir, runs: dict, payload_text: str, limits_text: str) -> list:
    """Write Figs. 2-8 (``fig2.png`` ... ``fig8.png``) and their data (``figN.csv``).

    Parameters
    ----------
    out_dir : folder to write into (must exist)
    runs : {case: {"free": SimulationResult, "loaded": SimulationResult,
                   "payload+": Payload, "payload-": Payload}}; cases among "none", "one",
        "two" ("none" is drawn as the reference where present)
    payload_text : description of the applied payload, for the titles
    limits_text : description of the limits of the maximum payload, for the title of Fig. 6

    Returns
    -------
    list of Path, the PNG files written
    """
    out = Path(out_dir)
    cases = [c for c in ("none", "one", "two") if c in runs]
    t = runs[cases[0]]["free"].t
    written = []

    def emit(name, columns, draw):
        write_csv(out / f"{name}.csv", {"t [s]": t, **columns})
        draw(out / f"{name}.png")
        written.append(out / f"{name}.png")

    free = {c: runs[c]["free"].d_alpha for c in cases}
    loaded = {c: runs[c]["loaded"].d_alpha for c in cases}
    emit("fig2", {f"d_alpha_{c} [rad]": v for c, v in free.items()},
         lambda p: deformation_figure(p, t, free, "Fig. 2  Angular deformation, link and joint "
                                      "deformation, no payload"))

    def forces(name, case, key, what):
        if case not in runs:
            return
        res = runs[case][key]
        ref = runs["none"][key] if "none" in runs else None
        cols = _tau_columns(case, res)
        if ref is not None:
            cols.update(_tau_columns("none", ref))
        emit(name, cols, lambda p: forces_figure(
            p, t, res.tau, res.actuators, what,
            None if ref is None else (ref.tau, ref.actuators, "none")))

    forces("fig3", "one", "free", "Fig. 3  Driving forces, no payload (one additional branch)")
    forces("fig4", "two", "free", "Fig. 4  Driving forces, no payload (two additional branches)")
    emit("fig5", {**{f"d_alpha_{c}_payload [rad]": v for c, v in loaded.items()},
                  **{f"d_alpha_{c}_no_payload [rad]": v for c, v in free.items()}},
         lambda p: deformation_figure(p, t, loaded, f"Fig. 5  Angular deformation with payload "
                                      f"({payload_text})", reference=free))
    pay = {c: (runs[c]["payload+"].fx_max, runs[c]["payload-"].fx_max) for c in cases}
    cols = {}
    for c in cases:
        cols[f"fx_max_{c}_+X [N]"] = runs[c]["payload+"].fx_max
        cols[f"binding_{c}_+X"] = runs[c]["payload+"].binding
        cols[f"fx_max_{c}_-X [N]"] = runs[c]["payload-"].fx_max
        cols[f"binding_{c}_-X"] = runs[c]["payload-"].binding
    emit("fig6", cols, lambda p: payload_figure(
        p, t, pay, f"Fig. 6  Maximum horizontal payload ({limits_text})"))
    forces("fig7", "one", "loaded", f"Fig. 7  Driving forces with payload, {payload_text} "
           "(one additional branch)")
    forces("fig8", "two", "loaded", f"Fig. 8  Driving forces with payload, {payload_text} "
           "(two additional branches)")
    return written


#: Line style per model of the stiffness comparison (pkmflex.stiffness_study.MODELS).
MODEL_STYLES = {"paper": ("0.35", "-", 1.6), "weighted": ("tab:green", "--", 1.4),
                "stiffness_rigid": ("tab:blue", ":", 1.8),
                "stiffness_finite": ("tab:red", "-", 1.2)}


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
                ax.plot(t, 1e6 * np.asarray(y), color=colour, ls=ls, lw=lw,
                        label=MODEL_LABELS[model])
            ax.axhline(0.0, color="k", lw=0.5)
            ax.set_title(f"{_label(case)}, {what}", fontsize=8)
            ax.grid(alpha=0.3)
            if c == 0:
                ax.set_ylabel(r"$d\alpha$ ($\mu$rad)")
            if r == 1:
                ax.set_xlabel("time t (s)")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=2, fontsize=8, frameon=False)
    fig.suptitle(f"Angular deformation: Eq. 49 and the stiffness model\n(finite: {finite_text})",
                 fontsize=9)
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
            ax.plot(t, 1e6 * res["dA_finite"], color=CASE_COLOURS.get(case), ls=ls,
                    lw=1.6 if key == "free" else 1.0,
                    label=f"{_label(case)}, {'no payload' if key == 'free' else 'payload'}")
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(r"displacement of A, $|dA| = \sqrt{dx^2 + dy^2}$ ($\mu$m)")
    ax.set_ylim(bottom=0.0)
    ax.set_title(f"Displacement of the tool point A, stiffness model\n({finite_text})",
                 fontsize=8)
    ax.grid(alpha=0.3)
    _legend(ax)
    png = out / "stiffness_deflection.png"
    write_csv(png.with_suffix(".csv"), cols)
    _save(fig, png)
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
    ax_e.plot(t, np.abs(r.error_alpha) * 1e3, color="tab:red", lw=1.2,
              label="|alpha - alpha_ref| (mrad)")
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
    ax_e.set_title(f"{title}\n" + ("no force limit bites" if onset is None else
                                   f"saturation (shaded) from t = {onset:.3f} s; max error "
                                   f"{r.max_error_position * 1e3:.2f} mm"), fontsize=10)
    write_csv(Path(path).with_suffix(".csv"), cols)
    _save(fig, path)
