"""Design sweeps, local engine: against the paper's study, the independent static model, the
exact route, and on bad input, invalid designs, files and resume."""

import math
import types

import numpy as np
import pytest
from reference import statics
from reference.parameter_sets import ASYMMETRIC, SETS

import pkmflex as pf
from pkmflex.design import designs, metrics, path_statistics, sweeps

pd = pytest.importorskip("pandas")
pytest.importorskip("pyarrow")

CASES = tuple(pf.PAPER_CASES)


@pytest.fixture(scope="module")
def paper_traj():
    return pf.paper_trajectory()


def _float_cols(df):
    return [c for c in df.columns if df[c].dtype.kind == "f"]


def assert_same_table(a, b, rtol=1e-12):
    assert list(a.columns) == list(b.columns) and len(a) == len(b)
    for c in a.columns:
        x, y = a[c].to_numpy(), b[c].to_numpy()
        if x.dtype.kind == "f":
            np.testing.assert_allclose(x, y, rtol=rtol, atol=0, equal_nan=True, err_msg=c)
        else:
            np.testing.assert_array_equal(x, y, err_msg=c)


@pytest.mark.parametrize("name", list(SETS))
def test_the_base_design_reproduces_the_paper_study(name, paper_traj):
    """Section 4.1 for the paper's machines, as pkmflex reproduce computes it per sample."""
    par = SETS[name]
    df = pf.sweep([{}], base=par, trajectory=paper_traj, check_struts=False)
    runs = pf.paper.run(par)
    for case in CASES:
        row = df[df.case == case].iloc[0]
        free, plus, minus = (runs[case][k] for k in ("free", "payload+", "payload-"))
        assert row.status == "ok" and row.n_invalid == 0 and row.n_samples == len(free)
        assert math.isclose(row.max_abs_d_alpha, np.abs(free.d_alpha).max(), rel_tol=1e-12)
        for j, joint in enumerate(pf.robot.manipulator.JOINTS):
            got = row[f"max_abs_tau_{joint}"]
            if joint in free.actuators:
                assert math.isclose(got, np.abs(free.tau[:, j]).max(), rel_tol=1e-12)
            else:
                assert math.isnan(got)
        # max_payload takes its slopes from the difference of two solves (1 N apart), good to
        # about 1e-12; the sweep's are the derived derivatives
        assert math.isclose(row.min_max_payload, plus.fx_max.min(), rel_tol=1e-10)
        assert math.isclose(row.mean_max_payload, plus.fx_max.mean(), rel_tol=1e-10)
        assert row.binding_min_payload == plus.binding[np.argmin(plus.fx_max)]
        assert math.isclose(row.min_max_payload_minus_x, minus.fx_max.min(), rel_tol=1e-10)
        q = free.robot.inverse_kinematics(free.p).q
        assert math.isclose(row.q1_stroke, np.ptp(q[:, 0]), rel_tol=1e-12)
        if "l3" in free.actuators:
            assert math.isclose(row.l3_min, q[:, 4].min(), rel_tol=1e-15)
            assert math.isclose(row.l3_max, q[:, 4].max(), rel_tol=1e-15)


def test_the_paper_strut_3_is_reported_by_the_strut_check(paper_traj):
    df = pf.sweep([{}], trajectory=paper_traj)
    by = df.set_index("case")
    assert by.loc["none", "status"] == "ok" and by.loc["one", "status"] == "ok"
    assert by.loc["two", "status"] == "strut out of telescopic range"
    assert by.loc["two", "n_invalid"] == 1001 and by.loc["two", "first_invalid"] == 0
    assert by.loc["two", "l3_min"] > 1.5  # l31 + l32 = 1.5 m
    assert np.isfinite(by.loc["two", "max_abs_d_alpha"])  # the metrics are there all the same


def _static_path(n=13):
    s = np.linspace(0.0, 1.0, n)[:, None]
    p = (1 - s) * np.array([-0.35, 0.45, -0.25]) + s * np.array([0.3, 0.8, 0.3])
    return types.SimpleNamespace(p=p, pdot=np.zeros_like(p), pddot=np.zeros_like(p))


