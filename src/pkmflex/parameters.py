"""Geometric, inertial and material parameters of the manipulator (Table 1 of the paper).

All values in SI units: lengths in m, masses in kg, rotational inertias in kg m^2 about the
pivots of MODEL.md (links about D_i, upper strut parts about E_i, lower parts about B, platform
about A), Young's modulus in Pa, section area in m^2, joint stiffness in N/m, gravity in m/s^2.
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, fields

import numpy as np

#: Field order = order of the kernels' parameter vector (checked against generated/ on import).
PARAMETER_NAMES = (
    "l0", "L1", "L2", "h", "H", "d",
    "l11", "l21", "l31", "l12", "l22", "l32",
    "I21", "I22", "I31", "I32", "I33", "I41", "I42", "I43", "IN",
    "m11", "m12", "m21", "m22", "m31", "m32", "m33", "m41", "m42", "m43", "mN",
    "E0", "SA", "k", "g",
)

UNITS = {**{n: "m" for n in ("l0", "L1", "L2", "h", "H", "d", "l11", "l21", "l31", "l12", "l22", "l32")},
         **{n: "kg m^2" for n in ("I21", "I22", "I31", "I32", "I33", "I41", "I42", "I43", "IN")},
         **{n: "kg" for n in ("m11", "m12", "m21", "m22", "m31", "m32", "m33", "m41", "m42", "m43", "mN")},
         "E0": "Pa", "SA": "m^2", "k": "N/m", "g": "m/s^2"}


@dataclass(frozen=True)
class Parameters:
    """Parameters of the manipulator; validated on construction (``ValueError`` names the field).

    Build the paper's set with :meth:`paper`, change fields with :meth:`replace`.
    """
    l0: float       #: platform length A-B (m)
    L1: float       #: length of link A-D_1 (m)
    L2: float       #: length of link A-D_2 (m)
    h: float        #: slider length D_i-E_i (m)
    H: float        #: column height, Y of the fixed pivot E_3 (m)
    d: float        #: distance between the columns (m)
    l11: float      #: upper-part lengths of struts 1, 2, 3 (m)
    l21: float
    l31: float
    l12: float      #: lower-part lengths of struts 1, 2, 3 (m)
    l22: float
    l32: float
    I21: float      #: link inertias about D_i (kg m^2)
    I22: float
    I31: float      #: upper-part inertias about E_i (kg m^2)
    I32: float
    I33: float
    I41: float      #: lower-part inertias about B (kg m^2)
    I42: float
    I43: float
    IN: float       #: platform inertia about A (kg m^2)
    m11: float      #: slider masses (kg)
    m12: float
    m21: float      #: link masses (kg)
    m22: float
    m31: float      #: upper-part masses (kg)
    m32: float
    m33: float
    m41: float      #: lower-part masses (kg)
    m42: float
    m43: float
    mN: float       #: platform mass (kg)
    E0: float       #: Young's modulus of the struts (Pa)
    SA: float       #: section area of the struts (m^2)
    k: float = 1.0e8    #: slider-strut joint stiffness (N/m); not given by the paper
    g: float = 9.8      #: gravity (m/s^2), along -Y

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
                raise TypeError(f"parameter {f.name} must be a real number, got {type(v).__name__} {v!r}")
            v = float(v)
            object.__setattr__(self, f.name, v)
            if not math.isfinite(v):
                raise ValueError(f"parameter {f.name} = {v} is not finite")
            if v <= 0.0:
                raise ValueError(f"parameter {f.name} = {v} {UNITS[f.name]} must be > 0")
        if self.h >= self.H:
            raise ValueError(f"parameter h = {self.h} m must be below the column height H = {self.H} m")

    @classmethod
    def paper(cls) -> "Parameters":
        """Table 1 of the paper, with the MODEL.md defaults k = 1e8 N/m and g = 9.8 m/s^2."""
        return cls(l0=0.25, L1=1.15, L2=1.15, h=0.25, H=3.0, d=1.17,
                   l11=1.0, l21=1.0, l31=1.0, l12=0.5, l22=0.5, l32=0.5,
                   I21=105.6, I22=105.6, I31=7.2, I32=7.2, I33=7.2,
                   I41=4.27, I42=4.27, I43=4.27, IN=10.12,
                   m11=120.0, m12=120.0, m21=220.0, m22=220.0,
                   m31=60.0, m32=60.0, m33=60.0, m41=20.0, m42=20.0, m43=20.0, mN=150.0,
                   E0=2.1e11, SA=1.5e-3, k=1.0e8, g=9.8)

    def replace(self, **changes) -> "Parameters":
        """A copy with ``changes`` applied (validated); unknown names raise ``TypeError``."""
        unknown = set(changes) - set(PARAMETER_NAMES)
        if unknown:
            raise TypeError(f"unknown parameter(s): {', '.join(sorted(unknown))}")
        return dataclasses.replace(self, **changes)

    def as_dict(self) -> dict:
        return {n: getattr(self, n) for n in PARAMETER_NAMES}

    def to_vector(self) -> np.ndarray:
        """The kernels' parameter vector ``theta`` (36,), in :data:`PARAMETER_NAMES` order."""
        return np.array([getattr(self, n) for n in PARAMETER_NAMES], dtype=np.float64)
