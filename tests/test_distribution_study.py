"""The force distributions side by side along Section 4's path (``pkmflex.distribution_study``),
and ``pkmflex simulate --distribution``.

Truths: the linear programs of ``distribution_reference`` (scipy's linprog on the balancing
condition from ``robot.jacobian`` and ``robot.generalized_forces``, the deformation from the
Eq. 49 kernel at given forces), the minimum-norm forces' generalized force, and properties of an
optimum (no strategy deforms less than min-deformation, none carries more than optimal).
"""

import numpy as np
import pytest
from reference.distribution_reference import (
    largest_payload,
    least_deformation,
    least_ratio,
    problem,
)

import pkmflex as pf
from pkmflex import cli, paper
from pkmflex.forces.distributions import PAYLOAD_DISTRIBUTIONS, STRATEGIES
from pkmflex.forces.payload import wrench_at_A
from pkmflex.io import tables
from pkmflex.motion.trajectory import line_trajectory
from pkmflex.paper import distribution_study

pytestmark = pytest.mark.filterwarnings("ignore::pkmflex.PkmflexWarning")

N = 61


def _trajectory(study):
    return line_trajectory(
        study.start, study.end, v_max=study.v_max, a_max=study.a_max, j_max=study.j_max, n=study.n
    )


@pytest.fixture(scope="module")
def study_run():
    study = paper.PaperStudy(n=N)
    traj = _trajectory(study)
    return study, traj, distribution_study.run(pf.Parameters.paper(), study, traj)


def test_min_deformation_is_the_least_deformation_the_limits_allow(study_run):
    study, traj, dist = study_run
    cols = distribution_study.summary_columns(dist)
    lim = np.full(5, study.tau_max)
    for case in paper.CASES:
        robot = pf.Manipulator.paper_case(case)
        act = robot.active > 0
        for key, tag in distribution_study.LOADS:
            F = np.zeros((N, 3))
            if key == "loaded":
                F = wrench_at_A(robot, traj.p, [study.fx, 0.0, 0.0], study.at)
            J, rhs, a0, b = problem(robot, traj.p, traj.pdot, traj.pddot, F)
            best, _, ok = least_deformation(J, rhs, a0, b, lim[act])
            assert ok.all()
            got = dist[case]["forces"]["min-deformation"][key]["d_alpha"]
            np.testing.assert_allclose(np.abs(got), best, rtol=1e-7, atol=1e-12)
            peak = cols[case][f"max_abs_d_alpha_{tag}_min-deformation [rad]"]
            assert peak == pytest.approx(best.max(), rel=1e-7)
            # an optimum: no strategy deforms less
            for s in STRATEGIES:
                assert peak <= cols[case][f"max_abs_d_alpha_{tag}_{s} [rad]"] * (1 + 1e-9)
            mn = cols[case][f"max_abs_d_alpha_{tag}_min-norm [rad]"]
            if case == "none":  # no redundancy: one balancing force, every strategy alike
                assert peak == pytest.approx(mn, rel=1e-9)
            else:
                assert peak < 0.9 * mn
            assert cols[case][f"infeasible_{tag}_min-deformation"] == 0


def test_the_summary_forces_are_those_of_a_direct_simulation(study_run):
    study, traj, dist = study_run
    cols = distribution_study.summary_columns(dist)
    for case in ("one", "two"):
        robot = pf.Manipulator.paper_case(case)
        for s in STRATEGIES:
            res = pf.simulate(
                robot, traj, [study.fx, 0.0, 0.0], at=study.at, distribution=s, tau_max=1e4
            )
            assert cols[case][f"max_abs_d_alpha_payload_{s} [rad]"] == pytest.approx(
                np.abs(res.d_alpha).max(), rel=1e-12
            )
            for j, joint in enumerate(distribution_study.JOINTS):
                got = cols[case][f"max_abs_tau_{joint}_payload_{s} [N]"]
                if joint in robot.actuators:
                    assert got == pytest.approx(np.abs(res.tau[:, j]).max(), rel=1e-12)
                    if s in ("min-deformation", "min-max-force"):
                        assert got <= study.tau_max * (1 + 1e-12)
                else:
                    assert np.isnan(got)


