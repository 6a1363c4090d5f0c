"""The small-deformation model's validity: results outside it come with a warning.

Truth: the deformation the kernels return, against the stated limits (0.01 rad, 1 % strain).
Since d_alpha is proportional to 1/E0 when the joints are rigid, scaling E0 moves a result
across the limit by a factor known in advance.
"""

import warnings

import numpy as np
import pytest
from reference import parameter_sets

import pkmflex as pf
from pkmflex.engine import validity
from pkmflex.model import errors

pytestmark = pytest.mark.filterwarnings("ignore::pkmflex.model.errors.PkmflexWarning")


def _rigid_joints(par):
    return par.replace(k=1e30)


@pytest.mark.parametrize("name", parameter_sets.SETS)
def test_the_paper_study_is_well_inside(name):
    robot = pf.Manipulator(parameter_sets.SETS[name], actuators=("q1", "q2", "l1", "l2", "l3"))
    res = pf.simulate(robot, pf.paper_trajectory(n=301))
    assert np.abs(res.d_alpha).max() < 1e-2 * validity.D_ALPHA_MAX
    assert res.validity == []


@pytest.mark.parametrize("name", parameter_sets.SETS)
def test_the_warning_fires_exactly_past_the_limit(name):
    base = _rigid_joints(parameter_sets.SETS[name])
    robot = pf.Manipulator(base, actuators=("q1", "q2", "l2"))
    p, pd, pdd = pf.random_states(50, seed=2, robot=robot)
    da = np.abs(robot.deformation(p, pd, pdd).d_alpha).max()
    # d_alpha ~ 1/E0 with rigid joints: put the largest sample 5 % above / below the limit
    for factor, warns in ((1.05, True), (0.95, False)):
        E0 = base.E0 * da / (factor * validity.D_ALPHA_MAX)
        weak = pf.Manipulator(base.replace(E0=E0), actuators=("q1", "q2", "l2"))
        with warnings.catch_warnings(record=True) as record:
            warnings.simplefilter("always")
            d = weak.deformation(p, pd, pdd)
        got = [w for w in record if issubclass(w.category, errors.ValidityWarning)]
        assert np.abs(d.d_alpha).max() == pytest.approx(factor * validity.D_ALPHA_MAX, rel=1e-9)
        strain = validity.strain(base, d.u, d.u_joint).max()
        assert (len(got) == 1) == (warns or strain > validity.STRAIN_MAX)
        if warns:
            assert "|d_alpha| = " in str(got[0].message) and "check E0" in str(got[0].message)
            assert got[0].filename == __file__  # points at the caller


def test_the_issue_example_is_flagged_by_python_and_the_command_line(tmp_path):
    par = pf.Parameters.paper().replace(E0=2.1e-11)
    robot = pf.Manipulator(par, actuators=("q1", "q2", "l1", "l2", "l3"))
    with pytest.warns(errors.ValidityWarning, match="outside the model's validity"):
        res = pf.simulate(robot, pf.paper_trajectory(n=51))
    assert np.abs(res.d_alpha).max() > 1e16
    assert len(res.validity) == 3  # d_alpha, strain, what to check
    with warnings.catch_warnings():
        warnings.simplefilter("error", errors.ValidityWarning)
        res.max_payload()  # the result already warned


def test_masked_samples_do_not_count():
    robot = pf.Manipulator(pf.Parameters.paper().replace(E0=2.1e-11), actuators=("q1", "q2", "l2"))
    p = np.array([[9.0, 0.4, 0.0], [0.1, 0.5, 0.2]])
    z = np.zeros((2, 3))
    with pytest.warns(errors.ValidityWarning, match="at 1 sample"):
        m = robot.deformation(p, z, z, on_invalid="mask")
    assert m.counts == {"unreachable": 1}


def test_findings_name_the_largest_sample_and_count_like_numpy():
    """The one compiled pass of ``findings`` against the same statistics by NumPy."""
    base = pf.Parameters.paper()
    rng = np.random.default_rng(3)
    n = 5000
    d_alpha = rng.normal(0.0, 4e-3, n)
    u = rng.normal(0.0, 2e-3, (n, 3))
    uj = rng.normal(0.0, 2e-3, (n, 3))
    d_alpha[17] = np.nan
    u[29] = np.nan
    uj[29] = np.nan
    scale = np.array([max(base.l11, base.l12), max(base.l21, base.l22), max(base.l31, base.l32)])
    with np.errstate(invalid="ignore"):
        da = np.abs(d_alpha)
        e = ((np.abs(u) + np.abs(uj)) / scale).max(axis=1)
    lines = validity.findings(base, d_alpha, u, u_joint=uj, offset=100)
    for values, limit, line in zip(
        (da, e), (validity.D_ALPHA_MAX, validity.STRAIN_MAX), lines[:2], strict=True
    ):
        with np.errstate(invalid="ignore"):
            over = values > limit
        k = int(np.nanargmax(np.where(over, values, -np.inf)))
        assert f"= {values[k]:.3g}" in line
        assert f"at sample {100 + k} " in line
        assert f"at {int(over.sum())} sample(s)" in line


def test_the_other_distributions_warn_too():
    par = pf.Parameters.paper().replace(E0=2.1e-11)
    robot = pf.Manipulator(par, actuators=("q1", "q2", "l1", "l2", "l3"))
    p, pd, pdd = pf.random_states(20, seed=4, robot=pf.Manipulator.paper_case("two"))
    with pytest.warns(errors.ValidityWarning, match="outside the model's validity"):
        d = robot.deformation(p, pd, pdd, distribution="weighted", weights=[1, 1, 1, 2, 3])
    assert np.abs(d.d_alpha).max() > validity.D_ALPHA_MAX
