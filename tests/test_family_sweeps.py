"""Sweeps of the family's machines (issue: the family, part 2): a row of a four-strut machine
against point calls of the core API with the payload solved by hand, the strut count, anchors
and platform points as design variables, and the refusals of a bad design table."""

import math

import numpy as np
import pytest

import pkmflex as pf
from pkmflex.cli import main
from pkmflex.model.machines import Machine, Strut

pytest.importorskip("pandas")
pytest.importorskip("pyarrow")

FOUR = Machine.build(
    [
        Strut("slider1"),
        Strut("slider2"),
        Strut("base", at=(0.0, 3.0), l_upper=2.0, l_lower=1.0),
        Strut("base", at=(0.3, 2.4), platform=(0.1, 0.2), l_upper=1.5, l_lower=1.0),
    ],
    name="four",
)
PATH = pf.paper_trajectory(n=101)
TAU_MAX, ALLOW = 9000.0, 1e-4


def _payload_by_hand(value, slope, limit):
    """Largest F >= 0 with |value + F slope| <= limit, per sample (0 if exceeded at F = 0)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        up = np.where(slope > 0, (limit - value) / slope, np.inf)
        down = np.where(slope < 0, (-limit - value) / slope, np.inf)
    bound = np.minimum(up, down)
    return np.where(np.abs(value) > limit, 0.0, bound)


def _truth(machine, actuators, direction):
    """The row's metrics from batched point calls: strut lengths by the inverse kinematics, the
    forces and d_alpha at no load and at a unit force at A (both affine in it)."""
    robot = pf.Manipulator(machine=machine, actuators=actuators)
    p, pd, pdd = PATH.p, PATH.pdot, PATH.pddot
    unit = np.array([direction, 0.0, 0.0])
    t0 = robot.actuator_forces(p, pd, pdd)
    t1 = robot.actuator_forces(p, pd, pdd, f_ext=unit)
    d0 = robot.deformation(p, pd, pdd).d_alpha
    d1 = robot.deformation(p, pd, pdd, f_ext=unit).d_alpha
    bounds = [_payload_by_hand(d0, d1 - d0, ALLOW)]
    for j in np.flatnonzero(robot.active):
        bounds.append(_payload_by_hand(t0[:, j], t1[:, j] - t0[:, j], TAU_MAX))
    payload = np.min(bounds, axis=0)
    q = robot.inverse_kinematics(p).q
    return robot, t0, d0, payload, q


def test_a_sweep_row_of_a_four_strut_machine_is_the_point_calls_of_the_core_api():
    acts = ("q1", "q2", "l2", "l3", "l4")
    df = pf.sweep(
        [{}],
        cases=["all", acts],
        trajectory=PATH,
        machine=FOUR,
        tau_max=TAU_MAX,
        d_alpha_allow=ALLOW,
        check_columns=False,
        check_struts=False,
    )
    assert list(df.case) == ["all", "q1,q2,l2,l3,l4"]
    for (_, row), case in zip(df.iterrows(), (FOUR.joints, acts)):
        robot, tau, d_alpha, payload, q = _truth(FOUR, case, +1)
        assert row.status == "ok" and row.n_invalid == 0 and row.n_samples == 101
        assert row.max_abs_d_alpha == pytest.approx(np.max(np.abs(d_alpha)), rel=1e-10)
        for j, name in enumerate(robot.joints):
            col = row[f"max_abs_tau_{name}"]
            if name in case:
                assert col == pytest.approx(np.max(np.abs(tau[:, j])), rel=1e-10)
            else:
                assert math.isnan(col)
        assert row.peak_tau == pytest.approx(np.max(np.abs(tau[:, robot.active > 0])), rel=1e-10)
        assert row.min_max_payload == pytest.approx(payload.min(), rel=1e-8)
        assert row.mean_max_payload == pytest.approx(payload.mean(), rel=1e-8)
        minus = _truth(FOUR, case, -1)[3]
        assert row.min_max_payload_minus_x == pytest.approx(minus.min(), rel=1e-8)
        assert row.l4_min == pytest.approx(q[:, 5].min(), rel=1e-13)
        assert row.l4_max == pytest.approx(q[:, 5].max(), rel=1e-13)
        assert row.q2_stroke == pytest.approx(np.ptp(q[:, 1]), rel=1e-12)
        assert row["strut4.at_x"] == 0.3 and row["strut4.anchor"] == "base"
    assert math.isnan(df.l1_min.iloc[1])  # l1 not actuated in the second case


def test_strut_count_anchor_and_platform_point_are_design_variables():
    """Each design's row is the sweep of the machine built by hand."""
    grid = {
        "struts": [3, 4],
        "strut4.anchor": ["base", "slider2"],
        "strut4.platform_x": [-0.1, 0.1],
    }
    df = pf.sweep(grid, trajectory=PATH, machine=FOUR, check_struts=False)
    assert len(df) == 8 and list(df.struts) == [3] * 4 + [4] * 4
    three = df[df.struts == 3]
    assert three["strut4.anchor"].eq("").all() and three["strut4.at_x"].isna().all()
    assert three.max_abs_tau_l4.isna().all() and three.l4_min.isna().all()
    assert (three.actuators == "q1,q2,l1,l2,l3").all()
    for _, row in df[df.struts == 4].iterrows():
        s4 = Strut(
            row["strut4.anchor"],
            at=(0.3, 2.4),
            platform=(row["strut4.platform_x"], 0.2),
            l_upper=1.5,
            l_lower=1.0,
        )
        machine = Machine.build(FOUR.struts[:3] + (s4,), name="four")
        want = pf.sweep([{}], trajectory=PATH, machine=machine, check_struts=False).iloc[0]
        assert row.max_abs_d_alpha == want.max_abs_d_alpha
        assert row.max_abs_tau_l4 == want.max_abs_tau_l4
        assert row.l4_min == want.l4_min
    by_hand = pf.sweep([{}], trajectory=PATH, machine=Machine.build(FOUR.struts[:3]))
    assert df.max_abs_d_alpha.iloc[0] == by_hand.max_abs_d_alpha.iloc[0]
    # the slider anchor keeps the offset at = (0.3, 2.4) from D_2: strut 4 is then far longer
    on_slider = df[(df.struts == 4) & (df["strut4.anchor"] == "slider2")]
    on_base = df[(df.struts == 4) & (df["strut4.anchor"] == "base")]
    assert (on_slider.l4_min.to_numpy() > on_base.l4_max.to_numpy()).all()


