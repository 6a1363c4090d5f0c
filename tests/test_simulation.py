"""Simulation along a trajectory, the maximum payload, CSV output and the command line."""

import math
import subprocess
import sys
from types import SimpleNamespace

import numpy as np
import pytest
import ruckig  # noqa: F401  (test extra: a missing ruckig fails the run, it never skips)

import pkmflex as pf
from pkmflex import cli
from pkmflex.engine import batches
from pkmflex.forces import payload
from pkmflex.io import tables

N = 201
# changed parameter sets draw consistency warnings, which are not under test here
pytestmark = pytest.mark.filterwarnings("ignore::pkmflex.PkmflexWarning")


@pytest.fixture(scope="module")
def traj():
    return pf.paper_trajectory(n=N)


@pytest.fixture(scope="module")
def results(traj):
    return {
        case: pf.simulate(pf.Manipulator.paper_case(case), traj) for case in ("none", "one", "two")
    }


def wrench(robot, p, fx, at):
    """(Fx, 0, 0) at point ``at`` as a wrench about A, from MODEL.md's geometry (N, 3)."""
    frac = {"A": 0.0, "B": 1.0, "centre": 0.5}[at]
    ry = frac * robot.params.l0 * np.cos(p[:, 2])  # lever arm A -> point, Y component
    return np.column_stack([fx, np.zeros_like(fx), -ry * fx])


def limited(robot, res, fx, direction, at, allow, tau_max):
    """|d_alpha| / allow and |tau_j| / tau_max of the active j, evaluated directly (N, 1 + n_a)."""
    load = res.f_ext + wrench(robot, res.p, direction * fx, at)
    d = robot.deformation(res.p, res.pdot, res.pddot, load)
    act = robot.active > 0
    return np.column_stack([np.abs(d.d_alpha) / allow, np.abs(d.tau[:, act]) / tau_max[act]])


def test_simulate_matches_the_manipulator_sample_by_sample(traj, results):
    robot = results["one"].robot
    k = [0, 57, 133, N - 1]
    d = robot.deformation(traj.p[k], traj.pdot[k], traj.pddot[k])
    r = results["one"]
    assert r.tau[k] == pytest.approx(d.tau, rel=1e-14, abs=1e-10)
    assert r.d_alpha[k] == pytest.approx(d.d_alpha, rel=1e-14, abs=1e-20)
    assert r.t == pytest.approx(traj.t) and r.actuators == ("q1", "q2", "l1", "l2")
    assert r.tau.shape == (N, 5) and r.u.shape == (N, 3) and r.u_joint.shape == (N, 3)
    assert np.all(r.tau[:, 4] == 0.0)  # l3 inactive


@pytest.mark.parametrize(
    "case, at, direction, tau_max, expect",
    [
        ("one", "A", +1, 1e4, "q1"),
        ("two", "A", -1, 1e4, "q2"),
        ("one", "B", +1, 1e9, "d_alpha"),  # huge force limits: the deformation binds
        ("two", "centre", -1, 1e9, "d_alpha"),
        ("none", "B", +1, 1e9, "d_alpha"),
    ],
)
def test_at_the_maximum_payload_the_binding_limit_is_met(
    results, case, at, direction, tau_max, expect
):
    res = results[case]
    robot = res.robot
    allow = 1e-4
    pay = res.max_payload(d_alpha_allow=allow, tau_max=tau_max, direction=direction, at=at)
    assert np.all(pay.binding == expect)
    assert np.all(np.isfinite(pay.fx_max)) and np.all(pay.fx_max > 0)
    lim = np.full(5, float(tau_max))
    at_max = limited(robot, res, pay.fx_max, direction, at, allow, lim)
    names = ["d_alpha"] + [j for j in robot.actuators]
    col = names.index(expect)
    assert at_max[:, col] == pytest.approx(1.0, abs=1e-9)  # met to round-off
    assert np.all(at_max <= 1.0 + 1e-9)  # nothing else exceeded
    above = limited(robot, res, pay.fx_max * (1 + 1e-6), direction, at, allow, lim)
    assert np.all(above[:, col] > 1.0)  # just above: violated


