"""Design sweeps on a Dask LocalCluster (worker processes): the same table as the local engine,
a worker killed mid-sweep, and an unreachable scheduler."""

import os
import signal
import socket
import time

import numpy as np
import pytest

import pkmflex as pf

pytest.importorskip("pandas")
pytest.importorskip("pyarrow")
distributed = pytest.importorskip("dask.distributed")

from test_sweep import assert_same_table  # noqa: E402

GRID = {"L1": np.linspace(1.0, 1.3, 5), "d": np.linspace(1.0, 1.25, 4)}


@pytest.fixture(scope="module")
def client():
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    )
    c = distributed.Client(cluster)
    try:
        yield c
    finally:
        c.close()
        cluster.close()


@pytest.fixture(scope="module")
def traj():
    return pf.line_trajectory([-0.4, 0.4, -0.3], [0.4, 0.45, 0.3], n=301)


def test_dask_gives_the_local_table(client, traj, tmp_path):
    local = pf.sweep(GRID, trajectory=traj)
    seen = []
    remote = pf.sweep(
        GRID,
        trajectory=traj,
        engine="dask",
        scheduler=client,
        partition_size=3,
        out=tmp_path / "s.parquet",
        progress=lambda d, t: seen.append((d, t)),
    )
    assert_same_table(remote, local, rtol=0)
    assert seen[-1] == (7, 7)
    assert_same_table(pf.design.sweeps.read_parquet(tmp_path / "s.parquet"), local, rtol=0)


def test_dask_gives_the_local_table_of_a_machine_sweep(client, traj):
    """Machines of the family travel to the workers (the design table holds Machine objects)."""
    base = pf.Machine.build(
        [
            pf.Strut("slider1"),
            pf.Strut("slider2"),
            pf.Strut("base", at=(0.0, 3.0)),
            pf.Strut("base", at=(0.3, 2.4), platform=(0.1, 0.2), l_upper=1.5, l_lower=1.0),
        ]
    )
    grid = {"struts": [3, 4], "strut4.at_x": [-0.3, 0.0, 0.3]}
    local = pf.sweep(grid, machine=base, trajectory=traj)
    remote = pf.sweep(
        grid, machine=base, trajectory=traj, engine="dask", scheduler=client, partition_size=2
    )
    assert len(remote) == 6 and remote.max_abs_d_alpha.notna().all()
    assert_same_table(remote, local, rtol=0)


def test_an_address_is_a_cluster(client, traj):
    local = pf.sweep(GRID, cases=("one",), trajectory=traj)
    remote = pf.sweep(
        GRID,
        cases=("one",),
        trajectory=traj,
        engine="dask",
        scheduler=client.scheduler.address,
        partition_size=4,
    )
    assert_same_table(remote, local, rtol=0)


def test_a_worker_killed_mid_sweep_loses_no_row(client, traj):
    """One worker is killed (SIGKILL) after the first partition arrives; its tasks are run again
    elsewhere and every row is there exactly once, as the local engine computes it."""

    def slow(ctx):  # keeps each task busy long enough to be killed
        time.sleep(0.02)
        return {"slow": float(ctx.params.L1)}

    pf.register_metric("test_slow", {"slow": "m"}, slow, replace=True)
    try:
        pids = client.run(os.getpid)
        killed = []

        def kill_one(done, total):
            if done >= 1 and not killed:
                addr, pid = sorted(pids.items())[0]
                os.kill(pid, signal.SIGKILL)
                killed.append(pid)

        metrics = ("deformation", "payload", "test_slow")
        remote = pf.sweep(
            GRID,
            trajectory=traj,
            metrics=metrics,
            engine="dask",
            scheduler=client,
            partition_size=1,
            progress=kill_one,
        )
        local = pf.sweep(GRID, trajectory=traj, metrics=metrics)
    finally:
        pf.METRICS.pop("test_slow")
    assert killed
    assert len(remote) == 20 * 3
    assert not remote.duplicated(["design", "case"]).any()
    assert_same_table(remote, local, rtol=0)
    np.testing.assert_array_equal(remote.slow, remote.L1)
    client.wait_for_workers(2, timeout=60)
    assert killed[0] not in client.run(os.getpid).values()


def test_an_unreachable_scheduler_fails_within_seconds(traj):
    with socket.socket() as s:  # a free local port: nothing listens there
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
    t0 = time.perf_counter()
    with pytest.raises(
        ConnectionError,
        match=f"cannot reach the Dask scheduler at tcp://127.0.0.1:{port} within 2 s",
    ):
        pf.sweep(
            GRID,
            trajectory=traj,
            engine="dask",
            scheduler=f"tcp://127.0.0.1:{port}",
            connect_timeout=2.0,
        )
    assert time.perf_counter() - t0 < 10.0
    with pytest.raises(TypeError, match="scheduler must be"):
        pf.sweep(GRID, trajectory=traj, engine="dask", scheduler=8786)
