"""The machine drawn to scale at a pose: the paper's missing Fig. 1, reconstructed from MODEL.md.

:class:`MachineDrawing` puts the base, the two columns with their sliders, the links A-D_i, the
telescopic struts B-E_i (upper part from E_i, lower part from B, each with its own length, so a
strut longer than its two parts shows the gap between them) and the platform A-B on a
matplotlib Axes, in metres, with the pivots labelled as in the paper (A, B, D_i, E_i). Given the
actuator forces, the struts are coloured by their force and each slider with its link by the
slider's force (the model has no other member force). :meth:`MachineDrawing.update` moves the
same artists to another pose, which is how :mod:`pkmflex.plots.animation` draws its frames.
Every coordinate comes from the compiled inverse kinematics of :class:`~pkmflex.Manipulator`.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..engine import optional
from ..io.tables import write_csv
from ..model.errors import shown
from ..model.machine import N_SLIDERS, STRUT_ATTACHMENTS, STRUTS
from ..model.study import PAPER_START
from ..robot.manipulator import Manipulator
from .figures import save

#: Colours of the parts that carry no force colour.
FRAME_COLOUR = "0.55"
PLATFORM_COLOUR = "0.1"
DEFORMED_COLOUR = "tab:red"
GAP_COLOUR = "tab:red"
STRUT_COLOUR = "tab:blue"
LINK_COLOUR = "tab:green"
SLIDER_COLOUR = "tab:orange"
#: Colour map of the forces (symmetric about zero: blue pulls, red pushes).
FORCE_CMAP = "coolwarm"

SLIDER_WIDTH = 0.11  # m, as drawn
COLUMN_WIDTH = 0.05  # m


def machine_points(robot: Manipulator, p) -> dict:
    """Every point of the drawing at pose ``p`` (3,), in metres: pivots and strut-part ends.

    Keys: ``A, B, D1, D2, E1, E2, E3`` and, per strut i present, ``Ui`` (the end of the upper
    part, ``l_i1`` from ``E_i`` towards B) and ``Li`` (the end of the lower part, ``l_i2`` from
    B towards ``E_i``); plus ``lengths``: {strut i: l_i} (m).
    """
    p = np.asarray(p, dtype=np.float64)
    if not robot.is_paper_layout:
        return _family_points(robot, p)
    par = robot.params
    ik = robot.inverse_kinematics(p)
    x, y, a = p
    A = np.array([x, y])
    B = A + par.l0 * np.array([-math.sin(a), math.cos(a)])
    c = {1: -par.d / 2, 2: par.d / 2}
    pts = {"A": A, "B": B}
    upper = {s: STRUT_ATTACHMENTS[s]["upper"] for s in STRUTS}
    anchor = {s: STRUT_ATTACHMENTS[s]["anchor"] for s in STRUTS}
    for i in range(1, N_SLIDERS + 1):  # each slider, then the upper joints riding on it
        pts[f"D{i}"] = np.array([c[i], ik.q[i - 1]])
        for s in STRUTS:
            if anchor[s] == f"slider{i}":  # h above D_i
                pts[upper[s]] = np.array([c[i], ik.q[i - 1] + par.h])
    for s in STRUTS:
        if anchor[s] == "base":
            pts[upper[s]] = np.array([0.0, par.H])
    return _strut_parts(robot, pts, ik.q, part_lengths(robot))


def part_lengths(robot: Manipulator) -> dict:
    """{strut i: (l_i1, l_i2)} (m): the lengths of its upper and lower parts."""
    n = len(robot.joints) - N_SLIDERS
    if robot.is_paper_layout:
        par = robot.params
        return {i: (getattr(par, f"l{i}1"), getattr(par, f"l{i}2")) for i in range(1, n + 1)}
    return {i: (s.l_upper, s.l_lower) for i, s in enumerate(robot.machine.struts, 1)}


def _family_points(robot: Manipulator, p) -> dict:
    """:func:`machine_points` of a machine of the family: strut j's upper joint
    ``E_j = a_j + on_j1 D_1 + on_j2 D_2`` (its anchor, MODEL.md "A family of machines") and
    its platform joint ``B_j = A + R(alpha) b_j``."""
    machine = robot.machine
    q = robot.inverse_kinematics(p).q
    x, y, a = p
    A = np.array([x, y])
    R = np.array([[math.cos(a), -math.sin(a)], [math.sin(a), math.cos(a)]])
    d = machine.common["d"]
    pts = {"A": A, "D1": np.array([-d / 2, q[0]]), "D2": np.array([d / 2, q[1]])}
    for j, (E, s) in enumerate(zip(machine.upper_joints(q[0], q[1]), machine.struts), 1):
        pts[f"E{j}"] = E
        pts[f"B{j}"] = A + R @ np.array(s.platform)
    pts["B"] = pts["B1"]
    return _strut_parts(robot, pts, q, part_lengths(robot))


def _strut_parts(robot, pts, q, parts) -> dict:
    """``pts`` with each present strut's part ends ``Ui``, ``Li`` and ``lengths``."""
    lengths = {}
    for i in present_struts(robot):
        E, B = pts[f"E{i}"], pts.get(f"B{i}", pts["B"])  # the paper's struts share B
        length = q[N_SLIDERS - 1 + i]
        s = (E - B) / length
        pts[f"U{i}"] = E - parts[i][0] * s
        pts[f"L{i}"] = B + parts[i][1] * s
        lengths[i] = float(length)
    pts["lengths"] = lengths
    return pts


