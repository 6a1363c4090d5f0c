"""The stiffness model beside Eq. 49 along the paper's path (pkmflex.stiffness_study), and its
figures and summary in ``pkmflex reproduce``."""

import math

import numpy as np
import pytest
from reference.parameter_sets import SETS

import pkmflex as pf
from pkmflex import cli
from pkmflex.forces import payload
from pkmflex.io import tables
from pkmflex.paper import stiffness_study


def test_realistic_stiffnesses_are_a_ball_screw_and_links_of_the_struts_section():
    # 40 mm screw, 34 mm root, 1.5 m loaded, nut and bearing 1e9 N/m each, steel
    screw = 2.1e11 * math.pi * 0.034**2 / 4 / 1.5
    expected = 1 / (1 / screw + 2 / 1.0e9)
    assert pf.stiffness.ball_screw_stiffness() == pytest.approx(expected, rel=1e-15)
    assert 1.0e8 < expected < 1.02e8
    for par in SETS.values():
        real = pf.stiffness.realistic_parameters(par)
        assert real.k_link == pytest.approx(par.E0 * par.SA / max(par.L1, par.L2), rel=1e-15)
        assert stiffness_study.finite_parameters(par) == real
        given = par.replace(k_slider=5.0e7)
        assert stiffness_study.finite_parameters(given) is given  # a given set is kept


@pytest.mark.parametrize("set_name", list(SETS))
def test_the_four_models_along_the_path(set_name):
    par = SETS[set_name]
    study = pf.PaperStudy(n=201)
    traj = pf.line_trajectory(
        study.start, study.end, v_max=study.v_max, a_max=study.a_max, j_max=study.j_max, n=study.n
    )
    comp = stiffness_study.run(par, study, traj)
    assert comp["rigid"].k_slider == math.inf and comp[
        "finite"
    ] == pf.stiffness.realistic_parameters(par)
    F = payload.wrench_at_A(
        pf.Manipulator.paper_case("one", par), traj.p, [study.fx, 0.0, 0.0], study.at
    )
    for case in ("none", "one", "two"):
        robot = pf.Manipulator.paper_case(case, par)
        for key, f in (("free", None), ("loaded", F)):
            res = comp[case][key]
            d = robot.deformation(traj.p, traj.pdot, traj.pddot, f)
            assert np.array_equal(res["paper"], d.d_alpha)
            # the rigid stiffness model turns the platform about A by the moment over sum k U^2
            g = (np.zeros(3) if f is None else f) - robot.generalized_forces(
                traj.p, traj.pdot, traj.pddot
            )
            k = (
                1.0
                / (robot.inverse_kinematics(traj.p).q[:, 2:] / (par.E0 * par.SA) + 1.0 / par.k)
                * robot.active[2:]
            )
            assert res["stiffness_rigid"] == pytest.approx(
                g[:, 2] / (k * d.U**2).sum(axis=1), rel=1e-10
            )
            assert res["dA_finite"] == pytest.approx(
                np.hypot(res["dx_finite"], res["dy_finite"]), rel=1e-15
            )
            assert (res["dA_finite"] > 0).all() and (res["dy_finite"] < 0).all()  # A sags
    cols = stiffness_study.summary_columns(comp)
    assert (
        cols["two"]["max_abs_d_alpha_weighted_payload [rad]"]
        == np.abs(comp["two"]["loaded"]["weighted"]).max()
    )
    # with one active strut the weights do not matter
    assert comp["none"]["free"]["weighted"] == pytest.approx(
        comp["none"]["free"]["paper"], rel=1e-12
    )
    md = stiffness_study.summary_markdown(comp)
    assert "## The stiffness model beside Eq. 49" in md and "ball-screw" in md


