"""``pkmflex warm-up``: compile every kernel into Numba's cache ahead of first use."""

from __future__ import annotations

import time

from .. import compilecache
from .shared import integer, number, subcommand


def cmd_warm_up(args) -> int:
    t0 = time.perf_counter()
    done = compilecache.warm_up(processes=args.processes, log=lambda m: print(m, flush=True))
    print(f"{len(done)} kernels ready in Numba's cache in {time.perf_counter() - t0:.1f} s")
    return 0


def add_warm_up(sub):
    warm = subcommand(
        sub,
        "warm-up",
        "compile all kernels into Numba's cache ahead of first use",
        "Compile every kernel for this machine, and the force distributions' per-sample\n"
        "programs, and store them in Numba's cache, in parallel processes; later runs load\n"
        "them instead of compiling them on first use.",
        ["pkmflex warm-up", "pkmflex warm-up --processes 1"],
    )
    warm.add_argument(
        "--processes",
        type=number(integer, lambda v: v >= 1, "at least 1", kind="an integer"),
        metavar="N",
        help="compiling processes (default: one per core)",
    )
    warm.set_defaults(run=cmd_warm_up)
