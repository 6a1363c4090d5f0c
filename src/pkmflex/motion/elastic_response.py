"""The elastic response of a machine along a motion, against the quasi-static deflection
(MODEL.md, "Vibration"): :func:`elastic_response`.

The rigid motion's loads on the platform, ``g = Q_ext - Q(p, pdot, pddot)`` (inertia, gravity
and the external wrench at A), drive the elastic model's small deflection, integrated in time
with modal damping (:mod:`pkmflex.vibration.response`); beside it the stiffness model's
quasi-static deflection ``C g`` at each sample and the paper's Eq. 49 ``d_alpha`` under a force
distribution. The default motion is the paper's path, sampled finely enough for the machine's
highest natural frequency.
"""

from __future__ import annotations

import math

import numpy as np

from ..engine import inputs
from ..model.errors import shown
from ..model.results import ElasticResponse
from ..model.study import STUDY
from ..robot.manipulator import Manipulator
from ..stiffness.equilibrium import present
from ..vibration import modes, response
from .trajectory import Trajectory, paper_trajectory

#: Time steps per period of the highest natural frequency the integration needs at least: the
#: period error of the average-acceleration step is about (pi^2 / 12) / RESOLUTION^2, 0.2 %.
RESOLUTION = 20

#: The default modal damping ratio.
DAMPING = 0.02


def samples_needed(robot, duration: float, resolution: int = RESOLUTION, probe=None) -> int:
    """Samples of a motion of ``duration`` (s) for ``resolution`` steps per period of the
    highest natural frequency along the poses ``probe`` (N, 3) (default: 101 samples of the
    paper's path)."""
    P = paper_trajectory(n=101).p if probe is None else probe
    top = np.nanmax(robot.natural_frequencies(P).hz)
    return int(math.ceil(duration * resolution * top)) + 1


def elastic_response(
    robot: Manipulator,
    trajectory: Trajectory | None = None,
    f_ext=None,
    damping: float = DAMPING,
    distribution: str = "min-norm",
    tau_max=None,
    resolution: int = RESOLUTION,
) -> ElasticResponse:
    """The rigid motion plus the elastic model's small deflection along ``trajectory``.

    Parameters
    ----------
    robot : Manipulator
        The machine; its ``k_slider``, ``k_link``, ``k``, ``E0``, ``SA`` set the springs.
    trajectory : Trajectory, optional
        The motion (default: the paper's path with enough samples for ``resolution`` steps
        per period of the highest natural frequency).
    f_ext : None, (3,) or (N, 3) array_like
        External wrench at A (N, N, N m), on top of the motion's inertia and gravity.
    damping : float
        Modal damping ratio of every mode, in ``[0, 1)`` (default 2 %).
    distribution, tau_max
        The force distribution of the paper's ``d_alpha`` shown beside (as
        :meth:`Manipulator.deformation`).
    resolution : int
        Time steps per period of the highest natural frequency the samples must give.

    Returns
    -------
    ElasticResponse

    Raises
    ------
    ValueError
        A damping ratio outside ``[0, 1)``; a trajectory too coarse for the highest frequency
        (naming the step it needs); a pose where the elastic model is singular (a free
        direction, a mass not positive definite) or any invalid pose, naming the sample.
    """
    if not isinstance(robot, Manipulator):
        raise TypeError(f"robot must be a Manipulator, got {type(robot).__name__}")
    if isinstance(damping, bool) or not isinstance(damping, (int, float, np.integer, np.floating)):
        raise TypeError(f"damping must be a number in [0, 1), got {shown(damping)}")
    if not 0.0 <= float(damping) < 1.0:
        raise ValueError(f"damping must be a ratio in [0, 1), got {shown(damping)}")
    if (
        isinstance(resolution, bool)
        or not isinstance(resolution, (int, np.integer))
        or resolution < 2
    ):
        raise ValueError(
            f"resolution must be an integer >= 2 steps a period, got {shown(resolution)}"
        )
    if trajectory is None:
        coarse = paper_trajectory()
        n = max(STUDY.n, samples_needed(robot, float(coarse.t[-1]), resolution, coarse.p[::10]))
        trajectory = paper_trajectory(n=n)
    if not isinstance(trajectory, Trajectory):
        raise TypeError(f"trajectory must be a Trajectory, got {type(trajectory).__name__}")
    t, p = trajectory.t, trajectory.p
    n = p.shape[0]
    if n < 2:
        raise ValueError("the trajectory needs at least 2 samples to integrate")
    F = np.zeros((n, 3))
    if f_ext is not None:
        Fb, _ = inputs.as_batch("f_ext", f_ext)
        F = np.ascontiguousarray(inputs.match_batch("f_ext", Fb, n).T)
    Q = robot.generalized_forces(p, trajectory.pdot, trajectory.pddot)
    robot.compliance(p)  # refuses an invalid pose (or a free direction of the chains) by name
    ks, theta = modes.family_arguments(robot)
    Pc = np.ascontiguousarray(p.T)
    rows, comp = ks.empty_outputs("stiffness_elements", n)
    ks.stiffness_elements(Pc, theta, rows, comp)
    (M,) = ks.empty_outputs("elastic_mass", n)
    ks.elastic_mass(Pc, theta, M)
    g = np.ascontiguousarray((F - Q).T)
    keep, rigid = present(robot._active), modes.rigid_elements(robot)
    t = np.asarray(t, dtype=np.float64)
    z, _, zs, hz, flag = response.respond(rows, comp, keep, rigid, M, g, t, damping)
    modes.refuse(p, flag)  # a free direction or a mass not positive definite, by name
    step = float(np.max(np.diff(t)))
    top = float(np.max(hz[:, 1]))
    need = 1.0 / (resolution * top)
    if step > need * (1.0 + 1e-9):  # the run is thrown away: its steps miss the highest mode
        i = int(np.argmax(hz[:, 1]))
        samples = int(math.ceil((t[-1] - t[0]) / need)) + 1
        raise ValueError(
            f"the trajectory is too coarse for the elastic response: its step {step * 1e3:.4g} "
            f"ms against the highest natural frequency {top:.4g} Hz (at sample {i}) needs a step "
            f"of at most {need * 1e3:.4g} ms ({resolution} steps a period): give about {samples} "
            "samples over the same motion"
        )
    d_alpha = robot.deformation(
        p, trajectory.pdot, trajectory.pddot, F, distribution=distribution, tau_max=tau_max
    ).d_alpha
    dyn, qs = z[:, :3], zs[:, :3]
    with np.errstate(invalid="ignore", divide="ignore"):
        peak_qs = np.max(np.abs(qs), axis=0)
        amp = np.where(peak_qs > 0.0, np.max(np.abs(dyn), axis=0) / peak_qs, np.nan)
    return ElasticResponse(
        t=t,
        dp=dyn,
        slider_deviation=z[:, 3:],
        dp_quasi_static=qs,
        d_alpha_paper=d_alpha,
        lowest_hz=hz[:, 0],
        amplification=amp,
        damping=float(damping),
        distribution=distribution,
    )