def test_maximum_payload_agrees_with_a_bisection(results):
    # a search that does not rely on affinity, on a few instants
    res = results["two"]
    robot = res.robot
    k = [3, 90, 170]
    few = SimpleNamespace(p=res.p[k], pdot=res.pdot[k], pddot=res.pddot[k], f_ext=res.f_ext[k])
    lim = np.full(5, 1e4)
    pay = res.max_payload(direction=-1, at="centre")
    lo, hi = np.zeros(len(k)), np.full(len(k), 1e6)
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        ok = limited(robot, few, mid, -1, "centre", 1e-4, lim).max(axis=1) <= 1.0
        lo, hi = np.where(ok, mid, lo), np.where(ok, hi, mid)
    assert pay.fx_max[k] == pytest.approx(lo, rel=1e-9)


def test_a_limit_exceeded_without_payload_gives_zero(results):
    res = results["one"]
    tau_max = {"q1": 1e4, "q2": 1e4, "l1": 300.0, "l2": 1e4}
    pay = res.max_payload(tau_max=tau_max)
    over = np.abs(res.tau[:, 2]) > 300.0
    assert over.any() and (~over).any()
    assert np.all(pay.fx_max[over] == 0.0) and np.all(pay.binding[over] == "l1")
    assert np.all(pay.fx_max[~over] > 0.0)
    small = res.max_payload(d_alpha_allow=1e-7)  # |d_alpha| is above 0.1 urad almost always
    tiny = np.abs(res.d_alpha) > 1e-7
    assert np.all(small.fx_max[tiny] == 0.0) and np.all(small.binding[tiny] == "d_alpha")


def test_largest_load_closed_form_by_hand():
    offset = np.array([[1.0, -2.0], [0.5, 0.0], [3.0, 0.0], [0.0, 0.0]])
    slope = np.array([[1.0, 1.0], [-0.5, 0.0], [1.0, 1.0], [0.0, 0.0]])
    limit = np.array([2.0, 5.0])
    F, which = payload.largest_load(offset, slope, limit)
    # row 0: 1 + F <= 2 -> 1; -2 + F <= 5 -> 7.  row 1: |0.5 - 0.5 F| <= 2 -> F <= 5; other free.
    # row 2: |3| > 2 already.  row 3: nothing depends on F.
    assert F.tolist() == [1.0, 5.0, 0.0, math.inf]
    assert which[:3].tolist() == [0, 0, 0]


def test_unknown_point_and_bad_limits(results):
    res = results["one"]
    with pytest.raises(ValueError, match="point of application"):
        res.max_payload(at="C")
    with pytest.raises(ValueError, match="direction"):
        res.max_payload(direction=2)
    with pytest.raises(ValueError, match="d_alpha_allow"):
        res.max_payload(d_alpha_allow=-1.0)
    with pytest.raises(ValueError, match="tau_max"):
        res.max_payload(tau_max=[1.0, 2.0])
    with pytest.raises(ValueError, match="unknown actuator"):
        res.max_payload(tau_max={"q3": 1.0})


def test_payload_at_B_is_a_force_and_a_moment_about_A(traj):
    robot = pf.Manipulator.paper_case("two")
    res = pf.simulate(robot, traj, f_ext=[1500.0, 0.0, 0.0], at="B")
    alpha = traj.p[:, 2]
    # r = B - A = l0 (-sin a, cos a); Mz = r_x Fy - r_y Fx
    assert res.f_ext[:, 2] == pytest.approx(-robot.params.l0 * np.cos(alpha) * 1500.0, rel=1e-14)
    direct = robot.deformation(traj.p, traj.pdot, traj.pddot, res.f_ext)
    assert res.d_alpha == pytest.approx(direct.d_alpha, rel=1e-14, abs=1e-20)


def test_chunks_and_progress(monkeypatch, traj, results):
    calls = []
    monkeypatch.setattr(batches, "CHUNK", 50)
    monkeypatch.setattr(batches, "ROW_CHUNK_FACTOR", 1)  # chunks of 50 for the row kernels too
    res = pf.simulate(
        results["two"].robot, traj, progress=lambda done, total: calls.append((done, total))
    )
    assert calls == [(50, N), (100, N), (150, N), (200, N), (N, N)]
    assert np.array_equal(res.tau, results["two"].tau)
    assert np.array_equal(res.d_alpha, results["two"].d_alpha)


