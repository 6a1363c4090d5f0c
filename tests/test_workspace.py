"""Workspace maps against the independent static model (tests/statics.py) and the API."""

import json

import numpy as np
import pytest
from reference import statics
from reference.parameter_sets import SETS

import pkmflex as pf
from pkmflex.design import workspace

CASES = tuple(pf.PAPER_CASES)
X = np.linspace(-0.45, 0.45, 10)
Y = np.linspace(0.0, 2.0, 9)
ALPHA = np.linspace(-0.5, 0.5, 7)


def _truth(par, case, P):
    acts = pf.PAPER_CASES[case]
    reasons = statics.reasons(par, acts, P)
    reach = reasons != "unreachable"
    Pr = P[reach]
    tau = statics.forces(par, acts, Pr)
    return {
        "reason": reasons,
        "reach": reach,
        "tau": tau,
        "d_alpha": statics.deformation(par, acts, Pr, tau),
        "cond": statics.cond(par, acts, Pr),
        "payload": statics.payload(par, acts, Pr),
        "payload-": statics.payload(par, acts, Pr, direction=-1.0),
    }


@pytest.mark.parametrize("case", CASES)
@pytest.mark.parametrize("plane", ["xy", "x-alpha"])
@pytest.mark.parametrize("name", list(SETS))
def test_static_map_matches_the_independent_model(name, plane, case):
    par = SETS[name]
    robot = pf.Manipulator.paper_case(case, par)
    if plane == "xy":
        m = pf.workspace_map(robot, X, Y, alpha=0.1)
        P = np.column_stack(
            [
                np.meshgrid(X, Y)[0].ravel(),
                np.meshgrid(X, Y)[1].ravel(),
                np.full(X.size * Y.size, 0.1),
            ]
        )
        assert m.shape == (Y.size, X.size)
    else:
        m = pf.workspace_map(robot, X, 0.6, alpha=ALPHA)
        Xg, Ag = np.meshgrid(X, ALPHA)
        P = np.column_stack([Xg.ravel(), np.full(Xg.size, 0.6), Ag.ravel()])
        assert m.shape == (ALPHA.size, X.size)
    t = _truth(par, case, P)
    np.testing.assert_array_equal(m.reasons.ravel(), t["reason"])
    reach = t["reach"]
    assert reach.sum() > 20
    assert m.model_valid.ravel()[reach].all() and not m.model_valid.ravel()[~reach].any()
    # the finite differences of the reference lose about 1e-10 relative, amplified by cond(J_a)
    cond = m.cond.ravel()[reach]
    tol = 2e-9 * cond
    assert (np.abs(cond - t["cond"]) <= tol * cond).all()
    tau = m.tau.reshape(5, -1).T[reach]
    assert (np.abs(tau - t["tau"]).max(axis=1) <= tol * np.abs(t["tau"]).max(axis=1)).all()
    d_alpha = m.d_alpha.ravel()[reach]
    assert (np.abs(d_alpha - t["d_alpha"]) <= tol * np.abs(t["d_alpha"]).max()).all()
    for got, bind, (F, binding, exceeded) in (
        (m.max_payload, m.binding, t["payload"]),
        (m.max_payload_minus_x, m.binding_minus_x, t["payload-"]),
    ):
        got, bind = got.ravel()[reach], bind.ravel()[reach]
        assert (got[exceeded] == 0.0).all()
        np.testing.assert_array_equal(bind, binding)
        finite = ~exceeded & np.isfinite(F)
        assert (np.abs(got[finite] - F[finite]) <= 1e-8 * cond[finite] * F[finite]).all()
        np.testing.assert_array_equal(np.isinf(got[~exceeded]), np.isinf(F[~exceeded]))
    assert np.isnan(m.d_alpha.ravel()[~reach]).all() and (m.binding.ravel()[~reach] == "").all()


