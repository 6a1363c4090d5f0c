"""Pictures of the machine: the drawing to scale, its colours in pixels, Fig. 1 (PNG and CSV),
the animation (GIF frames) and the animate command, all rendered headless (Agg).

Independent truth: the points of MODEL.md's geometry written out here (NumPy), and the colour
map evaluated here at the forces the inverse dynamics gives.
"""

import os

os.environ.setdefault("MPLBACKEND", "Agg")

import matplotlib  # noqa: E402

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402
from reference.parameter_sets import SETS  # noqa: E402

import pkmflex as pf  # noqa: E402
from pkmflex import cli
from pkmflex.io import tables
from pkmflex.plots import (
    animation,
    drawing,  # noqa: E402
)

PIL = pytest.importorskip("PIL.Image")
CASES = ("none", "one", "two")


def geometry(par, p):
    """Pivots and strut-part ends of MODEL.md at pose p, written out here."""
    x, y, a = p
    A = np.array([x, y])
    B = A + par.l0 * np.array([-np.sin(a), np.cos(a)])
    out = {"A": A, "B": B, "E3": np.array([0.0, par.H])}
    for i, c, L in ((1, -par.d / 2, par.L1), (2, par.d / 2, par.L2)):
        q = y + np.sqrt(L * L - (x - c) ** 2)
        out[f"D{i}"], out[f"E{i}"] = np.array([c, q]), np.array([c, q + par.h])
    for i in (1, 2, 3):
        E = out[f"E{i}"]
        s = (E - B) / np.linalg.norm(E - B)
        out[f"U{i}"] = E - getattr(par, f"l{i}1") * s
        out[f"L{i}"] = B + getattr(par, f"l{i}2") * s
        out[f"l{i}"] = np.linalg.norm(E - B)
    return out


@pytest.mark.parametrize("set_name", SETS)
@pytest.mark.parametrize("case", CASES)
def test_the_drawing_is_to_scale(case, set_name):
    par = SETS[set_name]
    robot = pf.Manipulator.paper_case(case, par)
    p, _, _ = pf.random_states(3, seed=90, robot=robot)
    fig, ax = plt.subplots()
    d = drawing.MachineDrawing(ax, robot)
    for pose in p:
        pts = d.update(pose)
        ref = geometry(par, pose)
        for key in ("A", "B", "D1", "D2", "E1", "E2", "E3"):
            np.testing.assert_allclose(pts[key], ref[key], rtol=0, atol=1e-13)
        struts = drawing.present_struts(robot)
        assert struts == tuple(i for i in (1, 2, 3) if f"l{i}" in robot.actuators)
        for i in struts:
            np.testing.assert_allclose(
                d.upper[i].get_xydata(), [ref[f"E{i}"], ref[f"U{i}"]], atol=1e-13
            )
            np.testing.assert_allclose(
                d.lower[i].get_xydata(), [ref["B"], ref[f"L{i}"]], atol=1e-13
            )
            gap = ref[f"l{i}"] > getattr(par, f"l{i}1") + getattr(par, f"l{i}2")
            assert (len(d.gaps[i].get_xdata()) == 2) == gap
            assert f"l{i} = {ref[f'l{i}']:.3f} m" in d.length_labels[i].get_text()
        for i in (1, 2):
            np.testing.assert_allclose(
                d.links[i].get_xydata(), [ref["A"], ref[f"D{i}"]], atol=1e-13
            )
            assert d.sliders[i].get_xy()[1] == pytest.approx(ref[f"D{i}"][1], abs=1e-13)
        np.testing.assert_allclose(d.platform.get_xydata(), [ref["A"], ref["B"]], atol=1e-13)
        labels = {k: v.get_text() for k, v in d.pivot_labels.items()}
        assert labels["A"] == "$A$" and labels["D1"] == "$D_1$" and labels["E2"] == "$E_2$"
        assert ("E3" in labels) == (3 in struts)
    assert ax.get_xlabel() == "X (m)" and ax.get_ylabel() == "Y (m)"
    plt.close(fig)


