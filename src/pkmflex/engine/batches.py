"""The one chunk loop behind every :class:`~pkmflex.Manipulator` method and :func:`simulate`.

:func:`evaluate` runs a row of :data:`pkmflex.engine.quantities.QUANTITIES` over a batch of any size
in chunks of :data:`CHUNK` samples (:data:`ROW_CHUNK_FACTOR` times that for the row kernels).
The public API's kernels (rows marked ``rows``) read the users' ``(N, 3)`` rows in place and
write the result's rows directly, each sample's reason code of the input and pose checks with
them, and flag (:data:`pkmflex.engine.poses.TO_CONFIRM`) the samples whose outputs the checks
after them must look at; a chunk they flag none in needs no pass after them. The others get,
per chunk, the inputs converted to their structure-of-arrays layout, a reason code per sample
(:mod:`pkmflex.engine.poses`), the inverse kinematics for the pose checks, and their outputs
copied into one preallocated result. Then the singularity, feasibility and finiteness checks of
the outputs. Errors name the sample's index in the whole batch; an optional progress hook is
called after every chunk.
"""

from __future__ import annotations

import sys

import numpy as np

from ..model import errors
from . import layout, poses, resultpool
from .inputs import on_invalid_mode, real_array
from .progress import ProgressLines
from .quantities import Quantity, kernel_outputs

#: Samples per chunk: about 5 MB of working memory (38 rows of float64 for the deformation
#: chain on the column path), small enough that the allocator reuses its blocks instead of
#: mapping fresh pages for every chunk (about 30 % faster than 2^18 samples) and that the
#: buffers stay in the last-level cache between the passes (9-16 % faster than 2^16 at
#: N = 1e6, one thread, in one run).
CHUNK = 1 << 14
#: The row kernels (the public API's) take chunks this many times larger (2^16 samples): they
#: copy nothing per chunk and nothing reads a chunk back unless a kernel flagged a sample, so
#: the chunk need not stay in the cache, and fewer launches of the thread pool cost less (at
#: N = 1e6, in one run: actuator_forces 10.3 -> 9.5 ns per sample on two threads, equal to one
#: kernel call over the whole batch; deformation 12.1 -> 10.7; 17.9 -> 17.2 on one thread).
ROW_CHUNK_FACTOR = 4


def stderr_progress(done: int, total: int) -> None:
    """A progress line on stderr: ``evaluating: done/total samples (p %)`` (kept under its
    name for callers of the flat layout; ``progress=True`` gives :class:`ProgressLines`)."""
    sys.stderr.write(f"\revaluating: {done}/{total} samples ({100.0 * done / total:3.0f} %)")
    if done >= total:
        sys.stderr.write("\n")
    sys.stderr.flush()


def progress_hook(progress):
    """``None``, ``True`` (progress lines on stderr with the time left, a fresh
    :class:`~pkmflex.engine.progress.ProgressLines` per run) or a callable
    ``progress(done, total)``."""
    if progress is None:
        return None
    if progress is True:
        return ProgressLines("evaluating")
    if callable(progress):
        return progress
    raise TypeError("progress must be None, True or a callable(done, total)")


def _rows(name, value, width=3):
    """``(array (M, width) of real numbers, single)`` from a ``(width,)`` or ``(M, width)``
    input."""
    a = real_array(name, value)
    if a.ndim == 1 and a.shape[0] == width:
        return a[None, :], True
    if a.ndim == 2 and a.shape[1] == width:
        return a, False
    raise ValueError(f"{name} must have shape ({width},) or (N, {width}), got {a.shape}")


def _native(a):
    """``a`` as an array the compiled copies read: float64 in native byte order, else a copy."""
    if a.dtype == np.float64 and a.dtype.isnative:
        return a
    with np.errstate(over="ignore"):  # e.g. float128 beyond the float64 range -> inf
        return a.astype(np.float64)


def _writable_rows(a):
    """``a`` as C-contiguous writable rows: the type the row kernels are compiled for, so a
    read-only input does not make Numba compile a second version of the kernel. A read-only
    view of writable memory (a :class:`~pkmflex.Trajectory`'s samples) is viewed writable,
    since the kernels only read their inputs; read-only memory (a memory map, a zero-copy
    Arrow column) is copied."""
    a = np.ascontiguousarray(a)
    if a.flags.writeable:
        return a
    owner = a
    while isinstance(owner.base, np.ndarray):
        owner = owner.base
    if owner is a or not owner.flags.writeable:
        return a.copy()
    offset = a.__array_interface__["data"][0] - owner.__array_interface__["data"][0]
    try:
        return np.ndarray(a.shape, a.dtype, buffer=owner, offset=offset, strides=a.strides)
    except (TypeError, ValueError, BufferError):  # an owner that exports no flat buffer
        return a.copy()


