"""The paper's question asked further: 0 to 4 additional branches, and where one should go.

The paper compares its machine with no, one and two additional branches (struts l1 and l3
beside the non-redundant q1, q2, l2). Machines of the family (MODEL.md, "A family of
machines") carry it on:

- **How many.** One five-strut machine, the paper's three struts plus two more on the frame at
  ``(-0.3, H)`` and ``(0.3, H)`` (the paper's parts), actuated as q1, q2, l2 (0 additional),
  + l1 (1), + l3 (2: the paper's case two), + l4 (3), + l5 (4). An unactuated strut is absent,
  so the first three rows are the paper's cases none, one and two.
- **Where one goes.** The non-redundant q1, q2, l2 with one more strut, over a grid of anchors
  (on slider 1 h above D_1, or on the frame along the top of the columns) and platform points
  (along the platform and across it), ranked by the stiffness model's physical deflection.

Why that ranking: under the minimum-deformation forces the paper's Eq. 49 ``d_alpha``, affine
in the forces, can be driven to zero (to round-off) once the redundancy reaches a strut whose
compatibility ``U_i`` the others do not fix (a strut off the platform's axis, or four
additional branches): the forces then preload the struts against each other, and Eq. 49 has
nothing left to show. The position-controlled stiffness model has no such freedom: its forces
follow from the springs.

Every machine runs along the paper's path with three measures of the platform's turn:
max |d_alpha| under the minimum-norm forces (Eq. 49), under the minimum-deformation forces
(within ``tau_max``), and the stiffness model's physical deflection with finite drives and links
(:func:`pkmflex.stiffness.realistic_parameters`). :func:`run` returns the rows,
:func:`write` the table (CSV) and the figure.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..engine import optional
from ..io.tables import write_csv
from ..model.errors import InvalidSampleError, MachineError
from ..model.machines import COMMON, Machine, Strut
from ..model.parameters import Parameters
from ..model.study import STUDY
from ..motion.simulation import simulate
from ..motion.trajectory import line_trajectory
from ..robot.manipulator import Manipulator
from ..stiffness.springs import realistic_parameters

#: Actuators of the five-strut machine with 0 ... 4 additional branches.
ACTUATORS = {
    0: ("q1", "q2", "l2"),
    1: ("q1", "q2", "l1", "l2"),
    2: ("q1", "q2", "l1", "l2", "l3"),
    3: ("q1", "q2", "l1", "l2", "l3", "l4"),
    4: ("q1", "q2", "l1", "l2", "l3", "l4", "l5"),
}
#: The frame anchors of struts 4 and 5 (x, m), at the height H of the paper's strut 3.
EXTRA_X = (-0.3, 0.3)
#: The placement grid of one additional branch: frame anchors along the top (x, m), and
#: platform points as fractions of l0 along the platform and offsets across it (m).
FRAME_X = (-0.45, -0.3, -0.15, 0.0, 0.15, 0.3, 0.45)
ALONG = (0.5, 1.0)
ACROSS = (-0.1, 0.0, 0.1)

#: The columns of a row, with units.
COLUMNS = (
    "machine",
    "additional",
    "anchor",
    "at_x [m]",
    "at_y [m]",
    "platform_x [m]",
    "platform_y [m]",
    "max_abs_d_alpha_min_norm [rad]",
    "max_abs_d_alpha_min_deformation [rad]",
    "max_abs_d_alpha_stiffness [rad]",
    "status",
)


def _common(params: Parameters) -> dict:
    """The common parameters of the study's machines: ``params`` with finite drives and links
    (the stiffness model's physical deflection needs them)."""
    finite = realistic_parameters(params).as_dict()
    return {n: finite[n] for n in COMMON}


def five_struts(params: Parameters) -> Machine:
    """The paper's three struts and two more on the frame (:data:`EXTRA_X`), the paper's
    parts (strut 3's) for the two."""
    H = params.H
    struts = [Strut("slider1"), Strut("slider2"), Strut("base", at=(0.0, H))]
    struts += [Strut("base", at=(x, H)) for x in EXTRA_X]
    return Machine.build(struts, name="five struts", **_common(params))


def measures(robot: Manipulator, traj, tau_max: float) -> dict:
    """The three measures of one machine along ``traj`` (see the module's text) and its
    ``status``: ``"ok"``, or why the minimum-deformation forces do not exist (no forces within
    ``tau_max`` at a sample: that measure NaN)."""
    free = simulate(robot, traj)
    row = {"max_abs_d_alpha_min_norm [rad]": float(np.max(np.abs(free.d_alpha)))}
    try:
        md = simulate(robot, traj, distribution="min-deformation", tau_max=tau_max)
        row["max_abs_d_alpha_min_deformation [rad]"] = float(np.max(np.abs(md.d_alpha)))
        row["status"] = "ok"
    except InvalidSampleError as exc:
        row["max_abs_d_alpha_min_deformation [rad]"] = np.nan
        row["status"] = f"min-deformation: {exc}"
    dp = robot.deflection(traj.p, traj.pdot, traj.pddot).dp
    row["max_abs_d_alpha_stiffness [rad]"] = float(np.max(np.abs(dp[:, 2])))
    return row


def placements(params: Parameters):
    """``(anchor, at, platform)`` of every candidate for the one additional branch."""
    l0, h, H = params.l0, params.h, params.H
    points = [(dx, f * l0) for f in ALONG for dx in ACROSS]
    anchors = [("slider1", (0.0, h))] + [("base", (x, H)) for x in FRAME_X]
    return [(kind, at, b) for kind, at in anchors for b in points]


def run(params: Parameters | None = None, n: int = 1001, tau_max: float = STUDY.tau_max):
    """The study's rows: ``(counts, placement)``, lists of dicts with :data:`COLUMNS`.

    ``counts``: the five-strut machine with 0 ... 4 additional branches; ``placement``: every
    candidate for one additional branch to the non-redundant machine, best first (least max
    |d_alpha| of the stiffness model; a candidate that is no machine, e.g. a strut on top of
    strut 2, last with its status).
    """
    params = Parameters.paper() if params is None else params
    traj = line_trajectory(STUDY.start, STUDY.end, n=n)
    five = five_struts(params)
    v = five.values()
    counts = []
    for k, acts in ACTUATORS.items():
        robot = Manipulator(machine=five, actuators=acts)
        j = int(acts[-1][1:])  # the branch added last (strut 2 for none)
        counts.append(
            {
                "machine": f"{k} additional",
                "additional": k,
                "anchor": five.struts[j - 1].anchor,
                "at_x [m]": v[f"a{j}x"] + v[f"on{j}1"] * (-v["d"] / 2) + v[f"on{j}2"] * v["d"] / 2,
                "at_y [m]": v[f"a{j}y"],
                "platform_x [m]": v[f"b{j}x"],
                "platform_y [m]": v[f"b{j}y"],
                **measures(robot, traj, tau_max),
            }
        )
    placement = []
    common = _common(params)
    for kind, at, b in placements(params):
        row = {
            "machine": "one more",
            "additional": 1,
            "anchor": kind,
            "at_x [m]": at[0],
            "at_y [m]": at[1],
            "platform_x [m]": b[0],
            "platform_y [m]": b[1],
        }
        try:
            machine = Machine.build(
                [Strut("slider2"), Strut(kind, at=at, platform=b)], name="one more", **common
            )
        except MachineError as exc:
            row.update(dict.fromkeys(COLUMNS[7:10], np.nan), status=str(exc).split(": ")[-1])
            placement.append(row)
            continue
        robot = Manipulator(machine=machine, actuators=("q1", "q2", "l1", "l2"))
        placement.append({**row, **measures(robot, traj, tau_max)})
    key = "max_abs_d_alpha_stiffness [rad]"
    placement.sort(key=lambda r: (not np.isfinite(r[key]), r[key] if np.isfinite(r[key]) else 0))
    return counts, placement


def write(out, counts, placement, dpi: int = 120) -> list[Path]:
    """``branches.csv`` (every row), ``branches.png`` (the three measures against the number
    of additional branches, and the best placement of one) into the folder ``out``."""
    plt = optional.pyplot()
    out = Path(out)
    rows = counts + placement
    write_csv(out / "branches.csv", {c: np.array([r[c] for r in rows]) for c in COLUMNS})
    fig, ax = plt.subplots(figsize=(8.0, 4.6))
    k = [r["additional"] for r in counts]
    styles = (
        ("max_abs_d_alpha_min_norm [rad]", "min-norm forces (Eq. 49)", "o-"),
        ("max_abs_d_alpha_min_deformation [rad]", "min-deformation forces (Eq. 49)", "s-"),
        ("max_abs_d_alpha_stiffness [rad]", "stiffness model, finite drives", "^-"),
    )
    best = placement[0]
    for col, label, style in styles:
        (line,) = ax.plot(k, [1e6 * r[col] for r in counts], style, label=label)
        ax.plot([1], [1e6 * best[col]], "*", ms=13, color=line.get_color())
    ax.set_xticks(k)
    ax.set_xlabel("additional branches (0: q1, q2, l2; 2: the paper's case two)")
    ax.set_ylabel(r"max $|d\alpha|$ along the path ($\mu$rad)")
    ax.set_ylim(bottom=0.0)  # min-deformation reaches 0 (round-off) where Eq. 49 can be zeroed
    ax.grid(alpha=0.3)
    where = (
        f"{best['anchor']} at ({best['at_x [m]']:g}, {best['at_y [m]']:g}) m, platform point "
        f"({best['platform_x [m]']:g}, {best['platform_y [m]']:g}) m"
    )
    ax.set_title(f"How many branches, and where. Stars: the best one more ({where})", fontsize=9)
    ax.legend(fontsize=8)
    fig.tight_layout()
    png = out / "branches.png"
    fig.savefig(png, dpi=dpi)
    plt.close(fig)
    return [out / "branches.csv", png]


def summary(counts, placement) -> list[str]:
    """The study in a few lines: the three measures per number of additional branches, and
    the best place for one."""
    um = 1e6
    lines = ["max |d_alpha| along the path (urad): min-norm / min-deformation / stiffness model"]
    for r in counts:
        lines.append(
            f"  {r['additional']} additional: {um * r['max_abs_d_alpha_min_norm [rad]']:.2f} / "
            f"{um * r['max_abs_d_alpha_min_deformation [rad]']:.3g} / "
            f"{um * r['max_abs_d_alpha_stiffness [rad]']:.2f}"
        )
    best = placement[0]
    lines.append(
        f"best place for one additional branch (by the stiffness model): {best['anchor']} at "
        f"({best['at_x [m]']:g}, {best['at_y [m]']:g}) m, platform point "
        f"({best['platform_x [m]']:g}, {best['platform_y [m]']:g}) m: "
        f"{um * best['max_abs_d_alpha_min_norm [rad]']:.2f} / "
        f"{um * best['max_abs_d_alpha_min_deformation [rad]']:.3g} / "
        f"{um * best['max_abs_d_alpha_stiffness [rad]']:.2f}"
    )
    return lines