@pytest.mark.parametrize("name", list(SETS))
def test_a_static_path_matches_the_independent_model(name):
    base = SETS[name]
    path = _static_path()
    table = [{}, {"L1": base.L1 * 1.05, "d": base.d * 0.95}, {"l31": 1.3, "l32": 1.2, "H": 2.6}]
    df = pf.sweep(table, base=base, trajectory=path)
    for _, row in df.iterrows():
        par = pf.Parameters(**{n: row[n] for n in pf.PARAMETER_NAMES})
        acts = metrics.case_actuators(row.case)
        P = path.p
        reasons = statics.reasons(par, acts, P)
        bad = np.flatnonzero(reasons != "valid")
        assert row.n_invalid == bad.size
        assert row.status == ("ok" if bad.size == 0 else reasons[bad[0]])
        assert row.first_invalid == (bad[0] if bad.size else -1)
        tau = statics.forces(par, acts, P)
        d_alpha = statics.deformation(par, acts, P, tau)
        cond = statics.cond(par, acts, P).max()
        tol = 2e-9 * cond
        assert abs(row.max_abs_d_alpha - np.abs(d_alpha).max()) <= tol * np.abs(d_alpha).max()
        for j, joint in enumerate(statics.JOINTS):
            if joint in acts:
                want = np.abs(tau[:, j]).max()
                assert abs(row[f"max_abs_tau_{joint}"] - want) <= tol * want
        for tag, direction in (("", 1.0), ("_minus_x", -1.0)):
            F, binding, exceeded = statics.payload(par, acts, P, direction=direction)
            F = np.where(exceeded, 0.0, F)
            k = int(np.argmin(F))
            assert abs(row["min_max_payload" + tag] - F[k]) <= 1e-8 * cond * F[k]
            assert abs(row["mean_max_payload" + tag] - F.mean()) <= 1e-8 * cond * F.mean()
            assert row["binding_min_payload" + tag] == binding[k]
        q, _, _ = statics.geometry(par, P)
        for i in (1, 2, 3):
            if f"l{i}" in acts:
                assert math.isclose(row[f"l{i}_max"], q[:, 1 + i].max(), rel_tol=1e-13)
                assert math.isclose(row[f"l{i}_min"], q[:, 1 + i].min(), rel_tol=1e-13)
        assert math.isclose(row.q2_stroke, np.ptp(q[:, 1]), rel_tol=1e-12)


def _mixed_grid():
    """Designs that are fine, that lose the path's ends (reach), drive a slider off its column,
    need a longer strut, or are no machine at all."""
    return {"L1": [0.95, 1.15, 1.3], "d": [1.0, 1.17, 1.5, 2.3], "H": [1.8, 3.0], "l31": [1.0, 2.0]}


def test_the_compiled_pass_equals_the_exact_route():
    traj = pf.line_trajectory([-0.45, 0.5, -0.3], [0.45, 0.3, 0.3], n=201)
    grid = _mixed_grid()
    fast = pf.sweep(grid, trajectory=traj, partition_size=7)
    exact = pf.sweep(grid, trajectory=traj, exact=True)
    assert_same_table(fast, exact, rtol=1e-12)
    statuses = set(fast.status)
    assert {"ok", "unreachable", "slider off column", "strut out of telescopic range"} <= statuses
    assert any(s.startswith("invalid design: parameter d") for s in statuses)
    # rows are in design order, every case of a design in turn
    np.testing.assert_array_equal(fast.design, np.repeat(np.arange(48), 3))
    np.testing.assert_array_equal(fast.case, np.tile(CASES, 48))


