"""Simulations streamed to a file in pieces, with a summary of the whole run."""

from __future__ import annotations

import math
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..engine import batches, validity
from ..io.tables import PIECE, TableWriter
from ..model.errors import InvalidSampleError
from ..model.machine import N_JOINTS
from .simulation import simulate
from .trajectory import Motion, Trajectory

#: The most samples a run may have: sample indices and times stay exact in float64.
MAX_SAMPLES = 2**53


# -- streaming a simulation -----------------------------------------------------------------------
@dataclass
class RunSummary:
    """What :func:`stream_simulation` accumulated over every piece.

    Attributes
    ----------
    n : int
        Samples.
    duration : float
        Duration of the motion (s).
    actuators : tuple of str
    max_abs_d_alpha : float
        max |d_alpha| (rad); ``argmax_d_alpha`` its sample.
    max_abs_tau : (n_joints,) ndarray
        max |tau_j| per actuator (N), joint order (0 for inactive ones).
    payload_min, payload_mean : float
        Minimum and mean of the maximum payload (N); NaN without a payload.
    binding : collections.Counter
        Samples per binding limit of the maximum payload.
    outside_validity : int
        Samples outside the small-deformation model's validity (:mod:`pkmflex.engine.validity`).
    validity : list of str
        Its findings on the first piece that has any.
    path : Path or None
        The file written.
    """

    n: int = 0
    duration: float = 0.0
    actuators: tuple = ()
    max_abs_d_alpha: float = 0.0
    argmax_d_alpha: int = 0
    max_abs_tau: np.ndarray = field(default_factory=lambda: np.zeros(N_JOINTS))
    payload_min: float = math.inf
    payload_sum: float = 0.0
    binding: Counter = field(default_factory=Counter)
    outside_validity: int = 0
    validity: list = field(default_factory=list)
    path: Path | None = None

    @property
    def payload_mean(self) -> float:
        return self.payload_sum / self.n if self.n and self.binding else math.nan


def stream_simulation(
    robot,
    motion,
    n: int | None = None,
    path=None,
    fmt: str | None = None,
    f_ext=None,
    at: str = "A",
    payload: dict | None = None,
    piece: int = PIECE,
    progress=None,
    distribution: str = "min-norm",
    tau_max=None,
    weights=None,
) -> RunSummary:
    """Simulate ``robot`` along ``motion`` piece by piece, writing each piece as it is done.

    Memory is that of one piece whatever the number of samples; the samples written are
    those :func:`~pkmflex.simulate` and :meth:`~pkmflex.SimulationResult.max_payload` give for
    the whole trajectory, bit for bit.

    Parameters
    ----------
    robot : Manipulator
    motion : Motion or Trajectory
        A planned motion (then ``n`` samples of it are made piece by piece) or a sampled
        trajectory (``n`` ignored).
    n : int, optional
        Samples of a :class:`~pkmflex.motion.trajectory.Motion`.
    path : str or Path, optional
        File to write every sample to (:meth:`SimulationResult.columns` layout, with the
        maximum payload); None writes nothing (only the summary is kept).
    fmt : {"csv", "parquet", "npz"}, optional
        Default: from the extension of ``path``.
    f_ext, at
        External load and its point of application, as for :func:`~pkmflex.simulate`.
    payload : dict, optional
        Keyword arguments of :meth:`~pkmflex.SimulationResult.max_payload`
        (``d_alpha_allow``, ``tau_max``, ``direction``; ``at`` is ``at``); None skips the
        maximum payload.
    piece : int
        Samples per piece.
    progress : callable(done, total), True or None
        Called after every piece is computed and written; True writes a line to stderr.
    distribution, tau_max, weights
        The force distribution over the redundant actuators and its settings, as for
        :func:`~pkmflex.simulate` (default: the minimum-norm forces; ``tau_max`` None: the
        default limits, N). The maximum payload is carried by the same distribution unless
        ``payload`` names another.

    Returns
    -------
    RunSummary
    """
    import warnings

    if isinstance(motion, Motion):
        if n is None:
            raise ValueError("n (samples) is required for a Motion")
        total = int(n)
        cut = lambda lo, hi: motion.piece(total, lo, hi)  # noqa: E731
        duration = motion.duration
    elif isinstance(motion, Trajectory):
        total = len(motion)
        cut = motion.piece
        duration = motion.duration
    else:
        raise TypeError(f"motion must be a Motion or a Trajectory, got {type(motion).__name__}")
    if total > MAX_SAMPLES:
        raise ValueError(
            f"n = {total:.4g} samples is more than a run can index (at most 2^53 = "
            f"{MAX_SAMPLES:.4g}, the integers a float64 time axis holds exactly)"
        )
    piece = int(piece)
    if piece < 1:
        raise ValueError(f"piece must be a positive number of samples, got {piece}")
    forces = {"distribution": distribution, "weights": weights}
    if tau_max is not None:
        forces["tau_max"] = tau_max
    report = batches.progress_hook(progress)
    summary = RunSummary(
        n=total,
        duration=duration,
        actuators=robot.actuators,
        max_abs_tau=np.zeros(robot.active.size),
        path=None if path is None else Path(path),
    )
    writer = TableWriter(path, fmt) if path is not None else None
    try:
        for lo in range(0, total, piece):
            hi = min(total, lo + piece)
            tr = cut(lo, hi)
            try:
                with warnings.catch_warnings():
                    # the summary counts the samples outside the model's validity instead
                    warnings.simplefilter("ignore", validity.ValidityWarning)
                    res = simulate(robot, tr, f_ext=f_ext, at=at, **forces)
                    pay = None if payload is None else res.max_payload(at=at, **payload)
            except InvalidSampleError as exc:
                raise _renumbered(exc, lo) from None
            _accumulate(summary, res, pay, lo)
            if writer is not None:
                columns = res.columns(pay)
                if lo == 0:
                    writer.require_space(total, columns)
                writer.write(columns)
            if report is not None:
                report(hi, total)
    except BaseException:
        if writer is not None:
            writer.abort()
        raise
    if writer is not None:
        writer.close()
    if summary.outside_validity:
        warnings.warn(
            f"{summary.outside_validity} of {total} samples: " + "; ".join(summary.validity),
            validity.ValidityWarning,
            stacklevel=2,
        )
    return summary


def _renumbered(exc, lo):

    if exc.index is None or lo == 0:
        return exc
    text = str(exc).replace(f"sample {exc.index}", f"sample {exc.index + lo}", 1)
    return InvalidSampleError(text, index=exc.index + lo, reason=exc.reason)


def _accumulate(summary, res, pay, lo):

    if len(res) == 0:
        return
    da = np.abs(res.d_alpha)
    k = int(np.argmax(da))
    if da[k] > summary.max_abs_d_alpha or lo == 0:
        summary.max_abs_d_alpha, summary.argmax_d_alpha = float(da[k]), lo + k
    summary.max_abs_tau = np.maximum(summary.max_abs_tau, np.abs(res.tau).max(axis=0))
    if pay is not None:
        summary.payload_min = min(summary.payload_min, float(pay.fx_max.min()))
        summary.payload_sum += float(pay.fx_max.sum())
        summary.binding.update(Counter(pay.binding.tolist()))
    struts = res.robot.description.STRUTS
    outside = validity.outside(res.robot.params, res.d_alpha, res.u, res.u_joint, struts)
    count = int(outside.sum())
    if count and not summary.validity:
        summary.validity = validity.findings(
            res.robot.params, res.d_alpha, res.u, res.u_joint, offset=lo, struts=struts
        )
    summary.outside_validity += count
