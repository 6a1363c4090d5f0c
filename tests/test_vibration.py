"""Natural frequencies and modes of the elastic model (MODEL.md, "Vibration") against an
independent nonlinear model of the bodies on their springs (``tests/reference/vibration.py``:
finite differences of the moved bodies and of the springs' energy, SciPy's eigensolver), a limit
computed by hand, and the rigid machine's mass matrix."""

import math

import numpy as np
import pytest
from reference import vibration as ref

import pkmflex as pf
from pkmflex.engine import kernels
from pkmflex.model.machines import Machine, Strut

pytest.importorskip("scipy")

FOUR = Machine.build(
    [
        Strut("slider1"),
        Strut("slider2"),
        Strut("base", at=(0.0, 3.0), l_upper=2.0, l_lower=1.0),
        Strut("base", at=(0.3, 2.4), platform=(0.1, 0.2), l_upper=1.5, l_lower=1.0),
    ],
    name="four",
)
P0 = np.array([0.05, 0.5, 0.12])


def springs(machine, **values):
    """``machine`` with other common values (k_slider, k_link, ...)."""
    return Machine.build(machine.struts, name=machine.name, **{**machine.common, **values})


CASES = [
    (pf.paper_machine(), {}, None, 1),
    (pf.paper_machine(), {"k_slider": 1e8}, None, 3),
    (pf.paper_machine(), {"k_slider": 1e8, "k_link": 2.7e8}, None, 5),
    (pf.paper_machine(), {"k_link": 2.7e8}, ("q1", "l1", "l2", "l3"), 4),
    (FOUR, {}, ("q1", "l1", "l2", "l3"), 2),
    (FOUR, {"k_slider": 1e8, "k_link": 2.7e8}, None, 5),
    (FOUR, {"k_link": 2.7e8}, None, 3),
]


@pytest.mark.parametrize("machine, values, actuators, n_modes", CASES)
def test_the_modes_are_those_of_the_bodies_on_their_springs(machine, values, actuators, n_modes):
    m = springs(machine, **values)
    robot = pf.Manipulator(machine=m, actuators=actuators)
    got = robot.natural_frequencies(P0)
    hz, X, M = ref.modes(m, robot._active, P0)
    assert got.hz.shape == (n_modes,) and hz.shape == (n_modes,)
    np.testing.assert_allclose(got.hz, hz, rtol=1e-7)
    rows = [("dx", "dy", "d_alpha", "s1", "s2").index(c) for c in got.coordinates]
    full = np.zeros((5, n_modes))
    full[rows] = got.modes
    # the slider a rigid drive holds is no coordinate: its deviation is 0 in every mode
    assert np.abs(X[[r for r in range(5) if r not in rows]]).max(initial=0.0) < 1e-9
    np.testing.assert_allclose(full.T @ M @ full, np.eye(n_modes), atol=1e-7)  # mass-normalized
    for j in range(n_modes):
        sign = np.sign(X[:, j] @ full[:, j])
        np.testing.assert_allclose(full[:, j], sign * X[:, j], atol=1e-6 * np.abs(X[:, j]).max())


def test_one_massless_strut_on_rigid_sliders_and_links_is_one_mode_by_hand():
    """omega^2 = k_alpha / I_alpha: the strut chain's stiffness k1 = 1 / (l1 / (E0 SA) + 1 / k)
    times U1^2 (U1 = d l1 / d alpha at fixed A), over the platform's inertia IN about A."""
    m = Machine.build(
        [
            Strut(
                "base",
                at=(0.2, 3.0),
                platform=(0.05, 0.25),
                m_upper=0.0,
                m_lower=0.0,
                I_upper=0.0,
                I_lower=0.0,
            )
        ],
        name="one",
    )
    robot = pf.Manipulator(machine=m)
    modes = robot.natural_frequencies(P0)
    c = m.common
    l1 = robot.inverse_kinematics(P0).q[2]
    U1 = robot.jacobian(P0)[2, 2]
    k1 = 1.0 / (l1 / (c["E0"] * c["SA"]) + 1.0 / c["k"])
    omega = math.sqrt(k1 * U1**2 / c["IN"])
    assert modes.hz == pytest.approx([omega / (2 * math.pi)], rel=1e-12)
    assert modes.coordinates == ("dx", "dy", "d_alpha")
    np.testing.assert_allclose(modes.modes[:, 0], [0.0, 0.0, 1.0 / math.sqrt(c["IN"])], atol=1e-15)


