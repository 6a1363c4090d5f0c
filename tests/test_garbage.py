"""Garbage in: every kind of bad input through every public function and the CLI.

Each input either works (is converted and computed, with the same result as the clean float64
input) or raises a ValueError / TypeError that names the argument; nothing crashes, nothing
returns a silent NaN or inf.
"""

import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

import pkmflex as pf
from pkmflex import random_states

ROBOT = pf.Manipulator.paper_case("two")

#: public functions and the arguments each takes
ARGS = {
    "inverse_kinematics": ("p",),
    "jacobian": ("p",),
    "mass_matrix": ("p",),
    "gravity_forces": ("p",),
    "bias_forces": ("p", "pdot"),
    "generalized_forces": ("p", "pdot", "pddot"),
    "actuator_forces": ("p", "pdot", "pddot", "f_ext"),
    "deformation": ("p", "pdot", "pddot", "f_ext"),
    "check_poses": ("p",),
}
FUNCS = tuple(ARGS)
MASKABLE = tuple(f for f in FUNCS if f != "check_poses")
PAIRS = [(f, a) for f in FUNCS for a in ARGS[f]]


def call(name, inputs, robot=ROBOT, **kw):
    return getattr(robot, name)(*(inputs[a] for a in ARGS[name]), **kw)


def arrays(result):
    """The output arrays of any public function, as a list."""
    if isinstance(result, pf.Masked):
        return arrays(result.value)
    if isinstance(result, pf.PoseReport):
        return [result.valid, result.code]
    if isinstance(result, (pf.InverseKinematics, pf.Deformation)):
        return [np.asarray(v) for v in vars(result).values()]
    return [np.asarray(result)]


def clean(n=6, seed=40):
    p, pd, pdd = random_states(n, seed=seed)
    f = np.random.default_rng(seed).normal(0, 500, (n, 3))
    return {"p": p, "pdot": pd, "pddot": pdd, "f_ext": f}


def exact_clean(n=6):
    """A clean batch of multiples of 1/64 (exact in every float format with 16+ bits)."""
    return {k: np.round(v * 64) / 64 for k, v in clean(n).items()}


# -- inputs that work ---------------------------------------------------------------------------
FORMS = {
    "list": lambda a: a.tolist(),
    "tuple of tuples": lambda a: tuple(map(tuple, a.tolist())),
    "object array": lambda a: a.astype(object),
    "float32": lambda a: a.astype(np.float32),
    "float16": lambda a: a.astype(np.float16),
    "longdouble": lambda a: a.astype(np.longdouble),
    "big-endian": lambda a: a.astype(">f8"),
    "Fortran order": lambda a: np.asfortranarray(a),
    "every other row": lambda a: np.repeat(a, 2, axis=0)[::2],
    "every other column": lambda a: np.repeat(a, 2, axis=1)[:, ::2],
    "reversed twice": lambda a: a[::-1][::-1],
    "read-only": lambda a: _read_only(a),
    "matrix": lambda a: np.asmatrix(a),
}


def _read_only(a):
    a = a.copy()
    a.flags.writeable = False
    return a


@pytest.mark.filterwarnings("ignore:the matrix subclass:PendingDeprecationWarning")
@pytest.mark.parametrize("form", FORMS)
@pytest.mark.parametrize("name", FUNCS)
def test_equivalent_array_forms_give_the_same_result(name, form):
    inputs = exact_clean()
    if form in ("float16", "float32"):  # lossy: compare with the same values in float64
        inputs = {k: np.asarray(FORMS[form](v)).astype(np.float64) for k, v in inputs.items()}
    ref = arrays(call(name, inputs))
    got = arrays(call(name, {k: FORMS[form](v) for k, v in inputs.items()}))
    for a, b in zip(got, ref):
        np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("name", FUNCS)
