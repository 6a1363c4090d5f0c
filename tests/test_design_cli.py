"""The workspace and sweep commands and the design figures: files written, units, refusals."""

import json

import numpy as np
import pytest

import pkmflex as pf
from pkmflex import cli
from pkmflex.design import workspace
from pkmflex.plots import design_figures

pd = pytest.importorskip("pandas")
pytest.importorskip("pyarrow")
pytest.importorskip("matplotlib")


def test_workspace_command_writes_maps_data_and_figures(tmp_path, capsys):
    out = tmp_path / "ws"
    assert (
        cli.main(
            [
                "workspace",
                "--case",
                "two",
                "--alpha",
                "0.1",
                "--grid",
                "41x31",
                "--out",
                str(out),
                "--format",
                "both",
            ]
        )
        == 0
    )
    text = capsys.readouterr().out
    assert "grid 41 x 31 = 1271 points" in text and "strut out of telescopic range" in text
    with np.load(out / "ws.npz") as f:
        meta = json.loads(str(f["metadata"]))
        d_alpha = f["d_alpha"]
    assert meta["units"]["max_payload"] == "N" and meta["fixed"] == {"alpha [rad]": 0.1}
    x, y = workspace.default_axes(pf.Parameters.paper(), "xy", (41, 31))
    m = pf.workspace_map(pf.Manipulator.paper_case("two"), x, y, alpha=0.1)
    np.testing.assert_array_equal(d_alpha, m.d_alpha)
    assert len(pd.read_parquet(out / "ws.parquet")) == 1271
    for name in design_figures.MAPS:
        assert (out / f"ws_{name}.png").stat().st_size > 5000


def test_workspace_command_maps_distributions_and_stiffness(tmp_path, capsys):
    from pkmflex.stiffness import realistic_parameters

    out = tmp_path / "ws"
    argv = ["workspace", "--grid", "21x17", "--alpha", "0.1", "--out", str(out)]
    argv += ["--distributions", "min-deformation,min-max-force", "--stiffness", "realistic"]
    assert cli.main(argv) == 0
    text = capsys.readouterr().out
    assert "softest principal stiffness" in text and "min-deformation forces" in text
    x, y = workspace.default_axes(pf.Parameters.paper(), "xy", (21, 17))
    m = pf.workspace_map(
        pf.Manipulator.paper_case("two"),
        x,
        y,
        alpha=0.1,
        distributions=("min-deformation", "min-max-force"),
        stiffness=realistic_parameters(pf.Parameters.paper()),
    )
    with np.load(out / "ws.npz") as f:
        np.testing.assert_array_equal(f["d_alpha_min_deformation"], m.d_alpha_min_deformation)
        np.testing.assert_array_equal(f["k_min"], m.k_min)
    for name in design_figures.EXTRA_MAPS:
        if name not in ("d_alpha_weighted", "lowest_hz"):
            assert (out / f"ws_{name}.png").stat().st_size > 5000, name
    assert not (out / "ws_d_alpha_weighted.png").exists()
    assert not (out / "ws_lowest_hz.png").exists()  # not asked for