def test_the_optimal_payload_is_the_linear_programs_and_no_distribution_beats_it(study_run):
    study, traj, dist = study_run
    lim = np.full(5, study.tau_max)
    for case in paper.CASES:
        robot = pf.Manipulator.paper_case(case)
        act = robot.active > 0
        J, rhs, a0, b = problem(robot, traj.p, traj.pdot, traj.pddot, np.zeros((N, 3)))
        unit = wrench_at_A(robot, traj.p, [1.0, 0.0, 0.0], study.at)
        best = largest_payload(J, rhs, a0, b, lim[act], study.d_alpha_allow, unit)
        opt = dist[case]["payload"]["optimal"].fx_max
        np.testing.assert_allclose(opt, best, rtol=1e-7)
        for d in PAYLOAD_DISTRIBUTIONS:
            assert (dist[case]["payload"][d].fx_max <= opt * (1 + 1e-9)).all()
        # min-norm's own payload is the paper's: the study's min-norm column
        mn = pf.simulate(robot, traj).max_payload(study.d_alpha_allow, study.tau_max, +1)
        np.testing.assert_allclose(dist[case]["payload"]["min-norm"].fx_max, mn.fx_max)
    cols = distribution_study.summary_columns(dist)
    # the redundancy carries more: strictly on the redundant machines, not at all without it
    assert cols["none"]["payload_min_+X_optimal [N]"] == pytest.approx(
        cols["none"]["payload_min_+X_min-norm [N]"], rel=1e-9
    )
    for case in ("one", "two"):
        assert cols[case]["payload_min_+X_optimal [N]"] > cols[case]["payload_min_+X_min-norm [N]"]


def test_infeasible_samples_are_masked_and_counted():
    # min-max-force with equal limits does not depend on their value where it is feasible:
    # a sample is infeasible exactly where the least max |tau_j| exceeds the limit
    study = paper.PaperStudy(n=N, tau_max=6000.0)
    traj = _trajectory(study)
    robot = pf.Manipulator.paper_case("two")
    J, rhs, _, _ = problem(robot, traj.p, traj.pdot, traj.pddot, np.zeros((N, 3)))
    s_star, _ = least_ratio(J, rhs, np.full(J.shape[1], study.tau_max))
    expected = int(np.count_nonzero(s_star > 1.0))
    assert 0 < expected < N
    dist = distribution_study.run(pf.Parameters.paper(), study, traj)
    free = dist["two"]["forces"]["min-max-force"]["free"]
    assert free["infeasible"] == expected and free["reasons"] == {"infeasible": expected}
    assert np.isnan(free["d_alpha"]).sum() == expected
    cols = distribution_study.summary_columns(dist)
    assert cols["two"]["infeasible_no_payload_min-max-force"] == expected
    assert np.isfinite(cols["two"]["max_abs_d_alpha_no_payload_min-max-force [rad]"])
    lines = distribution_study.summary_lines(dist, study)
    assert f"two min-max-force no payload: {expected}" in lines[-1]


def test_summary_states_the_conclusion_in_numbers(study_run):
    study, _, dist = study_run
    cols = distribution_study.summary_columns(dist)
    md = distribution_study.summary_markdown(dist, study)
    assert "## Force distributions: using the redundancy" in md
    ratio = (
        cols["one"]["max_abs_d_alpha_no_payload_min-deformation [rad]"]
        / cols["two"]["max_abs_d_alpha_no_payload_min-deformation [rad]"]
    )
    assert f"one / two {ratio:.3f} under min-deformation" in md
    gain = cols["two"]["payload_min_+X_optimal [N]"] / cols["two"]["payload_min_+X_min-norm [N]"]
    assert f"({gain:.3f})" in md