class _Buffers:
    """Working arrays of one chunk size, reused from chunk to chunk (a shorter last chunk gets
    its own, so that every array the kernels see is C-contiguous)."""

    def __init__(self, shapes: dict, size: int):
        self.shapes, self.size = shapes, size
        self.full = self._make(size)

    def _make(self, m):
        return {k: np.empty((rows, m)) for k, rows in self.shapes.items()}

    def get(self, m):
        return self.full if m == self.size else self._make(m)


def evaluate(
    robot,
    name: str,
    p,
    on_invalid="raise",
    progress=None,
    constants=(),
    check_columns=None,
    check_struts=None,
    out=None,
    **inputs,
):
    """Run quantity ``name`` of :data:`QUANTITIES` for ``robot`` over the batch ``p``.

    Parameters
    ----------
    robot : Manipulator
    name : str
        Row of :data:`~pkmflex.engine.quantities.QUANTITIES`.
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
    check_struts : bool, optional
        Check every active strut against its telescopic range (default: the robot's setting).
    out : ndarray or result object, optional
        Arrays to write the result into instead of new ones (:func:`result_arrays`): for a row
        with one kept output, an array of the result's shape; otherwise an object with one
        attribute per kept output (a result of an earlier call of the same size, e.g. a
        :class:`~pkmflex.model.results.Deformation`). Returned filled; on an error, partly written.
    **inputs
        The row's batched inputs (``pdot``, ``pddot``, ``f_ext``), each ``(3,)`` or ``(N, 3)``.

    Returns
    -------
    The row's result, ``(N, *shape)`` per output, or ``(*shape)`` for a single sample.
    """
    ks = robot._kernels  # the machine's kernels and description
    desc = ks.description
    qty: Quantity = robot._table[name]
    widths = {"tau": desc.width("tau")}
    mask = on_invalid_mode(on_invalid)
    report = progress_hook(progress)
    P, single = _rows("p", p)
    n = P.shape[0]
    R = {}
    for key in qty.inputs:
        value = inputs.get(key)
        if value is None and key in qty.optional:  # omitted: zero (no wrench, at rest)
            R[key] = np.zeros((1, widths.get(key, 3)))
            continue
        a, _ = _rows(key, value, widths.get(key, 3))
        if a.shape[0] not in (1, n):
            raise ValueError(f"{key} has {a.shape[0]} samples, p has {n}")
        R[key] = a
    if qty.validate is not None:
        qty.validate(robot, R)
    kept = [o for o in qty.outputs if qty.keep is None or o.name in qty.keep]
    out, owners = result_arrays(qty, kept, n, single, out, [P, *R.values()])
    code = np.zeros(n, dtype=np.int8) if mask else None  # per chunk only when raising
    first = None
    columns = robot.check_columns if check_columns is None else bool(check_columns)
    telescopic = robot.check_struts if check_struts is None else bool(check_struts)
    struts = robot.active[desc.N_SLIDERS :] > 0 if telescopic else None
    # the estimate of cond(J_a) from the kernel's own output, counted after the pose checks
    count_cond = qty.singular == "cond" and np.isfinite(robot.cond_max)
    limits = poses.limits(
        robot.params,
        poses.ALPHA_MAX,
        poses.STRUT_MIN,
        columns,
        struts,
        robot.cond_max if count_cond else np.inf,
        desc,
    )
    theta = robot._theta
    extra = ([robot._active] if qty.uses_active else []) + [
        np.ascontiguousarray(c, dtype=np.float64) for c in constants
    ]
    kernel = qty.kernel if callable(qty.kernel) else getattr(ks, qty.kernel)
    P = _native(P)
    R = {k: _native(a) for k, a in R.items()}
    step = CHUNK * ROW_CHUNK_FACTOR if qty.rows else CHUNK
    size = min(n, step)
    rows_out = {o.name: out[o.name].reshape(n, o.rows) for o in kept}
    if qty.rows:
        P = _writable_rows(P)
        # an input given once is repeated over a chunk, which the row kernel reads
        R = {
            k: _writable_rows(a if a.shape[0] == n else np.repeat(a, size, 0)) for k, a in R.items()
        }
        chunk_rows = {
            o.name: np.empty((size, o.rows)) for o in qty.outputs if o.name not in rows_out
        }
    else:
        shapes = {"p": 3, **{k: a.shape[1] for k, a in R.items()}}
        if not qty.checks:
            ik = kernel_outputs("inverse_kinematics", desc=desc)
            shapes.update({o.name: o.rows for o in ik})
        if qty.kernel != "inverse_kinematics":
            shapes.update({o.name: o.rows for o in qty.outputs})
        buffers = _Buffers(shapes, size)
    any_flagged = False
    for lo in range(0, n, step):
        hi = min(n, lo + step)
        m = hi - lo
        if mask:
            cc = code[lo:hi]
        else:
            cc = np.zeros(m, dtype=np.int8)
        if qty.rows:
            given = [P[lo:hi]] + [a[lo:hi] if a.shape[0] == n else a[:m] for a in R.values()]
            written = {
                o.name: rows_out[o.name][lo:hi] if o.name in rows_out else chunk_rows[o.name][:m]
                for o in qty.outputs
            }
            # the kernel writes every sample's code of the input and pose checks into cc, and
            # flags those whose outputs the checks below confirm
            kernel(
                *map(layout.records, given),
                theta,
                *extra,
                limits,
                *map(layout.records, written.values()),
                cc,
            )
            flagged = cc.any()
            any_flagged |= flagged
            if flagged:
                cc[cc == poses.TO_CONFIRM] = poses.VALID
            # what follows reads the chunk as (k, m) columns: transposed views
            Pc = given[0].T
            Rc = {k: a.T for k, a in zip(R, given[1:])}
            bufs = {k: a.T for k, a in written.items()}
            q = None  # the joint coordinates, computed only for a message
        else:
            flagged = True  # the column kernels' chunks are always checked
            b = buffers.get(m)
            Pc = b["p"]
            layout.gather(P, lo, Pc, cc, poses.NONFINITE)
            Rc = {}
            for k, a in R.items():
                layout.gather(a, lo, b[k], cc, poses.NONFINITE)
                Rc[k] = b[k]
            if qty.kernel == "inverse_kinematics":
                q, bsc, psc = b["q"], b["beta_sc"], b["phi_sc"]
                kernel(Pc, theta, q, bsc, psc)
                bufs = {"q": q, "beta_sc": bsc, "phi_sc": psc}
                cos_beta = bsc[1::2]
            else:
                if not qty.checks:
                    q, bsc, psc = b["q"], b["beta_sc"], b["phi_sc"]
                    ks.inverse_kinematics(Pc, theta, q, bsc, psc)
                    cos_beta = bsc[1::2]
                bufs = {o.name: b[o.name] for o in qty.outputs}
                kernel(Pc, *Rc.values(), theta, *extra, *bufs.values())
                if qty.checks:
                    checks = bufs["checks"]
                    q, cos_beta = checks[: desc.N_JOINTS], checks[desc.N_JOINTS :]
        if not qty.rows:
            ks.pose_codes(Pc, q, cos_beta, limits, cc)
        i, conds, ratios = None, {}, None
        # a row kernel's chunk without a flag: every sample valid, its outputs finite, far
        # from singular and small, so no check of the outputs is needed
        if flagged:
            conds, ratios = _output_checks(robot, qty, bufs, cc, Pc, theta, count_cond)
            if qty.rows:
                j = layout.mark_rows_first_invalid(tuple(written.values()), cc, poses.BAD_RESULT)
                i = None if j < 0 else j
            else:
                for name, buf in bufs.items():
                    if name in rows_out:
                        layout.scatter(buf, rows_out[name], lo, cc, poses.BAD_RESULT)
                    elif name != "checks":  # the checks' values were tested by the pose checks
                        layout.mark_nonfinite(buf, cc, poses.BAD_RESULT)
                i = poses.first_invalid(cc)
        if i is not None and q is None:
            q = _joint_coordinates(ks, Pc, theta)
        if i is not None:
            message, reason = _message(robot, qty, Pc, Rc, q, cc, i, lo, conds, struts, ratios)
            if not mask:
                raise errors.InvalidSampleError(message, index=lo + i, reason=reason)
            first = first if first is not None else message
            bad = cc != poses.VALID
            for rows in rows_out.values():
                rows[lo:hi][bad] = np.nan
        if report is not None:
            report(hi, n)
    if single:
        out = {k: v[0] for k, v in out.items()}
    out.update(owners)  # the caller's own arrays, not views of them
    if qty.check is not None and (any_flagged or not qty.flags_check):
        qty.check(robot, out)
    if qty.result is not None:
        value = qty.result(out)
    else:
        value = out[kept[0].name] if kept else None
    return poses.Masked(value, poses.report(code, first)) if mask else value