def test_integer_arrays_work(name):
    ints = {
        "p": np.array([[0, 1, 0], [0, 0, 1]]),
        "pdot": np.array([[1, 0, -1], [0, 2, 0]]),
        "pddot": np.array([[3, -4, 5], [0, 0, 0]]),
        "f_ext": np.array([[100, 0, 0], [0, 5, 0]]),
    }
    ref = arrays(call(name, {k: v.astype(float) for k, v in ints.items()}))
    for dtype in (np.int8, np.int32, np.int64, np.uint64):
        if dtype == np.uint64:  # unsigned: non-negative values only
            got = arrays(call(name, {k: np.abs(v).astype(dtype) for k, v in ints.items()}))
            want = arrays(call(name, {k: np.abs(v).astype(float) for k, v in ints.items()}))
        else:
            got = arrays(call(name, {k: v.astype(dtype) for k, v in ints.items()}))
            want = ref
        for a, b in zip(got, want):
            np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("name", FUNCS)
def test_single_sample_as_list_and_broadcast_rates(name):
    inputs = clean(4)
    single = {k: v[1].tolist() for k, v in inputs.items()}
    batch = arrays(call(name, inputs))
    one = arrays(call(name, single))
    for a, b in zip(one, batch):
        if name == "check_poses":
            np.testing.assert_array_equal(a, b[1:2])
        else:
            np.testing.assert_array_equal(a, b[1])
    # rates given once for a whole batch of poses
    if len(ARGS[name]) > 1:
        shared = {"p": inputs["p"], **{k: v[1] for k, v in inputs.items() if k != "p"}}
        expanded = {
            "p": inputs["p"],
            **{k: np.tile(v[1], (4, 1)) for k, v in inputs.items() if k != "p"},
        }
        for a, b in zip(arrays(call(name, shared)), arrays(call(name, expanded))):
            np.testing.assert_array_equal(a, b)


@pytest.mark.parametrize("name", FUNCS)
def test_empty_batch_returns_empty_outputs(name):
    inputs = {k: np.zeros((0, 3)) for k in ("p", "pdot", "pddot", "f_ext")}
    out = call(name, inputs)
    ref = arrays(call(name, clean(2)))
    for a, b in zip(arrays(out), ref):
        assert a.shape == (0,) + b.shape[1:]
    if name in MASKABLE:
        m = call(name, inputs, on_invalid="mask")
        assert m.valid.shape == (0,) and m.counts == {}
    # an empty list is ambiguous (no width): refused
    with pytest.raises(ValueError, match=r"p must have shape"):
        call(name, {**inputs, "p": []})


def test_f_ext_none_is_no_wrench():
    inputs = clean(3)
    zero = {**inputs, "f_ext": np.zeros(3)}
    for name in ("actuator_forces", "deformation"):
        for a, b in zip(arrays(call(name, {**inputs, "f_ext": None})), arrays(call(name, zero))):
            np.testing.assert_array_equal(a, b)


# -- inputs that are refused ------------------------------------------------------------------
@pytest.mark.parametrize("shape", [(), (2,), (4,), (1, 2), (5, 2), (2, 3, 3), (3, 6), (1, 1, 3)])
@pytest.mark.parametrize("name, arg", PAIRS)
def test_wrong_shapes_are_refused(name, arg, shape):
    inputs = clean(3)
    inputs[arg] = np.zeros(shape)
    with pytest.raises(ValueError, match=rf"{arg} must have shape \(3,\) or \(N, 3\), got"):
        call(name, inputs)


@pytest.mark.parametrize("name, arg", [(f, a) for f, a in PAIRS if a != "p"])
def test_mismatched_batch_sizes_are_refused(name, arg):
    inputs = clean(4)
    inputs[arg] = inputs[arg][:3]
    with pytest.raises(ValueError, match=rf"{arg} has 3 samples, p has 4"):
        call(name, inputs)


