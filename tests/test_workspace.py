"""Workspace maps against the independent static model (tests/statics.py) and the API."""

import json

import numpy as np
import pytest
import statics
from parameter_sets import SETS

import pkmflex as pf
from pkmflex import workspace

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
    for j, joint in enumerate(pf.manipulator.JOINTS):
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
