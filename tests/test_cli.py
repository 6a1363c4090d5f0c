"""Command-line details: negative values, refused values, the study's defaults."""

import numpy as np
import pytest

import pkmflex as pf
from pkmflex import cli
from pkmflex.io import tables


def test_pose_options_accept_a_leading_minus(tmp_path):
    path = tmp_path / "s.csv"
    assert (
        cli.main(
            [
                "simulate",
                "--case",
                "one",
                "--start",
                "-0.3,0.5,0",
                "--end",
                "0.3,0.6,0.2",
                "-n",
                "51",
                "--out",
                str(path),
            ]
        )
        == 0
    )
    data = tables.read_csv(path)
    traj = pf.line_trajectory([-0.3, 0.5, 0.0], [0.3, 0.6, 0.2], n=51)
    np.testing.assert_array_equal(
        data["d_alpha [rad]"], pf.simulate(pf.Manipulator.paper_case("one"), traj).d_alpha
    )
    assert data["x [m]"][0] == -0.3


def test_negative_numbers_in_every_notation(tmp_path):
    """--fx -1e3, --fx -1000 and --fx=-1000.0 are one payload: the same CSV, bit for bit."""
    outs = []
    for k, value in enumerate(("-1e3", "-1000", "-1000.0", "-.1e4")):
        path = tmp_path / f"s{k}.csv"
        assert (
            cli.main(["simulate", "--case", "one", "-n", "21", "--fx", value, "--out", str(path)])
            == 0
        )
        outs.append(path.read_bytes())
    assert len(set(outs)) == 1
    data = tables.read_csv(tmp_path / "s0.csv")
    assert (data["Fx [N]"] == -1000.0).all()


def test_refused_values_get_one_line_and_status_2(capsys):
    for argv in (
        ["simulate", "--v-max", "-1"],
        ["simulate", "--fx", "nan"],
        ["simulate", "-n", "1"],
        ["simulate", "--start", "1,2"],
    ):
        assert cli.main(argv) == 2
        err = capsys.readouterr().err.strip().splitlines()
        assert len(err) == 1 and err[0].startswith("pkmflex: error:"), err


def test_study_defaults_are_the_cli_defaults():
    args = cli.build_parser().parse_args(["reproduce", "--out", "x"])
    s = pf.STUDY
    assert (
        args.n,
        args.v_max,
        args.a_max,
        args.j_max,
        args.fx,
        args.at,
        args.d_alpha_allow,
        args.tau_max,
    ) == (s.n, s.v_max, s.a_max, s.j_max, s.fx, s.at, s.d_alpha_allow, s.tau_max)
    assert (s.v_max, s.a_max, s.j_max, s.fx, s.d_alpha_allow, s.tau_max) == (
        1.2,
        10.0,
        100.0,
        2000.0,
        1e-4,
        1e4,
    )  # MODEL.md
    traj = pf.paper_trajectory(n=11)
    assert (traj.v_max, traj.a_max, traj.j_max) == (1.2, 10.0, 100.0)
    for bad in ({"v_max": 0.0}, {"n": 1}, {"at": "C"}, {"fx": float("inf")}):
        with pytest.raises(ValueError, match=next(iter(bad))):
            pf.PaperStudy(**bad)
