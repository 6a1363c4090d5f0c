"""The paper's figures: Figs. 2-8 of Section 4 and the studies beside them (matplotlib, extra
``plot``), each written with a CSV of the data it shows.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..engine import optional
from ..forces.distributions import PAYLOAD_DISTRIBUTIONS, STRATEGIES
from ..io.tables import write_csv
from ..model.machine import JOINTS
from ..plots.figures import (
    CASE_COLOURS,
    FORMATS,
    case_label,
    deformation_figure,
    forces_figure,
    legend_below,
    payload_figure,
    save,
)
from .distribution_study import LOADS
from .stiffness_study import MODEL_LABELS, MODELS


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
    comp : the result of :func:`pkmflex.paper.stiffness_study.run`
    finite_text : where the finite stiffnesses come from, for the titles
    payload_text : description of the payload, for the titles

    Returns
    -------
    list of Path, the PNG files written
    """

    plt = optional.pyplot()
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
            ax.set_title(f"{case_label(case)}, {what}", fontsize=8)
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
                label=f"{case_label(case)}, {'no payload' if key == 'free' else 'payload'}",
            )
    ax.set_xlabel("time t (s)")
    ax.set_ylabel(r"displacement of A, $|dA| = \sqrt{dx^2 + dy^2}$ ($\mu$m)")
    ax.set_ylim(bottom=0.0)
    ax.set_title(f"Displacement of the tool point A, stiffness model\n({finite_text})", fontsize=8)
    ax.grid(alpha=0.3)
    legend_below(ax)
    png = out / "stiffness_deflection.png"
    write_csv(png.with_suffix(".csv"), cols)
    save(fig, png)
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
    dist : the result of :func:`pkmflex.paper.distribution_study.run`
    payload_text : description of the payload, for the titles
    limits_text : the limits of the maximum payload, for the titles

    Returns
    -------
    list of Path, the PNG files written
    """

    plt = optional.pyplot()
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
            ax.set_title(f"{case_label(case)}, {what}", fontsize=8)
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
        curves = {}
        for d in PAYLOAD_DISTRIBUTIONS:
            fx = dist[case]["payload"][d].fx_max
            cols[f"fx_max_{d}_{case}_+X [N]"] = fx
            curves[d] = np.asarray(fx)
            colour, ls, lw = DISTRIBUTION_STYLES[d]
            ax.plot(t, curves[d], color=colour, ls=ls, lw=lw, label=d)
        same = coinciding(curves)
        # lines drawn over each other: say which, or the legend promises more lines than shown
        note = "".join(f"\n{' = '.join(g)} (one line)" for g in same)
        ax.set_title(case_label(case) + note, fontsize=8)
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


__all__ = [
    "MODEL_STYLES",
    "DISTRIBUTION_STYLES",
    "paper_figures",
    "stiffness_figures",
    "distribution_figures",
]


def coinciding(curves: dict, rtol: float = 1e-9) -> list[tuple]:
    """Groups (two or more names, in order) of the curves ``{name: (N,) array}`` that are equal
    to ``rtol`` of the largest value (NaN where the other is NaN), drawn over each other."""
    names = list(curves)
    scale = max((np.nanmax(np.abs(v)) for v in curves.values() if np.isfinite(v).any()), default=1)
    groups, seen = [], set()
    for i, a in enumerate(names):
        if a in seen:
            continue
        group = [a] + [
            b
            for b in names[i + 1 :]
            if b not in seen
            and np.allclose(curves[a], curves[b], rtol=0.0, atol=rtol * scale, equal_nan=True)
        ]
        if len(group) > 1:
            groups.append(tuple(group))
            seen.update(group)
    return groups


def vibration_figures(out_dir, t, vib: dict, finite_text: str) -> list:
    """The elastic model's vibration along the path: ``vibration_frequency.png`` (the lowest
    natural frequency against time, both sets), ``vibration_response.png`` (the dynamic against
    the quasi-static d_alpha and the paper's, per set and case) and
    ``vibration_amplification.png`` (the amplification against the jerk limit and the drive
    stiffness), each with its CSV.

    Parameters
    ----------
    out_dir : folder to write into (must exist)
    t : (N,) times of the study (s)
    vib : the result of :func:`pkmflex.paper.vibration_study.run`
    finite_text : where the finite stiffnesses come from, for the titles
    """
    plt = optional.pyplot()
    out = Path(out_dir)
    cases = ("none", "one", "two")
    written = []

    cols = {"t [s]": t}
    fig, ax = plt.subplots(figsize=(7.5, 5.0))
    for name, ls in (("rigid", "-"), ("finite", "--")):
        for case in cases:
            if "hz" not in vib[name][case]:
                continue  # the elastic model is singular (the summary says why)
            hz = vib[name][case]["hz"]
            cols[f"lowest_hz_{name}_{case} [Hz]"] = hz[:, 0]
            what = "rigid drives and links" if name == "rigid" else "finite drives and links"
            ax.plot(
                t, hz[:, 0], color=CASE_COLOURS[case], ls=ls, label=f"{case_label(case)}, {what}"
            )
    ax.set_xlabel("time t (s)")
    ax.set_ylabel("lowest natural frequency (Hz)")
    ax.set_title(f"Lowest natural frequency along the path\n(finite: {finite_text})", fontsize=8)
    ax.grid(alpha=0.3)
    legend_below(ax)
    png = out / "vibration_frequency.png"
    write_csv(png.with_suffix(".csv"), cols)
    save(fig, png)
    written.append(png)

    motion = vib["motion"]
    cols = {"t [s]": motion.t}
    fig, axes = plt.subplots(2, 3, figsize=(12.5, 7.2), sharex=True, squeeze=False)
    for r, name in enumerate(("rigid", "finite")):
        for c, case in enumerate(cases):
            ax = axes[r, c]
            if "response" not in vib[name][case]:
                ax.set_title(f"{case_label(case)}, {name}: not computed", fontsize=8)
                continue
            res = vib[name][case]["response"]
            tag = f"{name}_{case}"
            cols[f"d_alpha_dynamic_{tag} [rad]"] = res.dp[:, 2]
            cols[f"d_alpha_quasi_static_{tag} [rad]"] = res.dp_quasi_static[:, 2]
            cols[f"d_alpha_paper_{tag} [rad]"] = res.d_alpha_paper
            cols[f"dx_dynamic_{tag} [m]"], cols[f"dy_dynamic_{tag} [m]"] = (
                res.dp[:, 0],
                res.dp[:, 1],
            )
            ax.plot(motion.t, 1e6 * res.d_alpha_paper, color="0.6", lw=2.4, label="Eq. 49 (paper)")
            ax.plot(
                motion.t,
                1e6 * res.dp_quasi_static[:, 2],
                color="tab:blue",
                lw=1.4,
                label="stiffness model, quasi-static",
            )
            ax.plot(
                motion.t,
                1e6 * res.dp[:, 2],
                color="tab:red",
                lw=0.9,
                ls="--",
                label=f"elastic response, {res.damping:.0%} modal damping",
            )
            ax.set_title(
                f"{case_label(case)}, {name}: amplification {res.amplification[2]:.4f}",
                fontsize=8,
            )
            ax.grid(alpha=0.3)
            if c == 0:
                ax.set_ylabel(r"$d\alpha$ ($\mu$rad)")
            if r == 1:
                ax.set_xlabel("time t (s)")
    handles, labels = axes[0, 0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, frameon=False)
    fig.suptitle(
        f"Dynamic against quasi-static rotation of the platform along the paper's motion\n"
        f"(finite: {finite_text})",
        fontsize=9,
    )
    fig.tight_layout(rect=(0, 0.06, 1, 0.95))
    png = out / "vibration_response.png"
    write_csv(png.with_suffix(".csv"), cols)
    fig.savefig(png, dpi=120)
    plt.close(fig)
    written.append(png)

    amp = vib["amplification"]
    cols = {"j_max [m/s^3]": amp["jerk"]}
    fig, ax = plt.subplots(figsize=(7.5, 5.0))
    for d, k in enumerate(amp["k_slider"]):
        cols[f"amplification_d_alpha_k_slider_{k:.3g} [-]"] = amp["d_alpha"][d]
        cols[f"amplification_dA_k_slider_{k:.3g} [-]"] = amp["dA"][d]
        line = ax.plot(
            amp["jerk"], amp["d_alpha"][d], "-o", ms=4, label=rf"$d\alpha$, k_slider {k:.3g} N/m"
        )
        ax.plot(
            amp["jerk"],
            amp["dA"][d],
            ":s",
            ms=3,
            color=line[0].get_color(),
            label=f"|dA|, k_slider {k:.3g} N/m",
        )
    ax.axhline(1.0, color="k", lw=0.6)
    ax.set_xscale("log")
    ax.set_xlabel(r"jerk limit of the S-curve $j_{max}$ (m/s$^3$)")
    ax.set_ylabel("dynamic amplification, max |dynamic| / max |quasi-static|")
    ax.set_title(
        "Case two along the paper's path: amplification against the jerk limit and the drive "
        "stiffness\n(links of the struts' section, 2 % modal damping)",
        fontsize=8,
    )
    ax.grid(alpha=0.3, which="both")
    legend_below(ax)
    png = out / "vibration_amplification.png"
    write_csv(png.with_suffix(".csv"), cols)
    save(fig, png)
    written.append(png)
    return written
