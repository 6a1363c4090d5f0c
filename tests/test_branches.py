"""The branches study (the family, part 2): its numbers by direct calls that share nothing with
it but the machine. The first three rows are the paper's cases none, one and two on the paper's
own kernels (the minimum-norm d_alpha, and the stiffness model in its closed form against the
family's equilibrium solver); the best placement's numbers from its machine built anew."""

import numpy as np
import pytest

import pkmflex as pf
from pkmflex.model.machines import Machine, Strut
from pkmflex.model.study import STUDY
from pkmflex.motion.trajectory import line_trajectory
from pkmflex.paper import branches
from pkmflex.stiffness.springs import realistic_parameters

N = 401


@pytest.fixture(scope="module")
def study():
    return branches.run(n=N)


def test_the_first_three_rows_are_the_papers_cases_on_the_papers_kernels(study):
    counts, _ = study
    traj = line_trajectory(STUDY.start, STUDY.end, n=N)
    finite = realistic_parameters(pf.Parameters.paper())
    for row, case in zip(counts[:3], ("none", "one", "two")):
        paper = pf.Manipulator.paper_case(case)
        d = np.max(np.abs(pf.simulate(paper, traj).d_alpha))
        assert row["max_abs_d_alpha_min_norm [rad]"] == pytest.approx(d, rel=1e-10)
        stiff = pf.Manipulator.paper_case(case, finite)
        dp = stiff.deflection(traj.p, traj.pdot, traj.pddot).dp
        assert row["max_abs_d_alpha_stiffness [rad]"] == pytest.approx(
            np.max(np.abs(dp[:, 2])), rel=1e-9
        )
    assert [r["additional"] for r in counts] == [0, 1, 2, 3, 4]


def test_the_best_placement_is_its_machine_built_anew_and_no_other_is_better(study):
    _, placement = study
    best = placement[0]
    assert best["status"] == "ok"
    finite = realistic_parameters(pf.Parameters.paper()).as_dict()
    machine = Machine.build(
        [
            Strut("slider2"),
            Strut(
                best["anchor"],
                at=(best["at_x [m]"], best["at_y [m]"]),
                platform=(best["platform_x [m]"], best["platform_y [m]"]),
            ),
        ],
        **{n: finite[n] for n in ("k_slider", "k_link")},
    )
    robot = pf.Manipulator(machine=machine, actuators=("q1", "q2", "l1", "l2"))
    traj = line_trajectory(STUDY.start, STUDY.end, n=N)
    dp = robot.deflection(traj.p, traj.pdot, traj.pddot).dp
    key = "max_abs_d_alpha_stiffness [rad]"
    assert best[key] == pytest.approx(np.max(np.abs(dp[:, 2])), rel=1e-12)
    d = np.max(np.abs(pf.simulate(robot, traj).d_alpha))
    assert best["max_abs_d_alpha_min_norm [rad]"] == pytest.approx(d, rel=1e-12)
    others = [r[key] for r in placement[1:] if r["status"] == "ok"]
    assert len(others) >= 40 and min(others) >= best[key]


def test_the_command_writes_the_table_and_the_figure(tmp_path, capsys):
    from pkmflex.cli import main
    from pkmflex.io import tables

    assert main(["branches", "--out", str(tmp_path), "-n", str(N)]) == 0
    out = capsys.readouterr().out
    assert "best place for one additional branch" in out
    table = tables.read(tmp_path / "branches.csv")
    assert len(table["machine"]) == 5 + len(branches.placements(pf.Parameters.paper()))
    assert (tmp_path / "branches.png").read_bytes()[:4] == b"\x89PNG"