def test_statistics_equal_an_evaluation_with_every_check_on():
    """The counts and first reasons are those of Manipulator.check_poses with the columns and
    the struts checked (and the values those of the masked Manipulator methods)."""
    traj = pf.line_trajectory([-0.45, 0.5, -0.3], [0.45, 0.3, 0.3], n=201)
    df = pf.sweep(_mixed_grid(), trajectory=traj)
    table = designs.design_table(_mixed_grid())
    for _, row in df[~df.status.str.startswith("invalid design")].iterrows():
        par = table.parameters(int(row.design))
        robot = pf.Manipulator(
            par, metrics.case_actuators(row.case), check_columns=True, check_struts=True
        )
        rep = robot.check_poses(traj.p)
        assert row.n_invalid == rep.n_invalid
        if rep.n_invalid:
            i = int(np.argmax(~rep.valid))
            assert row.first_invalid == i and row.first_reason == pf.REASONS[rep.code[i]]
        plain = pf.Manipulator(par, metrics.case_actuators(row.case))
        tau = plain.actuator_forces(traj.p, traj.pdot, traj.pddot, on_invalid="mask").value
        if np.isfinite(tau).any():
            assert math.isclose(row.max_abs_tau_q1, np.nanmax(np.abs(tau[:, 0])), rel_tol=1e-12)
        else:
            assert math.isnan(row.max_abs_tau_q1)


def test_invalid_designs_are_rows_not_errors(paper_traj):
    df = pf.sweep([{"L1": -1.0}, {"h": 3.5}, {}, {"d": 2.5}], cases=("one",), trajectory=paper_traj)
    assert list(df.status[:2]) == [
        "invalid design: parameter L1 = -1.0 m must be > 0",
        "invalid design: parameter h = 3.5 m must be below the column height H = 3.0 m",
    ]
    assert df.status[2] == "ok" and df.status[3].startswith("invalid design: parameter d = 2.5")
    assert np.isnan(df.max_abs_d_alpha[[0, 1, 3]]).all()
    assert (df.n_invalid[[0, 1, 3]] == 1001).all() and df.first_reason[0] == "invalid design"


def test_a_constant_load_is_that_of_simulate(paper_traj):
    F = [800.0, -300.0, 40.0]
    df = pf.sweep([{}], cases=("two",), trajectory=paper_traj, f_ext=F, check_struts=False)
    res = pf.simulate(pf.Manipulator.paper_case("two"), paper_traj, f_ext=F)
    pay = res.max_payload()
    assert math.isclose(df.max_abs_d_alpha[0], np.abs(res.d_alpha).max(), rel_tol=1e-12)
    assert math.isclose(df.min_max_payload[0], pay.fx_max.min(), rel_tol=1e-10)
    assert math.isclose(df.mean_max_payload[0], pay.fx_max.mean(), rel_tol=1e-10)


def test_registered_metrics(paper_traj):
    df = pf.sweep(
        [{}, {"l11": 1.1}],
        cases=("one", "two"),
        trajectory=paper_traj,
        metrics=("deformation", "strut_deformation"),
    )
    assert "max_abs_u1" in df.columns and "max_abs_tau_q1" not in df.columns
    d = pf.Manipulator.paper_case("two").deformation(
        paper_traj.p, paper_traj.pdot, paper_traj.pddot
    )
    row = df[(df.design == 0) & (df.case == "two")].iloc[0]
    assert math.isclose(row.max_abs_u3, np.abs(d.u[:, 2]).max(), rel_tol=1e-12)
    assert math.isnan(df[(df.design == 0) & (df.case == "one")].iloc[0].max_abs_u3)
    name = "test_rms_d_alpha"

    def rms(ctx):
        s = ctx.samples
        return {"rms_d_alpha": float(np.sqrt(np.nanmean(s["d_alpha"] ** 2)))}

    pf.register_metric(name, {"rms_d_alpha": "rad"}, rms, replace=True)
    try:
        df = pf.sweep([{}], cases=("two",), trajectory=paper_traj, metrics=(name,))
        assert math.isclose(df.rms_d_alpha[0], np.sqrt(np.mean(d.d_alpha**2)), rel_tol=1e-12)
        assert df.attrs["units"]["rms_d_alpha"] == "rad"
        with pytest.raises(ValueError, match="already registered"):
            pf.register_metric(name, {"x": "-"}, rms)
    finally:
        pf.METRICS.pop(name)
    with pytest.raises(ValueError, match="unknown metric"):
        pf.sweep([{}], metrics=("stiffness",), trajectory=paper_traj)


