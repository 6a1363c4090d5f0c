"""The stiffness model (MODEL.md, "Stiffness") against routes that share no code with it.

- a kernel-free NumPy assembly of the same energy (tests/stiffness_reference.py: element rows
  from unit vectors, rigid rows as constraints, the sliders condensed out) at 1000 random states
  for rigid, mixed and all-finite stiffness sets and for actuator subsets with passive sliders;
- a nonlinear static equilibrium of the real geometry with finite springs, solved from positions
  only by scipy.optimize.root, which must reproduce ``compliance(p) @ w`` to second order in w;
- closed forms: with rigid sliders and links ``dx = dy = 0`` and
  ``d_alpha = g_alpha / sum_i k_i U_i^2``; for independent compliant chains the weighted
  minimum-norm force distribution; Eq. 49 weighted by ``k_i`` as the force-controlled
  counterpart; the platform sags under gravity.
Every value test runs on both parameter sets of tests/parameter_sets.py.
"""

import math

import numpy as np
import pytest
from reference import stiffness_reference as ref
from reference.parameter_sets import SETS

import pkmflex as pf

INF = math.inf
#: (k_slider, k_link) in N/m: the paper's rigid elements, each one finite, both finite.
STIFFNESS = {
    "rigid": (INF, INF),
    "drive": (1.0e8, INF),
    "link": (INF, 2.7e8),
    "finite": (1.0e8, 2.7e8),
}
#: The paper's machines and subsets with a passive slider (with and without its strut).
ACTUATORS = {
    "none": ("q1", "q2", "l2"),
    "one": ("q1", "q2", "l1", "l2"),
    "two": ("q1", "q2", "l1", "l2", "l3"),
    "passive2": ("q1", "l1", "l2", "l3"),
    "passive1": ("q2", "l1", "l2"),
    "passive12": ("l1", "l2", "l3"),
}


def machine(set_name, stiffness, actuators):
    k_slider, k_link = STIFFNESS[stiffness]
    par = SETS[set_name].replace(k_slider=k_slider, k_link=k_link)
    return par, pf.Manipulator(par, actuators=ACTUATORS[actuators])


def finite_condition(C, rank):
    """Condition number of the nonzero part of a compliance of known rank."""
    sv = np.linalg.svd(C, compute_uv=False)
    return sv[0] / sv[rank - 1]


def strut_chain_stiffness(par, lengths):
    """k_i = 1 / (l_i/(E0 SA) + 1/k) (N/m) for strut lengths (..., 3)."""
    return 1.0 / (lengths / (par.E0 * par.SA) + 1.0 / par.k)


# -- the NumPy assembly ---------------------------------------------------------------------------
@pytest.mark.parametrize("actuators", list(ACTUATORS))
@pytest.mark.parametrize("stiffness", list(STIFFNESS))
@pytest.mark.parametrize("set_name", list(SETS))
def test_compliance_against_numpy_assembly_of_the_energy(set_name, stiffness, actuators):
    par, robot = machine(set_name, stiffness, actuators)
    p, _, _ = pf.random_states(1000, seed=101, robot=robot)
    C = robot.compliance(p)
    rank = 3 - len(pf.stiffness.rigid_chains(robot))
    J = robot.jacobian(p)[:, robot.active > 0]
    cond_J = np.linalg.cond(J)
    worst = 0.0
    for k in range(p.shape[0]):
        C_ref = ref.compliance(par, ACTUATORS[actuators], p[k])
        err = np.abs(C[k] - C_ref).max() / np.abs(C_ref).max()
        # both routes lose accuracy like the conditioning of the problem
        worst = max(worst, err / max(cond_J[k], finite_condition(C_ref, rank)))
    assert worst < 1e-14
    # the rigid directions have exactly zero compliance
    if rank < 3:
        assert np.linalg.matrix_rank(C[0], tol=1e-12 * np.abs(C[0]).max()) == rank