# -- pkmflex simulate --distribution ----------------------------------------------------------
def test_simulate_min_max_force_keeps_the_limits_and_balances_the_motion(tmp_path, capsys):
    out = tmp_path / "run.csv"
    argv = ["simulate", "--distribution", "min-max-force", "--tau-max", "7800", "-n", "41"]
    assert cli.main(argv + ["--case", "one", "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    assert "force distribution min-max-force (|tau_j| <= 7800 N)" in printed
    run = tables.read(out)
    robot = pf.Manipulator.paper_case("one")
    tau = np.column_stack([run[f"tau_{j} [N]"] for j in distribution_study.JOINTS])
    assert np.abs(tau).max() <= 7800.0 * (1 + 1e-12)
    p = np.column_stack([run["x [m]"], run["y [m]"], run["alpha [rad]"]])
    pd = np.column_stack([run["xdot [m/s]"], run["ydot [m/s]"], run["alphadot [rad/s]"]])
    pdd = np.column_stack([run["xddot [m/s^2]"], run["yddot [m/s^2]"], run["alphaddot [rad/s^2]"]])
    J = robot.jacobian(p)
    mn = robot.actuator_forces(p, pd, pdd)
    assert np.abs(mn).max() > 7800.0  # the limits bind: the forces differ from min-norm
    balance = np.einsum("nj,nji->ni", tau, J)
    np.testing.assert_allclose(balance, np.einsum("nj,nji->ni", mn, J), rtol=0, atol=1e-6)
    np.testing.assert_allclose(balance, robot.generalized_forces(p, pd, pdd), atol=1e-6)
    # the payload columns are carried by the same distribution
    J_a, rhs, a0, b = problem(robot, p, pd, pdd, np.zeros((41, 3)))
    unit = wrench_at_A(robot, p, [1.0, 0.0, 0.0], "A")
    best = largest_payload(J_a, rhs, a0, b, np.full(4, 7800.0), paper.STUDY.d_alpha_allow, unit)
    assert (run["fx_max [N]"] <= best * (1 + 1e-9)).all()
    res = pf.simulate(robot, _trajectory(paper.PaperStudy(n=41)))
    min_norm = res.max_payload(paper.STUDY.d_alpha_allow, 7800.0, +1).fx_max
    assert not np.allclose(run["fx_max [N]"], min_norm)


def test_simulate_takes_five_limits_in_joint_order(tmp_path, capsys):
    out = tmp_path / "run.csv"
    limits = "9000,9000,6000,5000,4000"
    argv = ["simulate", "--case", "two", "--distribution", "min-deformation", "-n", "21"]
    assert cli.main(argv + ["--tau-max", limits, "--out", str(out)]) == 0
    run = tables.read(out)
    for joint, lim in zip(distribution_study.JOINTS, map(float, limits.split(","))):
        assert np.abs(run[f"tau_{joint} [N]"]).max() <= lim * (1 + 1e-12)
    assert "(q1 9000, q2 9000, l1 6000, l2 5000, l3 4000) N" in capsys.readouterr().out


@pytest.mark.parametrize(
    "extra, message",
    [
        (["--distribution", "stiffest"], "invalid choice: 'stiffest'"),
        (["--tau-max", "1000,2000"], "got 2 values"),
        (["--tau-max", "0"], "positive"),
        (["--tau-max", "-5000"], "positive"),
        (["--tau-max", "5000,5000,5000,5000,nan"], "positive"),
        (["--tau-max", "a"], "not a number"),
        (["--distribution", "min-max-force", "--tau-max", "100"], "infeasible"),
    ],
)
def test_simulate_refuses_bad_distribution_settings(extra, message, capsys):
    assert cli.main(["simulate", "-n", "11"] + extra) == 2
    err = capsys.readouterr().err
    assert err.startswith("pkmflex: error:") and message in err
