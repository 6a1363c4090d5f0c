"""The force distributions over the redundant actuators against independent references.

Every reference works in the actuator forces themselves (``distribution_reference``): the
balance from ``robot.jacobian`` and ``robot.generalized_forces``, d_alpha as a function of tau
from the Eq. 49 kernel at given forces, the linear programs by ``scipy.optimize.linprog``
(HiGHS) and the 2-norm tie-breaks by an explicit KKT enumeration. 1000 random states per case
and parameter set; the limits are chosen so that some samples are infeasible, some reach
d_alpha = 0 (a segment of minimizers, the tie-break decides) and the others end on a vertex.
"""

import hashlib
from pathlib import Path

import numpy as np
import pytest
from reference import distribution_reference as ref
from reference import parameter_sets

import pkmflex as pf
from pkmflex.engine import batches, kernels
from pkmflex.forces import chains, distributions, exact, exact_payload, payload

pytestmark = pytest.mark.filterwarnings("ignore::pkmflex.PkmflexWarning")

N = 1000
#: Per-joint force limits (N), distinct, so that joint order and dict handling matter.
LIMITS = {"q1": 9000.0, "q2": 8500.0, "l1": 3500.0, "l2": 4000.0, "l3": 3000.0}
LIM5 = np.array([LIMITS[j] for j in ("q1", "q2", "l1", "l2", "l3")])
#: The tolerance of the issue (relative); the agreement measured is far better.
RTOL = 1e-9


def states(robot, n=N, seed=5):
    p, pd, pdd = pf.random_states(n, seed=seed, robot=robot, pddot_scale=4.0)
    f = np.random.default_rng(seed + 1).normal(0.0, 400.0, (n, 3))
    return p, pd, pdd, f


@pytest.fixture(
    scope="module",
    params=[(s, c) for s in parameter_sets.SETS for c in ("one", "two")],
    ids=lambda sc: f"{sc[0]}-{sc[1]}",
)
def setup(request):
    """A machine, its states, the reference problem and each strategy's forces (masked)."""
    sname, case = request.param
    robot = pf.Manipulator.paper_case(case, parameter_sets.SETS[sname])
    p, pd, pdd, f = states(robot)
    J, rhs, a0, b = ref.problem(robot, p, pd, pdd, f)
    act = robot.active > 0
    out = {
        "robot": robot,
        "x": (p, pd, pdd, f),
        "J": J,
        "rhs": rhs,
        "a0": a0,
        "b": b,
        "act": act,
        "lim": LIM5[act],
    }
    for name in ("min-deformation", "min-max-force"):
        out[name] = robot.deformation(
            p, pd, pdd, f, distribution=name, tau_max=LIMITS, on_invalid="mask"
        )
    return out


def _rel(a, ref_, axis=1):
    return np.max(np.abs(a - ref_), axis=axis) / np.linalg.norm(ref_, axis=axis)


def test_kernel_projector_and_affine_map(setup):
    """The emitted P is the projector onto null(J_a^T) (by SVD), a0 and b are those of the
    Eq. 49 kernel at given forces, and the kernel's tau is the full chain's, bit for bit."""
    robot = setup["robot"]
    p, pd, pdd, f = setup["x"]
    raw = batches.evaluate(robot, "redundancy", p, pdot=pd, pddot=pdd, f_ext=f)
    iu = np.triu_indices(5)
    Pm = np.zeros((N, 5, 5))
    Pm[:, iu[0], iu[1]] = raw["P"]
    Pm = Pm + np.triu(Pm, 1).transpose(0, 2, 1)
    Jfull = robot.jacobian(p) * robot.active[None, :, None]
    U, sv, _ = np.linalg.svd(Jfull)
    ref_P = np.eye(5) - np.einsum("nik,njk->nij", U[:, :, :3], U[:, :, :3])
    ref_P *= np.outer(robot.active, robot.active)
    assert np.max(np.abs(Pm - ref_P)) < 1e-13
    a0, b = ref.deformation_affine(robot, p, pd, pdd)
    assert np.max(np.abs(raw["a0"] - a0)) < 1e-12 * np.max(np.abs(a0))
    assert np.max(np.abs(raw["b"] - b[:, 2:])) < 1e-12 * np.max(np.abs(b))
    assert np.all(b[:, :2] == 0.0)
    np.testing.assert_array_equal(raw["tau"], robot.actuator_forces(p, pd, pdd, f))