@pytest.mark.parametrize("stiffness", list(STIFFNESS))
@pytest.mark.parametrize("set_name", list(SETS))
def test_compliance_is_symmetric_positive_semidefinite_and_stiffness_its_inverse(
    set_name, stiffness
):
    for actuators in ACTUATORS:
        par, robot = machine(set_name, stiffness, actuators)
        p, _, _ = pf.random_states(300, seed=7, robot=robot)
        C = robot.compliance(p)
        assert np.array_equal(C, np.swapaxes(C, 1, 2))
        lam = np.linalg.eigvalsh(C)
        assert (lam >= -1e-15 * lam[:, -1:]).all()
        if pf.stiffness.rigid_chains(robot):
            with pytest.raises(ValueError, match=r"rigid chain\(s\) q"):
                robot.stiffness(p)
            continue
        K = robot.stiffness(p)
        assert np.allclose(K, np.swapaxes(K, 1, 2), rtol=0, atol=1e-9 * np.abs(K).max())
        assert (np.linalg.eigvalsh(K) > 0).all()
        eye = np.einsum("nij,njk->nik", K, C)
        cond = np.linalg.cond(C)
        assert (np.abs(eye - np.eye(3)).max(axis=(1, 2)) < 1e-14 * cond).all()


# -- the nonlinear equilibrium --------------------------------------------------------------------
@pytest.mark.parametrize("actuators", ["none", "one", "two", "passive2", "passive12"])
@pytest.mark.parametrize("stiffness", list(STIFFNESS))
@pytest.mark.parametrize("set_name", list(SETS))
def test_nonlinear_equilibrium_reproduces_compliance_to_second_order(
    set_name, stiffness, actuators
):
    pytest.importorskip("scipy")
    par, robot = machine(set_name, stiffness, actuators)
    p, _, _ = pf.random_states(3, seed=23, robot=robot)
    rng = np.random.default_rng(24)
    for k in range(p.shape[0]):
        C = robot.compliance(p[k])
        w = rng.normal(0.0, 1.0, 3) * np.array([1.0, 1.0, 0.1])
        w *= 2e-5 / np.abs(C @ w).max()  # a displacement of 20 um or urad
        err = []
        for eps in (1.0, 0.5):
            dp = ref.equilibrium(par, ACTUATORS[actuators], p[k], eps * w)
            err.append(np.abs(dp - eps * C @ w).max())
        linear = np.abs(C @ w).max()
        # the difference is the second-order term: small, and a quarter at half the load
        assert err[0] < 1e-3 * linear
        assert 3.6 < err[0] / err[1] < 4.4


# -- the paper's model as a limit -----------------------------------------------------------------
@pytest.mark.parametrize("case", ["none", "one", "two"])
@pytest.mark.parametrize("set_name", list(SETS))
def test_rigid_sliders_and_links_rotate_the_platform_by_the_moment_over_sum_k_U2(set_name, case):
    par = SETS[set_name]
    robot = pf.Manipulator.paper_case(case, par)
    p, pd, pdd = pf.random_states(200, seed=31, robot=robot)
    f = np.random.default_rng(32).normal(0.0, [2e3, 2e3, 300.0], (200, 3))
    d = robot.deflection(p, pd, pdd, f)
    assert (d.dp[:, :2] == 0.0).all()  # A is held exactly
    assert (d.slider_deviation == 0.0).all()
    g = f - robot.generalized_forces(p, pd, pdd)
    # U_i = d l_i / d alpha at fixed A (Eq. 44): B turns about A, E_i stays
    U, lengths = np.empty((200, 3)), np.empty((200, 3))
    for n in range(200):
        geo = ref.geometry(par, p[n])
        for i in (1, 2, 3):
            U[n, i - 1] = -geo[f"s{i}"] @ geo["dB_dalpha"]
            lengths[n, i - 1] = geo[f"l{i}"]
    act = robot.active[2:]
    kU2 = (act * strut_chain_stiffness(par, lengths) * U**2).sum(axis=1)
    cond = np.linalg.cond(robot.jacobian(p)[:, robot.active > 0])
    assert (np.abs(d.dp[:, 2] * kU2 / g[:, 2] - 1.0) < 2e-15 * cond).all()
    # the strut forces share the moment in proportion to k_i U_i (complementary energy)
    tau_l = act * strut_chain_stiffness(par, lengths) * U * (-g[:, 2] / kU2)[:, None]
    assert (
        np.abs(d.tau[:, 2:] - tau_l).max(axis=1) < 2e-15 * cond * np.abs(tau_l).max(axis=1)
    ).all()


