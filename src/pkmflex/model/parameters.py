"""Geometric, inertial and material parameters of the manipulator (Table 1 of the paper).

All values in SI units: lengths in m, masses in kg, rotational inertias in kg m^2 about the
pivots of MODEL.md (links about D_i, upper strut parts about E_i, lower parts about B, platform
about A), Young's modulus in Pa, section area in m^2, joint stiffness in N/m, gravity in m/s^2,
slider-drive and link stiffnesses in N/m (``inf``: rigid, the paper's assumption).
"""

from __future__ import annotations

import dataclasses
import math
import os
import tomllib
from dataclasses import dataclass, fields

import numpy as np

from .machine import N_SLIDERS, N_STRUTS

#: Fields with a default value of their own (not from Table 1).
OPTIONAL = ("k", "g", "k_slider", "k_link")

#: Fields that may be ``inf``: a rigid element (MODEL.md, "Stiffness"); every other field must be
#: finite.
MAY_BE_RIGID = ("k_slider", "k_link")

#: Fields that may be zero: a machine in the horizontal plane has g = 0.
NON_NEGATIVE = ("g",)

UNITS = {
    **{n: "m" for n in ("l0", "L1", "L2", "h", "H", "d", "l11", "l21", "l31", "l12", "l22", "l32")},
    **{n: "kg m^2" for n in ("I21", "I22", "I31", "I32", "I33", "I41", "I42", "I43", "IN")},
    **{
        n: "kg"
        for n in ("m11", "m12", "m21", "m22", "m31", "m32", "m33", "m41", "m42", "m43", "mN")
    },
    "E0": "Pa",
    "SA": "m^2",
    "k": "N/m",
    "g": "m/s^2",
    "k_slider": "N/m",
    "k_link": "N/m",
}


#: What each field is (for the parameter-file template).
DESCRIPTIONS = {
    "l0": "platform length A-B",
    "L1": "length of link A-D_1",
    "L2": "length of link A-D_2",
    "h": "slider length D_i-E_i",
    "H": "column height, Y of the fixed pivot E_3",
    "d": "distance between the columns",
    **{f"l{i}1": f"upper-part length of strut {i}" for i in range(1, N_STRUTS + 1)},
    **{f"l{i}2": f"lower-part length of strut {i}" for i in range(1, N_STRUTS + 1)},
    **{f"I2{i}": f"inertia of link {i} about D_{i}" for i in range(1, N_SLIDERS + 1)},
    **{
        f"I3{i}": f"inertia of the upper part of strut {i} about E_{i}"
        for i in range(1, N_STRUTS + 1)
    },
    **{f"I4{i}": f"inertia of the lower part of strut {i} about B" for i in range(1, N_STRUTS + 1)},
    "IN": "inertia of the platform about A",
    **{f"m1{i}": f"mass of slider {i}" for i in range(1, N_SLIDERS + 1)},
    **{f"m2{i}": f"mass of link {i}" for i in range(1, N_SLIDERS + 1)},
    **{f"m3{i}": f"mass of the upper part of strut {i}" for i in range(1, N_STRUTS + 1)},
    **{f"m4{i}": f"mass of the lower part of strut {i}" for i in range(1, N_STRUTS + 1)},
    "mN": "mass of the platform",
    "E0": "Young's modulus of the struts",
    "SA": "section area of the struts",
    "k": "slider-strut joint stiffness (not given by the paper)",
    "k_slider": "axial stiffness of an actuated slider's drive (inf: rigid, the paper's view)",
    "k_link": "axial stiffness of each link A-D_i (inf: rigid, the paper's view)",
    "g": "gravity along -Y (0: a machine in the horizontal plane)",
}