@pytest.mark.parametrize("name", list(SETS))
def test_reasons_are_those_of_check_poses_with_every_check_on(name):
    par = SETS[name]
    for case in CASES:
        robot = pf.Manipulator.paper_case(case, par, check_columns=True, check_struts=True)
        x, y = workspace.default_axes(par, "xy", (41, 37))
        m = pf.workspace_map(robot, x, y, alpha=-0.2)
        P, *_ = workspace.grid_points(x, y, -0.2)
        rep = robot.check_poses(P)
        np.testing.assert_array_equal(m.reason.ravel(), rep.code)
        np.testing.assert_array_equal(m.valid.ravel(), rep.valid)
        ok = m.model_valid.ravel()
        plain = pf.Manipulator.paper_case(case, par)
        tau = plain.actuator_forces(P[ok], np.zeros(3), np.zeros(3))
        assert np.abs(m.tau.reshape(5, -1).T[ok] - tau).max() <= 1e-12 * np.abs(tau).max()


def test_the_paper_design_fails_the_strut_check_only_in_case_two():
    """Strut 3 of Table 1 spans at most 1.5 m; at y = 0.4 it must reach about 2.4 m."""
    x = np.linspace(-0.4, 0.4, 9)
    for case, expected in (("none", 0), ("one", 0), ("two", 9)):
        m = pf.workspace_map(pf.Manipulator.paper_case(case), x, 0.4, alpha=np.array([0.0]))
        assert m.counts.get("strut out of telescopic range", 0) == expected
        assert np.isfinite(m.d_alpha).all()  # the values are there all the same
    off = pf.workspace_map(
        pf.Manipulator.paper_case("two"), x, 0.4, alpha=np.array([0.0]), check_struts=False
    )
    assert off.valid.all()


@pytest.mark.parametrize("name", list(SETS))
def test_a_given_motion_is_the_deformation_of_the_manipulator(name):
    robot = pf.Manipulator.paper_case("one", SETS[name])
    x, y = np.linspace(-0.3, 0.3, 7), np.linspace(0.2, 0.8, 5)
    P, *_ = workspace.grid_points(x, y, 0.05)
    rng = np.random.default_rng(3)
    pdot, pddot = rng.normal(0, 1, (5, 7, 3)), rng.normal(0, 8, (5, 7, 3))
    F = np.array([300.0, -200.0, 50.0])
    m = pf.workspace_map(robot, x, y, alpha=0.05, pdot=pdot, pddot=pddot, f_ext=F)
    d = robot.deformation(P, pdot.reshape(-1, 3), pddot.reshape(-1, 3), F)
    np.testing.assert_allclose(m.d_alpha.ravel(), d.d_alpha, rtol=1e-12, atol=1e-20)
    np.testing.assert_allclose(m.tau.reshape(5, -1).T, d.tau, rtol=1e-12, atol=1e-9)
    # the payload is on top of the given load: at F + fx_max e_x the binding limit is reached
    fx = m.max_payload.ravel()
    k = np.isfinite(fx) & (fx > 0)
    loaded = robot.deformation(
        P[k], pdot.reshape(-1, 3)[k], pddot.reshape(-1, 3)[k], F + np.outer(fx[k], [1.0, 0.0, 0.0])
    )
    bind = m.binding.ravel()[k]
    for j, joint in enumerate(pf.robot.manipulator.JOINTS):
        sel = bind == joint
        np.testing.assert_allclose(np.abs(loaded.tau[sel, j]), 1e4, rtol=1e-9)
    sel = bind == "d_alpha"
    np.testing.assert_allclose(np.abs(loaded.d_alpha[sel]), 1e-4, rtol=1e-9)


def test_files_carry_the_data_and_the_units(tmp_path):
    robot = pf.Manipulator.paper_case("two")
    m = pf.workspace_map(robot, np.linspace(-0.5, 0.5, 6), np.linspace(0, 2.5, 5), alpha=0.1)
    m.to_npz(tmp_path / "m.npz")
    with np.load(tmp_path / "m.npz") as f:
        np.testing.assert_array_equal(f["d_alpha"], m.d_alpha)
        np.testing.assert_array_equal(f["reason"], m.reason)
        np.testing.assert_array_equal(f["binding"], m.binding)
        meta = json.loads(str(f["metadata"]))
    assert meta["units"]["d_alpha"] == "rad" and meta["units"]["max_payload"] == "N"
    assert meta["actuators"] == list(robot.actuators) and meta["plane"] == "xy"
    pd = pytest.importorskip("pandas")
    m.to_parquet(tmp_path / "m.parquet")
    df = pd.read_parquet(tmp_path / "m.parquet")
    assert len(df) == 30
    np.testing.assert_array_equal(df["d_alpha [rad]"].to_numpy(), m.d_alpha.ravel())
    assert list(df["reason"]) == list(m.reasons.ravel())
    import pyarrow.parquet as pq

    meta = json.loads(pq.read_schema(tmp_path / "m.parquet").metadata[b"pkmflex"])
    assert meta["units"]["cond"] == "-"