def present_struts(robot: Manipulator) -> tuple:
    """The struts in the model: the actuated ones (MODEL.md: an unactuated strut is absent)."""
    struts = robot.joints[N_SLIDERS:]
    return tuple(i for i, s in enumerate(struts, 1) if s in robot.actuators)


#: Distance of a pivot's label from the pivot (points).
LABEL_OFFSET = 13.0


class MachineDrawing:
    """The machine on a matplotlib Axes, movable from pose to pose.

    Parameters
    ----------
    ax : matplotlib Axes
    robot : Manipulator
    force_limit : float, optional
        Force (N) at the ends of the colour scale; default: the largest |force| of the first
        :meth:`update` (or 10 kN).
    labels : bool
        Label the pivots (A, B, D_i, E_i) and the strut lengths.
    colorbar : bool
        Add a colour bar of the forces (kN) once forces are drawn.
    """

    def __init__(
        self,
        ax,
        robot: Manipulator,
        force_limit: float | None = None,
        labels: bool = True,
        colorbar: bool = True,
    ):
        import matplotlib.patheffects as pe
        from matplotlib.patches import Rectangle

        self.ax, self.robot, self.labels, self._want_colorbar = ax, robot, labels, colorbar
        self.force_limit = force_limit
        self.colorbar = None
        self.struts = present_struts(robot)
        par = robot.params
        c = {1: -par.d / 2, 2: par.d / 2}
        span = par.d / 2 + 0.45
        ax.plot([-span, span], [0.0, 0.0], color="0.25", lw=2.5, solid_capstyle="butt", zorder=1)
        for i in range(1, N_SLIDERS + 1):
            ax.add_patch(
                Rectangle(
                    (c[i] - COLUMN_WIDTH / 2, 0.0),
                    COLUMN_WIDTH,
                    par.H,
                    color=FRAME_COLOUR,
                    alpha=0.5,
                    lw=0,
                    zorder=1,
                )
            )
        ax.plot(
            [c[1], c[2]],
            [par.H, par.H],
            color=FRAME_COLOUR,
            lw=5,
            alpha=0.5,
            zorder=1,
            solid_capstyle="butt",
        )
        self.sliders = {
            i: ax.add_patch(
                Rectangle(
                    (c[i] - SLIDER_WIDTH / 2, 0.0),
                    SLIDER_WIDTH,
                    par.h,
                    facecolor=SLIDER_COLOUR,
                    edgecolor="k",
                    lw=0.8,
                    zorder=3,
                )
            )
            for i in range(1, N_SLIDERS + 1)
        }

        def line(lw, colour, z):
            (ln,) = ax.plot(
                [],
                [],
                color=colour,
                lw=lw,
                solid_capstyle="round",
                zorder=z,
                path_effects=[pe.Stroke(linewidth=lw + 1.6, foreground="k"), pe.Normal()],
            )
            return ln

        self.links = {i: line(4.0, LINK_COLOUR, 4) for i in range(1, N_SLIDERS + 1)}
        self.upper = {i: line(7.0, STRUT_COLOUR, 5) for i in self.struts}
        self.lower = {i: line(3.5, STRUT_COLOUR, 6) for i in self.struts}
        self.gaps = {
            i: ax.plot([], [], color=GAP_COLOUR, lw=1.4, ls=(0, (3, 2)), zorder=6)[0]
            for i in self.struts
        }
        self.platform = ax.plot(
            [], [], color=PLATFORM_COLOUR, lw=6.0, solid_capstyle="round", zorder=8
        )[0]
        self.deformed = ax.plot([], [], color=DEFORMED_COLOUR, lw=2.0, ls="--", zorder=9)[0]
        self.parts = part_lengths(robot)
        if robot.is_paper_layout:
            names = ["A", "B", "D1", "D2", "E1", "E2"] + (["E3"] if 3 in self.struts else [])
            self.platform_points = ("B",)
        else:  # every present strut's upper joint, and each distinct platform joint once
            names = ["A", "D1", "D2"] + [f"E{i}" for i in self.struts]
            seen = set()
            self.platform_points = ()
            for i in self.struts:
                b = tuple(robot.machine.struts[i - 1].platform)
                if b not in seen:
                    seen.add(b)
                    self.platform_points += (f"B{i}",)
            names += list(self.platform_points)
        self.pivots = {
            n: ax.plot([], [], "o", ms=6, mfc="white", mec="k", mew=1.3, zorder=10)[0]
            for n in names
        }
        self.pivot_labels = {}
        self.length_labels = {}
        if labels:
            for n in names:
                sub = n[1:] if len(n) <= 2 else f"{{{n[1:]}}}"
                text = f"${n[0]}_{sub}$" if len(n) >= 2 else f"${n}$"
                self.pivot_labels[n] = ax.annotate(
                    text,
                    (0, 0),
                    xytext=(7, 5),
                    textcoords="offset points",
                    fontsize=11,
                    zorder=12,
                    ha="center",
                    va="center",
                    bbox=dict(boxstyle="round,pad=0.08", fc="white", ec="none", alpha=0.75),
                )
            for i in self.struts:
                self.length_labels[i] = ax.annotate(
                    "",
                    (0, 0),
                    xytext=(0, 0),
                    textcoords="offset points",
                    fontsize=7.5,
                    ha="center",
                    va="center",
                    zorder=9,  # under the pivots (10) and their labels: a box never hides a pivot
                    color="0.15",
                    bbox=dict(boxstyle="round,pad=0.2", fc="white", ec="none", alpha=0.85),
                )
        self.factor_text = ax.text(
            0.02, 0.985, "", transform=ax.transAxes, va="top", fontsize=8.5, color=DEFORMED_COLOUR
        )
        ax.set_aspect("equal")
        ax.set_xlim(-span, span)
        ax.set_ylim(-0.12, par.H + 0.42)
        ax.set_xlabel("X (m)")
        ax.set_ylabel("Y (m)")
        ax.grid(alpha=0.25)
        self.points = None

    def moving_artists(self) -> list:
        """The artists :meth:`update` changes (the rest is drawn once per animation)."""
        out = list(self.sliders.values()) + list(self.links.values())
        out += list(self.upper.values()) + list(self.lower.values()) + list(self.gaps.values())
        out += [self.platform, self.deformed] + list(self.pivots.values())
        out += list(self.pivot_labels.values()) + list(self.length_labels.values())
        return out + [self.factor_text]

    # -- colours ---------------------------------------------------------------------------
    def _norm(self, forces):
        from matplotlib.colors import Normalize

        if self.force_limit is None:
            top = float(np.max(np.abs(forces))) if np.any(forces) else 1e4
            self.force_limit = top
        return Normalize(-self.force_limit / 1e3, self.force_limit / 1e3)

    def _colours(self, forces):
        """{member: colour}: slider i and link i by tau_qi, strut i by tau_li."""
        plt = optional.pyplot()
        if forces is None:
            return None
        f = np.asarray(forces, dtype=np.float64)
        joints = self.robot.joints
        if f.shape != (len(joints),) or not np.isfinite(f).all():
            raise ValueError(
                f"forces must be {len(joints)} finite actuator forces (N) in joint order "
                f"{joints}, got {shown(forces)}"
            )
        norm = self._norm(f)
        cmap = plt.get_cmap(FORCE_CMAP)
        if self.colorbar is None and self._want_colorbar:
            from matplotlib.cm import ScalarMappable

            self.colorbar = self.ax.figure.colorbar(
                ScalarMappable(norm=norm, cmap=cmap),
                ax=self.ax,
                shrink=0.6,
                pad=0.02,
                label="actuator force (kN): slider and its link, strut",
            )
        return {name: cmap(norm(f[j] / 1e3)) for j, name in enumerate(joints)}

    def _star(self, pts, ends):
        """(x, y) of the platform: a segment from A to each platform joint's point in ``ends``,
        the segments apart (NaN between them)."""
        gap = np.full(2, np.nan)
        rows = []
        for name in self.platform_points:
            rows += [pts["A"], ends[name], gap]
        return np.column_stack(rows[:-1])

    # -- drawing ---------------------------------------------------------------------------
    def update(self, p, forces=None, d_alpha=None, magnify=None):
        """Move the drawing to pose ``p`` (3,) (m, m, rad).

        Parameters
        ----------
        forces : (n_joints,) array_like, optional
            Actuator forces (N), joint order: colour the struts, sliders and links.
        d_alpha : float, optional
            Angular deformation of the platform about A (rad), drawn as a dashed platform
            rotated by ``magnify * d_alpha``.
        magnify : float, optional
            Magnification of ``d_alpha`` (printed on the axes); required with ``d_alpha``.

        Returns
        -------
        dict
            The points drawn (see :func:`machine_points`).
        """
        pts = machine_points(self.robot, p)
        colours = self._colours(forces)
        for i in range(1, N_SLIDERS + 1):
            D = pts[f"D{i}"]
            self.sliders[i].set_xy((D[0] - SLIDER_WIDTH / 2, D[1]))
            self.links[i].set_data(*np.column_stack([pts["A"], D]))
            if colours is not None:
                self.sliders[i].set_facecolor(colours[f"q{i}"])
                self.links[i].set_color(colours[f"q{i}"])
        for i in self.struts:
            E, B, U, L = pts[f"E{i}"], pts.get(f"B{i}", pts["B"]), pts[f"U{i}"], pts[f"L{i}"]
            self.upper[i].set_data(*np.column_stack([E, U]))
            self.lower[i].set_data(*np.column_stack([B, L]))
            if colours is not None:
                self.upper[i].set_color(colours[f"l{i}"])
                self.lower[i].set_color(colours[f"l{i}"])
            length = pts["lengths"][i]
            parts = self.parts[i][0] + self.parts[i][1]
            gap = length > parts
            self.gaps[i].set_data(*(np.column_stack([U, L]) if gap else ([], [])))
            if i in self.length_labels:
                lab = self.length_labels[i]
                mid = 0.5 * (E + B)
                lab.xy = tuple(mid)
                normal = np.array([(E - B)[1], -(E - B)[0]]) / length
                lab.set_position(tuple(34.0 * normal))
                # plain text: mathtext is parsed anew whenever the text changes (every frame)
                text = (
                    f"l{i} = {length:.3f} m\n(parts {self.parts[i][0]:g} + {self.parts[i][1]:g} m)"
                )
                if gap:
                    text += f"\ngap {length - parts:.3f} m"
                lab.set_text(text)
                lab.set_color(GAP_COLOUR if gap else "0.15")
        self.platform.set_data(*self._star(pts, pts))
        if d_alpha is not None:
            if magnify is None or not (math.isfinite(magnify) and magnify > 0):
                raise ValueError(
                    f"magnify must be a positive number with d_alpha, got {shown(magnify)}"
                )
            turn = magnify * float(d_alpha)  # the platform turned about A
            R = np.array([[math.cos(turn), -math.sin(turn)], [math.sin(turn), math.cos(turn)]])
            turned = {n: pts["A"] + R @ (pts[n] - pts["A"]) for n in self.platform_points}
            self.deformed.set_data(*self._star(pts, turned))
            self.factor_text.set_text(
                f"d_alpha = {float(d_alpha) * 1e6:.2f} urad, dashed x {magnify:g}"
            )
        else:
            self.deformed.set_data([], [])
            self.factor_text.set_text("")
        # each label away from the parts meeting at its pivot: along the pivot's direction from
        # the middle of the pivots, A below itself and B on along the platform
        middle = np.mean([pts[n] for n in self.pivots], axis=0)
        for n, ln in self.pivots.items():
            ln.set_data([pts[n][0]], [pts[n][1]])
            if n in self.pivot_labels:
                away = np.asarray(pts[n], dtype=float) - middle
                if n == "A":  # below the tool point: the links and the platform are above it
                    away = np.array([0.0, -1.0])
                elif n[0] == "B":  # on past B along the platform, clear of the links below
                    away = np.asarray(pts[n], dtype=float) - np.asarray(pts["A"], dtype=float)
                norm = float(np.hypot(*away))
                away = away / norm if norm > 0 else np.array([1.0, 0.0])
                self.pivot_labels[n].xy = tuple(pts[n])
                self.pivot_labels[n].xyann = tuple(LABEL_OFFSET * away)
        self.points = pts
        return pts


