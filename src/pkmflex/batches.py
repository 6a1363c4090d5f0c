"""The one chunk loop behind every :class:`~pkmflex.Manipulator` method and :func:`simulate`.

:func:`evaluate` runs a row of :data:`pkmflex.quantities.QUANTITIES` over a batch of any size
in chunks of :data:`CHUNK` samples: per chunk it converts the inputs to the kernels'
structure-of-arrays layout, gives every sample a reason code (:mod:`pkmflex.validation`), runs
the inverse kinematics for the pose checks and the quantity's kernel, and copies the outputs
into one preallocated result. Errors name the sample's index in the whole batch; an optional
progress hook is called after every chunk.
"""

from __future__ import annotations

import sys

import numpy as np

from . import kernels, validation
from .quantities import QUANTITIES, Quantity

#: Samples per chunk: about 20 MB of working memory, small enough that the allocator reuses its
#: blocks instead of mapping fresh pages for every chunk (about 30 % faster than 2^18 samples).
CHUNK = 1 << 16


def stderr_progress(done: int, total: int) -> None:
    """A progress line on stderr: ``evaluating: done/total samples (p %)``."""
    sys.stderr.write(f"\revaluating: {done}/{total} samples ({100.0 * done / total:3.0f} %)")
    if done >= total:
        sys.stderr.write("\n")
    sys.stderr.flush()


def progress_hook(progress):
    """``None``, ``True`` (a stderr line) or a callable ``progress(done, total)``."""
    if progress is None:
        return None
    if progress is True:
        return stderr_progress
    if callable(progress):
        return progress
    raise TypeError("progress must be None, True or a callable(done, total)")


def _rows(name, value, n=None):
    """``(array (M, 3) of real numbers, single)`` from a ``(3,)`` or ``(M, 3)`` input."""
    a = validation.real_array(name, value)
    if a.ndim == 1 and a.shape[0] == 3:
        return a[None, :], True
    if a.ndim == 2 and a.shape[1] == 3:
        return a, False
    raise ValueError(f"{name} must have shape (3,) or (N, 3), got {a.shape}")


def _chunk(a, lo, hi):
    """Rows ``lo:hi`` (or the one broadcast row) as a float64 ``(3, hi - lo)`` C array."""
    if a.shape[0] == 1:
        part = np.broadcast_to(a[0][:, None], (3, hi - lo))
    else:
        part = a[lo:hi].T
    with np.errstate(over="ignore"):  # e.g. float128 beyond the float64 range -> inf
        return np.ascontiguousarray(part, dtype=np.float64)


