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

from .validation import PkmflexWarning

#: Largest |d_alpha| (rad) of a small rotation.
D_ALPHA_MAX = 1.0e-2
#: Largest axial strain (strut and joint) of a small deformation.
STRAIN_MAX = 1.0e-2


class ValidityWarning(PkmflexWarning):
    """A result lies outside the small-deformation model's validity."""


def _strut_scale(params) -> np.ndarray:
    """(3,) the shortest length each strut can have, its longer part (m)."""
    return np.array([max(getattr(params, f"l{i}1"), getattr(params, f"l{i}2")) for i in (1, 2, 3)])


def strain(params, u, u_joint) -> np.ndarray:
    """(N,) the largest axial strain bound (|u_i| + |u_i^J|) / max(l_i1, l_i2) over the
    struts; ``u``, ``u_joint`` (N, 3) (m)."""
    u, uj = np.atleast_2d(u), np.atleast_2d(u_joint)
    with np.errstate(invalid="ignore"):
        return ((np.abs(u) + np.abs(uj)) / _strut_scale(params)).max(axis=1)


def outside(params, d_alpha, u, u_joint) -> np.ndarray:
    """(N,) bool: True where a sample leaves the small-deformation model's validity
    (NaN samples, e.g. masked ones, count as inside)."""
    da = np.atleast_1d(np.abs(d_alpha))
    e = strain(params, u, u_joint)
    with np.errstate(invalid="ignore"):
        return (da > D_ALPHA_MAX) | (e > STRAIN_MAX)


def findings(params, d_alpha, u, u_joint, offset: int = 0) -> list[str]:
    """One line per limit the samples exceed (empty when every sample is small).

    ``offset`` is added to the sample numbers named (for a piece of a longer run).
    """
    out = []
    da = np.atleast_1d(np.abs(d_alpha))
    e = strain(params, u, u_joint)
    for values, limit, what, unit in (
        (da, D_ALPHA_MAX, "|d_alpha|", " rad"),
        (e, STRAIN_MAX, "strut strain (|u_i| + |u_i^J|) / l_i", ""),
    ):
        with np.errstate(invalid="ignore"):
            over = values > limit
        if over.any():
            k = int(np.nanargmax(np.where(over, values, -np.inf)))
            out.append(
                f"{what} = {values[k]:.3g}{unit} at sample {offset + k} exceeds the "
                f"small-deformation limit {limit:g}{unit} at {int(over.sum())} sample(s)"
            )
    if out:
        out.append("the linear deformation model does not hold there: check E0, SA and k")
    return out


def warn_outside(params, d_alpha, u, u_joint, stacklevel: int = 3) -> list[str]:
    """Warn (:class:`ValidityWarning`, one message) if any sample is outside; return the
    findings."""
    found = findings(params, d_alpha, u, u_joint)
    if found:
        warnings.warn(
            "deformation outside the model's validity: " + "; ".join(found),
            ValidityWarning,
            stacklevel=stacklevel,
        )
    return found