def test_weighted_is_the_closed_form(setup):
    robot, act = setup["robot"], setup["act"]
    p, pd, pdd, f = setup["x"]
    weights = np.array([2.0e-8, 0.7e-8, 9.0e-8, 5.0e-8, 3.0e-8])
    tau = robot.actuator_forces(p, pd, pdd, f, distribution="weighted", weights=weights)
    want = ref.weighted(setup["J"], setup["rhs"], weights[act])
    assert np.max(_rel(tau[:, act], want)) < 1e-13
    assert np.all(tau[:, ~act] == 0.0)
    # default weights 1 / tau_max^2
    tau = robot.actuator_forces(p, pd, pdd, f, distribution="weighted", tau_max=LIMITS)
    want = ref.weighted(setup["J"], setup["rhs"], LIM5[act] ** -2)
    assert np.max(_rel(tau[:, act], want)) < 1e-13


def test_min_max_force_against_linprog(setup):
    act, lim = setup["act"], setup["lim"]
    got = setup["min-max-force"]
    s_ref, tau_ref = ref.least_ratio(setup["J"], setup["rhs"], lim)
    # infeasible exactly where the least ratio exceeds 1 (away from rounding of the limit)
    clear = np.abs(s_ref - 1.0) > 1e-9
    assert np.array_equal(~got.valid[clear], (s_ref > 1.0)[clear])
    assert set(got.counts) <= {"infeasible"} and 0 < got.report.n_invalid < N / 2
    # the optimum itself at the feasible samples: ratio and forces (the vertex is unique)
    ok = got.valid
    tau = got.value.tau[ok][:, act]
    assert np.max(np.abs(np.max(np.abs(tau) / lim, axis=1) - s_ref[ok])) < RTOL
    assert np.max(_rel(tau, tau_ref[ok])) < RTOL
    _balanced(setup, tau, ok)


def test_min_deformation_against_linprog_and_a_qp(setup):
    robot, act, lim = setup["robot"], setup["act"], setup["lim"]
    a0, b, J, rhs = setup["a0"], setup["b"], setup["J"], setup["rhs"]
    got = setup["min-deformation"]
    value, tau_lp, feasible = ref.least_deformation(J, rhs, a0, b, lim)
    s_ref, _ = ref.least_ratio(J, rhs, lim)
    clear = np.abs(s_ref - 1.0) > 1e-9
    assert np.array_equal(got.valid[clear], feasible[clear])
    ok = got.valid & feasible
    tau = got.value.tau[ok][:, act]
    scale = np.sum(np.abs(b) * lim, axis=1)[ok]  # the largest change of d_alpha
    assert np.max(np.abs(np.abs(got.value.d_alpha[ok]) - value[ok]) / scale) < RTOL
    assert np.all(np.abs(tau) <= lim * (1 + 1e-12))
    _balanced(setup, tau, ok)
    # d_alpha = 0 reachable: a segment of minimizers, the least 2-norm on it (a QP)
    zero = value[ok] <= 1e-13 * scale
    k = J.shape[1]
    G = np.broadcast_to(np.r_[np.eye(k), -np.eye(k)], (int(zero.sum()), 2 * k, k)).copy()
    h = np.broadcast_to(np.r_[lim, lim], (int(zero.sum()), 2 * k)).copy()
    Jz, rz, bz, az = J[ok][zero], rhs[ok][zero], b[ok][zero], a0[ok][zero]
    tau_qp = ref.least_norm(Jz, rz, G, h, E=bz[:, None, :], e=-az[:, None])
    assert np.isfinite(tau_qp).all()
    assert np.max(_rel(tau[zero], tau_qp)) < RTOL
    # otherwise a vertex of the feasible set: linprog's
    assert np.max(_rel(tau[~zero], tau_lp[ok][~zero])) < RTOL
    if robot.actuators[-1] == "l3":
        assert zero.sum() > 50 and (~zero).sum() > 50  # both branches exercised


