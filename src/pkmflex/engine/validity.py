"""Where the deformation model holds: small deformation.

The paper's deformation model (Eqs. 44-49, MODEL.md "Deformation") is linear: Hooke's law for
the struts and joints, and the compatibility ``u_i + u_i^J = U_i d_alpha`` to first order in
the rotation. Its results mean something only while the deformation is small:

- ``|d_alpha| <= D_ALPHA_MAX`` (0.01 rad): the second-order term of the compatibility, about
  ``d_alpha / 2`` relative to the first, stays below 0.5 %;
- ``(|u_i| + |u_i^J|) / max(l_i1, l_i2) <= STRAIN_MAX`` (1 %): the axial deformation of strut
  i and its joint stays small against the strut, whose length is at least its longer part.

Beyond either, a result (e.g. ``max |d_alpha| = 2.8e17 rad`` from ``E0 = 2.1e-11 Pa``) is not
a deformation of the machine but of a model used outside its validity: the deformation methods
warn with :class:`ValidityWarning`, and the command line flags it in its summary.
"""

from __future__ import annotations

import warnings

import numpy as np
from numba import njit

from ..model.errors import ValidityWarning
from ..model.machine import STRUTS
from .layout import records

#: Largest |d_alpha| (rad) of a small rotation.
D_ALPHA_MAX = 1.0e-2
#: Largest axial strain (strut and joint) of a small deformation.
STRAIN_MAX = 1.0e-2


def _strut_scale(params, struts=STRUTS) -> np.ndarray:
    """(n_struts,) the shortest length each strut of ``struts`` (their names) can have, its
    longer part (m)."""
    return np.array([max(getattr(params, f"{s}1"), getattr(params, f"{s}2")) for s in struts])


def inverse_strut_scale(params, struts=STRUTS) -> np.ndarray:
    """(n_struts,) the reciprocals of :func:`_strut_scale` (1/m), by which every strain here
    (and the deformation kernel's flag, ``pkmflex.engine.poses.limits``) multiplies."""
    return 1.0 / _strut_scale(params, struts)


def strain(params, u, u_joint, struts=STRUTS) -> np.ndarray:
    """(N,) the largest axial strain bound (|u_i| + |u_i^J|) / max(l_i1, l_i2) over the
    struts; ``u``, ``u_joint`` (N, n_struts) (m)."""
    u, uj = np.atleast_2d(u), np.atleast_2d(u_joint)
    with np.errstate(invalid="ignore"):  # times the reciprocal, as the warning's pass does
        return ((np.abs(u) + np.abs(uj)) * inverse_strut_scale(params, struts)).max(axis=1)


def outside(params, d_alpha, u, u_joint, struts=STRUTS) -> np.ndarray:
    """(N,) bool: True where a sample leaves the small-deformation model's validity
    (NaN samples, e.g. masked ones, count as inside)."""
    da = np.atleast_1d(np.abs(d_alpha))
    e = strain(params, u, u_joint, struts)
    with np.errstate(invalid="ignore"):
        return (da > D_ALPHA_MAX) | (e > STRAIN_MAX)


@njit(inline="always", error_model="numpy")
def _strain(a0, a1, a2, b0, b1, b2, inv_scale):
    """The largest strain bound of one sample (struts' and joints' deformations a, b)."""
    return max(
        (abs(a0) + abs(b0)) * inv_scale[0],
        max((abs(a1) + abs(b1)) * inv_scale[1], (abs(a2) + abs(b2)) * inv_scale[2]),
    )


@njit(cache=True, error_model="numpy")
def _largest(d_alpha, u, u_joint, inv_scale):
    """(max |d_alpha|, max strain) over the samples, NaN samples ignored: one branch-free pass
    that LLVM vectorizes (``u``, ``u_joint`` as (N,) records of 3 float64)."""
    da_max = 0.0
    e_max = 0.0
    for i in range(d_alpha.shape[0]):
        a = u[i]
        b = u_joint[i]
        e = _strain(a.f0, a.f1, a.f2, b.f0, b.f1, b.f2, inv_scale)
        da = abs(d_alpha[i])
        da_max = da if da > da_max else da_max
        e_max = e if e > e_max else e_max
    return da_max, e_max


