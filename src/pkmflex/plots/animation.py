"""The machine moving along a trajectory (matplotlib and pillow; extra ``plot``).

Each frame draws the machine at one sample (:class:`~pkmflex.plots.drawing.MachineDrawing`) with
the force colours and the platform's deformation magnified (the factor printed on the frame),
the time, and below it the traces of d_alpha and of the actuator forces with a cursor at that
time. A GIF is written with pillow from the canvas, the still parts drawn once and only the
moving artists per frame (matplotlib's blitting: ``copy_from_bbox``, ``restore_region``,
``draw_artist``); ``matplotlib.animation``'s writers redraw the whole figure for every frame,
about 0.35 s of CPU per frame here against 0.1 s. An MP4 is written with
``matplotlib.animation.FFMpegWriter`` where ffmpeg is installed.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..engine import optional
from ..model.errors import shown
from ..model.machine import JOINTS
from ..motion.simulation import SimulationResult, simulate
from ..motion.trajectory import Trajectory
from ..robot.manipulator import Manipulator
from .drawing import MachineDrawing
from .figures import ACTUATOR_COLOURS

#: Output formats by file suffix.
FORMATS = (".gif", ".mp4")

#: The magnified deformation turns the platform by about this much at its largest (rad).
SHOWN_ROTATION = 0.15


def magnification(d_alpha) -> float:
    """A round factor (1, 2 or 5 times a power of ten) that shows ``max |d_alpha|`` as about
    :data:`SHOWN_ROTATION` rad."""
    top = float(np.max(np.abs(d_alpha))) if np.size(d_alpha) else 0.0
    if not top > 0.0:
        return 1.0
    raw = SHOWN_ROTATION / top
    decade = 10.0 ** math.floor(math.log10(raw))
    return max(m * decade for m in (1.0, 2.0, 5.0) if m * decade <= raw)


class GifWriter:
    """A GIF of the frames the canvas holds, with pillow; the calls of matplotlib's
    movie writers (``setup``, ``grab_frame``, ``finish``).

    matplotlib's ``PillowWriter`` redraws the whole figure for every frame; here
    :func:`animate` draws the still parts once and only the moving artists per frame, so the
    frame is taken from the canvas as it is (three to four times faster).
    """

    redraws = False

    def __init__(self, fps: int):
        self.fps = fps
        self.frames = []

    def setup(self, fig, outfile, dpi=None):
        Path(outfile).parent.resolve(strict=True)
        self.fig, self.outfile = fig, outfile

    def grab_frame(self):
        from PIL import Image

        w, h = self.fig.canvas.get_width_height(physical=True)
        im = Image.frombuffer("RGBA", (w, h), self.fig.canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
        self.frames.append(im.convert("RGB"))

    def finish(self):
        self.frames[0].save(
            self.outfile,
            save_all=True,
            append_images=self.frames[1:],
            duration=int(round(1000 / self.fps)),
            loop=0,
        )


class _Mp4Writer:
    """matplotlib's FFMpegWriter; it redraws the whole figure for every frame."""

    redraws = True

    def __init__(self, fps: int):
        from matplotlib import animation

        self.inner = animation.FFMpegWriter(fps=fps, bitrate=2400)

    def setup(self, fig, outfile, dpi=None):
        self.inner.setup(fig, outfile, dpi)

    def grab_frame(self):
        self.inner.grab_frame()

    def finish(self):
        self.inner.finish()


def _writer(path: Path, fps: int):
    from matplotlib import animation

    suffix = path.suffix.lower()
    if suffix == ".gif":
        return GifWriter(fps)
    if suffix == ".mp4":
        if not animation.writers.is_available("ffmpeg"):
            raise ValueError(
                f"writing {path.name} needs ffmpeg, which is not installed; "
                "write a .gif instead (pillow)"
            )
        return _Mp4Writer(fps)
    raise ValueError(
        f"unknown output format {suffix or '(none)'!r} for {path}; choose among "
        f"{', '.join(FORMATS)}"
    )