def _balanced(setup, tau, ok):
    J, rhs = setup["J"][ok], setup["rhs"][ok]
    res = np.einsum("nki,nk->ni", J, tau) - rhs
    assert np.max(np.abs(res)) < 1e-9 * np.max(np.abs(rhs))


def test_deformation_under_a_strategy_is_eq49_at_its_forces(setup):
    robot = setup["robot"]
    p, pd, pdd, f = setup["x"]
    d = setup["min-deformation"].value
    ok = setup["min-deformation"].valid
    want = ref.d_alpha_of(robot, p[ok], pd[ok], pdd[ok], d.tau[ok])
    assert np.max(np.abs(d.d_alpha[ok] - want)) < 1e-20
    forces = robot.actuator_forces(
        p, pd, pdd, f, distribution="min-deformation", tau_max=LIMITS, on_invalid="mask"
    )
    np.testing.assert_array_equal(forces.value[ok], d.tau[ok])
    # the least |d_alpha| is never above the minimum-norm one where that fits in the limits
    mn = robot.deformation(p, pd, pdd, f)
    fits = ok & np.all(np.abs(mn.tau) <= LIM5 * (1 - 1e-12), axis=1)
    assert np.all(np.abs(d.d_alpha[fits]) <= np.abs(mn.d_alpha[fits]) * (1 + 1e-12) + 1e-20)


def test_optimal_payload_against_linprog(setup):
    robot, lim = setup["robot"], setup["lim"]
    p, pd, pdd, f = setup["x"]
    n = 400
    unit = np.zeros((n, 3))
    unit[:, 0] = 1.0
    allow = 5e-5
    fx, binding = payload.distributed_payload(
        robot, p[:n], pd[:n], pdd[:n], f[:n], unit, LIM5, allow, "optimal"
    )
    want = ref.largest_payload(
        setup["J"][:n], setup["rhs"][:n], setup["a0"][:n], setup["b"][:n], lim, allow, unit
    )
    assert np.array_equal(fx == 0.0, want == 0.0) and np.isfinite(want).all()
    pos = want > 0
    assert 50 < pos.sum() < n
    assert np.max(np.abs(fx[pos] - want[pos]) / want[pos]) < RTOL
    # r + 1 limits bind together (d_alpha among them where the deformation matters)
    sizes = np.array([len(b.split("+")) for b in binding[pos]])
    assert np.all(sizes <= robot.active.sum() - 2)


def test_min_max_force_payload_is_where_its_limits_are_first_reached(setup):
    robot = setup["robot"]
    p, pd, pdd, f = (a[:300] for a in setup["x"])
    traj = pf.Trajectory(
        t=np.arange(300.0),
        p=p,
        pdot=pd,
        pddot=pdd,
        s=np.zeros(300),
        sdot=np.zeros(300),
        sddot=np.zeros(300),
        sdddot=np.zeros(300),
        start=p[0],
        end=p[-1],
        v_max=1.0,
        a_max=1.0,
        j_max=1.0,
    )
    res = pf.simulate(robot, traj, f_ext=f, distribution="min-norm")
    allow = 5e-5
    pay = res.max_payload(allow, LIMITS, distribution="min-max-force")
    opt = res.max_payload(allow, LIMITS, distribution="optimal")
    assert np.all(pay.fx_max <= opt.fx_max * (1 + 1e-12))

    def within(fx):
        load = f + np.column_stack([fx, np.zeros(300), np.zeros(300)])
        d = robot.deformation(
            p, pd, pdd, load, distribution="min-max-force", tau_max=LIMITS, on_invalid="mask"
        )
        return d.valid & (np.abs(d.value.d_alpha) <= allow)

    pos = (pay.fx_max > 0) & np.isfinite(pay.fx_max)
    assert pos.sum() > 50
    # within every limit on the whole of [0, fx_max), beyond it not
    for frac in np.linspace(0.0, 1.0, 21)[:-1]:
        assert np.all(within(pay.fx_max * frac)[pos])
    assert np.all(within(pay.fx_max * (1 - 1e-9))[pos])
    assert not np.any(within(pay.fx_max * (1 + 1e-9) + 1e-9)[pos])
    zero = pay.fx_max == 0
    assert np.all(~within(np.full(300, 1e-6))[zero])