BAD_VALUES = {
    "bool array": (np.array([True, False, True]), ValueError, "real numbers"),
    "complex array": (np.array([0.0, 0.4, 0.1]) + 0j, ValueError, "real numbers"),
    "string array": (np.array(["0", "0.4", "0"]), ValueError, "real numbers"),
    "string": ("0, 0.4, 0", TypeError, "real numbers"),
    "bytes": (b"\x00\x01\x02", TypeError, "real numbers"),
    "object with None": (np.array([0.0, None, 0.0], dtype=object), ValueError, "real numbers"),
    "object with str": (np.array([0.0, "0.4", 0.0], dtype=object), ValueError, "real numbers"),
    "object with bool": (np.array([0.0, True, 0.0], dtype=object), ValueError, "real numbers"),
    "ragged list": ([[0.0, 0.4, 0.0], [0.0, 0.4]], ValueError, "cannot be read as an array"),
    "dict": ({"x": 0.0}, ValueError, "real numbers"),
    "datetime": (np.array(["2020-01-01"] * 3, dtype="datetime64[D]"), ValueError, "real numbers"),
    "structured": (np.zeros(3, dtype=[("a", float)]), ValueError, "real numbers"),
    "None": (None, TypeError, "is required"),
}


@pytest.mark.parametrize(
    "name, arg, kind",
    [(f, a, k) for f, a in PAIRS for k in BAD_VALUES if not (a == "f_ext" and k == "None")],
)
def test_non_numbers_are_refused(name, arg, kind):
    """(f_ext=None means no external wrench, see test_f_ext_none_is_no_wrench.)"""
    value, error, pattern = BAD_VALUES[kind]
    inputs = {k: v[0] for k, v in clean(1).items()}
    inputs[arg] = value
    with pytest.raises(error, match=rf"{arg}.*{pattern}|{pattern}.*{arg}"):
        call(name, inputs)


@pytest.mark.parametrize("bad", [np.nan, np.inf, -np.inf])
@pytest.mark.parametrize("name, arg", PAIRS)
def test_non_finite_inputs_name_the_argument_and_sample(name, arg, bad):
    inputs = clean(6)
    good = arrays(call(name, inputs))
    inputs[arg] = inputs[arg].copy()
    inputs[arg][4, 1] = bad
    if name == "check_poses":  # reports, never raises
        rep = call(name, inputs)
        assert rep.counts == {"non-finite input": 1} and not rep.valid[4]
        return
    with pytest.raises(pf.InvalidSampleError, match=rf"^{arg} is not finite at sample 4") as exc:
        call(name, inputs)
    assert exc.value.index == 4
    m = call(name, inputs, on_invalid="mask")
    assert m.counts == {"non-finite input": 1}
    np.testing.assert_array_equal(m.valid, np.arange(6) != 4)
    for a, b in zip(arrays(m), good):
        assert np.isnan(a[4]).all()
        np.testing.assert_array_equal(np.delete(a, 4, axis=0), np.delete(b, 4, axis=0))


@pytest.mark.parametrize("value", [1e300, -1e300, 1e200, 1e160, 1e100, 1e20, 1e7])
@pytest.mark.parametrize("name, arg", PAIRS)
def test_huge_values_raise_or_stay_finite(name, arg, value):
    """Never an inf or NaN without an error; in mask mode the same samples are flagged."""
    inputs = clean(3)
    for col in range(3):
        inputs[arg] = clean(3)[arg].copy()
        inputs[arg][1, col] = value
        if name == "check_poses":
            rep = call(name, inputs)
            assert rep.valid[0] and rep.valid[2]
            continue
        try:
            out = arrays(call(name, inputs))
        except pf.InvalidSampleError as exc:
            assert exc.index == 1
            m = call(name, inputs, on_invalid="mask")
            np.testing.assert_array_equal(m.valid, [True, False, True])
            assert all(np.isnan(a[1]).all() and np.isfinite(a[[0, 2]]).all() for a in arrays(m))
        else:
            assert all(np.isfinite(a).all() for a in out)