def draw(
    robot: Manipulator,
    p,
    forces=None,
    ax=None,
    d_alpha=None,
    magnify=None,
    labels: bool = True,
    force_limit: float | None = None,
) -> MachineDrawing:
    """Draw ``robot`` to scale at pose ``p`` (3,) (m, m, rad) on ``ax`` (a new figure if None).

    Parameters
    ----------
    forces : (n_joints,) array_like, optional
        Actuator forces (N), joint order, e.g. ``robot.actuator_forces(p, pdot, pddot)``: the
        struts are coloured by their force, each slider and its link by the slider's.
    d_alpha, magnify : float, optional
        A platform deformation (rad) drawn magnified ``magnify`` times.
    labels : bool
        Label the pivots and the strut lengths.
    force_limit : float, optional
        Force (N) at the ends of the colour scale (default: the largest |force|).

    Returns
    -------
    MachineDrawing
        ``.ax`` the Axes, ``.points`` the points drawn (m).
    """
    plt = optional.pyplot()
    if ax is None:
        _, ax = plt.subplots(figsize=(6.4, 7.6))
    drawing = MachineDrawing(ax, robot, force_limit=force_limit, labels=labels)
    drawing.update(np.asarray(p, dtype=np.float64), forces, d_alpha, magnify)
    return drawing


