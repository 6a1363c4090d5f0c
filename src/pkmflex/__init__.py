"""pkmflex: kinematics, inverse dynamics and flexible deformation of a planar 3-DOF parallel
manipulator with one or two additional (redundant) branches, from symbolically derived,
compiled kernels.

>>> import pkmflex as pf
>>> robot = pf.Manipulator.paper_case("one")
>>> tau = robot.actuator_forces([0.0, 0.4, 0.0], [0.5, 0.0, 0.1], [1.0, 0.0, 0.0])

The package is layered, each layer importing only those below it:

- :mod:`pkmflex.model`: the machine's data (its description, parameters, results, the paper's
  study settings, the exceptions);
- :mod:`pkmflex.engine`: the backend's kernels, the table of quantities, the chunk loop, the
  checks, memory and the result pool;
- :mod:`pkmflex.forces` and :mod:`pkmflex.stiffness`: the force distributions, their exact
  solvers and the payload; the stiffness model;
- :mod:`pkmflex.robot`: :class:`Manipulator`, the facade over one machine, and its random
  valid states;
- :mod:`pkmflex.io`, :mod:`pkmflex.motion`, :mod:`pkmflex.plots`, :mod:`pkmflex.design`:
  tables on disk; trajectories, simulation, integration and tracking; pictures; workspace maps
  and sweeps;
- :mod:`pkmflex.paper` and :mod:`pkmflex.cli`: the paper's study and the command line.

The modules of the flat layout before these layers (``pkmflex.kernels``, ``pkmflex.batches``,
``pkmflex.output``, ...) stay importable under their old names (:data:`MOVED`).
"""

import sys
import types

from . import (
    compilecache,
    design,
    engine,
    forces,
    io,
    model,
    motion,
    paper,
    plots,
    robot,
    stiffness,
)
from .compilecache import warm_up
from .design import designs, fields, maps, metrics, path_statistics, sweeps, workspace
from .design.designs import DesignTable, design_table
from .design.maps import WorkspaceMap
from .design.metrics import METRICS, register_metric
from .design.sweeps import sweep
from .design.workspace import workspace_map
from .engine import (
    batches,
    inputs,
    kernels,
    layout,
    memory,
    poses,
    quantities,
    resultpool,
    validity,
)
from .engine.poses import REASONS, Masked, PoseReport
from .forces import chains, distributions, exact, exact_payload, payload
from .io import tables
from .model import errors, machine, parameters, results, study
from .model.errors import (
    InvalidSampleError,
    MachineError,
    MemoryBudgetError,
    PkmflexWarning,
    ValidityWarning,
)
from .model.machines import Machine, Strut, load_machine, paper_machine
from .model.parameters import PARAMETER_NAMES, ParameterFileError, Parameters
from .model.results import (
    Deflection,
    Deformation,
    ForceFamily,
    InverseKinematics,
    PrincipalStiffness,
)
from .model.study import PAPER_CASES, STUDY, PaperStudy, reference_path
from .motion import (
    integration,
    integrator,
    profile,
    simulation,
    streaming,
    tracking,
    trajectory,
    trajectory_inputs,
)
from .motion.elastic_response import elastic_response
from .motion.integration import IntegrationResult, integrate
from .motion.simulation import Payload, SimulationResult, simulate
from .motion.tracking import TrackingResult, time_scale_limit, track
from .motion.trajectory import (
    Motion,
    Trajectory,
    line_motion,
    line_trajectory,
    paper_trajectory,
    waypoint_motion,
)
from .plots import animation, design_figures, drawing
from .robot import manipulator, states
from .robot.manipulator import Manipulator
from .robot.states import random_states


def set_num_threads(n: int) -> None:
    """Number of threads the kernels use (Numba's thread pool)."""
    import numba

    numba.set_num_threads(int(n))