def test_bad_design_tables_are_refused_with_a_clear_message(paper_traj):
    for table, match in (
        ([{"L9": 1.0}], "unknown parameter name.*'L9'"),
        ({"L1": [1.0, "x"]}, "grid axis L1, value 1 must be a real number"),
        ([{}, {"d": float("nan")}], "design 1: parameter d = nan is not finite"),
        ([{"d": True}], "design 0: parameter d must be a real number"),
        ([], "the design table is empty"),
        ({}, "the design grid is empty"),
        ({"L1": []}, "grid axis L1 is empty"),
        (pd.DataFrame(), "the design table is empty"),
        (pd.DataFrame({"L1": [1.0, np.inf]}), "design 1: parameter L1 = inf is not finite"),
        (42, "designs must be"),
    ):
        with pytest.raises((ValueError, TypeError), match=match):
            pf.sweep(table, trajectory=paper_traj)
    for text, match in (
        ("L1=0.9:1.4:0", "count must be at least 1"),
        ("L1=0.9:1.4:-3", "count must be at least 1"),
        ("L1=0.9:1.4", "a range is LOW:HIGH:COUNT"),
        ("Lx=1", "unknown parameter"),
        ("L1=a", "not a number"),
        ("L1=1:2:2.5", "must be an integer"),
        ("L1", "a grid axis is"),
    ):
        with pytest.raises(ValueError, match=match):
            designs.parse_axis(text)
    with pytest.raises(ValueError, match="a case is one of"):
        pf.sweep([{}], cases=("three",), trajectory=paper_traj)
    with pytest.raises(ValueError, match="engine must be"):
        pf.sweep([{}], engine="spark", trajectory=paper_traj)
    bad = types.SimpleNamespace(
        p=np.full((3, 3), np.nan), pdot=np.zeros((3, 3)), pddot=np.zeros((3, 3))
    )
    with pytest.raises(ValueError, match="trajectory's p is not finite at sample 0"):
        pf.sweep([{}], trajectory=bad)


def test_design_tables_in_every_form_are_one_table():
    grid = designs.design_table({"L1": [1.0, 1.2], "d": [1.1, 1.17, 1.2]})
    assert len(grid) == 6 and grid.varied == ("L1", "d")
    rows = [{"L1": a, "d": b} for a in (1.0, 1.2) for b in (1.1, 1.17, 1.2)]
    np.testing.assert_array_equal(designs.design_table(rows).values, grid.values)
    np.testing.assert_array_equal(designs.design_table(pd.DataFrame(rows)).values, grid.values)
    np.testing.assert_array_equal(
        designs.design_table([pf.Parameters.paper().replace(**r) for r in rows]).values, grid.values
    )
    name, values = designs.parse_axis("L1=0.9:1.4:11")
    assert name == "L1" and np.array_equal(values, np.linspace(0.9, 1.4, 11))
    assert designs.parse_axis("d=1.0,1.2")[1].tolist() == [1.0, 1.2]
    # the vectorized machine checks say what Parameters says, design by design
    rng = np.random.default_rng(5)
    values = np.repeat(ASYMMETRIC.to_vector()[None], 400, axis=0)
    values[:, [1, 2, 3, 4, 5]] *= rng.uniform(0.3, 1.8, (400, 5))
    values[rng.random(400) < 0.05, 7] = -0.1
    problems = designs.machine_problems(values)
    for v, msg in zip(values, problems):
        try:
            pf.Parameters(**dict(zip(pf.PARAMETER_NAMES, v.tolist())))
            assert msg == ""
        except ValueError as exc:
            assert msg == str(exc)
    assert (problems != "").sum() > 20


