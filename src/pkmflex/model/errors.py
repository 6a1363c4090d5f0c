"""The exceptions and warnings of pkmflex."""

from __future__ import annotations


def shown(value) -> str:
    """``value`` as an error message shows it: ``repr``, with a NumPy scalar as the Python
    number it holds (``2.5``, not ``np.float64(2.5)``) and a small array as a list (a large one
    as its shape)."""
    item = getattr(value, "item", None)
    if callable(item) and getattr(value, "ndim", None) == 0:
        return repr(item())
    if hasattr(value, "tolist") and hasattr(value, "shape"):
        if value.size <= 10:
            return repr(value.tolist())
        return f"an array of shape {tuple(value.shape)}"
    return repr(value)


class PkmflexWarning(UserWarning):
    """A consistency finding: the inputs are accepted but probably not what was meant."""


class InvalidSampleError(ValueError):
    """A sample of a batch is invalid; ``index`` and ``reason`` say which and why."""

    def __init__(self, message, index=None, reason=None):
        super().__init__(message)
        self.index = index
        self.reason = reason


class ValidityWarning(PkmflexWarning):
    """A result lies outside the small-deformation model's validity."""


class MemoryBudgetError(MemoryError):
    """A run would need more memory than the machine has available; nothing was allocated."""


class DiskBudgetError(OSError):
    """A file would need more disk space than its folder has free; nothing was written."""


class MachineError(ValueError):
    """A machine description cannot be used; the one-line message names its source (the file
    or ``<python>``), the strut (1-based) where the problem concerns one, and the problem."""