def _output_checks(robot, qty, bufs, cc, Pc, theta, count_cond):
    """The singularity and feasibility checks of a chunk's outputs ``bufs`` ((k, m) each),
    marking ``cc`` in place; returns (the exact condition numbers by sample, the feasibility
    ratios or None), for the message."""
    suspects = count_cond and poses.singular_candidates(bufs["cond"][0], robot.cond_max, cc)
    conds = {}
    if qty.singular == "mass":
        _, conds = poses.mass_codes(bufs["cond_M"][0], robot.cond_max, cc)
    elif qty.singular is not None and (qty.singular != "cond" or suspects):
        if qty.singular == "cond":
            # condF(J_a^T J_a) >= cond2(J_a)^2: its square root bounds cond2(J_a) from
            # above, so only the samples it flags are confirmed exactly
            with np.errstate(invalid="ignore"):
                est = np.sqrt(bufs["cond"][0])
        else:
            with np.errstate(all="ignore"):
                est = poses.active_cond_estimate(bufs["J"], robot._active)
        _, conds = poses.singular_codes(
            est,
            lambda idx, Pc=Pc: _jacobian_at(robot._kernels, Pc, idx, theta),
            robot._active,
            robot.cond_max,
            cc,
            poses.FREE if qty.free else poses.SINGULAR,
        )
    ratios = None
    if qty.feasibility is not None:
        ratios = bufs[qty.feasibility][0]
        poses.infeasible_codes(cc, ratios)
    return conds, ratios


