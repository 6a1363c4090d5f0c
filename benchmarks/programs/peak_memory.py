"""Peak memory of one ``actuator_forces`` call on N samples: ``python -m ... N``.

The inputs are the benchmark's random valid states (the first 1e6 repeated up to N), drawn and
compiled for before the measurement. Prints ``{"n", "rss_before", "peak_before", "peak",
"peak_reset", "inputs_bytes", "output_bytes", "call_s"}`` (bytes, seconds); ``peak_reset`` says
whether the peak could be reset to the current RSS before the call (Linux ``clear_refs``),
without which ``peak`` also covers the drawing of the inputs.
"""

import json
import resource
import sys
import time

import numpy as np

import pkmflex
from benchmarks.harness import random_inputs

#: Distinct states drawn; larger batches repeat them.
DISTINCT = 10**6


def rss():
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * resource.getpagesize()


def peak_rss():
    try:
        with open("/proc/self/status") as fh:
            for line in fh:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1]) * 1024
    except OSError:
        pass
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss * 1024


def reset_peak():
    try:
        with open("/proc/self/clear_refs", "w") as fh:
            fh.write("5")
        return True
    except OSError:
        return False


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    n = int(argv[0])
    robot = pkmflex.Manipulator.paper_case("two")
    small = np.array([[0.1, 0.5, 0.1]] * 8)
    robot.actuator_forces(small, small * 0, small * 0)
    base = random_inputs(min(n, DISTINCT), robot, seed=1)
    p, pd, pdd, f = (np.resize(a, (n, 3)) for a in base)
    del base
    reset = reset_peak()
    before = rss()
    peak_before = peak_rss()
    t0 = time.perf_counter()
    tau = robot.actuator_forces(p, pd, pdd, f)
    dt = time.perf_counter() - t0
    peak = peak_rss()
    print(
        json.dumps(
            {
                "n": n,
                "rss_before": before,
                "peak_before": peak_before,
                "peak": peak,
                "peak_reset": reset,
                "inputs_bytes": p.nbytes * 4,
                "output_bytes": tau.nbytes,
                "call_s": dt,
            }
        )
    )


if __name__ == "__main__":
    main()