def test_bad_grids_are_refused_with_a_clear_message():
    robot = pf.Manipulator.paper_case("one")
    x = np.linspace(-0.3, 0.3, 5)
    for args, kw, match in (
        ((x, x), {"alpha": x}, "not both"),
        ((x, 0.4), {}, "must be a grid"),
        (([], x), {}, "grid of x is empty"),
        ((x, [0.1, np.nan]), {}, "not finite at index 1"),
        ((np.ones((2, 2)), x), {}, "1-D grid"),
        ((x, x), {"pdot": [1, 2]}, "pdot must have shape"),
        ((x, x), {"d_alpha_allow": 0.0}, "d_alpha_allow"),
        ((x, ["a", "b"]), {}, "real numbers"),
    ):
        with pytest.raises((ValueError, TypeError), match=match):
            pf.workspace_map(robot, *args, **kw)
    with pytest.raises(TypeError, match="Manipulator"):
        pf.workspace_map("two", x, x)


# -- the extras: other force distributions and the stiffness model -------------------------------
STRATEGIES = ("min-deformation", "min-max-force", "weighted")
#: limits that leave both feasible and infeasible points on the grid (X, Y) at alpha = 0.1
TAU_MAX = {"none": 1.0e4, "one": 5.5e3, "two": 4.0e3}


def _poses(m):
    Xg, Yg = np.meshgrid(m.x, m.rows)
    return np.column_stack([Xg.ravel(), Yg.ravel(), np.full(Xg.size, m.fixed)])


def test_default_maps_carry_no_extras():
    m = pf.workspace_map(pf.Manipulator.paper_case("two"), X, Y, alpha=0.1)
    assert m.extra == {} and m.settings == {} and "extras" not in m.metadata()
    with pytest.raises(AttributeError, match="extras of this map"):
        _ = m.d_alpha_min_deformation