def test_a_design_that_is_no_machine_is_a_row():
    coincide = {"strut4.at_x": 0.0, "strut4.at_y": 3.0, "strut4.platform_x": 0.0}
    coincide["strut4.platform_y"] = FOUR.common["l0"]
    df = pf.sweep([{}, coincide], trajectory=PATH, machine=FOUR)
    assert df.status.iloc[0] != df.status.iloc[1]
    assert df.status.iloc[1].startswith("invalid design: strut 4 coincides with strut 3")
    assert df.n_invalid.iloc[1] == 101 and math.isnan(df.max_abs_d_alpha.iloc[1])
    assert df["strut4.at_y"].iloc[1] == 3.0


@pytest.mark.parametrize(
    "designs, cases, message",
    [
        (
            {"strut5.at_x": [0.0, 0.1]},
            None,
            "names strut 5 .strut5.at_x., but machine 'four' has 4",
        ),
        ({"struts": [3, 5]}, None, "struts = 5; a design keeps 1 to 4"),
        ({"strut4.anchor": ["slider1", "wall"]}, None, "'wall' is not an anchor kind; choose"),
        ({"strut4.at": [0.0]}, None, "unknown design variable 'strut4.at'"),
        ({"struts": [3, 4]}, [("q1", "q2", "l2", "l4")], "names l4, which design 0 .3 struts."),
        ({"struts": [4]}, ["two"], "case 'two' is a case of the paper's machine"),
        ({"struts": [2.5]}, None, "struts = 2.5; a design keeps 1 to 4"),
    ],
)
def test_a_bad_design_table_is_refused_before_any_work(tmp_path, designs, cases, message):
    out = tmp_path / "s.parquet"
    with pytest.raises(ValueError, match=message):
        pf.sweep(designs, cases=cases, trajectory=PATH, machine=FOUR, out=out)
    assert list(tmp_path.iterdir()) == []


def test_a_machine_sweep_takes_no_parameter_set():
    with pytest.raises(ValueError, match="give base .* or machine, not both"):
        pf.sweep({"struts": [3]}, machine=FOUR, base=pf.Parameters.paper())


def test_the_command_line_sweeps_a_machine_file_and_refuses_in_one_line(tmp_path, capsys):
    path = tmp_path / "four.toml"
    path.write_text(FOUR.to_toml())
    out = tmp_path / "s.parquet"
    common = ["sweep", "--machine", str(path), "--out", str(out), "-n", "51"]
    for extra, message in [
        (["--grid", "strut5.at_x=0:1:2"], "names strut 5"),
        (["--grid", "strut4.anchor=slider1,wall"], "'wall' is not an anchor kind"),
        (["--grid", "struts=3,4", "--params", str(path)], "drop --params"),
        (["--grid", "struts=3,4", "--cases", "q1,q2,l2,l4"], "which design 0 (3 struts) lacks"),
    ]:
        assert main(common + extra) == 2
        err = capsys.readouterr().err.strip()
        assert err.count("\n") == 0 and message in err, err
        assert not out.exists() and not list(tmp_path.glob("*.parts"))
    assert main(common + ["--grid", "struts=3,4", "--cases", "all;q1,q2,l1,l2"]) == 0
    printed = capsys.readouterr().out
    assert "4 rows (2 designs x 2 cases)" in printed
    df = pf.design.sweeps.read_parquet(out)
    assert list(df.case) == ["all", "q1,q2,l1,l2"] * 2
    assert df.attrs["units"]["strut4.at_x"] == "m" and df.attrs["units"]["max_abs_tau_l4"] == "N"


def test_the_command_lines_actuator_set_is_one_case_of_the_papers_sweep(tmp_path, capsys):
    """``--cases q1,q2,l1,l3`` (the help's example) is one case, not four."""
    out = tmp_path / "p.parquet"
    assert main(["sweep", "--grid", "L1=1.0", "--cases", "q1,q2,l1,l3;one", "--out", str(out)]) == 0
    capsys.readouterr()
    df = pf.design.sweeps.read_parquet(out)
    assert list(df.case) == ["q1,q2,l1,l3", "one"]
    want = pf.sweep({"L1": [1.0]}, cases=[("q1", "q2", "l1", "l3")])
    assert df.max_abs_d_alpha.iloc[0] == want.max_abs_d_alpha.iloc[0]