def test_min_deformation_payload_is_the_optimal_one(setup):
    robot = setup["robot"]
    p, pd, pdd, f = (a[:200] for a in setup["x"])
    unit = np.tile([1.0, 0.0, 0.0], (200, 1))
    opt, _ = payload.distributed_payload(robot, p, pd, pdd, f, unit, LIM5, 5e-5, "optimal")
    md, _ = payload.distributed_payload(robot, p, pd, pdd, f, unit, LIM5, 5e-5, "min-deformation")
    np.testing.assert_array_equal(md, opt)
    pos = (opt > 0) & np.isfinite(opt)
    for scale, inside in ((1 - 1e-9, True), (1 + 1e-9, False)):
        d = robot.deformation(
            p,
            pd,
            pdd,
            f + unit * (opt * scale)[:, None],
            distribution="min-deformation",
            tau_max=LIMITS,
            on_invalid="mask",
        )
        ok = d.valid & (np.abs(d.value.d_alpha) <= 5e-5)
        assert np.all(ok[pos] == inside)


@pytest.mark.parametrize("sname", list(parameter_sets.SETS))
def test_without_redundancy_every_strategy_is_min_norm(sname):
    robot = pf.Manipulator.paper_case("none", parameter_sets.SETS[sname])
    p, pd, pdd, f = states(robot, 300)
    mn = robot.actuator_forces(p, pd, pdd, f)
    fits = np.all(np.abs(mn) <= LIM5, axis=1)
    for name in ("weighted", "min-deformation", "min-max-force"):
        r = robot.actuator_forces(
            p, pd, pdd, f, distribution=name, tau_max=LIMITS, on_invalid="mask"
        )
        np.testing.assert_allclose(r.value[fits], mn[fits], rtol=0, atol=1e-12 * np.abs(mn).max())
        if name != "weighted":
            assert np.array_equal(r.valid, fits)
    traj_like = pf.paper_trajectory(n=101)
    res = pf.simulate(robot, traj_like)
    mnp = res.max_payload(tau_max=LIMITS)
    for name in ("optimal", "min-deformation", "min-max-force"):
        other = res.max_payload(tau_max=LIMITS, distribution=name)
        np.testing.assert_allclose(other.fx_max, mnp.fx_max, rtol=1e-12)
        assert np.array_equal(other.binding, mnp.binding)


def test_the_default_is_bit_identical_to_the_minimum_norm_kernel():
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd, f = states(robot, 500)
    soa = [np.ascontiguousarray(a.T) for a in (p, pd, pdd, f)]
    tau, d, c = np.empty((5, 500)), np.empty((1, 500)), np.empty((1, 500))
    kernels.full_chain(*soa, robot.theta, robot.active, tau, d, c)
    np.testing.assert_array_equal(robot.actuator_forces(p, pd, pdd, f), tau.T + 0.0)
    np.testing.assert_array_equal(
        robot.actuator_forces(p, pd, pdd, f, distribution="min-norm", tau_max=None), tau.T + 0.0
    )
    np.testing.assert_array_equal(robot.deformation(p, pd, pdd, f).d_alpha, d[0])