def test_an_unreachable_sample_is_named_across_chunks(monkeypatch):
    monkeypatch.setattr(batches, "CHUNK", 50)
    tr = pf.line_trajectory((0.0, 0.4, 0.0), (1.6, 0.4, 0.0), n=N)
    x = tr.p[:, 0]
    par = pf.Parameters.paper()
    first = int(np.argmax(np.abs(x + par.d / 2) >= par.L1))  # |x - c1| >= L1, c1 = -d/2
    assert first > 50
    with pytest.raises(ValueError, match=f"sample {first} "):
        pf.simulate(pf.Manipulator.paper_case("one"), tr)


def test_csv_round_trip(tmp_path, results):
    res = results["two"]
    pay = res.max_payload(tau_max=1e9, at="B")
    path = tmp_path / "two.csv"
    res.to_csv(path, pay)
    back = tables.read_csv(path)
    assert np.array_equal(back["t [s]"], res.t)
    assert np.array_equal(back["alpha [rad]"], res.p[:, 2])
    assert np.array_equal(back["yddot [m/s^2]"], res.pddot[:, 1])
    for j, joint in enumerate(("q1", "q2", "l1", "l2", "l3")):
        assert np.array_equal(back[f"tau_{joint} [N]"], res.tau[:, j])
    assert np.array_equal(back["d_alpha [rad]"], res.d_alpha)
    assert np.array_equal(back["uJ3 [m]"], res.u_joint[:, 2])
    assert np.array_equal(back["fx_max [N]"], pay.fx_max)
    assert back["binding"].tolist() == pay.binding.tolist()
    assert len(path.read_text().splitlines()) == N + 1


# -- the command line --------------------------------------------------------------------------
def test_reproduce_writes_figures_data_and_summary(tmp_path, capsys):
    out = tmp_path / "out"
    assert cli.main(["reproduce", "--out", str(out)]) == 0
    for k in range(2, 9):
        png = out / f"fig{k}.png"
        assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        data = tables.read_csv(out / f"fig{k}.csv")
        assert data["t [s]"].shape == (1001,)
    bindings = set(tables.read_csv(out / "fig6.csv")["binding_one_+X"])
    assert bindings <= {"d_alpha", "q1", "q2", "l1", "l2"}
    summary = tables.read_csv(out / "summary.csv")
    assert summary["case"].tolist() == ["none", "one", "two"]
    printed = capsys.readouterr().out
    assert (out / "summary.md").read_text() in printed
    assert "| one | q1,q2,l1,l2 |" in printed and "Conclusion" in printed
    # the summary agrees with the per-case simulation CSV it was computed from
    sim = tables.read_csv(out / "simulation_two_no_payload.csv")
    assert summary["max_abs_d_alpha_no_payload [rad]"][2] == np.abs(sim["d_alpha [rad]"]).max()
    assert (
        summary["payload_min_+X [N]"][1]
        == tables.read_csv(out / "simulation_one_no_payload.csv")["fx_max [N]"].min()
    )


def test_simulate_command(tmp_path, capsys):
    path = tmp_path / "s.csv"
    assert (
        cli.main(
            [
                "simulate",
                "--actuators",
                "q1,q2,l1,l2",
                "-n",
                "101",
                "--fx",
                "1500",
                "--at",
                "centre",
                "--k",
                "5e7",
                "--out",
                str(path),
            ]
        )
        == 0
    )
    data = tables.read_csv(path)
    assert data["t [s]"].shape == (101,)
    robot = pf.Manipulator(pf.Parameters.paper().replace(k=5e7), actuators=("q1", "q2", "l1", "l2"))
    tr = pf.paper_trajectory(n=101)
    expect = pf.simulate(robot, tr, f_ext=[1500.0, 0.0, 0.0], at="centre")
    assert np.array_equal(data["d_alpha [rad]"], expect.d_alpha)
    assert np.all(data["Fx [N]"] == 1500.0)
    assert "max |d_alpha|" in capsys.readouterr().out