def test_on_invalid_must_be_raise_or_mask():
    for value in ("ignore", "MASK", None, True):
        with pytest.raises(ValueError, match="on_invalid"):
            ROBOT.jacobian([0.0, 0.4, 0.0], on_invalid=value)


def test_manipulator_arguments():
    with pytest.raises(ValueError, match="cond_max"):
        pf.Manipulator(cond_max=0.5)
    with pytest.raises(ValueError, match="cond_max"):
        pf.Manipulator(cond_max=np.nan)
    with pytest.raises(TypeError, match="cond_max"):
        pf.Manipulator(cond_max="big")
    with pytest.raises(TypeError, match="check_columns"):
        pf.Manipulator(check_columns="yes")
    with pytest.raises(TypeError, match="params"):
        pf.Manipulator(params={"l0": 0.25})
    with pytest.raises(ValueError, match="at least 3"):
        pf.Manipulator(actuators=("q1", "q2"))
    with pytest.raises(ValueError, match="twice"):
        pf.Manipulator(actuators=("q1", "q2", "l1", "l1"))


# -- invalid poses: raise by default, masked on request ---------------------------------------
def _bad_batch():
    """Valid poses with one unreachable, one zero-length strut 3, one alpha far out of range."""
    p, pd, pdd = random_states(8, seed=41)
    p[1] = [0.7, 0.4, 0.0]  # |x - c1| = 1.285 m >= L1 = 1.15 m
    p[3] = [0.0, 3.0 - 0.25, 0.0]  # B = E_3 = (0, H)
    p[6] = [0.0, 0.4, 2e6]
    return {"p": p, "pdot": pd, "pddot": pdd, "f_ext": np.zeros((8, 3))}


@pytest.mark.parametrize("name", FUNCS)
def test_invalid_poses_raise_at_the_first_and_mask_all(name):
    inputs = _bad_batch()
    expected = {"unreachable": 1, "zero strut length": 1, "alpha out of range": 1}
    if name == "check_poses":
        rep = call(name, inputs)
        assert rep.counts == expected and "sample 1" in rep.first
        return
    with pytest.raises(
        pf.InvalidSampleError,
        match=r"sample 1 \(p = \(0.7, 0.4, 0\)\): "
        r"unreachable: \|x - c1\| = 1.285 m",
    ):
        call(name, inputs)
    m = call(name, inputs, on_invalid="mask")
    assert m.counts == expected
    bad = np.isin(np.arange(8), [1, 3, 6])
    np.testing.assert_array_equal(m.valid, ~bad)
    np.testing.assert_array_equal(
        m.report.reasons[[1, 3, 6]], ["unreachable", "zero strut length", "alpha out of range"]
    )
    good = {k: v[~bad] for k, v in inputs.items()}
    for a, b in zip(arrays(m), arrays(call(name, good))):
        assert np.isnan(a[bad]).all()
        np.testing.assert_array_equal(a[~bad], b)


def test_column_check_on_request():
    # at x = 0: q_i = y + sqrt(1.15^2 - 0.585^2) = y + 0.99 m, the column allows [0, 2.75] m
    p = np.array([[0.0, 0.4, 0.0], [0.0, 1.9, 0.0], [0.0, -1.5, 0.0]])
    plain = pf.Manipulator.paper_case("two")
    assert plain.check_poses(p).valid.all()
    assert plain.check_poses(p, check_columns=True).counts == {"slider off column": 2}
    strict = pf.Manipulator.paper_case("two", check_columns=True)
    with pytest.raises(pf.InvalidSampleError, match=r"sample 1 .*slider off column: q1 = 2.89"):
        strict.gravity_forces(p)
    m = strict.gravity_forces(p, on_invalid="mask")
    np.testing.assert_array_equal(m.valid, [True, False, False])
    assert m.report.first.startswith("invalid pose at sample 1")


