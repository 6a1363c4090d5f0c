"""Start-up: ``import pkmflex``, a first ``full_chain`` call and a first ``actuator_forces`` call.

Prints ``{"import_s", "first_kernel_call_s", "import_and_first_call_s", "first_api_call_s"}``
(seconds; ``first_api_call_s`` is the error's text if that call fails). The Numba cache is
whatever ``NUMBA_CACHE_DIR`` (or the default next to the kernels) holds.
"""

import json
import time

t0 = time.perf_counter()
import numpy as np  # noqa: E402

import pkmflex  # noqa: E402
from pkmflex.engine import kernels  # noqa: E402

t1 = time.perf_counter()


def main():
    robot = pkmflex.Manipulator.paper_case("two")
    n = 1000
    p = np.empty((3, n))
    p[0], p[1], p[2] = 0.1, 0.5, 0.1
    z = np.zeros((3, n))
    out = (np.empty((5, n)), np.empty((1, n)), np.empty((1, n)))
    kernels.full_chain(p, z, z, z, robot.theta, robot.active, *out)
    t2 = time.perf_counter()
    try:
        robot.actuator_forces(p.T.copy(), z.T.copy(), z.T.copy())
        api = time.perf_counter() - t2
    except Exception as exc:
        api = repr(exc)
    print(
        json.dumps(
            {
                "import_s": t1 - t0,
                "first_kernel_call_s": t2 - t1,
                "import_and_first_call_s": t2 - t0,
                "first_api_call_s": api,
            }
        )
    )


if __name__ == "__main__":
    main()