def test_the_table_is_written_partition_by_partition_and_resumes(tmp_path, paper_traj, monkeypatch):
    grid = {"L1": np.linspace(1.0, 1.3, 4), "d": np.linspace(1.0, 1.2, 3)}
    whole = pf.sweep(grid, trajectory=paper_traj)
    out = tmp_path / "sweep.parquet"

    def interrupt(done, total):
        if done >= 3:
            raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        pf.sweep(grid, trajectory=paper_traj, out=out, partition_size=2, progress=interrupt)
    parts = out.with_name("sweep.parquet.parts")
    assert sorted(p.name for p in parts.glob("part-*.parquet")) == [
        "part-00000.parquet",
        "part-00001.parquet",
        "part-00002.parquet",
    ]
    assert not out.exists()
    ran = []
    real = sweeps.run_partition

    def counting(table, start, *args):
        ran.append(start)
        return real(table, start, *args)

    monkeypatch.setattr(sweeps, "run_partition", counting)
    done = pf.sweep(grid, trajectory=paper_traj, out=out, partition_size=2, resume=True)
    assert ran == [6, 8, 10]  # only the three missing partitions
    assert_same_table(done, whole, rtol=0)
    assert not parts.exists()
    back = sweeps.read_parquet(out)
    assert_same_table(back, whole, rtol=0)
    assert back.attrs["units"]["max_abs_d_alpha"] == "rad"
    assert back.attrs["units"]["L1"] == "m"
    # partitions of another sweep are not mixed in
    with pytest.raises(KeyboardInterrupt):
        pf.sweep(grid, trajectory=paper_traj, out=out, partition_size=2, progress=interrupt)
    with pytest.raises(ValueError, match="partitions of another sweep"):
        pf.sweep(
            grid, trajectory=paper_traj, out=out, partition_size=2, resume=True, d_alpha_allow=2e-4
        )


def test_the_compiled_payload_is_largest_load():
    """Per sample, the compiled pass's payload and binding index are those of
    simulation.largest_load, slopes of zero and limits exceeded at no load included."""
    from pkmflex.forces.payload import largest_load

    rng = np.random.default_rng(11)
    n = 4000
    a = rng.normal(0, 1, (n, 6)) * np.array([6e-5, 6e3, 6e3, 6e3, 6e3, 6e3])
    b = rng.normal(0, 1, (n, 6)) * np.array([1e-8, 0.5, 0.5, 0.5, 0.5, 0.5])
    b[rng.random((n, 6)) < 0.1] = 0.0
    b[:50] = 0.0  # no limit depends on the load
    c = np.array([1e-4, 1e4, 1e4, 9e3, 1e4, 8e3])
    use = np.array([True, True, False, True, True, True])
    q = np.tile([[1.0], [1.0], [1.2], [1.2], [1.2]], n)
    bufs = (
        q,
        np.ones((2, n)),
        np.ascontiguousarray(a[:, 1:].T),
        np.ascontiguousarray(b[:, 1:].T),
        np.ascontiguousarray(a[:, :1].T),
        np.ascontiguousarray(b[:, :1].T),
        np.ones((1, n)),
    )
    p = np.zeros((3, n))
    bounds = np.array([-1.0, 1.0, 5.0, 0.5, 0.5, 0.5, 2.0, 2.0, 2.0])
    limits = np.array([*c, 1e8, 1e-12, 1e6])
    scratch = [np.empty(n) for _ in range(5)]
    out = np.empty(path_statistics.N_STATS)
    path_statistics.path_stats(bufs, p, bounds, limits, use, np.zeros(4, dtype=bool), scratch, out)
    for direction, (F, W) in ((1, scratch[:2]), (-1, scratch[2:4])):
        want, which = largest_load(a[:, use], direction * b[:, use], c[use])
        np.testing.assert_array_equal(F, want)
        names = np.flatnonzero(use)[which]
        finite = np.isfinite(want)
        np.testing.assert_array_equal(W[finite], names[finite])
        assert (W[~finite] == -1).all() and (~finite).sum() >= 20
    assert (scratch[4] == 0).all()
    assert out[path_statistics.S["min_max_payload"]] == scratch[0].min()
    assert out[path_statistics.S["n_model"]] == n