def _pixel(fig, ax, point):
    """RGB (0-1) of the canvas pixel at data point ``point``."""
    fig.canvas.draw()
    img = np.asarray(fig.canvas.buffer_rgba())
    x, y = ax.transData.transform(point)
    return img[int(round(img.shape[0] - y)), int(round(x)), :3] / 255.0


@pytest.mark.parametrize("set_name", SETS)
def test_members_are_coloured_by_their_force_in_pixels(set_name):
    par = SETS[set_name]
    robot = pf.Manipulator.paper_case("two", par)
    pose = np.array([0.0, 0.5, 0.0])  # links and struts well apart
    _, pd, pdd = pf.random_states(1, seed=91, robot=robot)
    tau = robot.actuator_forces(pose, pd[0], pdd[0])
    fig, ax = plt.subplots(figsize=(6, 8), dpi=100)
    d = pf.plots.draw(robot, pose, forces=tau, ax=ax, labels=False)
    ref = geometry(par, pose)
    lim = np.abs(tau).max()
    cmap = plt.get_cmap(drawing.FORCE_CMAP)
    assert d.force_limit == lim
    # the middle of link i has slider i's colour, the middle of strut i's upper part strut i's
    for where, force in (
        (0.5 * (ref["A"] + ref["D1"]), tau[0]),
        (0.5 * (ref["A"] + ref["D2"]), tau[1]),
        (0.5 * (ref["E1"] + ref["U1"]), tau[2]),
        (0.5 * (ref["E2"] + ref["U2"]), tau[3]),
        (0.5 * (ref["E3"] + ref["U3"]), tau[4]),
    ):
        want = np.array(cmap(0.5 + 0.5 * force / lim)[:3])
        assert np.abs(_pixel(fig, ax, where) - want).max() < 0.03
    assert d.colorbar is not None
    plt.close(fig)


def test_the_magnified_deformation_is_drawn():
    robot = pf.Manipulator.paper_case("one")
    p = np.array([0.1, 0.5, 0.2])
    fig, ax = plt.subplots()
    d = drawing.MachineDrawing(ax, robot)
    d.update(p, d_alpha=5e-5, magnify=2000.0)
    a = 0.2 + 2000.0 * 5e-5
    Bd = p[:2] + robot.params.l0 * np.array([-np.sin(a), np.cos(a)])
    np.testing.assert_allclose(d.deformed.get_xydata(), [p[:2], Bd], atol=1e-14)
    assert "x 2000" in d.factor_text.get_text() and "50.00 urad" in d.factor_text.get_text()
    with pytest.raises(ValueError, match="magnify"):
        d.update(p, d_alpha=5e-5)
    with pytest.raises(ValueError, match="forces must be 5 finite"):
        d.update(p, forces=[1.0, 2.0])
    plt.close(fig)


@pytest.mark.parametrize("set_name", SETS)
def test_figure1_png_and_csv(tmp_path, set_name):
    par = SETS[set_name]
    path = tmp_path / "fig1.png"
    drawing.figure1(path, par)
    data = tables.read_csv(tmp_path / "fig1.csv")
    ref = geometry(par, pf.paper.PAPER_START)
    for name, x, y in zip(data["point"], data["x [m]"], data["y [m]"]):
        np.testing.assert_allclose([x, y], ref[name], rtol=0, atol=1e-13)
    assert set(data["point"]) == {
        "A",
        "B",
        "D1",
        "D2",
        "E1",
        "E2",
        "E3",
        "U1",
        "L1",
        "U2",
        "L2",
        "U3",
        "L3",
    }
    img = np.asarray(PIL.open(path).convert("RGB")) / 255.0
    assert img.shape[0] > 800 and img.shape[1] > 600
    # the drawing holds the struts' blue, the links' green and, for Table 1, strut 3's red gap
    for colour, present in (
        (drawing.STRUT_COLOUR, True),
        (drawing.LINK_COLOUR, True),
        (drawing.GAP_COLOUR, set_name == "table1"),
    ):
        rgb = np.array(matplotlib.colors.to_rgb(colour))
        count = int((np.abs(img - rgb).max(axis=2) < 0.04).sum())
        assert (count > 50) == present, (colour, count)


