"""pkmflex: kinematics, inverse dynamics and flexible deformation of a planar 3-DOF parallel
manipulator with one or two additional (redundant) branches, from symbolically derived,
compiled kernels.

>>> import pkmflex as pf
>>> robot = pf.Manipulator.paper_case("one")
>>> tau = robot.actuator_forces([0.0, 0.4, 0.0], [0.5, 0.0, 0.1], [1.0, 0.0, 0.0])
"""

from . import output, paper, plots, resultpool, stiffness, validity  # noqa: F401  (pf.plots.draw, ...)
from .compilecache import warm_up
from .designs import DesignTable, design_table
from .integration import IntegrationResult, integrate
from .manipulator import PAPER_CASES, Manipulator
from .memory import MemoryBudgetError
from .metrics import METRICS, register_metric
from .paper import STUDY, PaperStudy, reference_path
from .parameters import PARAMETER_NAMES, ParameterFileError, Parameters
from .results import Deflection, Deformation, ForceFamily, InverseKinematics, PrincipalStiffness
from .simulation import Payload, SimulationResult, simulate
from .states import random_states
from .sweeps import sweep
from .tracking import TrackingResult, time_scale_limit, track
from .trajectory import (
    Motion,
    Trajectory,
    line_motion,
    line_trajectory,
    paper_trajectory,
    waypoint_motion,
)
from .validation import REASONS, InvalidSampleError, Masked, PkmflexWarning, PoseReport
from .validity import ValidityWarning
from .workspace import WorkspaceMap, workspace_map


def set_num_threads(n: int) -> None:
    """Number of threads the kernels use (Numba's thread pool)."""
    import numba

    numba.set_num_threads(int(n))


__all__ = [
    "Manipulator",
    "Parameters",
    "PARAMETER_NAMES",
    "PAPER_CASES",
    "InverseKinematics",
    "Deformation",
    "InvalidSampleError",
    "set_num_threads",
]
__all__ += [
    "Trajectory",
    "paper_trajectory",
    "line_trajectory",
    "simulate",
    "SimulationResult",
    "Payload",
    "random_states",
]
__all__ += ["integrate", "IntegrationResult", "track", "TrackingResult", "time_scale_limit"]
__all__ += [
    "PoseReport",
    "Masked",
    "REASONS",
    "PkmflexWarning",
    "ParameterFileError",
    "reference_path",
    "paper",
    "PaperStudy",
    "STUDY",
]
__all__ += ["Deflection", "PrincipalStiffness", "stiffness", "ForceFamily"]
__all__ += [
    "WorkspaceMap",
    "workspace_map",
    "DesignTable",
    "design_table",
    "METRICS",
    "register_metric",
    "sweep",
]
__all__ += [
    "Motion",
    "line_motion",
    "waypoint_motion",
    "MemoryBudgetError",
    "ValidityWarning",
    "warm_up",
    "output",
    "validity",
]
__version__ = "0.1.0"
#: The paper this package implements.
__citation__ = (
    'Chen, Wu, Yu and Wang, "Deformation analysis of a 3-DOF parallel manipulator '
    'with one or two additional branches" (2013)'
)