def _view(name: str, *parts: types.ModuleType, **renamed) -> types.ModuleType:
    """A module ``name`` holding the public names of ``parts`` (a flat module that was split),
    and ``renamed``: old name -> the object it names now."""
    view = types.ModuleType(name, f"The names of {', '.join(m.__name__ for m in parts)}.")
    for m in parts:
        view.__dict__.update({k: v for k, v in vars(m).items() if not k.startswith("__")})
    view.__dict__.update(renamed)
    return view


#: The modules of the flat layout, by old name: the module each became, or a view of the
#: modules it was split into (later parts win where a name is in two).
MOVED = {
    "kernels": kernels,
    "layout": layout,
    "validation": _view("pkmflex.validation", inputs, poses, errors),
    "posecodes": poses,
    "validity": _view("pkmflex.validity", validity, errors),
    "memory": _view("pkmflex.memory", memory, errors),
    "resultpool": resultpool,
    "quantities": quantities,
    "batches": batches,
    "lpsolve": _view("pkmflex.lpsolve", exact, exact_payload),
    "distributions": _view(
        "pkmflex.distributions",
        distributions,
        chains,
        payload,
        payload=payload.distributed_payload,
    ),
    "manipulator": _view("pkmflex.manipulator", machine, study, manipulator),
    "states": states,
    "parameters": parameters,
    "results": results,
    "trajectory": _view("pkmflex.trajectory", profile, trajectory_inputs, trajectory),
    "simulation": _view("pkmflex.simulation", payload, tables, simulation),
    "integration": _view("pkmflex.integration", integrator, integration),
    "tracking": tracking,
    "output": _view("pkmflex.output", tables, streaming),
    "workspace": _view("pkmflex.workspace", fields, maps, workspace),
    "designs": designs,
    "metrics": _view("pkmflex.metrics", path_statistics, metrics),
    "sweeps": sweeps,
    "drawing": drawing,
    "animation": animation,
    "design_plots": design_figures,
    "distribution_study": paper.distribution_study,
    "stiffness_study": paper.stiffness_study,
}
for _old, _module in MOVED.items():
    sys.modules[f"{__name__}.{_old}"] = _module
    globals()[_old] = _module
del _old, _module
# the flat plots module held the paper's figures too, which now join the paper's run
for _name in paper.figures.__all__:
    setattr(plots, _name, getattr(paper.figures, _name))
del _name

__all__ = [
    # the machine and its quantities
    "Manipulator",
    "Parameters",
    "PARAMETER_NAMES",
    "Machine",
    "Strut",
    "load_machine",
    "paper_machine",
    "PAPER_CASES",
    "InverseKinematics",
    "Deformation",
    "Deflection",
    "PrincipalStiffness",
    "ForceFamily",
    "random_states",
    "set_num_threads",
    "warm_up",
    # checks, errors and warnings
    "PoseReport",
    "Masked",
    "REASONS",
    "InvalidSampleError",
    "PkmflexWarning",
    "ParameterFileError",
    "MachineError",
    "ValidityWarning",
    "MemoryBudgetError",
    # motion
    "Trajectory",
    "Motion",
    "paper_trajectory",
    "line_trajectory",
    "line_motion",
    "waypoint_motion",
    "simulate",
    "elastic_response",
    "SimulationResult",
    "Payload",
    "integrate",
    "IntegrationResult",
    "track",
    "TrackingResult",
    "time_scale_limit",
    # design
    "WorkspaceMap",
    "workspace_map",
    "DesignTable",
    "design_table",
    "METRICS",
    "register_metric",
    "sweep",
    # the paper's study
    "reference_path",
    "PaperStudy",
    "STUDY",
    # the layers, bottom to top, and the modules the README names
    "model",
    "engine",
    "forces",
    "stiffness",
    "robot",
    "io",
    "motion",
    "plots",
    "design",
    "paper",
    "compilecache",
    "output",
    "validity",
    "resultpool",
]
__version__ = "0.1.0"
#: The paper this package implements.
__citation__ = (
    'Chen, Wu, Yu and Wang, "Deformation analysis of a 3-DOF parallel manipulator '
    'with one or two additional branches" (2013)'
)