def animate(
    robot: Manipulator,
    traj: Trajectory,
    out,
    f_ext=None,
    at: str = "A",
    frames: int = 120,
    fps: int = 24,
    magnify: float | None = None,
    dpi: int = 90,
    result: SimulationResult | None = None,
    progress=None,
) -> dict:
    """Write an animation of ``robot`` moving along ``traj`` to ``out`` (.gif or .mp4).

    Parameters
    ----------
    robot : Manipulator
    traj : Trajectory
    out : str or Path
        Output file; its suffix chooses the format (``.gif``: pillow, ``.mp4``: ffmpeg).
    f_ext, at
        Payload and its point of application, as for :func:`pkmflex.simulate`.
    frames : int
        Frames drawn (>= 2), at samples evenly spread over the trajectory.
    fps : int
        Frames per second of the file.
    magnify : float, optional
        Magnification of d_alpha (default: :func:`magnification` of the run's d_alpha).
    dpi : int
        Resolution of the frames.
    result : SimulationResult, optional
        A simulation of ``robot`` along ``traj`` to show instead of running one.
    progress : callable(done, total), optional
        Called after every frame written.

    Returns
    -------
    dict
        ``path``, ``frames``, ``magnify``, ``size`` (pixels) of what was written.

    Raises
    ------
    ValueError
        On an unknown output format, an MP4 without ffmpeg, a bad frame count.
    """

    path = Path(out)
    if isinstance(frames, bool) or not isinstance(frames, (int, np.integer)) or frames < 2:
        raise ValueError(f"frames must be an integer >= 2, got {shown(frames)}")
    if isinstance(fps, bool) or not isinstance(fps, (int, np.integer)) or fps < 1:
        raise ValueError(f"fps must be an integer >= 1, got {shown(fps)}")
    writer = _writer(path, int(fps))  # an unknown format fails before any work
    plt = optional.pyplot()

    res = result if result is not None else simulate(robot, traj, f_ext=f_ext, at=at)
    factor = magnification(res.d_alpha) if magnify is None else float(magnify)
    if not (math.isfinite(factor) and factor > 0):
        raise ValueError(f"magnify must be a positive number, got {shown(magnify)}")
    n = len(res)
    picks = np.unique(np.linspace(0, n - 1, min(int(frames), n)).round().astype(int))
    limit = float(np.max(np.abs(res.tau))) or 1.0

    fig = plt.figure(figsize=(7.0, 9.6))
    grid = fig.add_gridspec(
        3,
        1,
        height_ratios=(5.0, 1.0, 1.1),
        hspace=0.32,
        top=0.94,
        bottom=0.06,
        left=0.12,
        right=0.97,
    )
    ax = fig.add_subplot(grid[0])
    drawing = MachineDrawing(ax, robot, force_limit=limit, labels=True)
    fig.suptitle(
        f"actuators {', '.join(robot.actuators)}"
        + ("" if f_ext is None else f"; payload {np.asarray(f_ext).tolist()} N at {at}"),
        fontsize=9,
    )
    stamp = ax.title
    stamp.set_fontsize(10)
    ax_d = fig.add_subplot(grid[1])
    ax_d.plot(res.t, res.d_alpha * 1e6, color="tab:red", lw=1.2)
    ax_d.set_ylabel(r"$d\alpha$ ($\mu$rad)")
    ax_d.grid(alpha=0.3)
    ax_t = fig.add_subplot(grid[2], sharex=ax_d)
    for j, joint in enumerate(JOINTS):
        if joint in robot.actuators:
            ax_t.plot(
                res.t, res.tau[:, j] / 1e3, color=ACTUATOR_COLOURS[joint], lw=1.2, label=joint
            )
    ax_t.set_ylabel("force (kN)")
    ax_t.set_xlabel("time t (s)")
    ax_t.grid(alpha=0.3)
    ax_t.legend(fontsize=7, ncol=5, loc="upper center", frameon=False)
    cursors = [a.axvline(0.0, color="k", lw=0.8) for a in (ax_d, ax_t)]

    def frame(k):
        drawing.update(res.p[k], res.tau[k], res.d_alpha[k], factor)
        stamp.set_text(f"t = {res.t[k]:.3f} s")
        for c in cursors:
            c.set_xdata([res.t[k], res.t[k]])

    # the still parts are drawn once; per frame only the moving artists, on that background
    moving = drawing.moving_artists() + [stamp] + cursors
    frame(picks[0])
    fig.set_dpi(dpi)
    if not writer.redraws:
        for a in moving:
            a.set_animated(True)
        fig.canvas.draw()
        background = fig.canvas.copy_from_bbox(fig.bbox)
    try:
        writer.setup(fig, path, dpi)
        for count, k in enumerate(picks, 1):
            frame(k)
            if not writer.redraws:
                fig.canvas.restore_region(background)
                for a in moving:
                    a.axes.draw_artist(a)
            writer.grab_frame()
            if progress is not None:
                progress(count, len(picks))
        writer.finish()
        size = fig.canvas.get_width_height(physical=True)
    finally:
        plt.close(fig)
    return {"path": path, "frames": int(len(picks)), "magnify": factor, "size": size}