def test_workspace_command_in_the_plane_x_alpha(tmp_path):
    out = tmp_path / "xa"
    assert (
        cli.main(
            [
                "workspace",
                "--actuators",
                "q1,q2,l1,l2",
                "--plane",
                "x-alpha",
                "--y",
                "0.5",
                "--grid",
                "21x11",
                "--alpha-range",
                "-0.4:0.4",
                "--x-range",
                "-0.5:0.5",
                "--pdot",
                "0.5,0,0.1",
                "--no-figures",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    with np.load(out / "ws.npz") as f:
        np.testing.assert_array_equal(f["rows"], np.linspace(-0.4, 0.4, 11))
        np.testing.assert_array_equal(f["x"], np.linspace(-0.5, 0.5, 21))
        meta = json.loads(str(f["metadata"]))
    assert meta["plane"] == "x-alpha" and meta["motion"]["pdot"] == [0.5, 0.0, 0.1]
    assert not list(out.glob("*.png"))


def test_sweep_command_writes_the_table_and_plots(tmp_path, capsys):
    out = tmp_path / "s.parquet"
    assert (
        cli.main(
            [
                "sweep",
                "--grid",
                "L1=1.1:1.2:3",
                "--grid",
                "d=1.1,1.17",
                "--cases",
                "one,two",
                "-n",
                "201",
                "--out",
                str(out),
                "--plots",
                str(tmp_path / "plots"),
            ]
        )
        == 0
    )
    text = capsys.readouterr().out
    assert "12 rows (6 designs x 2 cases)" in text
    df = pf.design.sweeps.read_parquet(out)
    traj = pf.line_trajectory(pf.STUDY.start, pf.STUDY.end, n=201)
    want = pf.sweep(
        {"L1": np.linspace(1.1, 1.2, 3), "d": [1.1, 1.17]}, cases=("one", "two"), trajectory=traj
    )
    np.testing.assert_array_equal(df.max_abs_d_alpha, want.max_abs_d_alpha)
    assert df.attrs["units"]["min_max_payload"] == "N"
    assert (tmp_path / "plots" / "pareto.png").is_file()
    assert (tmp_path / "plots" / "sensitivity.png").is_file()


def test_sweep_command_reads_a_design_file(tmp_path):
    table = tmp_path / "d.csv"
    pd.DataFrame({"L1": [1.1, 1.2], "l31": [2.0, 2.2]}).to_csv(table, index=False)
    out = tmp_path / "s.parquet"
    assert (
        cli.main(
            ["sweep", "--designs", str(table), "--cases", "two", "-n", "101", "--out", str(out)]
        )
        == 0
    )
    df = pf.design.sweeps.read_parquet(out)
    assert list(df.l31) == [2.0, 2.2] and list(df.L1) == [1.1, 1.2]


@pytest.mark.parametrize(
    "argv, match",
    [
        (["sweep", "--grid", "L1=0.9:1.4:0", "--out", "x.parquet"], "count must be at least 1"),
        (["sweep", "--grid", "L1=0.9:1.4:-2", "--out", "x.parquet"], "count must be at least 1"),
        (["sweep", "--grid", "Lz=1", "--out", "x.parquet"], "unknown parameter name"),
        (["sweep", "--out", "x.parquet"], "give the designs"),
        (["sweep", "--grid", "L1=1", "--grid", "L1=2", "--out", "x.parquet"], "given twice"),
        (["sweep", "--grid", "L1=1", "--cases", "one,three", "--out", "x.parquet"], "a case is"),
        (["workspace", "--grid", "401", "--out", "x"], "a grid is NXxNY"),
        (["workspace", "--x-range", "1", "--out", "x"], "a range is LOW:HIGH"),
        (["workspace", "--x-range", "1:-1", "--out", "x"], "LOW < HIGH, got '1:-1'"),
        (["workspace", "--y-range", "0.5:0.5", "--out", "x"], "LOW < HIGH"),
        (["workspace", "--distributions", "min-norm", "--out", "x"], "distributions are"),
        (["workspace", "--stiffness", "soft", "--out", "x"], "invalid choice: 'soft'"),
    ],
)
def test_refusals_are_one_line_with_status_2(argv, match, capsys, monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)  # nothing may be left in the working directory either way
    assert cli.main(argv) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and err[0].startswith("pkmflex: error:") and match in err[0], err


def test_unreachable_scheduler_on_the_command_line(capsys, monkeypatch, tmp_path):
    monkeypatch.chdir(tmp_path)
    assert (
        cli.main(
            [
                "sweep",
                "--grid",
                "L1=1.1",
                "--engine",
                "dask",
                "--scheduler",
                "tcp://127.0.0.1:9",
                "-n",
                "21",
                "--out",
                "x.parquet",
            ]
        )
        == 2
    )
    err = capsys.readouterr().err
    assert "cannot reach the Dask scheduler at tcp://127.0.0.1:9" in err


def test_pareto_front_is_the_set_of_undominated_points():
    rng = np.random.default_rng(9)
    x, y = rng.random(300), rng.random(300)
    front = design_figures.pareto_front(x, y)
    for i in range(300):
        dominated = ((x <= x[i]) & (y <= y[i]) & ((x < x[i]) | (y < y[i]))).any()
        assert front[i] == (not dominated)