@pytest.mark.parametrize("case", ["none", "one", "two"])
@pytest.mark.parametrize("set_name", list(SETS))
def test_eq49_weighted_by_k_is_the_force_controlled_counterpart(set_name, case):
    """Weighted by k_i, Eq. 49 gives d_alpha = (Q_ext - Q)_alpha / sum k U^2 (the stiffness model
    with rigid sliders) plus what u_i + u^J_i holds beyond -tau_i / k_i: the struts' own loads
    (Eqs. 45, 48) and tau_i / k, the joint compliance Eq. 48 does not apply to tau."""
    par = SETS[set_name]
    robot = pf.Manipulator.paper_case(case, par)
    p, pd, pdd = pf.random_states(200, seed=41, robot=robot)
    f = np.random.default_rng(42).normal(0.0, [2e3, 2e3, 300.0], (200, 3))
    w = robot.weighted_deformation(p, pd, pdd, f)
    paper_model = robot.deformation(p, pd, pdd, f)
    assert w.tau == pytest.approx(paper_model.tau, rel=1e-12, abs=1e-9)
    stiff = robot.deflection(p, pd, pdd, f).dp[:, 2]
    lengths = robot.inverse_kinematics(p).q[:, 2:]
    k = strut_chain_stiffness(par, lengths) * robot.active[2:]
    own = (
        paper_model.u
        + paper_model.u_joint
        + paper_model.tau[:, 2:] / strut_chain_stiffness(par, lengths)
    )  # u + u^J beyond -tau / k_i
    U = paper_model.U
    expected = stiff + (k * U * own).sum(axis=1) / (k * U**2).sum(axis=1)
    assert np.abs(w.d_alpha - expected).max() < 1e-9 * np.abs(w.d_alpha).max()
    # unweighted (the paper) it is the same only with one active strut
    if case == "none":
        assert paper_model.d_alpha == pytest.approx(w.d_alpha, rel=1e-12)
    else:
        assert np.abs(paper_model.d_alpha - w.d_alpha).max() > 1e-3 * np.abs(w.d_alpha).max()


# -- deflection and forces ------------------------------------------------------------------------
@pytest.mark.parametrize("actuators", list(ACTUATORS))
@pytest.mark.parametrize("stiffness", list(STIFFNESS))
@pytest.mark.parametrize("set_name", list(SETS))
def test_deflection_and_element_forces_against_numpy_saddle_point(set_name, stiffness, actuators):
    par, robot = machine(set_name, stiffness, actuators)
    p, pd, pdd = pf.random_states(60, seed=51, robot=robot)
    f = np.random.default_rng(52).normal(0.0, [2e3, 2e3, 300.0], (60, 3))
    d = robot.deflection(p, pd, pdd, f)
    g = f - robot.generalized_forces(p, pd, pdd)
    # equilibrium of the platform: J_a^T tau_a = Q - Q_ext, exactly
    J = robot.jacobian(p)
    assert np.abs(np.einsum("nji,nj->ni", J, d.tau) + g).max() < 1e-9 * np.abs(g).max()
    assert (d.tau[:, robot.active == 0] == 0.0).all()
    acts = ACTUATORS[actuators]
    cond = np.linalg.cond(J[:, robot.active > 0])
    for k in range(p.shape[0]):
        z, t = ref.solve(par, acts, p[k], g[k])
        tol = 2e-12 * cond[k]  # both lose accuracy like the conditioning
        scale = np.abs(z).max()
        assert np.abs(d.dp[k] - z[:3]).max() < tol * scale
        assert np.abs(d.slider_deviation[k] - z[3:]).max() < tol * scale
        fscale = max(abs(v) for v in t.values())
        for i in (1, 2):
            assert d.link_force[k, i - 1] == pytest.approx(t[f"link{i}"], abs=tol * fscale)
            if f"q{i}" in acts:  # a drive pushing up is a drive in compression
                assert d.tau[k, i - 1] == pytest.approx(-t[f"drive{i}"], abs=tol * fscale)
        for i in (1, 2, 3):
            if f"l{i}" in acts:
                assert d.tau[k, 1 + i] == pytest.approx(-t[f"strut{i}"], abs=tol * fscale)
    # stiffness_forces is the same distribution
    assert np.array_equal(robot.stiffness_forces(p, pd, pdd, f), d.tau)


