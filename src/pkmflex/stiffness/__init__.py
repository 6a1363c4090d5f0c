"""The position-controlled stiffness model of the whole machine (MODEL.md, "Stiffness")."""

from .springs import (
    BALL_SCREW,
    ball_screw_stiffness,
    principal_stiffness,
    realistic_parameters,
    rigid_chains,
    stiffness,
)

__all__ = [
    "BALL_SCREW",
    "ball_screw_stiffness",
    "principal_stiffness",
    "realistic_parameters",
    "rigid_chains",
    "stiffness",
]
