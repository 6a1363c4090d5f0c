"""Result files: CSV, Parquet and npz, written at once or in pieces, and streamed simulations.

Truths: the arrays written (every number must read back bit for bit), and the in-memory
simulation and maximum payload (a streamed run must write exactly their samples).
"""

import numpy as np
import pytest
from reference import parameter_sets

import pkmflex as pf
from pkmflex.engine import batches, memory
from pkmflex.io import tables
from pkmflex.model import errors
from pkmflex.motion import streaming

pytestmark = pytest.mark.filterwarnings("ignore::pkmflex.PkmflexWarning")

FORMATS = [
    "csv",
    "npz",
    pytest.param(
        "parquet",
        marks=pytest.mark.skipif(tables._pyarrow() is None, reason="pyarrow is not installed"),
    ),
]


def awkward_columns(n=1000, seed=5):
    rng = np.random.default_rng(seed)
    x = rng.normal(size=n) * 10.0 ** rng.integers(-300, 300, n)
    x[:6] = [0.0, -0.0, 1 / 3, 5e-324, 1.7976931348623157e308, 0.1]
    return {
        "t [s]": np.arange(n) * 0.1,
        "x [m/s^2]": x,
        "binding": np.array(["q1", "d_alpha", "none", "l3"] * (n // 4)),
    }


@pytest.mark.parametrize("fmt", FORMATS)
def test_every_number_reads_back_bit_for_bit(tmp_path, fmt):
    cols = awkward_columns()
    path = tmp_path / f"table.{fmt}"
    tables.write(path, cols, piece=77)
    back = tables.read(path)
    assert list(back) == list(cols)
    for k, v in cols.items():
        if v.dtype.kind == "f":
            assert np.array_equal(back[k].view(np.int64), v.view(np.int64)), k  # -0.0 too
        else:
            assert back[k].tolist() == v.tolist()


def test_the_standard_library_writer_gives_the_same_values(tmp_path, monkeypatch):
    cols = awkward_columns(200)
    tables.write(tmp_path / "arrow.csv", cols)
    monkeypatch.setattr(tables, "_pyarrow", lambda: None)
    tables.write(tmp_path / "plain.csv", cols)
    a, b = tables.read(tmp_path / "arrow.csv"), tables.read(tmp_path / "plain.csv")
    for k in cols:
        assert np.array_equal(a[k], b[k])


def test_format_from_the_extension_and_refusals(tmp_path):
    assert tables.format_of("a.CSV") == "csv" and tables.format_of("a.pq") == "parquet"
    assert tables.format_of("a") == "csv" and tables.format_of("a.txt", "npz") == "npz"
    with pytest.raises(ValueError, match="unknown extension '.xlsx'"):
        tables.format_of("a.xlsx")
    with pytest.raises(ValueError, match="unknown format"):
        tables.format_of("a.csv", "hdf5")
    with pytest.raises(FileNotFoundError):
        tables.TableWriter(tmp_path / "no" / "such.csv")
    with tables.TableWriter(tmp_path / "x.npz") as w:
        w.write({"a [m]": np.zeros(3)})
        with pytest.raises(ValueError, match="columns of the first"):
            w.write({"b [m]": np.zeros(3)})


def test_a_format_that_contradicts_the_extension_is_refused():
    with pytest.raises(ValueError, match=r"x.csv: the extension .csv is csv, but the format"):
        tables.format_of("x.csv", "parquet")
    with pytest.raises(ValueError, match="extension .pq is parquet"):
        tables.format_of("x.pq", "npz")
    assert tables.format_of("x.PARQUET", "parquet") == "parquet"


@pytest.mark.parametrize("fmt", ["csv", "npz"])
def test_the_final_name_appears_only_when_the_table_is_complete(tmp_path, fmt):
    path = tmp_path / f"t.{fmt}"
    with tables.TableWriter(path) as w:
        w.write({"a [m]": np.arange(4.0)})
        w.write({"a [m]": np.arange(4.0, 7.0)})
        assert not path.exists()
        hidden = [p.name for p in tmp_path.iterdir()]
        assert hidden and all(n.startswith(".t.") for n in hidden), hidden
    assert [p.name for p in tmp_path.iterdir()] == [path.name]
    assert np.array_equal(tables.read(path)["a [m]"], np.arange(7.0))


def test_a_failed_write_leaves_no_partial_file(tmp_path):
    path = tmp_path / "part.npz"
    with pytest.raises(RuntimeError):
        with tables.TableWriter(path) as w:
            w.write({"a [m]": np.zeros(5)})
            raise RuntimeError("interrupted")
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("name", parameter_sets.SETS)
@pytest.mark.parametrize("fmt", FORMATS)
def test_a_streamed_run_writes_the_in_memory_samples(tmp_path, name, fmt):
    robot = pf.Manipulator(parameter_sets.SETS[name], actuators=("q1", "q2", "l1", "l2"))
    motion = pf.motion.trajectory.line_motion((-0.35, 0.45, -0.2), (0.3, 0.55, 0.25))
    n = 2001
    limits = {"d_alpha_allow": 1e-4, "tau_max": 1e4, "direction": -1}
    path = tmp_path / f"run.{fmt}"
    run = streaming.stream_simulation(
        robot,
        motion,
        n,
        path=path,
        f_ext=[-500.0, 0.0, 0.0],
        at="centre",
        payload=limits,
        piece=333,
    )
    res = pf.simulate(robot, motion.trajectory(n), f_ext=[-500.0, 0.0, 0.0], at="centre")
    pay = res.max_payload(at="centre", **limits)
    back = tables.read(path)
    for k, v in res.columns(pay).items():
        assert np.array_equal(back[k], v), k
    assert run.max_abs_d_alpha == np.abs(res.d_alpha).max()
    assert run.argmax_d_alpha == int(np.argmax(np.abs(res.d_alpha)))
    np.testing.assert_array_equal(run.max_abs_tau, np.abs(res.tau).max(axis=0))
    assert run.payload_min == pay.fx_max.min()
    assert run.payload_mean == pytest.approx(pay.fx_max.mean(), rel=1e-13)
    assert sum(run.binding.values()) == n and run.outside_validity == 0


def test_stream_progress_counts_every_sample_and_errors_are_numbered_in_the_whole_run(tmp_path):
    robot = pf.Manipulator.paper_case("one")
    calls = []
    streaming.stream_simulation(
        robot,
        pf.paper_trajectory(n=1000),
        path=tmp_path / "a.csv",
        piece=300,
        progress=lambda d, t: calls.append((d, t)),
    )
    assert calls == [(300, 1000), (600, 1000), (900, 1000), (1000, 1000)]
    far = pf.motion.trajectory.line_motion((0.0, 0.4, 0.0), (1.6, 0.4, 0.0))
    x = far.trajectory(1001).p[:, 0]
    first = int(np.argmax(np.abs(x + 0.585) >= 1.15))  # |x - c1| >= L1
    assert first > 300
    path = tmp_path / "far.csv"
    with pytest.raises(ValueError, match=f"invalid pose at sample {first} ") as exc:
        streaming.stream_simulation(robot, far, 1001, path=path, piece=300)
    assert exc.value.index == first and not path.exists()


def test_a_streamed_run_outside_validity_warns_once_with_the_count():
    robot = pf.Manipulator(pf.Parameters.paper().replace(E0=2.1e-11), actuators=("q1", "q2", "l2"))
    with pytest.warns(errors.ValidityWarning, match="101 of 101 samples") as record:
        run = streaming.stream_simulation(robot, pf.paper_trajectory(n=101), piece=40, payload={})
    assert len([w for w in record if issubclass(w.category, errors.ValidityWarning)]) == 1
    assert run.outside_validity == 101 and run.max_abs_d_alpha > 1e10


def test_the_chunk_loop_and_the_pieces_agree_when_both_split(tmp_path, monkeypatch):
    monkeypatch.setattr(batches, "CHUNK", 64)
    robot = pf.Manipulator.paper_case("two")
    tr = pf.paper_trajectory(n=500)
    streaming.stream_simulation(robot, tr, path=tmp_path / "s.npz", piece=100)
    back = tables.read(tmp_path / "s.npz")
    np.testing.assert_array_equal(back["d_alpha [rad]"], pf.simulate(robot, tr).d_alpha)


def test_a_run_that_would_not_fit_on_the_disk_is_refused_before_writing(tmp_path, monkeypatch):
    """Truth: the estimate by hand from the columns a small run wrote (read back): 25
    characters for each number of a CSV row, 9 for each label."""
    import shutil as _shutil

    robot = pf.Manipulator.paper_case("two")
    motion = pf.motion.trajectory.line_motion((-0.35, 0.45, -0.2), (0.3, 0.55, 0.25))
    small = tmp_path / "small" / "s.csv"
    small.parent.mkdir()
    streaming.stream_simulation(robot, motion, 100, path=small, payload={})
    cols = tables.read(small)
    numbers = sum(v.dtype.kind == "f" for v in cols.values())
    labels = len(cols) - numbers
    out = tmp_path / "out"
    out.mkdir()
    usage = _shutil.disk_usage(out)
    monkeypatch.setattr(
        tables.shutil, "disk_usage", lambda p: type(usage)(usage.total, usage.used, 10**6)
    )
    path = out / "big.csv"
    with pytest.raises(errors.DiskBudgetError) as exc:
        streaming.stream_simulation(robot, motion, 200_000, path=path, payload={}, piece=1000)
    text = str(exc.value)
    need = 200_000 * (25 * numbers + 9 * labels)
    # an estimate from above: the small run's own bytes a row, as many rows, fit in it
    assert small.stat().st_size / 100 * 200_000 <= need
    assert f"{path}: 2e+05 rows of {len(cols)} columns in csv" in text, text
    assert f"would need about {memory.human(need)} of disk" in text, text
    assert "more than the 1.0 MB free there" in text
    assert list(out.iterdir()) == []


def test_more_samples_than_a_run_can_index_are_refused():
    robot = pf.Manipulator.paper_case("two")
    motion = pf.motion.trajectory.line_motion((-0.35, 0.45, -0.2), (0.3, 0.55, 0.25))
    with pytest.raises(ValueError, match=r"n = 1e\+30 samples is more than a run can index"):
        streaming.stream_simulation(robot, motion, 10**30)