@pytest.mark.parametrize("case", ["none", "one", "two"])
@pytest.mark.parametrize("set_name", list(SETS))
def test_platform_sags_under_gravity_with_finite_drives(set_name, case):
    par = SETS[set_name].replace(k_slider=1.0e8)
    robot = pf.Manipulator.paper_case(case, par)
    p, _, _ = pf.random_states(500, seed=61, robot=robot)
    d = robot.deflection(p)  # at rest, no load but gravity
    # gravity does positive work on the displacement: the potential energy decreases
    assert (np.einsum("ni,ni->n", -robot.gravity_forces(p), d.dp) > 0.0).all()
    # the drives' compression is their stiffness times their deviation
    assert d.tau[:, :2] == pytest.approx(-par.k_slider * d.slider_deviation, rel=1e-9)
    # away from singular poses (where a huge rotation can lift A) and along the paper's path,
    # A sags and the drives give way downwards, pushing the sliders up
    cond = np.linalg.cond(robot.jacobian(p)[:, robot.active > 0])
    for d in (robot.deflection(p[cond < 100.0]), robot.deflection(pf.reference_path(201))):
        assert (d.dp[:, 1] < 0.0).all()
        assert (d.slider_deviation < 0.0).all() and (d.tau[:, :2] > 0.0).all()


@pytest.mark.parametrize("set_name", list(SETS))
def test_independent_compliant_chains_give_the_weighted_minimum_norm_distribution(set_name):
    # rigid links, finite drives: every chain is one spring on its own Jacobian row
    par = SETS[set_name].replace(k_slider=1.3e8)
    for case in ("none", "one", "two"):
        robot = pf.Manipulator.paper_case(case, par)
        p, pd, pdd = pf.random_states(100, seed=71, robot=robot)
        f = np.random.default_rng(72).normal(0.0, [2e3, 2e3, 300.0], (100, 3))
        tau = robot.stiffness_forces(p, pd, pdd, f)
        Qe = robot.generalized_forces(p, pd, pdd) - f
        lengths = robot.inverse_kinematics(p).q[:, 2:]
        k = np.column_stack([np.full((100, 2), par.k_slider), strut_chain_stiffness(par, lengths)])
        J = robot.jacobian(p)
        act = robot.active > 0
        for n in range(100):
            Ja, kw = J[n][act], k[n][act]
            # min sum tau_j^2 / k_j subject to J_a^T tau = Q - Q_ext
            lam = np.linalg.solve(Ja.T @ (kw[:, None] * Ja), Qe[n])
            expected = kw * (Ja @ lam)
            assert np.abs(tau[n][act] - expected).max() < 1e-9 * np.abs(expected).max()


@pytest.mark.parametrize("stiffness", ["rigid", "finite"])
@pytest.mark.parametrize("set_name", list(SETS))
def test_principal_stiffness_of_the_finite_part(set_name, stiffness):
    par, robot = machine(set_name, stiffness, "two")
    p, _, _ = pf.random_states(50, seed=81, robot=robot)
    ps = robot.principal_stiffness(p)
    ell = par.l0
    if stiffness == "rigid":
        # one finite direction, the rotation: sum_i k_i U_i^2 / l0^2 in (x, y, l0 alpha)
        assert ps.stiffness.shape == (50, 1) and ps.directions.shape == (50, 3, 1)
        assert np.abs(np.abs(ps.directions[:, 2, 0]) - 1.0).max() < 1e-15
        C = robot.compliance(p)
        assert ps.stiffness[:, 0] == pytest.approx(1.0 / (C[:, 2, 2] * ell**2), rel=1e-12)
        return
    assert ps.stiffness.shape == (50, 3) and (np.diff(ps.stiffness, axis=1) >= 0).all()
    for k in range(50):
        # independent: eigenvalues of the NumPy Schur-complement stiffness in (x, y, l0 alpha)
        K = np.linalg.inv(ref.compliance(par, ACTUATORS["two"], p[k]))
        T = np.diag([1.0, 1.0, 1.0 / ell])
        lam = np.linalg.eigvalsh(T @ K @ T)
        assert ps.stiffness[k] == pytest.approx(lam, rel=1e-9)
        for j in range(3):
            v = ps.directions[k, :, j]
            assert np.abs(T @ K @ T @ v - lam[j] * v).max() < 1e-9 * lam[j]


