"""Design sweeps: many designs x the paper's cases along a path, locally or on a Dask cluster.

:func:`sweep` evaluates every design of a table (:mod:`pkmflex.design.designs`) for every case
along a trajectory (default: the paper's path, 1001 samples) and returns one row per design and case
(:mod:`pkmflex.design.metrics`): the design's parameters, ``case``, ``status`` (``"ok"``, the
reason of the first invalid sample, or why the design is not a valid machine) and the metrics. A bad
design is a row, never an aborted sweep.

The designs are cut into partitions of consecutive designs, each carrying about
:data:`TARGET_SAMPLES` kernel samples, evaluated by ``engine="local"`` in this process (one
thread: the kernels run a short path fastest on one core) or by ``engine="dask"`` as one task
per partition on a ``dask.distributed`` cluster: a ``LocalCluster`` with one single-threaded
worker process per core when no ``scheduler`` is given, or the cluster at ``scheduler``
(an address or a ``Client``). With ``out``, every partition is written as it completes
(``<out>.parts/part-NNNNN.parquet``, atomically, with a manifest of the sweep); ``resume=True``
after an interruption computes only the partitions that are missing, then the whole table is
written to ``out`` and the partitions are removed. Tasks lost with a worker are run again by
Dask; rows are collected by partition, so none is missing or duplicated.

Needs pandas and pyarrow, and dask[distributed] for the Dask engine: ``pip install
pkmflex[sweep]``.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
import shutil
import sys
from contextlib import contextmanager
from pathlib import Path as FilePath

import numpy as np

from ..engine import kernels, optional, poses
from ..forces import distributions
from ..generated import DERIVATION_SHA256
from ..model.errors import shown
from ..model.machine import JOINTS, N_JOINTS, N_SLIDERS
from ..model.machines import Machine, load_machine
from ..model.parameters import PARAMETER_NAMES
from ..model.parameters import UNITS as PARAMETER_UNITS
from ..model.study import STUDY
from ..motion.trajectory import paper_trajectory
from ..robot.manipulator import kernel_theta
from . import machine_sweeps
from . import metrics as mt
from .designs import DesignTable, design_table
from .machine_designs import MachineDesignTable, machine_design_table
from .path_statistics import (
    N_STATS,
    STAT_NAMES,
    Limits,
    Path,
    S,
    design_bounds,
    exact_stats,
    path_stats,
    stat_columns,
)

#: Kernel samples per partition (designs x cases x path samples): about 40 ms of work, so that
#: a task's overhead on a cluster (about 1 ms) stays small and a sweep still splits into many.
TARGET_SAMPLES = 2_000_000

#: Paths shorter than this run on one kernel thread (a parallel launch costs more than it saves).
SINGLE_THREAD_BELOW = 1 << 15

ENGINES = ("local", "dask")


# -- one partition --------------------------------------------------------------------------------
@contextmanager
def _kernel_threads(n):
    if n >= SINGLE_THREAD_BELOW:
        yield
        return
    import numba

    old = numba.get_num_threads()
    numba.set_num_threads(1)
    try:
        yield
    finally:
        numba.set_num_threads(old)


def _active(actuators) -> np.ndarray:
    return np.array([1.0 if j in actuators else 0.0 for j in JOINTS])


def run_partition(
    table: DesignTable,
    start: int,
    cases: tuple,
    path: Path,
    limits: Limits,
    chosen: tuple,
    exact: bool = False,
) -> dict:
    """Rows (design-major: every case of a design in turn) for the designs of ``table``,
    numbered from ``start``, as ``{column: (R,) array}``.

    ``chosen``: the :class:`~pkmflex.design.metrics.Metric` objects to report (they travel with the
    task, so a metric registered in the calling process also runs on a cluster's workers).
    ``exact=True`` evaluates every design through
    :func:`~pkmflex.design.path_statistics.exact_stats` instead
    of the compiled pass (the reference the compiled pass is tested against).
    """
    kernels.require_current()
    extra = [m for m in chosen if m.compute is not None]
    D, n = len(table), path.n
    labels = [mt.case_label(c) for c in cases]
    acts_of = [mt.case_actuators(c) for c in cases]
    bounds = design_bounds(table.values)
    lim = limits.vector()
    per_case = []
    with _kernel_threads(n):
        for acts in acts_of:
            active = _active(acts)
            thetas = kernel_theta(table.values, active)
            use = np.concatenate([[True], active > 0])
            checks = np.array(
                [limits.check_columns]
                + [limits.check_struts and active[j] > 0 for j in range(N_SLIDERS, N_JOINTS)]
            )
            stats = np.full((D, N_STATS), np.nan)
            bufs = list(kernels.empty_outputs("design_chain", n))
            scratch = [np.empty(n) for _ in ("F_p", "W_p", "F_m", "W_m", "flag")]
            added = {c: np.full(D, np.nan) for m in extra for c in m.columns}
            for j in range(D):
                if table.problems[j]:
                    continue
                done = None
                if not exact:
                    kernels.design_chain(
                        path.p, path.pdot, path.pddot, path.f_ext, thetas[j], active, *bufs
                    )
                    path_stats(bufs, path.p, bounds[j], lim, use, checks, scratch, stats[j])
                if exact or stats[j, S["n_suspect"]] > 0:
                    done = exact_stats(table.parameters(j), acts, path, limits, stats[j])
                if extra:
                    ctx = mt.PathContext(
                        table.parameters(j),
                        acts,
                        path,
                        limits,
                        dict(zip(STAT_NAMES, stats[j])),
                        done,
                    )
                    for m in extra:
                        values = m.compute(ctx)
                        for c in m.columns:
                            added[c][j] = values[c]
            cols = stat_columns(stats, active, n)
            cols.update(added)
            per_case.append(cols)
    return _rows(table, start, labels, acts_of, per_case, chosen, n)


def _rows(table, start, labels, acts_of, per_case, chosen, n):
    D, C = len(table), len(labels)
    R = D * C
    out = {
        "design": np.repeat(np.arange(start, start + D, dtype=np.int64), C),
        "case": np.tile(np.array(labels, dtype=object), D).astype(str),
        "actuators": np.tile(np.array([",".join(a) for a in acts_of], dtype=object), D).astype(str),
    }
    values = np.repeat(table.values, C, axis=0)
    for k, name in enumerate(PARAMETER_NAMES):
        out[name] = values[:, k]
    problems = np.repeat(table.problems, C)
    bad = problems != ""
    wanted = [c for m in chosen for c in m.columns]
    merged = {}
    for col in wanted:
        parts = [pc[col] for pc in per_case]
        stacked = np.empty(R, dtype=parts[0].dtype)
        for c, part in enumerate(parts):
            stacked[c::C] = part
        merged[col] = stacked
    reason = merged["first_reason"]
    status = np.where(merged["n_invalid"] > 0, reason, "ok").astype(object)
    status[bad] = np.char.add("invalid design: ", problems[bad].astype(str))
    out["status"] = status.astype(str)
    merged["n_samples"][:] = n
    merged["n_invalid"][bad] = n
    merged["first_invalid"][bad] = 0
    merged["first_reason"][bad] = "invalid design"
    out.update(merged)
    return out


# -- the sweep ------------------------------------------------------------------------------------
def _path_of(trajectory, f_ext) -> Path:
    if trajectory is None:
        trajectory = paper_trajectory()
    for name in ("p", "pdot", "pddot"):
        if not hasattr(trajectory, name):
            raise TypeError(
                "trajectory must be a pkmflex Trajectory (or have p, pdot and pddot "
                f"arrays (N, 3)), got {type(trajectory).__name__}"
            )
    return Path.from_arrays(trajectory.p, trajectory.pdot, trajectory.pddot, f_ext)


def partition_bounds(n_designs: int, n_cases: int, n_samples: int, size=None) -> list:
    """``[(lo, hi), ...]`` consecutive design ranges of about :data:`TARGET_SAMPLES` samples
    (or ``size`` designs) each."""
    if size is None:
        size = max(1, TARGET_SAMPLES // max(1, n_cases * n_samples))
    if isinstance(size, bool) or not isinstance(size, (int, np.integer)) or size < 1:
        raise ValueError(f"partition_size must be an integer >= 1, got {shown(size)}")
    return [(lo, min(n_designs, lo + int(size))) for lo in range(0, n_designs, int(size))]


def _spec_digest(table, cases, path, limits, metric_names, bounds) -> str:

    h = hashlib.sha256()
    if isinstance(table, MachineDesignTable):
        h.update(table.digest_bytes())
    else:
        h.update(np.ascontiguousarray(table.values).tobytes())
    for a in (path.p, path.pdot, path.pddot, path.f_ext):
        h.update(np.ascontiguousarray(a).tobytes())
    h.update(
        json.dumps(
            {
                "problems": table.problems.tolist(),
                "cases": [str(c) for c in cases],
                "limits": [
                    limits.d_alpha_allow,
                    list(limits.tau_max),
                    limits.cond_max,
                    limits.check_columns,
                    limits.check_struts,
                ],
                "metrics": list(metric_names),
                "partitions": bounds,
                "kernels": DERIVATION_SHA256,
            }
        ).encode()
    )
    return h.hexdigest()


def units() -> dict:
    """Unit of every column a sweep can report."""
    out = {name: PARAMETER_UNITS[name] for name in PARAMETER_NAMES}
    for m in mt.METRICS.values():
        out.update(m.columns)
    return out


class _Store:
    """Partition files of a sweep written to ``out``: ``<out>.parts/part-NNNNN.parquet``."""

    def __init__(self, out, digest, n_parts, resume):
        self.out = FilePath(out)
        self.dir = self.out.with_name(self.out.name + ".parts")
        self.digest = digest
        manifest = self.dir / "manifest.json"
        if self.dir.exists() and resume:
            try:
                old = json.loads(manifest.read_text())
            except (OSError, ValueError):
                old = {}
            if old.get("digest") != digest:
                raise ValueError(
                    f"{self.dir} holds partitions of another sweep (other designs, "
                    "cases, path, limits or metrics); remove it or run without "
                    "resume"
                )
        elif self.dir.exists():
            shutil.rmtree(self.dir)
        self.dir.mkdir(parents=True, exist_ok=True)
        manifest.write_text(json.dumps({"digest": digest, "partitions": n_parts}))

    def path(self, k):
        return self.dir / f"part-{k:05d}.parquet"

    def done(self, k) -> bool:
        return self.path(k).is_file()

    def write(self, k, cols: dict):
        pa, pq = _arrow()
        tmp = self.dir / f".part-{k:05d}.tmp"
        pq.write_table(pa.table(cols), tmp)
        os.replace(tmp, self.path(k))

    def read(self, k) -> dict:
        _, pq = _arrow()
        table = pq.read_table(self.path(k))
        return {name: table.column(name).to_numpy() for name in table.column_names}

    def finish(self, df):
        write_parquet(df, self.out, {"digest": self.digest})
        shutil.rmtree(self.dir)


def _arrow():
    optional.require("pyarrow", "a sweep's Parquet files", extra="sweep")
    import pyarrow as pa
    import pyarrow.parquet as pq

    return pa, pq


def write_parquet(df, path, extra: dict | None = None) -> None:
    """Write a sweep's table as Parquet with the units (and ``extra``) in the schema metadata."""
    pa, pq = _arrow()
    table = pa.Table.from_pandas(df, preserve_index=False)
    meta = dict(table.schema.metadata or {})
    known = df.attrs.get("units") or units()
    cols = {c: u for c, u in known.items() if c in df.columns}
    meta[b"pkmflex"] = json.dumps({"units": cols, **(extra or {})}).encode()
    pq.write_table(table.replace_schema_metadata(meta), path)


def read_parquet(path):
    """A sweep's table written by :func:`sweep` (``out``) or :func:`write_parquet`, with the
    units in ``df.attrs["units"]``."""
    pd = optional.require("pandas", "reading a sweep", extra="sweep")
    _, pq = _arrow()
    df = pd.read_parquet(path)
    meta = pq.read_schema(path).metadata or {}
    if b"pkmflex" in meta:
        df.attrs["units"] = json.loads(meta[b"pkmflex"])["units"]
    return df


def _progress(progress, total):
    """A callable(done) from None, True (a tqdm bar or a stderr line) or callable(done, total)."""
    if progress is None:
        return lambda done: None, lambda: None
    if callable(progress):
        return lambda done: progress(done, total), lambda: None
    if progress is not True:
        raise TypeError("progress must be None, True or a callable(done, total)")
    try:
        from tqdm import tqdm
    except ImportError:

        def line(done):
            sys.stderr.write(f"\rsweep: {done}/{total} partitions")
            if done >= total:
                sys.stderr.write("\n")

        return line, lambda: None
    bar = tqdm(total=total, unit="partition", desc="sweep")

    def step(done):
        bar.update(done - bar.n)

    return step, bar.close


def sweep(
    designs,
    cases=None,
    trajectory=None,
    metrics=None,
    engine: str = "local",
    scheduler=None,
    *,
    base=None,
    f_ext=None,
    d_alpha_allow: float = STUDY.d_alpha_allow,
    tau_max=STUDY.tau_max,
    cond_max: float = poses.COND_MAX,
    check_columns: bool = True,
    check_struts: bool = True,
    out=None,
    resume: bool = False,
    partition_size=None,
    progress=None,
    n_workers: int | None = None,
    connect_timeout: float = 5.0,
    exact: bool = False,
    machine=None,
):
    """Evaluate every design of ``designs`` for every case along ``trajectory``.

    Parameters
    ----------
    designs : dict (grid spec), list of dicts, pandas.DataFrame or DesignTable
        The designs, see :func:`pkmflex.design.designs.design_table`; parameters not given are those
        of ``base`` (default :meth:`Parameters.paper`). With ``machine``: designs of the family
        made from that machine, see :mod:`pkmflex.design.machine_designs` (``struts``, the common
        parameters, ``strut<j>.anchor``, ``strut<j>.at_x`` ...).
    cases : sequence, optional
        Paper case names (``"none"``, ``"one"``, ``"two"``) or actuator lists; default the
        paper's three. With ``machine``: ``"all"`` (every actuator of a design, the default) or
        actuator lists.
    trajectory : Trajectory, optional
        The path (default :func:`pkmflex.paper_trajectory`, 1001 samples).
    metrics : sequence of str, optional
        Registered metrics (:data:`pkmflex.mt.METRICS`); default every built-in one.
    engine : {"local", "dask"}
    scheduler : None, str or dask.distributed.Client
        With ``engine="dask"``: None starts a ``LocalCluster`` (``n_workers`` processes, default
        one per core, one thread each) for this sweep; an address (``"tcp://host:8786"``) or a
        ``Client`` uses that cluster.
    f_ext : None or (3,) array_like
        A constant external wrench at A (N, N, N m) along the whole path (default none).
    d_alpha_allow, tau_max : float
        Limits of the maximum payload (rad; N, one for all or 5 in joint order).
    cond_max : float
        Singularity threshold on cond(J_a).
    check_columns, check_struts : bool
        Count a slider off its column, an active strut outside its telescopic range, as an
        invalid sample (default on; the metrics are computed there all the same).
    out : path, optional
        Parquet file for the table; partitions are written as they complete.
    resume : bool
        Reuse the partitions an interrupted sweep with the same settings wrote next to ``out``.
    partition_size : int, optional
        Designs per partition (default: about :data:`TARGET_SAMPLES` kernel samples).
    progress : None, True or callable(done, total)
        Progress over the partitions; ``True`` shows a tqdm bar.
    connect_timeout : float
        Seconds to reach a scheduler before giving up (``ConnectionError``).
    exact : bool
        Evaluate every design through the checked per-sample route (slower; for testing). A
        machine sweep always does.
    machine : Machine or path, optional
        The base machine of a sweep of the family's machines (a :class:`Machine` or a machine
        file); its designs run on the family's kernels (:mod:`pkmflex.design.machine_sweeps`)
        and the rows carry every design column (``struts``, the common parameters, each strut's
        fields; NaN for a strut a design lacks) and a metric column per joint of the machine.
        Not with ``base``.

    Returns
    -------
    pandas.DataFrame
        One row per design and case, in design order, cases in the order given; units in
        ``df.attrs["units"]``.
    """
    pd = optional.require("pandas", "a sweep", extra="sweep")
    if engine not in ENGINES:
        raise ValueError(f"engine must be one of {ENGINES}, got {shown(engine)}")
    chosen = mt.resolve(metrics)
    metric_names = tuple(m.name for m in chosen)
    if machine is not None:
        if base is not None:
            raise ValueError(
                "give base (a Parameters set, for the paper's machine) or machine, not both"
            )
        if not isinstance(machine, Machine):
            machine = load_machine(machine)
        table = machine_design_table(designs, machine)
        cases = (machine_sweeps.ALL,) if cases is None else cases
        run, joints = machine_sweeps.run_partition, machine.joints
        column_units = machine_sweeps.units(machine.n_struts, metrics)
    else:
        table = design_table(designs, base)
        cases = ("none", "one", "two") if cases is None else cases
        run, joints, column_units = run_partition, JOINTS, units()
    cases = tuple(cases) if not isinstance(cases, str) else (cases,)
    if not cases:
        raise ValueError("cases is empty: give at least one case")
    if machine is not None:
        machine_sweeps.check_cases(table, cases)
    else:
        for c in cases:
            mt.case_actuators(c)  # refuse bad cases before any work

    lim = distributions.tau_limits(tau_max, joints)
    allow = float(d_alpha_allow)
    if not (math.isfinite(allow) and allow > 0):
        raise ValueError(
            f"d_alpha_allow must be a positive finite angle (rad), got {shown(d_alpha_allow)}"
        )
    limits = Limits(
        allow, tuple(lim.tolist()), float(cond_max), bool(check_columns), bool(check_struts)
    )
    path = _path_of(trajectory, f_ext)
    bounds = partition_bounds(len(table), len(cases), path.n, partition_size)
    store = None
    if out is not None:
        digest = _spec_digest(table, cases, path, limits, metric_names, bounds)
        store = _Store(out, digest, len(bounds), resume)
    results = {}
    if store is not None:
        for k in range(len(bounds)):
            if store.done(k):
                results[k] = store.read(k)
    todo = [k for k in range(len(bounds)) if k not in results]
    step, close = _progress(progress, len(bounds))
    args = (cases, path, limits, chosen, exact)
    try:
        step(len(results))
        if engine == "local":
            for k in todo:
                lo, hi = bounds[k]
                results[k] = run(table.part(lo, hi), lo, *args)
                if store is not None:
                    store.write(k, results[k])
                step(len(results))
        else:
            _run_dask(
                run,
                table,
                bounds,
                todo,
                args,
                results,
                store,
                step,
                scheduler,
                n_workers,
                connect_timeout,
            )
    finally:
        close()
    cols = {
        name: np.concatenate([results[k][name] for k in range(len(bounds))]) for name in results[0]
    }
    df = pd.DataFrame(cols)
    df.attrs["units"] = {c: u for c, u in column_units.items() if c in df.columns}
    df.attrs["varied"] = list(table.varied)
    if store is not None:
        store.finish(df)
    return df


def _client(scheduler, n_workers, connect_timeout):
    """(client, cluster to close or None, client to close or None)."""
    distributed = optional.require("dask.distributed", "the Dask engine", extra="sweep")
    Client, LocalCluster = distributed.Client, distributed.LocalCluster
    if isinstance(scheduler, Client):
        return scheduler, None, None
    if scheduler is None:
        workers = n_workers or os.cpu_count() or 1
        cluster = LocalCluster(
            n_workers=int(workers), threads_per_worker=1, processes=True, dashboard_address=None
        )
        return Client(cluster), cluster, None
    if not isinstance(scheduler, str):
        raise TypeError(
            "scheduler must be None, an address such as 'tcp://host:8786' or a "
            f"dask.distributed.Client, got {type(scheduler).__name__}"
        )
    try:
        client = Client(scheduler, timeout=f"{float(connect_timeout)}s")
    except (OSError, TimeoutError) as exc:
        raise ConnectionError(
            f"cannot reach the Dask scheduler at {scheduler} within "
            f"{float(connect_timeout):g} s ({type(exc).__name__}: "
            f"{' '.join(str(exc).split())[:200]})"
        ) from None
    return client, None, client


def _run_dask(
    run, table, bounds, todo, args, results, store, step, scheduler, n_workers, connect_timeout
):
    from dask.distributed import as_completed

    client, cluster, owned = _client(scheduler, n_workers, connect_timeout)
    try:
        cases, path, limits, chosen, exact = args
        shared = client.scatter(path, broadcast=True)
        futures = {}
        for k in todo:
            lo, hi = bounds[k]
            f = client.submit(
                run,
                table.part(lo, hi),
                lo,
                cases,
                shared,
                limits,
                chosen,
                exact,
                retries=3,
                pure=False,
            )
            futures[f] = k
        for f in as_completed(list(futures)):
            k = futures[f]
            results[k] = f.result()
            if store is not None:
                store.write(k, results[k])
            step(len(results))
    finally:
        if owned is not None:
            owned.close()
        if cluster is not None:
            client.close()
            cluster.close()


def summary(df) -> list:
    """A few lines describing a sweep's table in numbers (for the command line): rows per
    status, and per case among the designs with status ok the one of least max |d_alpha| (with
    its peak force and payload where the table has them) and, with the ``frequencies``
    metric, the one whose lowest natural frequency along the path is highest."""
    lines = [f"{len(df)} rows ({df.design.nunique()} designs x {df.case.nunique()} cases)"]
    counts = df.status.where(~df.status.str.startswith("invalid design"), "invalid design")
    lines.append("status: " + ", ".join(f"{k} {v}" for k, v in counts.value_counts().items()))
    given = df.attrs.get("varied", PARAMETER_NAMES)
    varied = [n for n in given if n in df.columns and df[n].nunique(dropna=False) > 1]

    def where(row):
        params = ", ".join(
            f"{n} = {_shown(row[n])}" for n in varied if _shown(row[n]) not in ("", "nan")
        )
        return f"design {row.design} ({params})"

    for case in dict.fromkeys(df.case):
        ok = df[(df.case == case) & (df.status == "ok")]
        if ok.empty:
            lines.append(f"{case}: no design with status ok")
            continue
        if "max_abs_d_alpha" in ok and ok.max_abs_d_alpha.notna().any():
            best = ok.loc[ok.max_abs_d_alpha.idxmin()]
            extra = ""
            if "peak_tau" in ok:
                extra += f"; peak |tau| {best.peak_tau:.6g} N"
            if "min_max_payload" in ok:
                extra += f", min payload +X {best.min_max_payload:.6g} N"
            lines.append(
                f"{case}: least max |d_alpha| {best.max_abs_d_alpha * 1e6:.4g} urad at "
                f"{where(best)}{extra}"
            )
        if "min_lowest_hz" in ok and ok.min_lowest_hz.notna().any():
            best = ok.loc[ok.min_lowest_hz.idxmax()]
            lines.append(
                f"{case}: highest lowest natural frequency along the path "
                f"{best.min_lowest_hz:.4g} Hz at {where(best)}"
            )
    return lines


def _shown(v) -> str:
    return v if isinstance(v, str) else f"{v:.4g}"