def test_ties_of_min_max_force_by_the_least_norm():
    """An actuator whose force the balance fixes (its row of the null space is zero) and that
    sets the least ratio by itself: every lam keeping the others below it is optimal, and the
    least 2-norm among them is a QP (here checked against the KKT enumeration)."""
    rng = np.random.default_rng(3)
    n = 200
    J = rng.normal(size=(n, 5, 3))
    J[:, :, 0] = 0.0
    J[:, 0, 0] = 1.0  # e_0 in range(J): actuator q1 is fixed
    rhs = rng.normal(size=(n, 3)) * 1000.0
    lim = np.array([2000.0, 5000.0, 4000.0, 6000.0, 5000.0])
    rhs[:, 0] = 2500.0 * np.sign(rhs[:, 0])  # |tau_q1| = 2500 N: ratio 1.25 on its own
    tau_mn = np.einsum("nij,nj->ni", np.linalg.pinv(np.swapaxes(J, 1, 2)), rhs)
    Pm = np.eye(5) - np.einsum("nij,njk->nik", J, np.linalg.pinv(J))
    iu = np.triu_indices(5)
    P = np.ascontiguousarray(Pm[:, iu[0], iu[1]].T)
    a0 = rng.normal(size=(1, n)) * 1e-5
    b = np.ascontiguousarray((rng.normal(size=(n, 3)) * 1e-8).T)
    out = np.empty((5, n)), np.empty((1, n)), np.empty((1, n))
    exact.distribute(
        np.ascontiguousarray(tau_mn.T),
        P,
        a0,
        b,
        np.ones(5),
        lim,
        lim**-2,
        exact.MIN_MAX_FORCE,
        *out,
    )
    s_ref, _ = ref.least_ratio(J, rhs, lim)
    tie = np.abs(s_ref - 1.25) < 1e-12  # q1 alone sets the least ratio
    assert tie.sum() > 150
    assert np.max(np.abs(out[2][0] - s_ref)) < RTOL
    G = np.broadcast_to(np.r_[np.eye(5), -np.eye(5)], (n, 10, 5)).copy()
    h = (s_ref[:, None] * np.r_[lim, lim]) * (1 + 1e-13)
    want = ref.least_norm(J[tie], rhs[tie], G[tie], h[tie])
    assert np.max(_rel(out[0].T[tie], want)) < RTOL


def test_infeasible_is_its_own_reason_named_with_the_sample():
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd, f = states(robot, 50)
    mn = robot.actuator_forces(p, pd, pdd, f)
    with pytest.raises(pf.InvalidSampleError, match="infeasible") as err:
        robot.actuator_forces(p, pd, pdd, f, distribution="min-max-force", tau_max=100.0)
    assert err.value.index == 0 and err.value.reason.startswith("infeasible")
    m = robot.deformation(
        p, pd, pdd, f, distribution="min-deformation", tau_max=100.0, on_invalid="mask"
    )
    assert m.counts == {"infeasible": 50} and np.isnan(m.value.tau).all()
    assert "infeasible" in pf.REASONS and np.all(m.report.reasons == "infeasible")
    # a later sample: its index in the whole batch, across chunks
    big = float(np.abs(mn).max()) * 1.01
    p2 = np.repeat(p[:1], 70000, axis=0)
    f2 = np.repeat(f[:1], 70000, axis=0)
    f2[69000, 0] += 1e6
    with pytest.raises(pf.InvalidSampleError, match="sample 69000"):
        robot.actuator_forces(p2, pd[0], pdd[0], f2, distribution="min-deformation", tau_max=big)


@pytest.mark.parametrize("strategy", distributions.CONSTRAINED)
def test_the_infeasible_message_names_the_factor_that_just_fits(strategy):
    # s* scales as 1 / tau_max: limits s* times as large are the least that fit (the message's
    # claim), checked by the solver itself on either side of it
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd, f = states(robot, 1)
    lim = np.array([9000.0, 8000.0, 3000.0, 2500.0, 2000.0])
    with pytest.raises(pf.InvalidSampleError) as err:
        robot.actuator_forces(p, pd, pdd, f, distribution=strategy, tau_max=lim)
    factor = float(err.value.reason.split("limits ")[1].split(" times")[0])
    assert factor > 1.0
    wider = lim * factor * (1 + 1e-5)
    ok = robot.actuator_forces(p, pd, pdd, f, distribution=strategy, tau_max=wider)
    assert (np.abs(ok[0]) <= wider * (1 + 1e-12)).all()  # at a limit, up to rounding
    with pytest.raises(pf.InvalidSampleError, match="infeasible"):
        robot.actuator_forces(
            p, pd, pdd, f, distribution=strategy, tau_max=lim * factor * (1 - 1e-5)
        )