def test_the_compiled_pass_is_written_for_the_machine_description():
    """The compiled pass spells its joints out (a variable and a statistics slot per joint,
    strut and slider), for speed: it must be written for the description's joints, and refuses
    at import a machine it is not written for."""
    from pkmflex.model import machine

    ps = path_statistics
    assert (ps.COMPILED_JOINTS, ps.COMPILED_SLIDERS, ps.COMPILED_STRUTS) == (
        machine.JOINTS,
        machine.SLIDERS,
        machine.STRUTS,
    )
    ps.check_compiled_joints(machine.JOINTS, machine.SLIDERS, machine.STRUTS)
    other = (
        (machine.JOINTS + ("l4",), machine.SLIDERS, machine.STRUTS + ("l4",)),  # a strut more
        (machine.JOINTS[1:], machine.SLIDERS[1:], machine.STRUTS),  # a slider less
        (("q1", "q2", "l2", "l1", "l3"), machine.SLIDERS, ("l2", "l1", "l3")),  # another order
    )
    for joints, sliders, struts in other:
        with pytest.raises(ImportError, match="must be regenerated or extended for this machine"):
            ps.check_compiled_joints(joints, sliders, struts)


def test_the_statistics_slots_the_compiled_pass_writes_are_those_named_by_the_description():
    """STAT_NAMES is built from the description's joints; the compiled pass writes each slot by
    number: every per-joint, per-strut and per-slider statistic must land under its name."""
    from pkmflex.model import machine

    rng = np.random.default_rng(5)
    n, nj, ns = 500, machine.N_JOINTS, machine.N_STRUTS
    q = rng.uniform(0.5, 1.5, (nj, n))
    tau, tau_fx = rng.normal(0, 1e3, (nj, n)), rng.normal(0, 1, (nj, n))
    d_alpha, d_alpha_fx = rng.normal(0, 1e-5, (1, n)), rng.normal(0, 1e-8, (1, n))
    bufs = (q, np.ones((machine.N_SLIDERS, n)), tau, tau_fx, d_alpha, d_alpha_fx, np.ones((1, n)))
    bounds = np.array([-1.0, 1.0, 5.0, *[0.1] * ns, *[2.0] * ns])
    limits = np.array([1e-4, *[1e4] * nj, 1e8, 1e-12, 1e6])
    use, checks = np.ones(1 + nj, dtype=bool), np.zeros(1 + ns, dtype=bool)
    scratch = [np.empty(n) for _ in range(5)]
    out = np.full(path_statistics.N_STATS, -7.0)
    path_statistics.path_stats(bufs, np.zeros((3, n)), bounds, limits, use, checks, scratch, out)
    S = path_statistics.S
    assert len(S) == path_statistics.N_STATS == len(path_statistics.STAT_NAMES)
    assert out[S["n_model"]] == n and out[S["n_invalid"]] == 0 and out[S["n_suspect"]] == 0
    assert out[S["max_abs_d_alpha"]] == np.abs(d_alpha).max()
    for j, name in enumerate(machine.JOINTS):  # the sliders, then the struts
        assert out[S[f"max_abs_tau_{name}"]] == np.abs(tau[j]).max()
        assert (out[S[f"{name}_min"]], out[S[f"{name}_max"]]) == (q[j].min(), q[j].max())
    assert out[S["min_max_payload"]] == scratch[0].min()
    assert math.isclose(out[S["sum_max_payload_minus_x"]], scratch[2].sum(), rel_tol=1e-12)
    assert not (out == -7.0).any()  # every slot written


def test_a_singular_path_takes_the_exact_route():
    """With cond_max = 15, part of the path counts as singular (cond(J_a) runs from 11 to 20 on
    it for Table 1, case none): the compiled pass cannot decide it and the design's row is the
    one of the checked route."""
    traj = pf.line_trajectory([-0.5, 0.3, -0.5], [0.5, 0.3, 0.5], n=101)
    df = pf.sweep([{}, {"L1": 1.2}], cases=("none",), trajectory=traj, cond_max=15.0)
    exact = pf.sweep([{}, {"L1": 1.2}], cases=("none",), trajectory=traj, cond_max=15.0, exact=True)
    assert_same_table(df, exact, rtol=1e-12)
    assert (df.status == "singular").any()
    for _, row in df.iterrows():
        par = designs.design_table([{"L1": row.L1}]).parameters(0)
        rep = pf.Manipulator(
            par, pf.PAPER_CASES["none"], cond_max=15.0, check_columns=True, check_struts=True
        ).check_poses(traj.p)
        assert row.n_invalid == rep.n_invalid
        assert row.first_reason == pf.REASONS[rep.code[row.first_invalid]]


