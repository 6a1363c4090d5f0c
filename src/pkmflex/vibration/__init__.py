"""The elastic model's vibration: natural frequencies and modes about a pose (MODEL.md,
"Vibration")."""

from .modes import natural_frequencies

__all__ = ["natural_frequencies"]
