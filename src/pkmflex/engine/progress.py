"""Progress of a long run on stderr, with an estimate of the time left.

:class:`ProgressLines` is a ``progress(done, total)`` callable (the form every long call of
pkmflex takes). On a terminal it redraws one line in place; elsewhere (a log, a pipe, a batch
job) it writes a line at most every ``every`` seconds and one at the end, so that a log of a
run of hours holds a few hundred lines, not millions.
"""

from __future__ import annotations

import math
import sys
import time


def duration_text(seconds: float) -> str:
    """``seconds`` as ``"42 s"``, ``"3 min 05 s"`` or ``"2 h 07 min"``."""
    if not math.isfinite(seconds):
        return "unknown"
    s = int(round(seconds))
    if s < 60:
        return f"{s} s"
    if s < 3600:
        return f"{s // 60} min {s % 60:02d} s"
    return f"{s // 3600} h {(s % 3600) // 60:02d} min"


class ProgressLines:
    """``progress(done, total)`` writing ``"<what>: 37 % (3.7e+06 of 1e+07), 41 s left"``.

    Parameters
    ----------
    what : str
        The run's name at the start of each line.
    every : float
        Seconds between two lines when the stream is not a terminal (default 5).
    stream : file, optional
        Default ``sys.stderr``.
    tty : bool, optional
        Redraw one line in place; default: whether ``stream`` is a terminal.
    clock : callable, optional
        Seconds, monotonic (``time.monotonic``); the time left is the elapsed time since the
        first call scaled by the fraction still to do.
    """

    def __init__(self, what="pkmflex", every=5.0, stream=None, tty=None, clock=time.monotonic):
        self.what, self.every, self.clock = what, float(every), clock
        self.stream = sys.stderr if stream is None else stream
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)()) if tty is None else tty
        self._start = self._last = None

    def __call__(self, done: int, total: int) -> None:
        now = self.clock()
        if self._start is None:
            self._start = self._last = now
        finished = done >= total
        gap = 0.1 if self.tty else self.every
        if not finished and now - self._last < gap:
            return
        self._last = now
        frac = done / total if total else 1.0
        left = (now - self._start) * (1.0 - frac) / frac if frac > 0 else math.inf
        tail = "done" if finished else f"{duration_text(left)} left"
        line = f"{self.what}: {100.0 * frac:.0f} % ({done:.4g} of {total:.4g}), {tail}"
        if self.tty:
            self.stream.write("\r" + line + ("\n" if finished else ""))
        else:
            self.stream.write(line + "\n")
        self.stream.flush()