def test_simulate_reads_a_parameter_file(tmp_path, capsys):
    par = pf.Parameters.paper().replace(k=2e7, mN=180.0)
    par.to_toml(tmp_path / "p.toml")
    out = tmp_path / "s.csv"
    assert (
        cli.main(
            [
                "simulate",
                "--case",
                "one",
                "-n",
                "51",
                "--params",
                str(tmp_path / "p.toml"),
                "--out",
                str(out),
            ]
        )
        == 0
    )
    expect = pf.simulate(pf.Manipulator.paper_case("one", par), pf.paper_trajectory(n=51))
    assert np.array_equal(tables.read_csv(out)["tau_q1 [N]"], expect.tau[:, 0])
    (tmp_path / "bad.toml").write_text("l0 = 'long'\n")
    assert cli.main(["simulate", "--params", str(tmp_path / "bad.toml")]) == 2
    err = capsys.readouterr().err.splitlines()
    assert err[-1].startswith("pkmflex: error: ") and "bad.toml" in err[-1]


def test_check_params_reports_the_paper_findings(capsys):
    """Table 1 has I3i = 7.2 < m3i (l_i1/2)^2 = 15 kg m^2, and strut 3 must reach ~2.38 m
    with parts of 1 + 0.5 m: check-params lists them and exits with status 1."""
    status = cli.main(["check-params"])
    out = capsys.readouterr().out
    assert status == 1
    for name in ("I31", "I32", "I33"):
        assert name in out
    assert "l3" in out or "strut 3" in out


@pytest.mark.parametrize(
    "argv, match",
    [
        (["simulate", "--v-max", "-1"], "--v-max"),
        (["simulate", "--case", "three"], "--case"),
        (["simulate", "--actuators", "q1,q2,x9"], "unknown actuator"),
        (["simulate", "--actuators", "q1,q2"], "at least 3 actuators"),
        (["simulate", "--start", "2.0,0.4,0.0", "-n", "11"], "unreachable"),
        (["simulate", "--start", "0.1,0.4,0.2", "--end", "0.1,0.4,0.2"], "same pose"),
        (["simulate", "--params", "/nonexistent/p.toml"], "p.toml"),
        (["reproduce", "--out"], "--out"),
        (["frobnicate"], "frobnicate"),
    ],
)
def test_user_errors_give_one_line_and_status_2(capsys, argv, match):
    assert cli.main(argv) == 2
    captured = capsys.readouterr()
    lines = captured.err.splitlines()
    assert len(lines) == 1 and lines[0].startswith("pkmflex: error: ")
    assert match in lines[0]
    assert captured.out == ""


def test_user_error_from_a_real_process():
    code = "import sys; from pkmflex.cli import main; sys.exit(main())"
    proc = subprocess.run(
        [sys.executable, "-c", code, "simulate", "--end", "1.8,0.4,0.0"],
        capture_output=True,
        text=True,
    )
    assert proc.returncode == 2
    assert proc.stderr.count("\n") == 1 and proc.stderr.startswith("pkmflex: error: ")
    assert "Traceback" not in proc.stderr


def test_the_result_shares_the_trajectorys_read_only_samples(traj, results):
    """A trajectory's arrays are read-only, so the simulation keeps them instead of copies."""
    for name in ("t", "p", "pdot", "pddot", "s", "start"):
        a = getattr(traj, name)
        assert not a.flags.writeable, name
        with pytest.raises(ValueError, match="read-only"):
            a[0] = 0.0
    res = results["two"]
    for name in ("t", "p", "pdot", "pddot"):
        assert np.shares_memory(getattr(res, name), getattr(traj, name)), name
    given = pf.Trajectory.from_arrays(traj.t, traj.p.copy())  # from_arrays copies
    assert not np.shares_memory(given.p, traj.p) and not given.p.flags.writeable


def test_simulate_into_an_earlier_result(traj, results):
    """``out=``: the forces and the deformation of a second run overwrite the arrays of an
    earlier result of the same size, and equal a new run's."""
    robot = results["two"].robot
    earlier = pf.simulate(pf.Manipulator.paper_case("one"), traj, f_ext=[500.0, 0.0, 0.0])
    res = pf.simulate(robot, traj, out=earlier)
    for name in ("tau", "d_alpha", "u", "u_joint", "U"):
        assert getattr(res, name) is getattr(earlier, name), name
        np.testing.assert_array_equal(getattr(res, name), getattr(results["two"], name))
    np.testing.assert_array_equal(res.f_ext, 0.0)
    with pytest.raises(ValueError, match=r"out.tau must be .* \(202, 5\), got float64 \(201, 5\)"):
        pf.simulate(robot, pf.paper_trajectory(n=N + 1), out=earlier)