def test_principal_stiffness_length_scale():
    robot = pf.Manipulator.paper_case("two", pf.stiffness.realistic_parameters(SETS["table1"]))
    p = np.array([0.1, 0.5, 0.2])
    a, b = robot.principal_stiffness(p, length=1.0), robot.principal_stiffness(p, length=0.5)
    assert a.stiffness.shape == (3,) and a.length == 1.0
    assert not np.allclose(a.stiffness, b.stiffness)
    for bad in (0.0, -1.0, math.nan, math.inf, "1"):
        with pytest.raises(ValueError, match="length"):
            robot.principal_stiffness(p, length=bad)


# -- bad input ------------------------------------------------------------------------------------
@pytest.mark.parametrize("name", ["k_slider", "k_link"])
def test_stiffness_parameters_may_be_inf_but_nothing_else_non_positive(name):
    par = pf.Parameters.paper()
    assert getattr(par, name) == INF
    assert getattr(par.replace(**{name: 3.0e8}), name) == 3.0e8
    for bad in (0.0, -1.0, math.nan, -INF):
        with pytest.raises(ValueError, match=rf"\b{name} = "):
            par.replace(**{name: bad})
    for other in ("k", "E0", "SA"):
        with pytest.raises(ValueError, match=rf"{other} = inf is not finite \(only k_slider"):
            par.replace(**{other: INF})


def test_toml_round_trip_keeps_inf_and_finite_stiffnesses(tmp_path):
    for par in (pf.Parameters.paper(), pf.stiffness.realistic_parameters(SETS["asymmetric"])):
        path = tmp_path / "p.toml"
        par.to_toml(path)
        assert pf.Parameters.from_toml(path) == par
    text = pf.Parameters.paper().toml_text()
    assert "k_slider = inf  # N/m" in text
    lines = [ln for ln in text.splitlines() if not ln.startswith(("k_slider", "k_link"))]
    path.write_text("\n".join(lines) + "\n")
    assert pf.Parameters.from_toml(path) == pf.Parameters.paper()  # optional, rigid


def test_a_free_direction_is_a_per_sample_error_with_its_own_reason():
    # strut 2 through A: in case "none" nothing holds the rotation about A
    par = SETS["table1"].replace(k_slider=1.0e8, k_link=2.7e8)
    robot = pf.Manipulator.paper_case("none", par)
    good, _, _ = pf.random_states(4, seed=91, robot=robot)
    x, y = 0.2, 0.5
    c2 = par.d / 2
    E2 = np.array([c2, y + math.sqrt(par.L2**2 - (x - c2) ** 2) + par.h])
    e = (E2 - np.array([x, y])) / np.hypot(*(E2 - np.array([x, y])))
    alpha = math.atan2(-e[0], e[1])  # B on the line A-E_2
    p = np.vstack([good[:2], [x, y, alpha], good[2:]])
    for method, args in (
        (robot.compliance, ()),
        (robot.deflection, ()),
        (robot.stiffness_forces, (np.zeros((5, 3)), np.zeros((5, 3)))),
    ):
        with pytest.raises(pf.InvalidSampleError, match="sample 2.*free direction") as exc:
            method(p, *args)
        assert exc.value.index == 2 and exc.value.reason.startswith("free direction")
        r = method(p, *args, on_invalid="mask")
        assert r.counts == {"free direction": 1} and not r.valid[2] and r.valid[[0, 1, 3, 4]].all()
    C = robot.compliance(p, on_invalid="mask").value
    assert np.isnan(C[2]).all() and np.isfinite(C[[0, 1, 3, 4]]).all()
    ps = robot.principal_stiffness(p, on_invalid="mask")
    assert np.isnan(ps.value.stiffness[2]).all() and np.isfinite(ps.value.stiffness[0]).all()
    # K itself is finite there (singular), and stiffness() does not refuse it
    K = robot.stiffness(p[2])
    assert np.isfinite(K).all() and abs(np.linalg.det(K)) < 1e-9 * np.linalg.norm(K) ** 3