@dataclass(frozen=True)
class Parameters:
    """Parameters of the manipulator; validated on construction (``ValueError`` names the field).

    Build the paper's set with :meth:`paper`, change fields with :meth:`replace`.
    """

    l0: float  #: platform length A-B (m)
    L1: float  #: length of link A-D_1 (m)
    L2: float  #: length of link A-D_2 (m)
    h: float  #: slider length D_i-E_i (m)
    H: float  #: column height, Y of the fixed pivot E_3 (m)
    d: float  #: distance between the columns (m)
    l11: float  #: upper-part lengths of struts 1, 2, 3 (m)
    l21: float
    l31: float
    l12: float  #: lower-part lengths of struts 1, 2, 3 (m)
    l22: float
    l32: float
    I21: float  #: link inertias about D_i (kg m^2)
    I22: float
    I31: float  #: upper-part inertias about E_i (kg m^2)
    I32: float
    I33: float
    I41: float  #: lower-part inertias about B (kg m^2)
    I42: float
    I43: float
    IN: float  #: platform inertia about A (kg m^2)
    m11: float  #: slider masses (kg)
    m12: float
    m21: float  #: link masses (kg)
    m22: float
    m31: float  #: upper-part masses (kg)
    m32: float
    m33: float
    m41: float  #: lower-part masses (kg)
    m42: float
    m43: float
    mN: float  #: platform mass (kg)
    E0: float  #: Young's modulus of the struts (Pa)
    SA: float  #: section area of the struts (m^2)
    k: float = 1.0e8  #: slider-strut joint stiffness (N/m); not given by the paper
    g: float = 9.8  #: gravity (m/s^2), along -Y; 0 for a machine in the horizontal plane
    k_slider: float = math.inf  #: axial stiffness of an actuated slider's drive (N/m); inf: rigid
    k_link: float = math.inf  #: axial stiffness of each link A-D_i (N/m); inf: rigid

    def __post_init__(self):
        for f in fields(self):
            v = getattr(self, f.name)
            if isinstance(v, bool) or not isinstance(v, (int, float, np.integer, np.floating)):
                raise TypeError(
                    f"parameter {f.name} must be a real number, got {type(v).__name__} {v!r}"
                )
            v = float(v)
            object.__setattr__(self, f.name, v)
            if not math.isfinite(v) and not (v == math.inf and f.name in MAY_BE_RIGID):
                rigid = (
                    f" (only {' and '.join(MAY_BE_RIGID)} may be inf: rigid)"
                    if v == math.inf
                    else ""
                )
                raise ValueError(f"parameter {f.name} = {v} is not finite{rigid}")
            if f.name in NON_NEGATIVE:
                if v < 0.0:
                    raise ValueError(f"parameter {f.name} = {v} {UNITS[f.name]} must be >= 0")
            elif v <= 0.0:
                raise ValueError(f"parameter {f.name} = {v} {UNITS[f.name]} must be > 0")
        if self.h >= self.H:
            raise ValueError(
                f"parameter h = {self.h} m must be below the column height H = {self.H} m"
            )
        if self.d >= self.L1 + self.L2:
            # |x - c1| < L1 and |x - c2| < L2 have no common x: no pose is reachable
            raise ValueError(
                f"parameter d = {self.d} m: the columns are too far apart for the "
                f"links to meet (L1 + L2 = {self.L1 + self.L2} m); no pose is reachable"
            )

    @classmethod
    def paper(cls) -> Parameters:
        """Table 1 of the paper, with the MODEL.md defaults k = 1e8 N/m and g = 9.8 m/s^2 (and
        rigid slider drives and links, k_slider = k_link = inf)."""
        return cls(
            l0=0.25,
            L1=1.15,
            L2=1.15,
            h=0.25,
            H=3.0,
            d=1.17,
            l11=1.0,
            l21=1.0,
            l31=1.0,
            l12=0.5,
            l22=0.5,
            l32=0.5,
            I21=105.6,
            I22=105.6,
            I31=7.2,
            I32=7.2,
            I33=7.2,
            I41=4.27,
            I42=4.27,
            I43=4.27,
            IN=10.12,
            m11=120.0,
            m12=120.0,
            m21=220.0,
            m22=220.0,
            m31=60.0,
            m32=60.0,
            m33=60.0,
            m41=20.0,
            m42=20.0,
            m43=20.0,
            mN=150.0,
            E0=2.1e11,
            SA=1.5e-3,
            k=1.0e8,
            g=9.8,
        )

    def replace(self, **changes) -> Parameters:
        """A copy with ``changes`` applied (validated); unknown names raise ``TypeError``."""
        unknown = set(changes) - set(PARAMETER_NAMES)
        if unknown:
            raise TypeError(f"unknown parameter(s): {', '.join(sorted(unknown))}")
        return dataclasses.replace(self, **changes)

    def as_dict(self) -> dict:
        """Every parameter by its Table 1 / MODEL.md name, in the order of
        :data:`~pkmflex.model.parameters.PARAMETER_NAMES`: ``{name: float}`` (SI units, as the
        attributes). ``Parameters(**p.as_dict())`` is ``p`` again."""
        return {n: getattr(self, n) for n in PARAMETER_NAMES}

    # -- consistency ------------------------------------------------------------------------
    def inertia_findings(self) -> list[str]:
        """Inertias below the parallel-axis bound: about a pivot, no body has less than ``m r^2``
        for its centre at distance ``r`` (links about D_i, r = L_i/2; upper strut parts about
        E_i, r = l_i1/2; lower parts about B, r = l_i2/2; platform about A, r = l0/2).

        The checks along a path are :func:`pkmflex.paper.consistency_findings`.
        """
        out = []
        for name, mass, pivot, r, rname in self._pivot_bodies():
            I, m = getattr(self, name), getattr(self, mass)
            bound = m * r * r
            if I < bound * (1.0 - 1e-12):
                out.append(
                    f"{name} = {I:.6g} kg m^2 is below {mass} ({rname})^2 = {bound:.6g} "
                    f"kg m^2: no body of mass {m:.6g} kg with its centre {r:.6g} m from "
                    f"{pivot} has so small an inertia about {pivot} (parallel-axis theorem)"
                )
        return out

    def _pivot_bodies(self):
        """(inertia, mass, pivot, r, r as text) for every body with a rotational inertia."""
        rows = [
            (f"I2{i}", f"m2{i}", f"D_{i}", getattr(self, f"L{i}") / 2, f"L{i}/2")
            for i in range(1, N_SLIDERS + 1)
        ]
        rows += [
            (f"I3{i}", f"m3{i}", f"E_{i}", getattr(self, f"l{i}1") / 2, f"l{i}1/2")
            for i in range(1, N_STRUTS + 1)
        ]
        rows += [
            (f"I4{i}", f"m4{i}", "B", getattr(self, f"l{i}2") / 2, f"l{i}2/2")
            for i in range(1, N_STRUTS + 1)
        ]
        rows.append(("IN", "mN", "A", self.l0 / 2, "l0/2"))
        return rows

    # -- files ------------------------------------------------------------------------------
    @classmethod
    def from_toml(cls, path, base: Parameters | None = None, strict: bool = False) -> Parameters:
        """Load a parameter set from a flat TOML file of ``name = number`` lines (SI units).

        A file may give only the fields it changes: the others are those of ``base`` (default
        the paper's set, :meth:`paper`). The file is parsed as data only (``tomllib``);
        nothing in it is evaluated. :meth:`template_text` is a commented starting point.

        Parameters
        ----------
        path : str or Path
            The TOML file.
        base : Parameters, optional
            Where the fields the file does not give come from (default :meth:`paper`).
        strict : bool
            Require every field but ``k``, ``g``, ``k_slider`` and ``k_link`` in the file (no
            fields from ``base``).

        Raises
        ------
        ParameterFileError
            (a ``ValueError``) naming the file and every unknown, missing (``strict``) or
            mistyped key, or the field and value a check refuses; also for a path that is a
            directory. ``OSError`` if the file cannot be read.
        """
        if os.path.isdir(path):
            raise ParameterFileError(f"{path}: is a directory, not a parameter file")
        with open(path, "rb") as f:
            try:
                data = tomllib.load(f)
            except tomllib.TOMLDecodeError as exc:
                raise ParameterFileError(f"{path}: not a valid TOML file: {exc}") from None
            except UnicodeDecodeError as exc:
                raise ParameterFileError(f"{path}: not a UTF-8 text file: {exc}") from None
        problems = []
        unknown = sorted(set(data) - set(PARAMETER_NAMES))
        if unknown:
            problems.append(f"unknown key(s): {', '.join(unknown)}")
        missing = [n for n in PARAMETER_NAMES if n not in data and n not in OPTIONAL]
        if missing and strict:
            problems.append(f"missing key(s): {', '.join(missing)}")
        for n in PARAMETER_NAMES:
            v = data.get(n)
            if n in data and (isinstance(v, bool) or not isinstance(v, (int, float))):
                problems.append(f"{n} must be a number, got {_toml_type(v)} {v!r}")
        if problems:
            raise ParameterFileError(f"{path}: " + "; ".join(problems))
        given = {n: float(data[n]) for n in PARAMETER_NAMES if n in data}
        fill = {} if strict else (cls.paper() if base is None else base).as_dict()
        try:
            par = cls(**{**fill, **given})
        except (TypeError, ValueError, OverflowError) as exc:
            raise ParameterFileError(f"{path}: {exc}") from None
        return par

    def to_toml(self, path) -> None:
        """Write the parameter set as flat TOML that :meth:`from_toml` reads back exactly."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self.toml_text())

    def toml_text(self) -> str:
        """The parameter set as flat TOML text, one ``name = value  # unit`` line per field."""
        lines = ["# pkmflex parameter set, SI units; inertias about the pivots of MODEL.md"]
        for n in PARAMETER_NAMES:
            lines.append(f"{n} = {float(getattr(self, n))!r}  # {UNITS[n]}")
        return "\n".join(lines) + "\n"

    @classmethod
    def template_text(cls) -> str:
        """A commented parameter file: every field with the paper's value, its unit and
        meaning, commented out; uncomment and change only the lines you need
        (``pkmflex params --template > my.toml``)."""
        paper = cls.paper()
        lines = [
            "# pkmflex parameter file (TOML), SI units; inertias about the pivots of MODEL.md.",
            "# Every line is commented out: uncomment and change the fields you need. A field",
            "# that is not given takes the paper's value (Table 1; k and g: MODEL.md).",
            "# Use it with: pkmflex simulate --params my.toml",
            "",
        ]
        for n in PARAMETER_NAMES:
            lines.append(
                f"# {n} = {float(getattr(paper, n))!r}".ljust(24)
                + f"# {UNITS[n]}: {DESCRIPTIONS[n]}"
            )
        return "\n".join(lines) + "\n"

    def to_vector(self) -> np.ndarray:
        """The kernels' parameter vector ``theta`` (38,), in :data:`PARAMETER_NAMES` order."""
        return np.array([getattr(self, n) for n in PARAMETER_NAMES], dtype=np.float64)


#: Field order = order of the kernels' parameter vector (checked against generated/ on import).
PARAMETER_NAMES = tuple(f.name for f in fields(Parameters))


class ParameterFileError(ValueError):
    """A parameter file cannot be used; the message names the file and each problem."""


def _toml_type(v) -> str:
    return {bool: "a boolean", str: "a string", list: "an array", dict: "a table"}.get(
        type(v), type(v).__name__
    )
