"""The kernels' compilation: which are in Numba's on-disk cache, and compiling them ahead.

Numba compiles a kernel on its first call (a few seconds each on a 2-core machine) and keeps
the machine code in its cache (``__pycache__`` next to the kernels, or ``NUMBA_CACHE_DIR``);
later processes load it in milliseconds. :func:`warm_up` compiles kernels ahead, several at a
time in worker processes (one per core), which is what ``pkmflex warm-up`` runs and what the
command line does, with a message, when a run finds the kernels it needs missing from the
cache.
"""

from __future__ import annotations

import inspect
import os
import sys
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context

from .engine import kernels
from .engine.batches import evaluate
from .engine.layout import records
from .engine.quantities import QUANTITIES
from .forces import exact, exact_payload
from .model.machine import N_JOINTS
from .motion.elastic_response import elastic_response
from .motion.simulation import simulate
from .motion.trajectory import Trajectory, paper_trajectory
from .robot.manipulator import Manipulator
from .robot.states import random_states
from .stiffness.springs import realistic_parameters
from .vibration import modes as vibration_modes
from .vibration import response as vibration_response


def _cost(name):
    """Length of a kernel's source: a proxy of its compilation time."""
    k = getattr(kernels, name)
    return len(inspect.getsource(getattr(k, "py_func", k)))  # a plain function without the JIT


#: Every kernel of :mod:`pkmflex.engine.kernels`, the most expensive to compile first (so that
#: parallel workers finish together).
KERNELS = tuple(sorted(kernels.__all__, key=_cost, reverse=True))

#: The per-sample programs of the force distributions (:mod:`pkmflex.forces.exact`, i.e.
#: :mod:`pkmflex.forces.exact` and :mod:`pkmflex.forces.exact_payload`, and the emitted
#: ``generated/distribution.py`` with its one-pass chains), compiled as one unit by calling
#: every strategy and payload mode on a few samples (about 1 min, measured from an empty cache).
SOLVERS = "force-distributions"
#: The elastic model (:mod:`pkmflex.vibration`: the family's kernels of three struts that it
#: runs on, its eigenproblem and its integration in time), compiled as one unit by calling
#: ``natural_frequencies`` and ``elastic_response`` on a few samples.
VIBRATION = "vibration"
#: What :func:`warm_up` compiles by default: the solvers (the longest) first, the elastic model,
#: then every kernel.
TARGETS = (SOLVERS, VIBRATION) + KERNELS

#: What the command line's simulations call: the deformation's kernel (from the table of
#: quantities), the inverse kinematics of the pose checks and, for poses close to a
#: singularity, the Jacobian.
SIMULATION = (QUANTITIES["deformation"].kernel, "inverse_kinematics", "jacobian")
#: The same under a force distribution other than the minimum norm.
DISTRIBUTED_SIMULATION = SIMULATION + ("redundancy_chain", "deformation_kernel", SOLVERS)


def _signature(kernel):
    """Numba signature of a kernel, read from its docstring as :mod:`pkmflex.engine.batches` passes
    the arguments: ``(k, N)`` batches as 2-D C arrays, ``(N,) records of k float64`` as
    :func:`pkmflex.engine.layout.records` views, ``(N,)`` float64 or int8 as 1-D C arrays and every
    per-call vector (``theta``, ``w``, ``lim``) as a 1-D C array; all writable but the pose
    checks' limits, which :func:`pkmflex.engine.poses.limits` shares read-only."""
    import re

    import numba
    import numpy as np
    from numba import types

    doc = {}
    for line in kernel.py_func.__doc__.splitlines():
        m = re.match(r"\s+(\w+) : (.*)$", line)
        if m:
            doc[m[1]] = m[2]

    def typ(name):
        d = doc.get(name, "")
        m = re.match(r"\(N,\) records of (\d+) float64", d)
        if m:
            return numba.typeof(records(np.empty((1, int(m[1])))))
        if d.startswith("(N,) int8"):
            return types.int8[::1]
        if "the limits of the pose checks" in d:  # one read-only vector per setting, shared
            return types.Array(types.float64, 1, "C", readonly=True)
        if re.match(r"\(\d+, N\) float64", d):
            return types.float64[:, ::1]
        return types.float64[::1]

    return tuple(typ(n) for n in inspect.signature(kernel.py_func).parameters)


def _dispatchers(name):
    if name == VIBRATION:
        ks = kernels.family(3, note=False)
        units = (vibration_modes, vibration_response)
        own = [  # the functions inlined into others are never compiled on their own
            v
            for m in units
            for v in vars(m).values()
            if hasattr(v, "overloads") and v.targetoptions.get("inline") != "always"
        ]
        return own + [getattr(ks, k) for k in ("stiffness_elements", "elastic_mass")]
    if name == SOLVERS:
        units = (exact, exact_payload, kernels.distribution)
        return [v for m in units for v in vars(m).values() if hasattr(v, "overloads")]
    return [getattr(kernels, name)]


def _in_cache(k) -> bool:
    if k.overloads:
        return True
    try:
        return os.path.exists(k._cache._cache_file._index_path)
    except AttributeError:  # another Numba: cannot tell, assume it is there
        return True


