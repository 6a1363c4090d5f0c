"""The backend's compiled kernels: the one runtime module that picks them.

derive/ emits the kernels through a backend (``derive/codegen/backends/<language>/``, see its
README); the Numba CPU backend writes them into ``generated/`` (installed as
``pkmflex.generated``). This module imports the modules of :data:`BACKEND`'s package that the
machine description names (:data:`pkmflex.model.machine.KERNELS`), refuses kernels emitted for
another parameter order than :class:`pkmflex.Parameters` (:func:`require_current`), and gives
every kernel under its own name: ``kernels.full_chain``, ``kernels.jacobian``, ... (the kernel
``deformation``, whose module has the same name, as ``deformation_kernel``). The kernels take
structure-of-arrays batches, ``(3, N)`` in and ``(k, N)`` out, or the users' rows for the
``_checked`` twins (see each kernel's docstring and its entry in the description).

Everything above the engine calls the kernels through this module only, so that another
backend is one more entry of :data:`PACKAGES` providing the same names and signatures.
"""

import functools
import importlib
import os
import sys

import numpy as np

from ..model import machine
from ..model.parameters import PARAMETER_NAMES

#: The backend whose kernels run, and the package each backend's kernels are emitted into.
BACKEND = "numba"
PACKAGES = {"numba": "pkmflex.generated"}

#: The emitted modules, by name (those the machine description's kernels live in).
MODULES = {
    name: importlib.import_module(f"{PACKAGES[BACKEND]}.{name}")
    for name in sorted({k["module"] for k in machine.KERNELS.values()})
}
#: Kernels whose runtime name differs from their emitted one (the emitted name is a module's).
RENAMED = {"deformation": "deformation_kernel"}
#: The module whose kernels compile with the per-sample programs of the force distributions
#: (:data:`pkmflex.compilecache.SOLVERS`), not alone: their limits and weights are per joint.
SOLVER_MODULE = "distribution"

_STALE = [
    m.__name__
    for m in MODULES.values()
    if tuple(m.PARAMETERS) != PARAMETER_NAMES or tuple(m.PARAMETERS) != machine.PARAMETERS
]


def require_current() -> None:
    """Refuse to run kernels emitted for another parameter order than :class:`Parameters`.

    Checked when a :class:`~pkmflex.Manipulator` is built rather than on import, so that
    ``import pkmflex`` works while ``generated/`` is being brought up to date.
    """
    if _STALE:
        raise RuntimeError(
            f"{', '.join(_STALE)} emitted for another parameter order than "
            "pkmflex.Parameters; run make generate"
        )


def empty_outputs(kernel: str, n: int) -> tuple:
    """New float64 arrays ``(rows, n)`` for every output of ``kernel``, in its argument order
    (rows from the machine description)."""
    return tuple(
        np.empty((rows, n))
        for name, rows, _, _ in machine.KERNELS[kernel]["outputs"]
        if name not in machine.INT8_OUTPUTS
    )


_KERNELS = {
    RENAMED.get(name, name): getattr(MODULES[spec["module"]], name)
    for name, spec in machine.KERNELS.items()
}
globals().update(_KERNELS)
distribution = MODULES[SOLVER_MODULE]

#: The force distributions in one pass (every actuator active), keyed by the exact solvers'
#: strategy code (:mod:`pkmflex.forces.exact`).
ONE_PASS_DISTRIBUTIONS = {
    distribution.WEIGHTED: distribution.weighted_chain,
    distribution.MIN_DEFORMATION: distribution.min_deformation_chain,
    distribution.MIN_MAX_FORCE: distribution.min_max_force_chain,
}

#: The kernels compiled one by one (:mod:`pkmflex.compilecache`), in the description's order.
__all__ = [
    RENAMED.get(name, name)
    for name, spec in machine.KERNELS.items()
    if spec["module"] != SOLVER_MODULE
]

#: The column pass of the pose checks of the paper's machine.
pose_codes = MODULES["chain"].pose_codes
#: The description these kernels were emitted for (the paper's machine).
description = machine.PAPER


class KernelSet:
    """The kernels of one emitted machine, under their own names (as this module gives the
    paper's machine's): ``ks.full_chain``, ``ks.deformation_kernel``, ``ks.pose_codes``.

    Parameters
    ----------
    description : pkmflex.model.machine.Description
        The machine description the kernels were emitted with (its ``package``).
    """

    def __init__(self, description):
        self.description = description
        modules = {
            name: importlib.import_module(f"{description.package}.{name}")
            for name in sorted({k["module"] for k in description.KERNELS.values()})
        }
        for m in modules.values():
            if tuple(m.PARAMETERS) != description.PARAMETERS:
                raise RuntimeError(
                    f"{m.__name__} emitted for another parameter order; run make generate"
                )
        for name, spec in description.KERNELS.items():
            setattr(self, RENAMED.get(name, name), getattr(modules[spec["module"]], name))
        self.pose_codes = modules["chain"].pose_codes
        self.modules = modules

    def __repr__(self):
        return f"KernelSet({self.description.package})"

    def uncompiled(self) -> list:
        """The kernels neither compiled in this process nor in Numba's cache."""
        out = []
        for name in self.description.KERNELS:
            k = getattr(self, RENAMED.get(name, name))
            try:
                cached = bool(k.overloads) or os.path.exists(k._cache._cache_file._index_path)
            except AttributeError:  # another Numba: cannot tell, assume it is there
                cached = True
            if not cached:
                out.append(name)
        return out

    def empty_outputs(self, kernel: str, n: int) -> tuple:
        """New float64 arrays ``(rows, n)`` for every output of ``kernel``, in its argument
        order."""
        return tuple(
            np.empty((rows, n))
            for name, rows, _, _ in self.description.KERNELS[kernel]["outputs"]
            if name not in self.description.INT8_OUTPUTS
        )


@functools.cache
def family(n_struts: int, note: bool = True) -> KernelSet:
    """The kernels of the family's machines with ``n_struts`` struts; the first time in a
    process that some are not in Numba's cache, one line on stderr says so (``note=False``:
    not)."""
    ks = KernelSet(machine.family(n_struts))
    todo = ks.uncompiled() if note else ()
    if todo:
        print(
            f"pkmflex: note: {len(todo)} kernel(s) of the machines with {n_struts} strut(s) are "
            "not in Numba's cache yet: each compiles when first called, once (cached for later "
            "runs)",
            file=sys.stderr,
            flush=True,
        )
    return ks


def family_theta(machine, desc, active) -> np.ndarray:
    """The family kernels' parameter vector of ``machine`` (in ``desc.PARAMETERS`` order), the
    masses and inertias of every absent (not actuated) strut set to 0."""
    names = desc.PARAMETERS
    theta = machine.vector(names)
    for k, strut in enumerate(desc.STRUTS):
        if active[desc.N_SLIDERS + k] == 0.0:
            j = strut[1:]
            theta[[names.index(f) for f in (f"m3{j}", f"m4{j}", f"I3{j}", f"I4{j}")]] = 0.0
    return theta