def test_singular_poses_are_masked_where_j_a_is_inverted():
    robot = pf.Manipulator.paper_case("none")
    # strut 2 through A: J[l2, alpha] = 0 with J_a = rows q1, q2, l2 -> rank 2; at x = 0.1,
    # y = 0.4, the direction of strut 2 from B equals the platform's when alpha = phi_2
    x, y = 0.1, 0.4
    lo, hi = -1.2, 0.0
    for _ in range(100):
        mid = 0.5 * (lo + hi)
        f_lo = np.sin(robot.inverse_kinematics([x, y, lo]).phi[1] - lo)
        f_mid = np.sin(robot.inverse_kinematics([x, y, mid]).phi[1] - mid)
        lo, hi = (mid, hi) if f_lo * f_mid > 0 else (lo, mid)
    p = np.array([[0.0, 0.4, 0.0], [x, y, 0.5 * (lo + hi)], [0.1, 0.5, 0.2]])
    zero = np.zeros((3, 3))
    rep = robot.check_poses(p)
    assert rep.counts == {"singular": 1} and "cond(J_a)" in rep.first
    for name in ("actuator_forces", "deformation"):
        m = getattr(robot, name)(p, zero, zero, on_invalid="mask")
        np.testing.assert_array_equal(m.valid, [True, False, True])
        assert all(np.isnan(a[1]).all() and np.isfinite(a[[0, 2]]).all() for a in arrays(m))
    # J, q, Q, M, C, G exist at a singular J_a: computed, not refused
    assert np.isfinite(robot.jacobian(p)).all() and np.isfinite(robot.mass_matrix(p)).all()
    # the check can be turned off
    loose = pf.Manipulator.paper_case("none", cond_max=np.inf)
    assert loose.check_poses(p).valid.all()


# -- huge batches -------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def huge():
    n = 2_000_000
    p, pd, pdd = random_states(n, seed=42)
    return {"p": p, "pdot": pd, "pddot": pdd, "f_ext": np.zeros((n, 3))}


@pytest.mark.parametrize("name", FUNCS)
def test_huge_batch(huge, name):
    n = huge["p"].shape[0]
    out = arrays(call(name, huge))
    assert all(a.shape[0] == n for a in out)
    idx = [0, 1_234_567, n - 1]
    few = arrays(call(name, {k: v[idx] for k, v in huge.items()}))
    for a, b in zip(out, few):
        np.testing.assert_array_equal(a[idx], b)
    if name in ("jacobian", "actuator_forces"):
        bad = {**huge, "p": huge["p"].copy()}
        bad["p"][1_999_998, 0] = 5.0
        m = call(name, bad, on_invalid="mask")
        assert m.counts == {"unreachable": 1} and m.report.first.startswith(
            "invalid pose at sample 1999998"
        )


# -- the command line ---------------------------------------------------------------------------
def _cli():
    exe = Path(sys.executable).with_name("pkmflex")
    if exe.exists():
        return [str(exe)]
    if shutil.which("pkmflex"):
        return [shutil.which("pkmflex")]
    pytest.fail("the pkmflex command is not installed: pip install -e '.[test]'")


@pytest.fixture(scope="module")
def cli_env(tmp_path_factory):
    """The environment of the CLI runs, with a kernel cache of their own: the runs must not
    depend on what other processes left in generated/__pycache__."""
    return {**os.environ, "NUMBA_CACHE_DIR": str(tmp_path_factory.mktemp("numba-cache"))}


@pytest.fixture
def run_cli(cli_env):
    def run(*args, timeout=600):
        return subprocess.run(
            _cli() + list(args), capture_output=True, text=True, timeout=timeout, env=cli_env
        )

    return run


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    d = tmp_path_factory.mktemp("cli")
    (d / "garbage.toml").write_text("this is = = not toml\n")
    (d / "binary.toml").write_bytes(b"\xff\xfe\x00\x01")
    (d / "unknown.toml").write_text(pf.Parameters.paper().toml_text() + "mass = 1.0\n")
    (d / "string.toml").write_text(
        pf.Parameters.paper().toml_text().replace("mN = 150.0", 'mN = "150"')
    )
    (d / "negative.toml").write_text(
        pf.Parameters.paper().toml_text().replace("mN = 150.0", "mN = -150.0")
    )
    (d / "far.toml").write_text(pf.Parameters.paper().toml_text().replace("d = 1.17", "d = 2.5"))
    (d / "dir.toml").mkdir()
    return d


