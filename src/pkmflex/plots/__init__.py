"""Pictures (matplotlib and pillow, extra ``plot``): the figures of simulation results, the
machine drawn to scale, its animation, and the design tools' figures."""

from .drawing import MachineDrawing, draw, figure1
from .figures import (
    ACTUATOR_COLOURS,
    ACTUATOR_NAMES,
    BINDING_COLOURS,
    CASE_COLOURS,
    CASE_LABELS,
    FORMATS,
    binding_text,
    deformation_figure,
    forces_figure,
    mark_phases,
    payload_figure,
    require,
    tracking_figure,
)

__all__ = [
    "ACTUATOR_COLOURS",
    "ACTUATOR_NAMES",
    "BINDING_COLOURS",
    "CASE_COLOURS",
    "CASE_LABELS",
    "FORMATS",
    "MachineDrawing",
    "binding_text",
    "deformation_figure",
    "draw",
    "figure1",
    "forces_figure",
    "mark_phases",
    "payload_figure",
    "require",
    "tracking_figure",
]