def test_deflection_inputs_are_checked_like_every_method():
    robot = pf.Manipulator.paper_case("two")
    with pytest.raises(ValueError, match="pdot has 2 samples, p has 3"):
        robot.deflection(np.zeros((3, 3)) + [0.0, 0.4, 0.0], np.zeros((2, 3)))
    with pytest.raises(pf.InvalidSampleError, match="f_ext is not finite at sample 1"):
        robot.deflection(
            np.zeros((3, 3)) + [0.0, 0.4, 0.0], f_ext=[[0, 0, 0], [math.nan, 0, 0], [0, 0, 0]]
        )
    with pytest.raises(pf.InvalidSampleError, match="sample 0.*unreachable"):
        robot.compliance([2.0, 0.4, 0.0])
    single = robot.deflection([0.0, 0.4, 0.1])
    assert single.dp.shape == (3,) and single.tau.shape == (5,) and single.link_force.shape == (2,)
    assert robot.compliance(np.empty((0, 3))).shape == (0, 3, 3)


# -- the emitted kernels and the derivation ------------------------------------------------------
def _symbol_values(p, pd, pdd, f, robot):
    from derive.model.symbols import ACCEL, ACTIVE, PARAMETERS, POSE, RATE, WRENCH

    vals = {}
    for syms, arr in ((POSE, p), (RATE, pd), (ACCEL, pdd), (WRENCH, f)):
        vals.update(zip(syms, arr.T))
    vals.update(zip(ACTIVE, robot.active))
    vals.update(zip(PARAMETERS, robot.theta))
    return vals


@pytest.mark.parametrize("stiffness", ["rigid", "finite"])
@pytest.mark.parametrize("set_name", list(SETS))
def test_kernels_equal_the_unoptimized_derivation(set_name, stiffness):
    """CSE, the printer and the loop change nothing beyond 1e-12 (norm-wise per output)."""
    pytest.importorskip("sympy")
    from derive.model import build_stiffness

    m = build_stiffness()
    st = m.stiff
    for actuators in ("none", "two", "passive2"):
        _, robot = machine(set_name, stiffness, actuators)
        p, pd, pdd = pf.random_states(200, seed=95, robot=robot)
        f = np.random.default_rng(96).normal(0.0, 1e3, (200, 3))
        C = list(st.C)
        outs = C + st.dp + st.tau + st.link_force + st.slider_deviation + [st.d_alpha_weighted]
        want = m.prog.evaluate(outs, _symbol_values(p, pd, pdd, f, robot))
        want = np.array([np.broadcast_to(np.asarray(r, dtype=float), (200,)) for r in want])
        d = robot.deflection(p, pd, pdd, f)
        got = np.vstack(
            [
                robot.compliance(p).reshape(200, 9).T,
                d.dp.T,
                d.tau.T,
                d.link_force.T,
                d.slider_deviation.T,
                robot.weighted_deformation(p, pd, pdd, f).d_alpha[None, :],
            ]
        )
        # scales per group: compliance, displacements (dp, slider deviations), forces, d_alpha
        groups = [range(0, 9), list(range(9, 12)) + [19, 20], range(12, 19), [21]]
        for rows in groups:
            rows = list(rows)
            scale = np.abs(want[rows]).max()
            assert np.abs(got[rows] - want[rows]).max() <= 1e-12 * scale
        if stiffness == "rigid":
            assert ((want[:9] == 0.0) == (got[:9] == 0.0)).all()  # rigid zeros stay exact


def test_element_rows_are_the_rigid_chain_jacobian():
    """The derived element elongations, at fixed commanded joints, relate to the Jacobian as the
    rigid-chain kinematics says: a link row is -l_s J_q, a strut row J_l - s_s J_q."""
    pytest.importorskip("sympy")
    from derive.model import build_stiffness

    m = build_stiffness()
    rows, J = m.stiff.rows, m.J
    robot = pf.Manipulator.paper_case("two", SETS["asymmetric"])
    p, pd, pdd = pf.random_states(100, seed=97, robot=robot)
    vals = _symbol_values(p, pd, pdd, np.zeros_like(p), robot)
    exprs = []
    for i in (1, 2):
        ls, ss = rows["link"][i][3], rows["strut"][i][3]
        exprs += [rows["link"][i][c] + ls * J[i - 1, c] for c in range(3)]
        exprs += [rows["strut"][i][c] + ss * J[i - 1, c] - J[i + 1, c] for c in range(3)]
    exprs += [rows["strut"][3][c] - J[4, c] for c in range(3)] + [rows["strut"][3][3]]
    for e in m.prog.evaluate(exprs, vals):
        assert np.abs(np.asarray(e, dtype=float)).max() < 1e-13