def result_arrays(qty, kept, n, single, given, inputs):
    """``({name: (n, *shape) float64 array}, {name: the caller's array})`` of the kept outputs
    ``kept``: new arrays (from :mod:`pkmflex.engine.resultpool`; no caller's), or the caller's
    ``given`` (see :func:`evaluate`'s ``out``), checked, as views with the leading axis of
    ``n`` = 1 for a single sample.

    Raises
    ------
    TypeError, ValueError
        If ``given`` lacks an output, or one of its arrays has the wrong type, dtype or shape,
        is not C-contiguous or writable, or overlaps an input or another output.
    """
    if given is None:
        return {o.name: resultpool.empty((n,) + o.shape) for o in kept}, {}
    if len(kept) == 1 and not hasattr(given, kept[0].name):
        given = {kept[0].name: given}  # an array, checked below
    elif isinstance(given, np.ndarray):
        names = ", ".join(o.name for o in kept)
        raise TypeError(
            f"out must be a {qty.what} result of the same size (with the arrays {names}), "
            "got an array"
        )
    else:
        missing = [o.name for o in kept if not hasattr(given, o.name)]
        if missing:
            raise TypeError(
                f"out must be a {qty.what} result of the same size; "
                f"{type(given).__name__} has no {', '.join(missing)}"
            )
        given = {o.name: getattr(given, o.name) for o in kept}
    arrays = {}
    for o in kept:
        a = given[o.name]
        what = "out" if len(kept) == 1 else f"out.{o.name}"
        shape = o.shape if single else (n,) + o.shape
        if not isinstance(a, np.ndarray):
            raise TypeError(f"{what} must be a numpy array, got {type(a).__name__}")
        if a.dtype != np.float64 or a.shape != shape:
            raise ValueError(
                f"{what} must be a float64 array of shape {shape}, got {a.dtype} {a.shape}"
            )
        if not (a.flags.c_contiguous and a.flags.writeable):
            raise ValueError(f"{what} must be C-contiguous and writable")
        for other in [*inputs, *arrays.values()]:
            if np.may_share_memory(a, other):
                raise ValueError(f"{what} overlaps an input or another output")
        arrays[o.name] = a.reshape((n,) + o.shape)
    return arrays, {o.name: given[o.name] for o in kept}


def _joint_coordinates(ks, Pc, theta):
    """q (n_joints, m) of the poses ``Pc`` (3, m) by the kernels ``ks``, for a message (the
    row kernels do not write q)."""
    q, bsc, psc = ks.empty_outputs("inverse_kinematics", Pc.shape[1])
    ks.inverse_kinematics(np.ascontiguousarray(Pc), theta, q, bsc, psc)
    return q


def _jacobian_at(ks, Pc, idx, theta):
    (J,) = ks.empty_outputs("jacobian", idx.size)
    ks.jacobian(np.ascontiguousarray(Pc[:, idx]), theta, J)
    return J


def _message(robot, qty, Pc, Rc, q, cc, i, lo, conds, struts=None, ratios=None):
    """(message, reason) for sample ``i`` of a chunk starting at ``lo``."""
    if cc[i] == poses.NONFINITE:
        given = {"p": Pc, **Rc}
        key = next(k for k, a in given.items() if not np.isfinite(a[:, i]).all())
        return (
            f"{key} is not finite at sample {lo + i}: {given[key][:, i].tolist()}",
            "non-finite input",
        )
    reason = poses.describe(
        robot.params,
        Pc,
        i,
        cc,
        q,
        conds,
        robot.cond_max,
        qty.what,
        struts,
        ratio=None if ratios is None else float(ratios[i]),
        desc=robot._kernels.description,
    )
    return poses.invalid_message(Pc, i, reason, index=lo + i), reason
