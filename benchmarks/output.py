"""Motions and result files: ns per sample of planning/sampling a trajectory, writing a
simulation's samples (CSV by pyarrow and by the standard library, Parquet, npz) and a streamed
simulation with its maximum payload.

``python -m benchmarks.output [N]`` prints one row per variant (N samples, default 1e6).
"""

from __future__ import annotations

import sys
import tempfile
import time
from pathlib import Path

import numpy as np


def _best(fn, repeat=3):
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best


def rows(n: int = 1_000_000) -> list[tuple[str, int, float]]:
    """``(variant, N, ns per sample)`` for every variant."""
    import ruckig

    import pkmflex as pf
    from pkmflex.io import tables
    from pkmflex.motion import streaming, trajectory

    out = []
    motion = trajectory.line_motion(pf.paper.PAPER_START, pf.paper.PAPER_END)
    out.append(("trajectory, closed-form S-profile", n, _best(lambda: motion.trajectory(n))))
    m = min(n, 100_000)
    inp = ruckig.InputParameter(1)
    inp.current_position, inp.target_position = [0.0], [0.8]
    inp.max_velocity, inp.max_acceleration, inp.max_jerk = [1.2], [10.0], [100.0]
    ref = ruckig.Trajectory(1)
    ruckig.Ruckig(1).calculate(inp, ref)
    ts = np.linspace(0.0, ref.duration, m)
    out.append(
        (
            "trajectory, ruckig at_time per sample (before)",
            m,
            _best(lambda: [ref.at_time(float(x)) for x in ts], 1),
        )
    )
    robot = pf.Manipulator.paper_case("two")
    res = pf.simulate(robot, motion.trajectory(n))
    cols = res.columns(res.max_payload())
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp)
        for fmt in ("csv", "parquet", "npz"):
            out.append(
                (f"write {fmt}", n, _best(lambda f=fmt: tables.write(d / f"r.{f}", cols), 1))
            )
        keep = tables._pyarrow
        tables._pyarrow = lambda: None
        try:
            small = {k: v[:m] for k, v in cols.items()}
            out.append(
                (
                    "write csv, standard library (no pyarrow)",
                    m,
                    _best(lambda: tables.write(d / "s.csv", small), 1),
                )
            )
        finally:
            tables._pyarrow = keep
        out.append(
            (
                "stream_simulation to npz (simulate + max payload + write)",
                n,
                _best(
                    lambda: streaming.stream_simulation(
                        robot, motion, n, path=d / "s.npz", payload={}
                    ),
                    1,
                ),
            )
        )
    return [(name, k, 1e9 * sec / k) for name, k, sec in out]


def main(argv=None) -> None:
    argv = sys.argv[1:] if argv is None else argv
    n = int(float(argv[0])) if argv else 1_000_000
    print(f"{'variant':<62} {'N':>9} {'ns/sample':>10}")
    for name, k, ns in rows(n):
        print(f"{name:<62} {k:>9d} {ns:>10.1f}")


if __name__ == "__main__":
    main()