def test_reproduce_writes_the_stiffness_figures_and_summary(tmp_path, capsys):
    out = tmp_path / "out"
    assert cli.main(["reproduce", "--out", str(out), "-n", "101"]) == 0
    for name in ("stiffness_d_alpha", "stiffness_deflection"):
        assert (out / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
        assert tables.read_csv(out / f"{name}.csv")["t [s]"].shape == (101,)
    summary = tables.read_csv(out / "summary.csv")
    fig = tables.read_csv(out / "stiffness_d_alpha.csv")
    for j, case in enumerate(("none", "one", "two")):
        assert (
            summary["max_abs_d_alpha_stiffness_finite_no_payload [rad]"][j]
            == np.abs(fig[f"d_alpha_stiffness_finite_{case}_no_payload [rad]"]).max()
        )
        # the paper's own column is untouched and is the figure's paper curve
        assert (
            summary["max_abs_d_alpha_no_payload [rad]"][j]
            == np.abs(fig[f"d_alpha_paper_{case}_no_payload [rad]"]).max()
        )
    # the force distributions: their figures' data and the summary's columns
    from pkmflex.forces.distributions import PAYLOAD_DISTRIBUTIONS, STRATEGIES

    da = tables.read_csv(out / "distributions_d_alpha.csv")
    pay = tables.read_csv(out / "distributions_payload.csv")
    for name in ("distributions_d_alpha", "distributions_payload"):
        assert (out / f"{name}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    for j, case in enumerate(("none", "one", "two")):
        sim = tables.read_csv(out / f"simulation_{case}_payload.csv")
        # min-norm is the paper's own run, and min-deformation the least of every strategy
        assert (
            summary["max_abs_d_alpha_payload_min-norm [rad]"][j]
            == np.abs(sim["d_alpha [rad]"]).max()
        )
        for tag in ("no_payload", "payload"):
            least = summary[f"max_abs_d_alpha_{tag}_min-deformation [rad]"][j]
            for s in STRATEGIES:
                col = f"max_abs_d_alpha_{tag}_{s} [rad]"
                assert summary[col][j] == np.abs(da[f"d_alpha_{s}_{case}_{tag} [rad]"]).max()
                assert least <= summary[col][j] * (1 + 1e-9)
                assert summary[f"infeasible_{tag}_{s}"][j] == 0
        free = tables.read_csv(out / f"simulation_{case}_no_payload.csv")
        np.testing.assert_array_equal(pay[f"fx_max_min-norm_{case}_+X [N]"], free["fx_max [N]"])
        for d in PAYLOAD_DISTRIBUTIONS:
            fx = pay[f"fx_max_{d}_{case}_+X [N]"]
            assert summary[f"payload_min_+X_{d} [N]"][j] == fx.min()
            assert (fx <= pay[f"fx_max_optimal_{case}_+X [N]"] * (1 + 1e-9)).all()
    # the vibration study: its figures' data against direct calls
    from pkmflex.paper import vibration_study

    freq = tables.read_csv(out / "vibration_frequency.csv")
    resp = tables.read_csv(out / "vibration_response.csv")
    amp = tables.read_csv(out / "vibration_amplification.csv")
    path = pf.paper_trajectory(n=101)
    finite = pf.stiffness.realistic_parameters(pf.Parameters.paper())
    for j, case in enumerate(("none", "one", "two")):
        robot = pf.Manipulator.paper_case(case, finite)
        hz = robot.natural_frequencies(path.p).hz
        np.testing.assert_array_equal(freq[f"lowest_hz_finite_{case} [Hz]"], hz[:, 0])
        assert summary["min_lowest_hz_finite [Hz]"][j] == hz[:, 0].min()
        qs = resp[f"d_alpha_quasi_static_finite_{case} [rad]"]
        dyn = resp[f"d_alpha_dynamic_finite_{case} [rad]"]
        assert summary["amplification_d_alpha_finite [-]"][j] == pytest.approx(
            np.abs(dyn).max() / np.abs(qs).max(), rel=1e-15
        )
    robot = pf.Manipulator.paper_case("two", finite)
    direct = pf.elastic_response(robot, vibration_study._motion(pf.STUDY, [robot]))
    k = pf.stiffness.ball_screw_stiffness()
    assert amp[f"amplification_d_alpha_k_slider_{k:.3g} [-]"][2] == direct.amplification[2]
    assert (out / "vibration_response.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    printed = capsys.readouterr().out
    assert "## Vibration: natural frequencies and the elastic response" in printed
    assert "vibration_amplification.png" in printed
    assert "## Force distributions: using the redundancy" in printed
    assert "distributions_payload.png" in printed
    assert "## The stiffness model beside Eq. 49" in printed
    assert (out / "summary.md").read_text() in printed