def test_closed_form_of_the_bordered_system_is_exact():
    """derive's closed-form solution of [[K, B^T], [B, -D]] [x; f] = [g; 0], in exact rational
    arithmetic against SymPy's own solve, for D invertible, singular and zero."""
    sp = pytest.importorskip("sympy")
    from derive.codegen.program import Program
    from derive.model.stiffness import bordered_solve

    Ks = sp.symbols("k00 k01 k02 k11 k12 k22")
    us, vs, ds = sp.symbols("u0:3"), sp.symbols("v0:3"), sp.symbols("d1 d2")
    prog = Program(inputs=Ks + us + vs + ds, parameters=())
    K = sp.Matrix([[Ks[0], Ks[1], Ks[2]], [Ks[1], Ks[3], Ks[4]], [Ks[2], Ks[4], Ks[5]]])
    names = {
        "adj": "a",
        "det": "det",
        "n": "n",
        "Xu": "Xu",
        "Xv": "Xv",
        "num": "num",
        "Delta": "Delta",
        "X": "X",
        "F": "F",
    }
    X, F, _ = bordered_solve(prog, K, us, vs, ds[0], ds[1], names)
    rng = np.random.default_rng(5)
    for d in ((3, 7), (0, 5), (0, 0)):
        R = sp.Matrix(3, 2, [sp.Rational(int(v), 7) for v in rng.integers(-9, 10, 6)])
        Kv = R * R.T  # rank 2: singular, as K_s can be
        u = [sp.Rational(int(v), 3) for v in rng.integers(-9, 10, 3)]
        v = [sp.Rational(int(v), 5) for v in rng.integers(-9, 10, 3)]
        vals = dict(zip(Ks, [Kv[0, 0], Kv[0, 1], Kv[0, 2], Kv[1, 1], Kv[1, 2], Kv[2, 2]]))
        vals.update(zip(us, u))
        vals.update(zip(vs, v))
        vals.update(zip(ds, [sp.Rational(d[0], 11), sp.Rational(d[1], 13)]))
        S = sp.zeros(5, 5)
        S[:3, :3] = Kv
        S[3, :3], S[4, :3] = sp.Matrix([u]), sp.Matrix([v])
        S[:3, 3], S[:3, 4] = sp.Matrix(u), sp.Matrix(v)
        S[3, 3], S[4, 4] = -vals[ds[0]], -vals[ds[1]]
        inv = S.inv()
        got_X = X.applyfunc(lambda e: prog.expand(e).xreplace(vals))
        got_F = F.applyfunc(lambda e: prog.expand(e).xreplace(vals))
        assert got_X == inv[:3, :3] and got_F == inv[3:, :3]


@pytest.mark.parametrize("name", SETS)
def test_distribution_stiffness_is_the_stiffness_models_forces(name):
    """actuator_forces(distribution="stiffness") is stiffness_forces, and those balance the
    motion: J_a^T tau_a = Q - Q_ext with the kernels' own J and Q."""
    par = SETS[name].replace(k_slider=1.0e8, k_link=2.0e8)
    robot = pf.Manipulator(par, actuators=("q1", "q2", "l1", "l2", "l3"))
    p, pd, pdd = pf.random_states(200, seed=91, robot=robot)
    f = np.random.default_rng(92).normal(0.0, 500.0, p.shape)
    tau = robot.actuator_forces(p, pd, pdd, f, distribution="stiffness")
    np.testing.assert_array_equal(tau, robot.stiffness_forces(p, pd, pdd, f))
    residual = np.einsum("nji,nj->ni", robot.jacobian(p), tau) - (
        robot.generalized_forces(p, pd, pdd) - f
    )
    assert np.abs(residual).max() <= 1e-9 * np.abs(tau).max()
    assert not np.allclose(tau, robot.actuator_forces(p, pd, pdd, f))  # not the min-norm ones
    with pytest.raises(ValueError, match="weights apply to distribution='weighted'"):
        robot.actuator_forces(p, pd, pdd, f, distribution="stiffness", weights=np.ones(5))