@pytest.mark.parametrize(
    "kw, match",
    [
        ({"distribution": "min-normal"}, "unknown distribution 'min-normal'"),
        ({"distribution": None}, "unknown distribution None"),
        ({"distribution": "min-max-force", "tau_max": 0.0}, "tau_max must be positive"),
        ({"distribution": "min-max-force", "tau_max": -1e3}, "tau_max must be positive"),
        ({"distribution": "min-deformation", "tau_max": np.inf}, "tau_max must be positive"),
        (
            {"distribution": "min-deformation", "tau_max": [1e4, np.nan, 1e4, 1e4, 1e4]},
            "tau_max must be positive",
        ),
        ({"distribution": "min-deformation", "tau_max": [1e4, 1e4]}, "tau_max must be a number"),
        ({"distribution": "min-deformation", "tau_max": {"l4": 1e3}}, "unknown actuator"),
        ({"distribution": "min-deformation", "tau_max": None}, "give tau_max"),
        ({"distribution": "min-max-force", "tau_max": None}, "give tau_max"),
        ({"distribution": "weighted", "tau_max": None}, "needs weights or tau_max"),
        (
            {"distribution": "weighted", "weights": [1.0, 1.0, 0.0, 1.0, 1.0]},
            "weights must be positive",
        ),
        ({"distribution": "weighted", "weights": np.nan}, "weights must be positive"),
        ({"distribution": "weighted", "weights": {"q1": 1.0}}, "weights has no value"),
        ({"distribution": "min-norm", "weights": 1.0}, "weights apply to distribution='weighted'"),
        ({"tau_max": "1e4"}, "tau_max must be a number"),
    ],
)
def test_bad_settings_are_refused_by_name(kw, match):
    robot = pf.Manipulator.paper_case("one")
    z = np.zeros(3)
    with pytest.raises(ValueError, match=match):
        robot.actuator_forces([0.0, 0.4, 0.0], z, z, **kw)
    with pytest.raises(ValueError, match=match):
        robot.deformation([0.0, 0.4, 0.0], z, z, **kw)


def test_simulate_and_max_payload_settings():
    robot = pf.Manipulator.paper_case("two")
    traj = pf.paper_trajectory(n=51)
    res = pf.simulate(robot, traj, distribution="min-max-force", tau_max=LIMITS)
    assert res.distribution == "min-max-force" and res.tau_max.tolist() == LIM5.tolist()
    direct = robot.actuator_forces(
        traj.p, traj.pdot, traj.pddot, distribution="min-max-force", tau_max=LIMITS
    )
    np.testing.assert_array_equal(res.tau, direct)
    pay = res.max_payload(tau_max=LIMITS)  # the result's own distribution
    assert pay.distribution == "min-max-force"
    np.testing.assert_array_equal(
        pay.fx_max, res.max_payload(tau_max=LIMITS, distribution="min-max-force").fx_max
    )
    mn = pf.simulate(robot, traj)
    np.testing.assert_array_equal(
        res.max_payload(distribution="min-norm").fx_max, mn.max_payload().fx_max
    )
    with pytest.raises(ValueError, match="unknown distribution 'best'"):
        res.max_payload(distribution="best")
    with pytest.raises(ValueError, match="weights apply"):
        res.max_payload(distribution="optimal", weights=1.0)
    with pytest.raises(pf.InvalidSampleError, match="infeasible"):
        pf.simulate(robot, traj, distribution="min-deformation", tau_max=500.0)


@pytest.mark.parametrize("sname", parameter_sets.SETS)
@pytest.mark.parametrize("case", ("none", "one", "two"))
def test_force_family_against_the_jacobian_and_the_eq49_kernel(sname, case):
    robot = pf.Manipulator.paper_case(case, parameter_sets.SETS[sname])
    p, pd, pdd, f = states(robot, 300)
    fam = robot.force_family(p, pd, pdd, f)
    r = int(robot.active.sum()) - 3
    assert fam.null_space.shape == (300, 5, r)
    J, rhs, a0, b = ref.problem(robot, p, pd, pdd, f)
    act = robot.active > 0
    N = fam.null_space[:, act, :]
    scale = np.linalg.norm(J, axis=(1, 2))
    # an orthonormal basis of null(J_a^T), zero rows for the inactive actuators
    assert np.max(np.abs(np.einsum("nkc,nkr->ncr", J, N)), initial=0.0) <= 1e-13 * scale.max()
    np.testing.assert_allclose(
        np.einsum("nkr,nks->nrs", N, N), np.broadcast_to(np.eye(r), (300, r, r)), atol=1e-13
    )
    assert (fam.null_space[:, ~act, :] == 0).all()
    # every member balances the motion: J_a^T tau = Q - Q_ext (the generalized forces)
    lam = np.random.default_rng(8).normal(0.0, 2000.0, (300, r))
    tau = fam.tau(lam)
    np.testing.assert_allclose(
        np.einsum("nkc,nk->nc", J, tau[:, act]), rhs, rtol=0, atol=1e-9 * np.abs(rhs).max()
    )
    # d_alpha affine in tau: the Eq. 49 kernel at those forces, and its finite differences
    np.testing.assert_allclose(
        fam.d_alpha(tau), ref.d_alpha_of(robot, p, pd, pdd, tau), rtol=1e-9, atol=1e-18
    )
    np.testing.assert_allclose(fam.a0, a0, rtol=1e-9, atol=1e-18)
    np.testing.assert_allclose(fam.b[:, act], b, rtol=1e-6, atol=1e-18)


