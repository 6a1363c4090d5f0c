"""The position-controlled stiffness model of the whole machine (MODEL.md, "Stiffness").

Beside the paper's deformation (Eqs. 44-49, A held rigid, the platform only rotates), every
compliant element is a spring: the strut chains (strut and joint, when actuated), the slider
drives (``k_slider``, when actuated) and the links A-D_i (``k_link``). The platform's small
displacement follows from the Cartesian compliance ``C(p)`` and the forces in the elements from
the displacement. The compiled kernels are in :mod:`pkmflex.generated.stiffness`; this module
holds what the :class:`~pkmflex.Manipulator` methods need beyond them: which chains are rigid,
the stiffness matrix where it exists, the principal stiffnesses, and a documented realistic set
of finite stiffnesses for the comparison with the paper.
"""

from __future__ import annotations

import math

import numpy as np

from ..engine import poses
from ..engine.batches import evaluate
from ..model.errors import shown
from ..model.parameters import Parameters
from ..model.results import PrincipalStiffness

#: A ball-screw slider drive (the realistic set of :func:`realistic_parameters`): a 40 mm screw
#: of 34 mm root diameter, loaded over 1.5 m from its fixed bearing (half the column), in series
#: with its nut and its fixed bearing (1.0e9 N/m each, typical catalogue values of preloaded
#: ball-screw nuts and angular-contact bearing sets of that size).
BALL_SCREW = {"root_diameter": 0.034, "free_length": 1.5, "k_nut": 1.0e9, "k_bearing": 1.0e9}


def ball_screw_stiffness(
    E: float = 2.1e11,
    root_diameter: float = BALL_SCREW["root_diameter"],
    free_length: float = BALL_SCREW["free_length"],
    k_nut: float = BALL_SCREW["k_nut"],
    k_bearing: float = BALL_SCREW["k_bearing"],
) -> float:
    """Axial stiffness (N/m) of a ball-screw drive: screw ``E A / L`` in series with nut and
    bearing. Defaults: :data:`BALL_SCREW`, steel (E = 2.1e11 Pa): 1.01e8 N/m."""
    screw = E * math.pi * root_diameter**2 / 4.0 / free_length
    return 1.0 / (1.0 / screw + 1.0 / k_nut + 1.0 / k_bearing)


def realistic_parameters(params: Parameters) -> Parameters:
    """``params`` with a realistic finite drive and link stiffness.

    ``k_slider``: :func:`ball_screw_stiffness` (1.01e8 N/m); ``k_link``: a link of the struts'
    section and material, ``E0 SA / max(L1, L2)`` (2.74e8 N/m for Table 1).
    """
    return params.replace(
        k_slider=ball_screw_stiffness(), k_link=params.E0 * params.SA / max(params.L1, params.L2)
    )


def rigid_chains(robot) -> tuple:
    """The actuated sliders whose drive and link are both rigid (``k_slider = k_link = inf``).

    Each holds its slider and its link exactly, so the platform cannot move along ``J_qi``:
    a rigid direction (zero compliance, infinite stiffness). Returns e.g. ``("q1", "q2")``.
    """
    par = robot.params
    if not (math.isinf(par.k_slider) and math.isinf(par.k_link)):
        return ()
    return tuple(j for j in ("q1", "q2") if j in robot.actuators)


def stiffness(robot, p, on_invalid="raise", progress=None):
    """Cartesian stiffness ``K = C^-1`` (..., 3, 3); see :meth:`Manipulator.stiffness`."""
    rigid = rigid_chains(robot)
    if rigid:
        raise ValueError(
            f"the Cartesian stiffness is infinite along the rigid chain(s) {', '.join(rigid)} "
            "(actuated slider with k_slider = k_link = inf): it is not a number; use "
            "compliance() (0 along rigid directions) or principal_stiffness() (the finite part)"
        )
    return evaluate(robot, "stiffness", p, on_invalid, progress)


def principal_stiffness(robot, p, length=None, on_invalid="raise", progress=None):
    """Principal stiffnesses of the finite part; see :meth:`Manipulator.principal_stiffness`."""

    ell = robot.params.l0 if length is None else length
    if (
        isinstance(ell, bool)
        or not isinstance(ell, (int, float, np.integer, np.floating))
        or not (math.isfinite(ell) and ell > 0)
    ):
        raise ValueError(f"length must be a positive finite length (m), got {shown(length)}")
    ell = float(ell)
    res = evaluate(robot, "compliance", p, on_invalid, progress)
    mask = on_invalid == "mask"
    C = np.asarray(res.value if mask else res)
    single = C.ndim == 2
    C = C.reshape(-1, 3, 3)
    m = 3 - len(rigid_chains(robot))
    scale = np.array([1.0, 1.0, ell])
    Cs = C * scale[:, None] * scale[None, :]  # compliance in (x, y, length alpha)
    k = np.full((C.shape[0], m), np.nan)
    V = np.full((C.shape[0], 3, m), np.nan)
    ok = np.isfinite(Cs).all(axis=(1, 2))
    if ok.any():
        lam, vec = np.linalg.eigh(Cs[ok])  # ascending compliances
        # the rigid directions are the 3 - m zero compliances; the finite part the m largest,
        # softest (largest compliance) first
        k[ok] = 1.0 / lam[:, ::-1][:, :m]
        V[ok] = vec[:, :, ::-1][:, :, :m]
    out = PrincipalStiffness(k[0] if single else k, V[0] if single else V, ell)
    return poses.Masked(out, res.report) if mask else out
