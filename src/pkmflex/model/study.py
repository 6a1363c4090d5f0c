"""The paper's study settings (Section 4): the path, its limits, the payload, the cases.

:data:`STUDY` (a :class:`PaperStudy`) owns every default of Section 4: the path, the motion
limits, the payload of Section 4.2 and the limits of the maximum payload. The trajectories, the
simulation and the command line take their defaults from it; the run itself is
:mod:`pkmflex.paper`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .errors import shown

#: The paper's path (Section 4.1): A from (-0.4, 0.4) m to (0.4, 0.4) m, alpha from -pi/10 to
#: pi/10, linear in the path length of A.
PAPER_START = (-0.4, 0.4, -math.pi / 10)


PAPER_END = (0.4, 0.4, math.pi / 10)


#: The paper's cases, in the order of the study.
CASES = ("none", "one", "two")


@dataclass(frozen=True)
class PaperStudy:
    """The settings of Section 4 (MODEL.md, "The paper's simulation"); SI units.

    Attributes
    ----------
    start, end : (3,) tuple
        End poses of the path (m, m, rad).
    n : int
        Samples along the path.
    v_max, a_max, j_max : float
        Limits of the path-length profile of A (m/s, m/s^2, m/s^3); the paper gives only
        ``v_max``, the others are MODEL.md's defaults.
    fx : float
        Payload of Section 4.2, along X (N); the paper gives no value.
    at : {"A", "B", "centre"}
        Its point of application.
    d_alpha_allow : float
        Allowable |d_alpha| of the maximum payload (rad).
    tau_max : float
        Force limit of every actuator for the maximum payload (N); an assumption.
    similar_ratio : float
        max|d_alpha|(one) / max|d_alpha|(two) up to which one branch counts as deforming
        "about as little" as two.
    """

    start: tuple = PAPER_START
    end: tuple = PAPER_END
    n: int = 1001
    v_max: float = 1.2
    a_max: float = 10.0
    j_max: float = 100.0
    fx: float = 2000.0
    at: str = "A"
    d_alpha_allow: float = 1.0e-4
    tau_max: float = 1.0e4
    similar_ratio: float = 1.25

    def __post_init__(self):
        for name in ("v_max", "a_max", "j_max", "d_alpha_allow", "tau_max", "similar_ratio"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"{name} must be a positive finite number, got {shown(v)}")
        if not (isinstance(self.fx, (int, float)) and math.isfinite(self.fx)):
            raise ValueError(f"fx must be a finite number (N), got {shown(self.fx)}")
        if isinstance(self.n, bool) or not isinstance(self.n, (int, np.integer)) or self.n < 2:
            raise ValueError(f"n must be an integer >= 2, got {shown(self.n)}")
        if self.at not in ("A", "B", "centre"):
            raise ValueError(f"at must be 'A', 'B' or 'centre', got {shown(self.at)}")

    @property
    def is_paper_path(self) -> bool:
        return tuple(self.start) == PAPER_START and tuple(self.end) == PAPER_END


#: The defaults of Section 4.
STUDY = PaperStudy()


def reference_path(n: int = 201, start=PAPER_START, end=PAPER_END) -> np.ndarray:
    """Poses (n, 3) on the straight path from ``start`` to ``end`` (default: the paper's),
    alpha linear in the path length of A."""
    s = np.linspace(0.0, 1.0, n)[:, None]
    return (1.0 - s) * np.asarray(start, dtype=np.float64) + s * np.asarray(end, dtype=np.float64)


#: The paper's cases (MODEL.md): non-redundant, one and two additional branches.
PAPER_CASES = {
    "none": ("q1", "q2", "l2"),
    "one": ("q1", "q2", "l1", "l2"),
    "two": ("q1", "q2", "l1", "l2", "l3"),
}