def test_reproduce_writes_fig1(tmp_path):
    study = pf.PaperStudy(n=21)
    pf.paper.reproduce(tmp_path, study=study)
    assert (tmp_path / "fig1.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert (tmp_path / "fig1.csv").is_file() and (tmp_path / "fig8.png").is_file()


def test_magnification_is_round_and_shows_the_deformation():
    assert animation.magnification([44.87e-6, -3e-6]) == 2000.0
    assert animation.magnification([1e-3]) == 100.0
    assert animation.magnification([0.0]) == 1.0
    f = animation.magnification([2.6e-5])
    assert f * 2.6e-5 <= animation.SHOWN_ROTATION < 2.5 * f * 2.6e-5


def test_animation_frames_in_a_gif(tmp_path):
    robot = pf.Manipulator.paper_case("two")
    traj = pf.paper_trajectory(n=51)
    out = tmp_path / "two.gif"
    seen = []
    info = animation.animate(
        robot,
        traj,
        out,
        f_ext=[2000.0, 0.0, 0.0],
        frames=4,
        dpi=50,
        progress=lambda k, n: seen.append((k, n)),
    )
    assert seen == [(1, 4), (2, 4), (3, 4), (4, 4)]
    im = PIL.open(out)
    assert im.format == "GIF" and im.n_frames == 4 and im.size == info["size"]
    frames = []
    for k in range(4):
        im.seek(k)
        frames.append(np.asarray(im.convert("RGB"), dtype=float))
    # the machine moves: the upper part of the frames differs from frame to frame
    top = slice(0, frames[0].shape[0] // 2)
    assert all(np.abs(frames[k][top] - frames[k + 1][top]).mean() > 0.1 for k in range(3))
    # the still background (the base line, the axes frames) is in every frame alike
    bottom = np.abs(frames[0][-5:] - frames[3][-5:]).max()
    assert bottom == 0.0
    res = pf.simulate(robot, traj, f_ext=[2000.0, 0.0, 0.0])
    assert info["magnify"] == animation.magnification(res.d_alpha)


def test_animation_refuses_unknown_formats_and_mp4_without_ffmpeg(tmp_path):
    from matplotlib import animation as mpl_animation

    robot = pf.Manipulator.paper_case("one")
    traj = pf.paper_trajectory(n=11)
    with pytest.raises(ValueError, match="unknown output format '.avi'"):
        animation.animate(robot, traj, tmp_path / "x.avi", frames=2)
    with pytest.raises(ValueError, match="frames must be an integer >= 2"):
        animation.animate(robot, traj, tmp_path / "x.gif", frames=1)
    if mpl_animation.writers.is_available("ffmpeg"):
        info = animation.animate(robot, traj, tmp_path / "x.mp4", frames=3, dpi=40)
        assert info["path"].stat().st_size > 0
    else:
        with pytest.raises(ValueError, match="needs ffmpeg"):
            animation.animate(robot, traj, tmp_path / "x.mp4", frames=2)


def test_animate_command(tmp_path, capsys):
    out = tmp_path / "one.gif"
    assert (
        cli.main(
            [
                "animate",
                "--case",
                "one",
                "--fx",
                "-1500",
                "-n",
                "31",
                "--frames",
                "3",
                "--dpi",
                "40",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    assert PIL.open(out).n_frames == 3
    assert "3 frames" in capsys.readouterr().out
    assert cli.main(["animate", "--out", str(tmp_path / "one.webm")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and "unknown output format '.webm'" in err[0]