@pytest.mark.parametrize("case", CASES)
def test_distribution_fields_are_those_of_per_point_calls(case):
    robot = pf.Manipulator.paper_case(case)
    lim = TAU_MAX[case]
    m = pf.workspace_map(robot, X, Y, alpha=0.1, distributions=STRATEGIES, tau_max=lim)
    P = _poses(m)
    ok = m.model_valid.ravel()
    infeasible = m.infeasible.ravel()
    assert not infeasible[~ok].any()
    if case != "none":
        assert 0 < infeasible[ok].sum() < ok.sum()  # both kinds are checked below
    zero = np.zeros(3)
    picks = np.flatnonzero(ok)[:: max(1, ok.sum() // 8)]
    for i in picks:
        for s in STRATEGIES:
            key = s.replace("-", "_")
            tau = robot.actuator_forces(
                P[i], zero, zero, on_invalid="mask", distribution=s, tau_max=lim
            )
            d = robot.deformation(P[i], zero, zero, on_invalid="mask", distribution=s, tau_max=lim)
            if s != "weighted" and infeasible[i]:
                assert tau.report.counts == {"infeasible": 1}
                assert np.isnan(m.extra[f"d_alpha_{key}"].ravel()[i])
                continue
            assert tau.valid.all()
            np.testing.assert_allclose(
                m.extra[f"tau_{key}"].reshape(5, -1)[:, i], tau.value, rtol=1e-9, atol=1e-6
            )
            np.testing.assert_allclose(
                m.extra[f"d_alpha_{key}"].ravel()[i], d.value.d_alpha, rtol=1e-8, atol=1e-15
            )
        # the least force ratio is the min-max distribution's own ratio ...
        t = robot.actuator_forces(
            P[i], zero, zero, on_invalid="mask", distribution="min-max-force", tau_max=1e9
        ).value
        ratio = np.max(np.abs(t[robot.active > 0])) / lim
        assert m.force_ratio.ravel()[i] == pytest.approx(ratio, rel=1e-9)
        assert infeasible[i] == (ratio > 1.0)


@pytest.mark.parametrize("case", CASES)
def test_min_deformation_deforms_no_more_than_the_min_norm_forces(case):
    robot = pf.Manipulator.paper_case(case)
    x, y = np.linspace(-0.5, 0.5, 41), np.linspace(0.0, 2.7, 37)
    m = pf.workspace_map(robot, x, y, alpha=0.1, distributions="min-deformation", tau_max=2e4)
    lim = m.tau_max[robot.active > 0, None, None]
    within = m.model_valid & (np.max(np.abs(m.tau[robot.active > 0]) / lim, axis=0) <= 1.0)
    assert within.sum() > 500
    md, mn = np.abs(m.d_alpha_min_deformation[within]), np.abs(m.d_alpha[within])
    assert (md <= mn + 1e-12 * np.max(mn)).all()
    if case == "none":  # no redundancy: one balancing force
        np.testing.assert_allclose(md, mn, rtol=1e-9, atol=1e-16)
    else:
        assert (md < 0.99 * mn).mean() > 0.9  # the redundancy is spent on d_alpha
    # the least force ratio is never above the min-norm forces' own
    assert (
        m.force_ratio[within]
        <= np.max(np.abs(m.tau) / m.tau_max[:, None, None], axis=0)[within] * (1 + 1e-12)
    ).all()


@pytest.mark.parametrize("case", CASES)
def test_stiffness_fields_are_the_eigenvalues_of_the_stiffness_matrix(case):
    from pkmflex.stiffness import realistic_parameters

    finite = realistic_parameters(pf.Parameters.paper())
    robot = pf.Manipulator.paper_case(case)
    m = pf.workspace_map(robot, X, Y, alpha=0.1, stiffness=finite)
    assert m.settings["stiffness"]["rigid chains"] == []
    assert m.metadata()["extras"]["stiffness"]["k_slider [N/m]"] == finite.k_slider
    P = _poses(m)
    ok = m.model_valid.ravel()
    assert (
        np.isnan(m.k_min.ravel()[~ok]).all()
        and np.isfinite(m.k_principal.reshape(3, -1)[:, ok]).all()
    )
    idx = np.flatnonzero(ok)[::7]
    K = pf.Manipulator.paper_case(case, finite).stiffness(P[idx])  # (M, 3, 3)
    ell = finite.l0
    S = np.diag([1.0, 1.0, 1.0 / ell])
    eig = np.linalg.eigvalsh(S @ K @ S)  # in (x, y, ell alpha): N/m, ascending
    np.testing.assert_allclose(m.k_principal.reshape(3, -1)[:, idx].T, eig, rtol=1e-8)
    np.testing.assert_allclose(m.k_min.ravel()[idx], eig[:, 0], rtol=1e-8)
    C = np.linalg.inv(K)
    np.testing.assert_allclose(m.k_x.ravel()[idx], 1.0 / C[:, 0, 0], rtol=1e-8)
    np.testing.assert_allclose(m.k_y.ravel()[idx], 1.0 / C[:, 1, 1], rtol=1e-8)
    np.testing.assert_allclose(m.k_alpha.ravel()[idx], 1.0 / C[:, 2, 2], rtol=1e-8)
    # against the per-point method, with another length scale
    m2 = pf.workspace_map(robot, X, Y, alpha=0.1, stiffness=finite, stiffness_length=1.0)
    fr = pf.Manipulator.paper_case(case, finite)
    for i in idx[:3]:
        ps = fr.principal_stiffness(P[i], length=1.0)
        np.testing.assert_allclose(m2.k_principal.reshape(3, -1)[:, i], ps.stiffness, rtol=1e-12)
    np.testing.assert_allclose(m2.k_alpha, m.k_alpha, rtol=1e-9)  # N m/rad: no length in it


def test_rigid_drives_give_infinite_stiffness_along_the_sliders():
    robot = pf.Manipulator.paper_case("two")  # the paper's k_slider = k_link = inf
    m = pf.workspace_map(robot, X, Y, alpha=0.1, stiffness=True)
    assert m.settings["stiffness"]["rigid chains"] == ["q1", "q2"]
    ok = m.model_valid
    kp = m.k_principal[:, ok]
    assert np.isinf(kp[1:]).all() and np.isfinite(kp[0]).all()
    P = _poses(m)[ok.ravel()]
    np.testing.assert_allclose(
        m.k_min[ok], robot.principal_stiffness(P).stiffness[:, 0], rtol=1e-12
    )
    # A is held by the rigid sliders and links: no translational compliance
    assert np.isinf(m.k_x[ok]).all() and np.isinf(m.k_y[ok]).all()
    C = robot.compliance(P)
    np.testing.assert_allclose(m.k_alpha[ok], 1.0 / C[:, 2, 2], rtol=1e-9)


def test_the_extras_go_into_the_files(tmp_path):
    robot = pf.Manipulator.paper_case("two")
    m = pf.workspace_map(
        robot, X, Y, alpha=0.1, distributions=("min-deformation",), stiffness=True, tau_max=4e3
    )
    m.to_npz(tmp_path / "m.npz")
    with np.load(tmp_path / "m.npz") as f:
        np.testing.assert_array_equal(f["d_alpha_min_deformation"], m.d_alpha_min_deformation)
        np.testing.assert_array_equal(f["k_principal"], m.k_principal)
        np.testing.assert_array_equal(f["infeasible"], m.infeasible)
        meta = json.loads(str(f["metadata"]))
    assert meta["units"]["k_alpha"] == "N m/rad" and meta["units"]["k_min"] == "N/m"
    assert meta["extras"]["distributions"] == ["min-deformation"]
    cols = m.columns()
    np.testing.assert_array_equal(cols["force_ratio"], m.force_ratio.ravel())
    np.testing.assert_array_equal(
        cols["tau_min_deformation_l3 [N]"], m.tau_min_deformation[4].ravel()
    )
    np.testing.assert_array_equal(cols["k_principal_1 [N/m]"], m.k_principal[0].ravel())
    assert "d_alpha_min_deformation [rad]" in cols and "k_alpha [N m/rad]" in cols


def test_bad_extras_are_refused_with_a_clear_message():
    robot = pf.Manipulator.paper_case("two")
    x = np.linspace(-0.3, 0.3, 5)
    for kw, match in (
        ({"distributions": ("min-deformation", "fastest")}, "unknown distribution 'fastest'"),
        ({"distributions": "min-norm"}, "map's own d_alpha"),
        ({"distributions": "min-deformation", "tau_max": 0.0}, "tau_max must be positive"),
        ({"distributions": "min-max-force", "tau_max": -5.0}, "tau_max must be positive"),
        ({"distributions": "min-deformation", "weights": 1.0}, "weights apply"),
        ({"distributions": "weighted", "weights": [1, 1, 1, 1, 0]}, "weights must be positive"),
        ({"stiffness": "yes"}, "stiffness must be True"),
        ({"stiffness": pf.Parameters.paper().replace(L1=1.3)}, "differ in \\['L1'\\]"),
        ({"stiffness_length": 1.0}, "stiffness_length applies"),
        ({"stiffness": True, "stiffness_length": -1.0}, "length must be a positive"),
    ):
        with pytest.raises((ValueError, TypeError), match=match):
            pf.workspace_map(robot, x, x, **kw)


def test_distribution_fields_follow_a_per_point_motion():
    robot = pf.Manipulator.paper_case("two")
    rng = np.random.default_rng(3)
    shape = (Y.size, X.size)
    pdot, pddot = rng.normal(0, 0.3, shape + (3,)), rng.normal(0, 2.0, shape + (3,))
    m = pf.workspace_map(
        robot, X, Y, alpha=0.1, pdot=pdot, pddot=pddot, distributions="min-deformation"
    )
    P = _poses(m)
    ok = np.flatnonzero(m.model_valid.ravel())[::9]
    d = robot.deformation(
        P[ok], pdot.reshape(-1, 3)[ok], pddot.reshape(-1, 3)[ok], distribution="min-deformation"
    )
    np.testing.assert_allclose(
        m.d_alpha_min_deformation.ravel()[ok], d.d_alpha, rtol=1e-8, atol=1e-15
    )