def figure1(path, params=None, pose=None):
    """Fig. 1 (reconstructed): the machine with both additional branches at the paper's start
    pose, written as PNG with the points drawn as CSV (same name, ``.csv``).

    Parameters
    ----------
    path : str or Path
        PNG to write.
    params : Parameters, optional
        Default: Table 1.
    pose : (3,), optional
        Default: the start of the paper's path, :data:`pkmflex.paper.PAPER_START`.

    Returns
    -------
    dict
        The points drawn (m).
    """
    plt = optional.pyplot()
    pose = np.asarray(PAPER_START if pose is None else pose, dtype=np.float64)
    robot = Manipulator.paper_case("two", params)
    fig, ax = plt.subplots(figsize=(6.4, 7.8))
    drawing = MachineDrawing(ax, robot)
    pts = drawing.update(pose)
    ax.set_title(
        "Fig. 1 (reconstructed)  The 3-DOF parallel manipulator with two additional "
        f"branches,\nto scale, at the start pose p = ({pose[0]:g} m, {pose[1]:g} m, "
        f"{pose[2]:.4f} rad)",
        fontsize=9,
    )
    path = Path(path)
    names = [k for k in pts if k != "lengths"]
    write_csv(
        path.with_suffix(".csv"),
        {
            "point": np.array(names),
            "x [m]": np.array([pts[k][0] for k in names]),
            "y [m]": np.array([pts[k][1] for k in names]),
        },
    )
    save(fig, path)
    return pts
