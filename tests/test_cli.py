"""Command-line details: pose options with negative values."""
import numpy as np

import pkmflex as pf
from pkmflex import cli, simulation


def test_pose_options_accept_a_leading_minus(tmp_path):
    path = tmp_path / "s.csv"
    assert cli.main(["simulate", "--case", "one", "--start", "-0.3,0.5,0", "--end",
                     "0.3,0.6,0.2", "-n", "51", "--out", str(path)]) == 0
    data = simulation.read_csv(path)
    traj = pf.line_trajectory([-0.3, 0.5, 0.0], [0.3, 0.6, 0.2], n=51)
    np.testing.assert_array_equal(data["d_alpha [rad]"],
                                  pf.simulate(pf.Manipulator.paper_case("one"), traj).d_alpha)
    assert data["x [m]"][0] == -0.3