@njit(cache=True, error_model="numpy")
def _extremes(d_alpha, u, u_joint, inv_scale, limits, out):
    """One pass over the samples: per limit (|d_alpha|, strain) the count of samples over it,
    the largest value over it and its sample (-1: none); NaN samples count as inside.

    d_alpha (N,), u and u_joint (N, 3), inv_scale (3,) the reciprocals of the struts' lengths,
    limits (2,); out (2, 3) written.
    """
    for k in range(2):
        out[k, 0] = 0.0
        out[k, 1] = -np.inf
        out[k, 2] = -1.0
    for i in range(d_alpha.shape[0]):
        e = _strain(
            u[i, 0], u[i, 1], u[i, 2], u_joint[i, 0], u_joint[i, 1], u_joint[i, 2], inv_scale
        )
        da = abs(d_alpha[i])
        for k in range(2):
            v = da if k == 0 else e
            if v > limits[k]:
                out[k, 0] += 1.0
                if v > out[k, 1]:
                    out[k, 1] = v
                    out[k, 2] = i


def findings(params, d_alpha, u, u_joint, offset: int = 0, struts=STRUTS) -> list[str]:
    """One line per limit the samples exceed (empty when every sample is small).

    ``offset`` is added to the sample numbers named (for a piece of a longer run); ``struts``
    names the columns of ``u`` and ``u_joint`` (the paper's three by default).
    """
    if len(struts) != len(STRUTS):
        return _findings_any(params, d_alpha, u, u_joint, offset, struts)
    out = []
    u, uj = np.atleast_2d(u), np.atleast_2d(u_joint)
    da = np.atleast_1d(d_alpha)
    stats = np.zeros((2, 3))
    da = np.ascontiguousarray(da, dtype=np.float64)
    u = np.ascontiguousarray(u, dtype=np.float64)
    uj = np.ascontiguousarray(uj, dtype=np.float64)
    inv_scale = inverse_strut_scale(params)
    # compiled passes, no temporaries: the largest values first (the common case, every
    # sample small, ends there), the counts and the worst samples only if a limit is exceeded
    da_max, e_max = _largest(da, records(u), records(uj), inv_scale)
    if da_max > D_ALPHA_MAX or e_max > STRAIN_MAX:
        _extremes(da, u, uj, inv_scale, np.array([D_ALPHA_MAX, STRAIN_MAX]), stats)
    for (count, value, k), limit, what, unit in zip(
        stats.tolist(),
        (D_ALPHA_MAX, STRAIN_MAX),
        ("|d_alpha|", "strut strain (|u_i| + |u_i^J|) / l_i"),
        (" rad", ""),
    ):
        if count > 0:
            out.append(
                f"{what} = {value:.3g}{unit} at sample {offset + int(k)} exceeds the "
                f"small-deformation limit {limit:g}{unit} at {int(count)} sample(s)"
            )
    if out:
        out.append("the linear deformation model does not hold there: check E0, SA and k")
    return out


def _findings_any(params, d_alpha, u, u_joint, offset, struts) -> list[str]:
    """:func:`findings` for any number of struts, in NumPy (the compiled passes are written
    for the paper's three)."""
    da = np.abs(np.atleast_1d(d_alpha))
    e = strain(params, u, u_joint, struts)
    out = []
    for v, limit, what, unit in (
        (da, D_ALPHA_MAX, "|d_alpha|", " rad"),
        (e, STRAIN_MAX, "strut strain (|u_i| + |u_i^J|) / l_i", ""),
    ):
        with np.errstate(invalid="ignore"):
            over = v > limit
        if over.any():
            k = int(np.nanargmax(np.where(over, v, -np.inf)))
            out.append(
                f"{what} = {v[k]:.3g}{unit} at sample {offset + k} exceeds the "
                f"small-deformation limit {limit:g}{unit} at {int(over.sum())} sample(s)"
            )
    if out:
        out.append("the linear deformation model does not hold there: check E0, SA and k")
    return out


def warn_outside(params, d_alpha, u, u_joint, stacklevel: int = 3, struts=STRUTS) -> list[str]:
    """Warn (:class:`ValidityWarning`, one message) if any sample is outside; return the
    findings."""
    found = findings(params, d_alpha, u, u_joint, struts=struts)
    if found:
        warnings.warn(
            "deformation outside the model's validity: " + "; ".join(found),
            ValidityWarning,
            stacklevel=stacklevel,
        )
    return found