def test_the_compiled_reduction_uses_the_validation_codes():
    """pkmflex.design.path_statistics is self-contained for Numba's cache, so it spells the codes
    as numbers: they must be validation's."""
    import inspect

    from pkmflex.engine import poses

    src = inspect.getsource(path_statistics)
    assert "# validation's UNREACHABLE, ZERO_STRUT, OFF_COLUMN, TELESCOPIC" in src
    assert (
        poses.UNREACHABLE,
        poses.ZERO_STRUT,
        poses.OFF_COLUMN,
        poses.TELESCOPIC,
    ) == (3, 4, 5, 8)
    assert "3.0 if ~reach else (4.0 if short else (5.0 if off else (8.0 if tel" in src


def test_min_deformation_and_stiffness_metrics_are_the_direct_computations():
    traj = pf.paper_trajectory(n=201)
    lim = 7.0e3  # case one needs more than this on part of the path, case two does not
    finite = {"k_slider": 1.0e8, "k_link": 2.7e8}
    rows = [{**finite}, {**finite, "L1": 1.15, "k_slider": 5.0e7}]
    df = pf.sweep(
        rows,
        cases=("one", "two"),
        trajectory=traj,
        metrics=("deformation", "min_deformation", "principal_stiffness"),
        tau_max=lim,
    )
    units = df.attrs["units"]
    assert units["max_abs_d_alpha_min_deformation"] == "rad" and units["max_force_ratio"] == "-"
    assert units["min_principal_stiffness"] == "N/m" and units["min_stiffness_alpha"] == "N m/rad"
    base = pf.Parameters.paper()
    zero_load = np.zeros(3)
    n_infeasible = 0
    for j, design in enumerate(rows):
        par = base.replace(**design)
        for case in ("one", "two"):
            row = df[(df.design == j) & (df.case == case)].iloc[0]
            robot = pf.Manipulator.paper_case(case, par)
            d = robot.deformation(
                traj.p,
                traj.pdot,
                traj.pddot,
                zero_load,
                on_invalid="mask",
                distribution="min-deformation",
                tau_max=lim,
            )
            assert math.isclose(
                row.max_abs_d_alpha_min_deformation,
                np.max(np.abs(d.value.d_alpha[d.valid])),
                rel_tol=1e-9,
            )
            assert row.n_infeasible == d.report.counts.get("infeasible", 0)
            n_infeasible += row.n_infeasible
            assert row.max_abs_d_alpha_min_deformation <= row.max_abs_d_alpha
            t = robot.actuator_forces(
                traj.p, traj.pdot, traj.pddot, distribution="min-max-force", tau_max=1e9
            )
            ratio = np.max(np.abs(t[:, robot.active > 0]), axis=1) / lim
            assert math.isclose(row.max_force_ratio, ratio.max(), rel_tol=1e-9)
            K = robot.stiffness(traj.p)
            S = np.diag([1.0, 1.0, 1.0 / par.l0])
            k = np.linalg.eigvalsh(S @ K @ S)
            assert math.isclose(row.min_principal_stiffness, k[:, 0].min(), rel_tol=1e-8)
            C = np.linalg.inv(K)
            for col, i in (
                ("min_stiffness_x", 0),
                ("min_stiffness_y", 1),
                ("min_stiffness_alpha", 2),
            ):
                assert math.isclose(row[col], np.min(1.0 / C[:, i, i]), rel_tol=1e-8), col
    assert n_infeasible > 0  # the infeasible samples are left out, and counted


def test_stiffness_metric_of_rigid_drives_is_the_rotation():
    traj = pf.paper_trajectory(n=101)
    df = pf.sweep([{}], cases=("two",), trajectory=traj, metrics=("principal_stiffness",))
    robot = pf.Manipulator.paper_case("two")
    ps = robot.principal_stiffness(traj.p)
    assert math.isclose(df.min_principal_stiffness[0], ps.stiffness[:, 0].min(), rel_tol=1e-12)
    assert math.isinf(df.min_stiffness_x[0]) and math.isinf(df.min_stiffness_y[0])
