"""The exceptions and warnings of pkmflex."""

from __future__ import annotations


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