def is_cached(name: str) -> bool:
    """True if kernel ``name`` (or every function of :data:`SOLVERS`) is compiled in this
    process or has an entry in Numba's cache."""
    return all(_in_cache(k) for k in _dispatchers(name))


def missing(names=TARGETS) -> list[str]:
    """The kernels of ``names`` that a call would have to compile."""
    return [n for n in names if not is_cached(n)]


def _compile_solvers() -> None:
    """Every strategy of the force distributions and every payload mode, for none, one and
    two redundant actuators, on a few samples: feasible ones (the vectorized path) and, with
    limits too small, infeasible ones (the general path)."""
    import numpy as np

    traj = paper_trajectory(n=5)
    for case in ("none", "one", "two"):
        robot = Manipulator.paper_case(case)
        p, pd, pdd = random_states(4, seed=1, robot=robot)
        for tau_max in (1e5, 1.0):
            for strategy in ("weighted", "min-deformation", "min-max-force"):
                robot.actuator_forces(
                    p, pd, pdd, distribution=strategy, tau_max=tau_max, on_invalid="mask"
                )
        res = simulate(robot, traj)
        for mode in ("optimal", "min-max-force"):
            res.max_payload(distribution=mode, tau_max=np.full(N_JOINTS, 1e4))
        # the programs over the redundancy kernel's outputs (for five actuators the one-pass
        # chains hand them only the samples they leave) and the general path, which the
        # vectorized one hands only the samples it cannot settle
        o = evaluate(robot, "redundancy", p, "raise", None, pdot=pd, pddot=pdd)
        soa = [np.ascontiguousarray(o[k].reshape(4, -1).T) for k in ("tau", "P", "a0", "b")]
        lim = np.full(N_JOINTS, 1e4)
        for code in (exact.WEIGHTED, exact.MIN_DEFORMATION, exact.MIN_MAX_FORCE):
            out = (np.empty((N_JOINTS, 4)), np.empty((1, 4)), np.empty((1, 4)))
            exact.distribute(*soa, robot.active, lim, 1.0 / lim**2, code, *out)
            exact.general(*soa, robot.active, lim, 1.0 / lim**2, code, *out, np.arange(4))


def _compile_vibration() -> None:
    """The elastic model's modes (one and five) and its response, on a few samples."""
    import numpy as np

    for params in (None, realistic_parameters(Manipulator.paper_case("two").params)):
        robot = Manipulator.paper_case("two", params)
        robot.natural_frequencies(np.array([[0.0, 0.5, 0.0], [0.1, 0.5, 0.1]]))
        t = np.linspace(0.0, 1e-4, 3)  # steps fine enough for the highest frequency
        still = Trajectory.from_arrays(
            t, np.tile([0.0, 0.5, 0.0], (3, 1)), np.zeros((3, 3)), np.zeros((3, 3))
        )
        elastic_response(robot, still)


def compile_kernel(name: str) -> str:
    """Compile kernel ``name`` for the signature the runtime calls it with (into the cache);
    :data:`SOLVERS` and :data:`VIBRATION` by calling them."""
    if name == SOLVERS:
        _compile_solvers()
        return name
    if name == VIBRATION:
        _compile_vibration()
        return name
    k = getattr(kernels, name)
    k.compile(_signature(k))
    return name


def warm_up(names=TARGETS, processes: int | None = None, log=None) -> list[str]:
    """Compile the kernels ``names`` into Numba's cache, ``processes`` at a time.

    Parameters
    ----------
    names : sequence of str
        Kernels of :mod:`pkmflex.engine.kernels`, :data:`SOLVERS` and :data:`VIBRATION`
        (default: every one, :data:`TARGETS`).
    processes : int, optional
        Worker processes (default: one per core, at most one per kernel); 1 compiles in this
        process.
    log : callable(str), optional
        Called with a line per kernel compiled.

    Returns
    -------
    list of str
        The kernels compiled.
    """
    names = list(names)
    unknown = [n for n in names if n not in TARGETS]
    if unknown:
        raise ValueError(f"unknown kernel(s): {', '.join(unknown)}")
    workers = processes or min(len(names), os.cpu_count() or 1)
    done = []
    if workers <= 1 or len(names) <= 1:
        for n in names:
            done.append(compile_kernel(n))
            if log:
                log(f"compiled {n}")
        return done
    # spawned workers import pkmflex afresh and write to the same cache the caller reads
    with ProcessPoolExecutor(max_workers=workers, mp_context=get_context("spawn")) as pool:
        for n in pool.map(compile_kernel, names):
            done.append(n)
            if log:
                log(f"compiled {n}")
    return done


def ensure(names=SIMULATION, stream=sys.stderr) -> list[str]:
    """Compile the kernels of ``names`` missing from the cache, in parallel, after one line
    on ``stream`` saying so; return those compiled (none when all are cached)."""
    todo = missing(names)
    if todo:
        print(
            f"pkmflex: note: compiling {len(todo)} kernel(s) for this machine, once "
            "(Numba caches them for later runs; `pkmflex warm-up` compiles all ahead)",
            file=stream,
            flush=True,
        )
        warm_up(todo)
    return todo