def test_force_family_of_one_sample_and_masked():
    robot = pf.Manipulator.paper_case("two")
    p, pd, pdd, f = states(robot, 2)
    one = robot.force_family(p[0], pd[0], pdd[0], f[0])
    both = robot.force_family(p, pd, pdd, f)
    np.testing.assert_array_equal(one.tau_min_norm, both.tau_min_norm[0])
    assert one.null_space.shape == (5, 2) and np.ndim(one.a0) == 0
    bad = p.copy()
    bad[1, 0] = 9.0  # unreachable
    m = robot.force_family(bad, pd, pdd, f, on_invalid="mask")
    assert m.counts == {"unreachable": 1}
    assert np.isnan(m.value.null_space[1]).all() and np.isfinite(m.value.null_space[0]).all()
    with pytest.raises(pf.InvalidSampleError, match="sample 1"):
        robot.force_family(bad, pd, pdd, f)


def test_the_emitted_programs_use_the_strategy_codes_of_lpsolve():
    programs = kernels.distribution
    assert (programs.WEIGHTED, programs.MIN_DEFORMATION, programs.MIN_MAX_FORCE) == (
        exact.WEIGHTED,
        exact.MIN_DEFORMATION,
        exact.MIN_MAX_FORCE,
    )
    assert kernels.ONE_PASS_DISTRIBUTIONS[exact.MIN_DEFORMATION] is (programs.min_deformation_chain)


def test_the_payload_programs_record_the_helpers_they_compile_in():
    """The payload's programs (exact_payload.py) call helpers of exact.py, whose code Numba keeps
    in exact_payload.py's cache entry, checked against that file alone: the digest of those
    helpers recorded there must be current, so that changing them changes exact_payload.py too
    (and Numba compiles its programs again)."""
    text = Path(exact.__file__).read_text(encoding="utf-8")
    start = text.index("#: Absolute error of the orthonormal basis")
    end = text.index("# -- the least ratio s*")
    digest = hashlib.sha256(text[start:end].encode()).hexdigest()
    assert exact_payload.HELPERS_SHA256 == digest, (
        "the helpers exact_payload.py takes from exact.py changed: check its programs and set "
        f"HELPERS_SHA256 = {digest!r} there"
    )


def test_the_compiled_programs_are_written_for_the_widths_of_the_machine_description():
    """exact.py's compiled programs (and the payload's, through scaled_rows) take their widths
    from constants of their own file, for Numba's cache: they must be the description's, the
    rows of the redundancy kernel's outputs they read (the forces per joint, b per strut, the
    struts last), and a machine of other widths is refused at import."""
    from pkmflex.model import machine

    assert (exact.N_JOINTS, exact.N_STRUTS) == (machine.N_JOINTS, machine.N_STRUTS)
    tau_rows, P_rows, b_rows = (machine.output("redundancy_chain", k)[0] for k in ("tau", "P", "b"))
    assert (tau_rows, P_rows, b_rows) == (
        exact.N_JOINTS,
        exact.N_JOINTS * (exact.N_JOINTS + 1) // 2,
        exact.N_STRUTS,
    )
    assert machine.output("redundancy_chain", "b")[2] == tuple(f"b[{s}]" for s in machine.STRUTS)
    assert machine.JOINTS[-machine.N_STRUTS :] == machine.STRUTS
    exact.check_widths(machine.JOINTS, machine.STRUTS)
    other = (
        (machine.JOINTS + ("l4",), machine.STRUTS + ("l4",)),  # one strut more
        (machine.JOINTS[1:], machine.STRUTS),  # one slider less
        (machine.STRUTS + machine.SLIDERS, machine.STRUTS),  # the struts first
    )
    for joints, struts in other:
        with pytest.raises(ImportError, match="must be extended for this machine"):
            exact.check_widths(joints, struts)