def test_with_rigid_links_the_mass_is_the_rigid_machines():
    """Two derivations: the elastic mass (kinetic energy of z) through T = [I; J_q1; J_q2]
    against the mass matrix of Eq. 43 (virtual work)."""
    for machine in (pf.paper_machine(), FOUR):
        robot = pf.Manipulator(machine=machine)
        ks = kernels.family(machine.n_struts)
        theta = kernels.family_theta(machine, ks.description, robot._active)
        (M,) = ks.empty_outputs("elastic_mass", 1)
        ks.elastic_mass(P0[:, None].copy(), theta, M)
        J = robot.jacobian(P0)
        T = np.vstack([np.eye(3), J[:2]])
        rigid = T.T @ M[:, 0].reshape(5, 5) @ T
        np.testing.assert_allclose(rigid, robot.mass_matrix(P0), rtol=1e-12, atol=1e-12)


def test_a_batch_is_its_samples_and_a_bad_pose_is_named():
    robot = pf.Manipulator(machine=springs(FOUR, k_slider=1e8))
    P = np.array([P0, [0.1, 0.6, -0.05], [5.0, 0.5, 0.0]])
    with pytest.raises(pf.InvalidSampleError, match="sample 2 .*unreachable"):
        robot.natural_frequencies(P)
    masked = robot.natural_frequencies(P, on_invalid="mask")
    assert list(masked.valid) == [True, True, False]
    assert np.isnan(masked.value.hz[2]).all() and np.isnan(masked.value.modes[2]).all()
    for i in range(2):
        one = robot.natural_frequencies(P[i])
        np.testing.assert_array_equal(masked.value.hz[i], one.hz)
        np.testing.assert_array_equal(masked.value.modes[i], one.modes)


def test_a_mass_that_is_not_positive_definite_is_refused():
    """A platform of 1e4 kg whose inertia about A (1e-6 kg m^2) is far below m r^2: with
    elastic drives it moves in x, y and turns, and its inertia about its centre is negative."""
    m = springs(pf.paper_machine(), mN=1e4, IN=1e-6, k_slider=1e8)
    with pytest.raises(pf.InvalidSampleError, match="consistent mass is not positive definite"):
        pf.Manipulator(machine=m).natural_frequencies(P0)


def test_a_maps_frequencies_are_the_point_calls():
    for machine in (pf.paper_machine(), FOUR):
        robot = pf.Manipulator(machine=springs(machine, k_slider=1e8))
        x, y = np.array([-0.2, 0.0, 0.15]), np.array([0.45, 0.7])
        m = pf.workspace_map(robot, x, y, alpha=0.05, frequencies=True)
        assert m.extra["hz"].shape == (3, 2, 3) and m.extra["lowest_hz"].shape == (2, 3)
        for r, yy in enumerate(y):
            for c, xx in enumerate(x):
                want = robot.natural_frequencies([xx, yy, 0.05]).hz
                np.testing.assert_array_equal(m.extra["hz"][:, r, c], want)
        assert m.lowest_hz[1, 2] == m.extra["hz"][0, 1, 2]
        assert m.settings["frequencies"]["coordinates"] == ["dx", "dy", "d_alpha", "s1", "s2"]


def test_a_sweeps_frequencies_are_those_along_the_path():
    pytest.importorskip("pandas")
    path = pf.paper_trajectory(n=101)
    df = pf.sweep(
        {"k_slider": [1e8, np.inf]},
        cases=["one"],
        trajectory=path,
        metrics=["frequencies"],
        check_struts=False,
    )
    for row, k in zip(df.itertuples(), (1e8, np.inf)):
        robot = pf.Manipulator.paper_case("one", params=pf.Parameters.paper().replace(k_slider=k))
        hz = robot.natural_frequencies(path.p).hz
        assert row.min_lowest_hz == hz[:, 0].min() and row.max_lowest_hz == hz[:, 0].max()
        assert row.max_highest_hz == hz[:, -1].max()
    assert df.attrs["units"]["min_lowest_hz"] == "Hz"
    fam = pf.sweep(
        {"struts": [3, 4]},
        trajectory=path,
        machine=FOUR,
        metrics=["frequencies"],
        check_struts=False,
    )
    hz = pf.Manipulator(machine=FOUR).natural_frequencies(path.p).hz
    assert fam.min_lowest_hz.iloc[1] == hz[:, 0].min()
