"""The machine's description, as derive/ emits it (``generated/machine.py``): the joint and
actuator names in order, the struts and what each is attached to, the parameter order, every
kernel's inputs and outputs with their rows, and the layout of the pose-check limits.

Every name and width the runtime uses comes from here, so that no module writes the joint count
out; a machine with other struts changes this description, not the code that reads it.
"""

from __future__ import annotations

import functools
import importlib

from ..generated import machine as emitted

#: Joint (actuator) coordinates in the kernels' row order: the sliders, then the struts.
JOINTS: tuple = emitted.JOINTS
#: The slider positions and the strut lengths among :data:`JOINTS`.
SLIDERS: tuple = emitted.SLIDERS
STRUTS: tuple = emitted.STRUTS
#: ``len(JOINTS)``, ``len(SLIDERS)``, ``len(STRUTS)``.
N_JOINTS: int = emitted.N_JOINTS
N_SLIDERS: int = len(SLIDERS)
N_STRUTS: int = len(STRUTS)
#: The pose coordinates and the external wrench's components, in row order.
POSE: tuple = emitted.POSE
N_POSE: int = emitted.N_POSE
WRENCH: tuple = emitted.WRENCH
#: The link and strut angles of the inverse kinematics (``beta_sc``, ``phi_sc``: sin, cos pairs).
BETA: tuple = emitted.BETA
PHI: tuple = emitted.PHI
#: Per strut: its upper joint, what that joint rides on (a slider or the base), its lower joint.
STRUT_ATTACHMENTS: dict = emitted.STRUT_ATTACHMENTS
#: The order of the parameter vector ``theta``.
PARAMETERS: tuple = emitted.PARAMETERS
#: Every kernel's module, layout, inputs ``(name, rows)`` and outputs
#: ``(name, rows, shape, row names)``.
KERNELS: dict = emitted.KERNELS
#: The rows of each batched input.
INPUT_ROWS: dict = emitted.INPUT_ROWS
#: The slots of the pose checks' limit vector ``lim``, in order.
POSE_LIMITS: tuple = emitted.POSE_LIMITS
#: The reason codes the emitted pose checks write.
REASON_CODES: dict = emitted.REASON_CODES
#: Outputs of dtype int8 (the row kernels' reason codes); every other array is float64.
INT8_OUTPUTS: tuple = emitted.INT8_OUTPUTS

#: The strut index (0-based, among :data:`STRUTS`) of each strut name.
STRUT_INDEX = {s: i for i, s in enumerate(STRUTS)}


def output(kernel: str, name: str) -> tuple:
    """``(rows, shape, row names)`` of the output ``name`` of ``kernel``."""
    for n, rows, shape, row_names in KERNELS[kernel]["outputs"]:
        if n == name:
            return rows, shape, row_names
    raise KeyError(f"{kernel} has no output {name!r}")


def slot(name: str) -> int:
    """Index of ``name`` in the pose checks' limit vector (:data:`POSE_LIMITS`)."""
    return POSE_LIMITS.index(name)


def width(name: str) -> int:
    """Rows of a batched input (``"p"``, ``"pdot"``, ``"pddot"``, ``"f_ext"``, ``"tau"``)."""
    return len(INPUT_ROWS[name])


class Description:
    """An emitted machine description (a ``machine.py`` of ``generated/``) under the names of
    this module: the family's machines each have one (``generated/family/struts<n>/``).

    Attributes
    ----------
    package : str
        The package its kernels are emitted into (``pkmflex.generated.family.struts4``).
    JOINTS, SLIDERS, STRUTS, N_JOINTS, N_SLIDERS, N_STRUTS, POSE, N_POSE, WRENCH, BETA, PHI,
    STRUT_ATTACHMENTS, PARAMETERS, KERNELS, INPUT_ROWS, POSE_LIMITS, REASON_CODES, INT8_OUTPUTS,
    STRUT_INDEX
        As this module's own.
    """

    def __init__(self, module, package: str):
        self.package = package
        self.MACHINE = module.MACHINE
        for name in (
            "JOINTS", "SLIDERS", "STRUTS", "N_JOINTS", "POSE", "N_POSE", "WRENCH", "BETA", "PHI",
            "STRUT_ATTACHMENTS", "PARAMETERS", "KERNELS", "INPUT_ROWS", "POSE_LIMITS",
            "REASON_CODES", "INT8_OUTPUTS",
        ):  # fmt: skip
            setattr(self, name, getattr(module, name))
        self.N_SLIDERS = len(self.SLIDERS)
        self.N_STRUTS = len(self.STRUTS)
        self.STRUT_INDEX = {s: i for i, s in enumerate(self.STRUTS)}

    def __repr__(self):
        return f"Description({self.MACHINE!r}, {self.N_STRUTS} struts)"

    def output(self, kernel: str, name: str) -> tuple:
        """``(rows, shape, row names)`` of the output ``name`` of ``kernel``."""
        for n, rows, shape, row_names in self.KERNELS[kernel]["outputs"]:
            if n == name:
                return rows, shape, row_names
        raise KeyError(f"{kernel} has no output {name!r}")

    def slot(self, name: str) -> int:
        """Index of ``name`` in the pose checks' limit vector (:attr:`POSE_LIMITS`)."""
        return self.POSE_LIMITS.index(name)

    def width(self, name: str) -> int:
        """Rows of a batched input (``"p"``, ``"pdot"``, ``"pddot"``, ``"f_ext"``, ``"tau"``)."""
        return len(self.INPUT_ROWS[name])


#: The emitted machine of this module, as a :class:`Description` (the paper's machine).
MACHINE: str = emitted.MACHINE
PAPER = Description(emitted, "pkmflex.generated")


#: The most struts a machine of the family has (one emitted package per count).
MAX_STRUTS = 6


@functools.cache
def family(n_struts: int) -> Description:
    """The description of the family's machines with ``n_struts`` struts (1 to
    :data:`MAX_STRUTS`), emitted into ``generated/family/struts<n>/``."""
    if not (isinstance(n_struts, int) and 1 <= n_struts <= MAX_STRUTS):
        raise ValueError(f"a machine of the family has 1 to {MAX_STRUTS} struts, not {n_struts}")
    package = f"{PAPER.package}.family.struts{n_struts}"
    return Description(importlib.import_module(f"{package}.machine"), package)