@pytest.mark.parametrize("sname", list(parameter_sets.SETS))
@pytest.mark.parametrize("strategy", ["weighted", "min-deformation", "min-max-force"])
def test_one_pass_chains_are_the_two_passes_they_fuse(strategy, sname):
    """The emitted one-pass chains (five active actuators) against the redundancy kernel's
    outputs run through ``exact.distribute``: the same forces, d_alpha and ratio at every
    sample the pass settles, and, through ``forces_chain`` (the pass, then the two passes for
    the samples it leaves), at every sample; the pose checks' quantities against the inverse
    kinematics. The limits leave some samples infeasible and some at d_alpha = 0. (Both paths
    run the same per-sample program: this checks the fusion; the program itself is checked
    against linprog and the KKT enumeration above, through the API, which runs the one pass.)"""
    robot = pf.Manipulator.paper_case("two", parameter_sets.SETS[sname])
    n = 3000
    p, pd, pdd, f = (np.ascontiguousarray(a.T) for a in states(robot, n, seed=11))
    theta, w = robot._theta, robot._active
    lim, wts = LIM5, LIM5**-2.0
    code = distributions.CODES[strategy]
    fused = np.empty((5, n)), np.empty((1, n)), np.empty((1, n)), np.empty((1, n))
    cond, checks = np.empty((1, n)), np.empty((7, n))
    kernels.ONE_PASS_DISTRIBUTIONS[code](p, pd, pdd, f, theta, w, lim, wts, *fused, cond, checks)
    tau_mn, P, a0, b, cond2 = (np.empty((k, n)) for k in (5, 15, 1, 3, 1))
    kernels.redundancy_chain(p, pd, pdd, f, theta, w, tau_mn, P, a0, b, cond2)
    two = np.empty((5, n)), np.empty((1, n)), np.empty((1, n))
    exact.distribute(tau_mn, P, a0, b, w, lim, wts, code, *two)
    settled = fused[3][0] > 0.0
    assert settled.mean() > 0.5
    scale = np.linalg.norm(two[0], axis=0)
    assert np.max(np.abs(fused[0] - two[0])[:, settled] / scale[settled]) < 1e-13
    assert np.max(np.abs(fused[1] - two[1])[:, settled]) < 1e-13 * np.max(np.abs(two[1]))
    np.testing.assert_allclose(fused[2][:, settled], two[2][:, settled], rtol=1e-13, atol=0)
    np.testing.assert_array_equal(cond, cond2)
    q, bsc, psc = np.empty((5, n)), np.empty((4, n)), np.empty((6, n))
    kernels.inverse_kinematics(p, theta, q, bsc, psc)
    np.testing.assert_allclose(checks[:5], q, rtol=1e-15, atol=1e-15)
    np.testing.assert_allclose(checks[5:], bsc[1::2], rtol=1e-15, atol=1e-15)
    chained = np.empty((5, n)), np.empty((1, n)), np.empty((1, n)), np.empty((1, n))
    chains.forces_chain(
        p,
        pd,
        pdd,
        f,
        theta,
        w,
        lim,
        wts,
        [code],
        chained[0],
        chained[1],
        chained[3],
        chained[2],
        np.empty((7, n)),
    )
    assert np.max(np.abs(chained[0] - two[0]) / scale) < 1e-13
    np.testing.assert_allclose(chained[2], two[2], rtol=1e-13, atol=0)
    if strategy != "weighted":
        s = two[2][0]
        assert (s > 1.0).sum() > 10 and (s <= 1.0).sum() > 10  # infeasible and feasible ones
        assert (~settled).sum() >= (s > 1.0).sum() * (strategy == "min-deformation")