CLI_ERRORS = [
    ("simulate", "--start", "2,0.4,0"),  # unreachable
    ("simulate", "--start=-0.1,2.75,0", "--end=0.1,2.75,0"),  # strut 3 of zero length
    ("simulate", "--start", "nan,0.4,0"),
    ("simulate", "--start", "a,b,c"),
    ("simulate", "--start", "0,0.4"),
    ("simulate", "--start", "0,0.4,0", "--end", "0,0.4,0"),
    ("simulate", "--end", "0,0.4,1e300"),
    ("simulate", "-n", "0"),
    ("simulate", "-n", "1e-3"),
    ("simulate", "-n", "2.5"),
    ("simulate", "--v-max", "-1"),
    ("simulate", "--fx", "nan"),
    ("simulate", "--case", "three"),
    ("simulate", "--actuators", "q1,q2,l9"),
    ("simulate", "--actuators", "q1,q2"),
    ("simulate", "--at", "C"),
    ("simulate", "--params", "{d}/absent.toml"),
    ("simulate", "--params", "{d}/garbage.toml"),
    ("simulate", "--params", "{d}/unknown.toml"),
    ("simulate", "--params", "{d}/far.toml"),
    ("simulate", "--params", "{d}/dir.toml"),
    ("simulate", "--out", "{d}/no/such/folder/out.csv"),
    ("simulate", "--bogus"),
    ("check-params", "--params", "{d}/garbage.toml"),
    ("check-params", "--params", "{d}/binary.toml"),
    ("check-params", "--params", "{d}/string.toml"),
    ("check-params", "--params", "{d}/negative.toml"),
    ("check-params", "--params"),
    ("frobnicate",),
]


@pytest.mark.parametrize("args", CLI_ERRORS, ids=" ".join)
def test_cli_reports_user_errors_in_one_line(run_cli, files, args):
    args = [a.format(d=files) for a in args]
    r = (
        run_cli(*args, "-n", "51")
        if args[:1] == ["simulate"] and "-n" not in args
        else run_cli(*args)
    )
    assert r.returncode == 2, (r.returncode, r.stdout)
    assert "Traceback" not in r.stderr, r.stderr
    lines = [ln for ln in r.stderr.splitlines() if ln.strip()]
    errors = [ln for ln in lines if not ln.startswith(("pkmflex: warning:", "pkmflex: note:"))]
    assert len(errors) == 1, r.stderr
    assert errors[0].startswith("pkmflex: error:") or errors[0].startswith("usage:"), r.stderr


def test_cli_check_params_prints_every_finding(run_cli, files):
    r = run_cli("check-params")
    assert "Traceback" not in r.stderr
    out = r.stdout.strip().splitlines()
    assert out == pf.paper.consistency_findings(pf.Parameters.paper())
    ok = files / "ok.toml"
    pf.Parameters.paper().replace(I31=15.0, I32=15.0, l31=2.0, l32=1.0, I33=60.0, I43=5.0).to_toml(
        ok
    )
    r = run_cli("check-params", "--params", str(ok))
    assert r.returncode == 0 and "Traceback" not in r.stderr, r.stderr


def test_cli_simulate_works_on_good_input(run_cli, files):
    out = files / "run.csv"
    r = run_cli("simulate", "-n", "101", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert "Traceback" not in r.stderr and out.exists()


def test_cli_simulate_huge_batch(run_cli):
    r = run_cli("simulate", "-n", "2000000")
    assert r.returncode == 0, r.stderr
    assert "2000000 samples" in r.stdout and "Traceback" not in r.stderr