def evaluate(
    robot, name: str, p, on_invalid="raise", progress=None, constants=(), check_columns=None,
    **inputs,
):
    """Run quantity ``name`` of :data:`QUANTITIES` for ``robot`` over the batch ``p``.

    Parameters
    ----------
    robot : Manipulator
    name : str
        Row of :data:`~pkmflex.quantities.QUANTITIES`.
    p : (3,) or (N, 3) array_like
        Pose(s) (m, m, rad).
    on_invalid : {"raise", "mask"}
        Raise :class:`~pkmflex.InvalidSampleError` at the first bad sample, or return a
        :class:`~pkmflex.Masked` result (NaN at bad samples, with a report).
    progress : None, True or callable(done, total)
        Called after every chunk; ``True`` writes a progress line to stderr.
    constants : sequence of arrays
        Per-call vectors for the kernel, in the order of the row's ``constants``.
    check_columns : bool, optional
        Check the sliders on their columns (default: the robot's setting).
    **inputs
        The row's batched inputs (``pdot``, ``pddot``, ``f_ext``), each ``(3,)`` or ``(N, 3)``.

    Returns
    -------
    The row's result, ``(N, *shape)`` per output, or ``(*shape)`` for a single sample.
    """
    qty: Quantity = QUANTITIES[name]
    mask = validation.on_invalid_mode(on_invalid)
    report = progress_hook(progress)
    P, single = _rows("p", p)
    n = P.shape[0]
    R = {}
    for key in qty.inputs:
        value = inputs.get(key)
        if value is None and key == "f_ext":  # omitted: no external wrench
            R[key] = np.zeros((1, 3))
            continue
        a, _ = _rows(key, value)
        if a.shape[0] not in (1, n):
            raise ValueError(f"{key} has {a.shape[0]} samples, p has {n}")
        R[key] = a
    out = {o.name: np.empty((n,) + o.shape) for o in qty.outputs}
    code = np.zeros(n, dtype=np.int8)
    first = None
    columns = robot.check_columns if check_columns is None else bool(check_columns)
    theta = robot._theta
    extra = ([robot._active] if qty.uses_active else []) + [
        np.ascontiguousarray(c, dtype=np.float64) for c in constants
    ]
    kernel = qty.kernel if callable(qty.kernel) else getattr(kernels, qty.kernel)
    for lo in range(0, n, CHUNK):
        hi = min(n, lo + CHUNK)
        m = hi - lo
        Pc = _chunk(P, lo, hi)
        Rc = {k: _chunk(a, lo, hi) for k, a in R.items()}
        cc = code[lo:hi]
        cc[:] = validation.nonfinite_codes(Pc, *Rc.values())
        validation.reach_codes(robot.params, Pc, cc)
        q, bsc, psc = np.empty((5, m)), np.empty((4, m)), np.empty((6, m))
        kernels.inverse_kinematics(Pc, theta, q, bsc, psc)
        validation.joint_codes(robot.params, q, cc, columns, bsc)
        if qty.kernel == "inverse_kinematics":
            bufs = {"q": q, "beta_sc": bsc, "phi_sc": psc}
        else:
            bufs = {o.name: np.empty((o.rows, m)) for o in qty.outputs}
            kernel(Pc, *Rc.values(), theta, *extra, *bufs.values())
        conds = {}
        if qty.singular is not None:
            if qty.singular == "cond":
                # condF(J_a^T J_a) >= cond2(J_a)^2: its square root bounds cond2(J_a) from
                # above, so only the samples it flags are confirmed exactly
                with np.errstate(invalid="ignore"):
                    est = np.sqrt(bufs["cond"][0])
            else:
                with np.errstate(all="ignore"):
                    est = validation.active_cond_estimate(bufs["J"], robot._active)
            _, conds = validation.singular_codes(
                est, lambda idx, Pc=Pc: _jacobian_at(Pc, idx, theta), robot._active,
                robot.cond_max, cc,
            )
        ratios = None
        if qty.feasibility is not None:
            ratios = bufs[qty.feasibility][0]
            validation.infeasible_codes(cc, ratios)
        validation.result_codes(cc, *bufs.values())
        i = validation.first_invalid(cc)
        if i is not None:
            message, reason = _message(robot, qty, Pc, Rc, q, cc, i, lo, conds, ratios)
            if not mask:
                raise validation.InvalidSampleError(message, index=lo + i, reason=reason)
            first = first if first is not None else message
            validation.mask_columns(cc, *bufs.values())
        for o in qty.outputs:
            out[o.name][lo:hi] = bufs[o.name].T.reshape((m,) + o.shape)
        if report is not None:
            report(hi, n)
    if single:
        out = {k: v[0] for k, v in out.items()}
    value = qty.result(out) if qty.result is not None else out[qty.outputs[0].name]
    return validation.Masked(value, validation.report(code, first)) if mask else value


def _jacobian_at(Pc, idx, theta):
    J = np.empty((15, idx.size))
    kernels.jacobian(np.ascontiguousarray(Pc[:, idx]), theta, J)
    return J


def _message(robot, qty, Pc, Rc, q, cc, i, lo, conds, ratios=None):
    """(message, reason) for sample ``i`` of a chunk starting at ``lo``."""
    if cc[i] == validation.NONFINITE:
        given = {"p": Pc, **Rc}
        key = next(k for k, a in given.items() if not np.isfinite(a[:, i]).all())
        return (
            f"{key} is not finite at sample {lo + i}: {given[key][:, i].tolist()}",
            "non-finite input",
        )
    reason = validation.describe(
        robot.params, Pc, i, cc, q, conds, robot.cond_max, qty.what,
        ratio=None if ratios is None else float(ratios[i]),
    )
    return validation.invalid_message(Pc, i, reason, index=lo + i), reason
