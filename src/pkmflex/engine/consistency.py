"""Consistency of a parameter set along the paper's path: what no single value shows.

How the study finds that the paper's strut 3 is too short for its path; every
:class:`~pkmflex.Manipulator` built from a parameter set other than the paper's warns once of its
findings (:func:`warn_findings`).
"""

from __future__ import annotations

import functools
import math
import warnings

import numpy as np

from ..model.errors import PkmflexWarning
from ..model.machine import N_SLIDERS, SLIDERS, STRUTS
from ..model.parameters import Parameters
from ..model.study import reference_path
from . import kernels


# -- consistency along the path ------------------------------------------------------------------
def consistency_findings(params: Parameters, poses=None) -> list[str]:
    """What no single value of ``params`` shows; the set is accepted, each is worth a look.

    The inertias below the parallel-axis bound (:meth:`Parameters.inertia_findings`), and over
    the poses: every pose reachable by both links; each telescopic strut no longer than its
    two parts together and no shorter than the longer part; each slider on its column
    (``0 <= q_i <= H - h``). All three struts are checked (the parameters do not say which are
    actuated).

    Parameters
    ----------
    params : Parameters
    poses : (N, 3) or (3,) array_like, optional
        Poses (m, m, rad); default :func:`reference_path`, the paper's Section 4 path.

    Returns
    -------
    list of str
        One line per finding, empty when the set is consistent.
    """
    out = params.inertia_findings()
    P = reference_path() if poses is None else np.asarray(poses, dtype=np.float64)
    P = np.atleast_2d(P)
    if P.ndim != 2 or P.shape[1] != 3 or not np.isfinite(P).all():
        raise ValueError(f"poses must be finite with shape (3,) or (N, 3), got {P.shape}")
    where = "the paper's path" if poses is None else "the given poses"
    x = P[:, 0]
    for i, L, c in ((1, params.L1, -params.d / 2), (2, params.L2, params.d / 2)):
        far = ~(np.abs(x - c) < L)
        if far.any():
            j = int(np.argmax(far))
            out.append(
                f"{int(far.sum())} of {len(P)} poses ({where}) are out of reach of link {i} "
                f"(first: p = {_fmt(P[j])}, |x - c{i}| = {abs(P[j, 0] - c):.6g} m >= "
                f"L{i} = {L:.6g} m)"
            )
    reach = (np.abs(x + params.d / 2) < params.L1) & (np.abs(x - params.d / 2) < params.L2)
    if not reach.any():
        return out
    q = joint_coordinates(params, P[reach])
    for j, s in enumerate(STRUTS, N_SLIDERS):
        i = j - N_SLIDERS + 1  # the strut's number
        upper, lower = getattr(params, f"{s}1"), getattr(params, f"{s}2")
        lo, hi = float(q[:, j].min()), float(q[:, j].max())
        if hi > upper + lower:
            out.append(
                f"strut {i} must reach {hi:.6g} m on {where}, longer than its two parts "
                f"together (l{i}1 + l{i}2 = {upper + lower:.6g} m)"
            )
        if lo < max(upper, lower):
            longer = f"l{i}1" if upper >= lower else f"l{i}2"
            out.append(
                f"strut {i} must shorten to {lo:.6g} m on {where}, shorter than its longer "
                f"part ({longer} = {max(upper, lower):.6g} m)"
            )
    top = params.H - params.h
    for i, _ in enumerate(SLIDERS, 1):
        lo, hi = float(q[:, i - 1].min()), float(q[:, i - 1].max())
        if lo < 0.0 or hi > top:
            out.append(
                f"slider {i} is driven off its column on {where}: q{i} in [{lo:.6g}, {hi:.6g}] "
                f"m, the column allows [0, H - h] = [0, {top:.6g}] m"
            )
    return out


def joint_coordinates(params: Parameters, P: np.ndarray) -> np.ndarray:
    """Joint coordinates (N, n_joints) (:data:`pkmflex.model.machine.JOINTS`) of reachable
    poses (N, 3), compiled."""
    Pt = np.ascontiguousarray(np.asarray(P, dtype=np.float64).T)
    n = Pt.shape[1]
    q, bsc, psc = kernels.empty_outputs("inverse_kinematics", n)
    kernels.inverse_kinematics(Pt, params.to_vector(), q, bsc, psc)
    return q.T


#: The parameter sets already looked at, and (under ``"warned"``) whether this process has
#: warned: one warning per process at most.
_WARNED: set = set()


def own_findings(params: Parameters) -> list[str]:
    """The consistency findings of ``params`` that concern the values given: those the paper's
    own set (Table 1, whose findings are properties of the reference data) does not have word
    for word. A changed value a finding depends on changes its numbers, so it is kept."""
    paper = _paper_findings()
    return [f for f in consistency_findings(params) if f not in paper]


@functools.cache
def _paper_findings() -> frozenset:
    return frozenset(consistency_findings(Parameters.paper()))


def warn_findings(params: Parameters) -> None:
    """One short :class:`PkmflexWarning` line for a parameter set with findings of its own
    (:func:`own_findings`), once per process: the first such set warns, no later one."""
    if "warned" in _WARNED or params in _WARNED:
        return
    if params.replace(k_slider=math.inf, k_link=math.inf) == Parameters.paper():
        return
    _WARNED.add(params)
    found = own_findings(params)
    if found:
        _WARNED.add("warned")
        warnings.warn(
            f"{len(found)} consistency finding(s) about the parameters given; "
            "`pkmflex check-params --params FILE` lists them",
            PkmflexWarning,
            stacklevel=3,
        )


def _fmt(p) -> str:
    return "(" + ", ".join(f"{v:.6g}" for v in p) + ")"
