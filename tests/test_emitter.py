"""The emitter under test: the printer's exact output, constant folding, CSE names, a compiled
kernel, and the digest and comparison behind ``make check-generated``."""

import hashlib
import importlib.util
import math
import re
from pathlib import Path

import numpy as np
import pytest
import sympy as sp

from derive.codegen import emit
from derive.codegen.backends.numba.kernel_module import render_kernel, render_module
from derive.codegen.backends.numba.printer import KernelPrinter, code
from derive.codegen.catalog import Finish, Kernel, plain, specialize
from derive.codegen.program import Program
from derive.model.symbols import PARAMETERS, POSE, P

ROOT = Path(__file__).resolve().parents[1]
x, y, z = sp.symbols("x y z", real=True)
R = sp.Rational


# -- the printer, exact strings ------------------------------------------------------------------
@pytest.mark.parametrize(
    "expr, text",
    [
        (x**2, "(x*x)"),
        (x**3, "(x*x*x)"),
        (x**-1, "1.0/x"),
        (x**-2, "1.0/(x*x)"),
        (y / x**2, "y/(x*x)"),
        ((x + y) ** 2, "((x + y)*(x + y))"),
        (-(x**2), "-(x*x)"),
        (x**2 * y**2, "(x*x)*(y*y)"),
    ],
)
def test_integer_powers_are_products(expr, text):
    assert code(expr) == text


@pytest.mark.parametrize(
    "expr, text",
    [
        (sp.sqrt(x), "math.sqrt(x)"),
        (x ** R(-1, 2), "1.0/math.sqrt(x)"),
        (x ** R(3, 2), "(x*math.sqrt(x))"),
        (x ** R(-3, 2), "1.0/(x*math.sqrt(x))"),
        (x ** R(5, 2), "(x*x*math.sqrt(x))"),
        (x ** R(1, 4), "math.sqrt(math.sqrt(x))"),
        (x ** R(3, 4), "math.sqrt(x*math.sqrt(x))"),
        (x ** R(5, 4), "(x*math.sqrt(math.sqrt(x)))"),
        (x ** R(7, 4), "(x*math.sqrt(x*math.sqrt(x)))"),
        (x ** R(-5, 4), "1.0/(x*math.sqrt(math.sqrt(x)))"),
        ((x + y) ** R(3, 2), "((x + y)*math.sqrt(x + y))"),
        ((x + y) ** R(3, 4), "math.sqrt((x + y)*math.sqrt(x + y))"),
        (y / x ** R(3, 2), "y/(x*math.sqrt(x))"),
        (y / sp.sqrt(x), "y/math.sqrt(x)"),
    ],
)
def test_half_and_quarter_powers_take_one_or_two_square_roots(expr, text):
    assert code(expr) == text


def test_other_powers_fall_back_to_pow():
    assert code(x ** R(1, 3)) == "x**(0.3333333333333333)"
    assert code(x**y) == "x**y"


@pytest.mark.parametrize(
    "e",
    [
        R(1, 2),
        R(-1, 2),
        R(3, 2),
        R(-3, 2),
        R(5, 2),
        R(7, 2),
        R(1, 4),
        R(3, 4),
        R(5, 4),
        R(-3, 4),
        R(7, 4),
        R(9, 4),
        2,
        3,
        -1,
        -4,
    ],
)
def test_printed_powers_have_the_value_of_the_power(e):
    """The printed text, evaluated, is x**e to a few ulp (math.pow as the truth)."""
    f = eval("lambda x: " + code(x**e), {"math": math})
    for v in (0.3, 1.7, 2.0, 12.5, 1e-3):
        assert f(v) == pytest.approx(math.pow(v, float(e)), rel=4e-16), (e, v)


def test_numbers_print_as_floats():
    assert code(sp.Integer(2) * x) == "2.0*x"
    assert code(R(1, 2)) == "0.5"
    assert code(R(1, 3) * x) == "(0.3333333333333333)*x"
    assert code(sp.Integer(1)) == "1.0"
    assert code(sp.Float(0.1) * x) == "0.1*x"
    assert code(sp.sqrt(2) * x) == "math.sqrt(2.0)*x"


def test_sin_and_cos_are_the_polynomial_helpers():
    assert code(sp.sin(x) + sp.cos(y)) == "_sin(x) + _cos(y)"
    assert code(sp.cos(2 * x)) == "_cos(2.0*x)"
    assert "math.sin" not in code(sp.sin(x) * sp.cos(x) ** 2)


def test_a_fresh_printer_prints_the_same():
    p = KernelPrinter({"fully_qualified_modules": True, "standard": "python3"})
    e = (x + y) ** R(3, 2) / z**2 + sp.sin(x)
    assert p.doprint(e) == code(e)


# -- specialization: folding, renaming, dropping -------------------------------------------------
k = sp.Symbol("k", positive=True)


def _small_program():
    prog = Program(inputs=(x, y), parameters=(k,))
    c1 = prog.define("c1", 3 * y, "Eq. A", "becomes 0")
    c2 = prog.define("c2", x + c1, "Eq. A", "becomes x")
    c3 = prog.define("c3", k * x, "Eq. B", "unchanged (N)")
    c5 = prog.define("c5", x * x, "Eq. B", "needed only by c6")
    c6 = prog.define("c6", y * c5, "Eq. C", "becomes 0")
    return prog, [c2 + c6, c3 * c2]


def test_specialize_folds_renames_and_drops():
    prog, outs = _small_program()
    defs, new = specialize(prog, outs, {y: 0}, "_s", "y = 0")
    assert [str(d.symbol) for d in defs] == ["c2_s", "c3"]
    c2_s, c3 = (d.symbol for d in defs)
    assert defs[0].expr == x and defs[1].expr == k * x
    assert defs[0].doc == "becomes x, at y = 0" and defs[1].doc == "unchanged (N)"
    assert new == [c2_s, c3 * c2_s]


def test_specialized_definitions_compute_the_program_at_the_substituted_values():
    prog, outs = _small_program()
    defs, new = specialize(prog, outs, {y: 0}, "_s", "y = 0")
    env = {x: 1.7, k: 2.5}
    for d in defs:
        env[d.symbol] = float(d.expr.subs(env))
    got = [float(o.subs(env)) for o in new]
    ref = prog.evaluate(outs, {x: 1.7, y: 0.0, k: 2.5}, modules="math")
    assert got == pytest.approx([float(r) for r in ref], rel=1e-15)
    assert ref[1] == pytest.approx(2.5 * 1.7 * 1.7, rel=1e-15)


def test_plain_keeps_every_needed_definition_in_program_order():
    prog, outs = _small_program()
    assert [str(d.symbol) for d in plain(prog, outs)] == ["c1", "c2", "c3", "c5", "c6"]


def test_a_definition_that_is_already_a_number_is_folded():
    prog = Program(inputs=(x,), parameters=())
    two = prog.define("two", sp.Integer(2), "Eq. A", "a constant")
    u = prog.define("u", two * x, "Eq. A", "twice x")
    defs, new = specialize(prog, [u], {}, "_s", "nothing")
    assert [(str(d.symbol), d.expr) for d in defs] == [("u_s", 2 * x)]


# -- a compiled kernel ---------------------------------------------------------------------------
def _tiny_kernels():
    """Two kernels over p = (x, y, alpha) and theta: powers, sin/cos, and names t0, t1."""
    X, Y, A = POSE
    l0, L1 = P["l0"], P["L1"]
    prog = Program(inputs=POSE, parameters=PARAMETERS)
    r2 = prog.define("r2", X**2 + Y**2 + l0, "Eq. T1", "squared radius (m^2)")
    c = prog.define("c", sp.cos(A), "Eq. T1", "cos(alpha)")
    s = prog.define("s", sp.sin(A), "Eq. T2", "sin(alpha)")
    outs = [r2 ** R(3, 2) * c, s / r2 ** R(3, 4) + L1 * r2 ** R(-1, 2), c * c + s * s]
    first = Kernel(
        "powers", "Powers and angles.", ("p",), [("v", outs, "three values")], plain(prog, outs)
    )
    prog2 = Program(inputs=POSE, parameters=PARAMETERS)
    t0 = prog2.define("t0", (X + Y) ** 2 + (X + Y) * A, "Eq. T3", "named t0")
    t1 = prog2.define("t1", (X + Y) ** 2 * t0 + (X + Y) * A, "Eq. T3", "named t1")
    outs2 = [t0 + t1 + (X + Y) ** 2 * A, t1 * (X + Y)]
    second = Kernel(
        "names",
        "Temporaries beside t0, t1.",
        ("p",),
        [("v", outs2, "two values")],
        plain(prog2, outs2),
    )
    return first, second


def _reference(p, theta):
    X, Y, A = p
    l0, L1 = theta[PARAMETERS.index(P["l0"])], theta[PARAMETERS.index(P["L1"])]
    r2 = X**2 + Y**2 + l0
    powers = [
        r2**1.5 * np.cos(A),
        np.sin(A) / r2**0.75 + L1 / np.sqrt(r2),
        np.cos(A) ** 2 + np.sin(A) ** 2,
    ]
    u = X + Y
    t0 = u**2 + u * A
    t1 = u**2 * t0 + u * A
    return np.array(powers), np.array([t0 + t1 + u**2 * A, t1 * u])


def test_cse_temporaries_never_shadow_a_name():
    _, names = _tiny_kernels()
    body = render_kernel(names).split("for i in prange", 1)[1]
    assigned = re.findall(r"^\s+(\w+) = ", body, re.M)
    temps = [a for a in assigned if re.fullmatch(r"t\d+", a)]
    assert temps.count("t0") == 1 and temps.count("t1") == 1  # the named quantities
    assert len(temps) > 2  # and CSE temporaries beside
    assert len(assigned) == len(set(assigned))  # nothing assigned twice


def test_cse_temporaries_avoid_names_of_other_assumptions():
    """A symbol t0 that is not real=True (a positive parameter) is a different SymPy symbol
    from the temporaries, but the same Python name: the temporaries still avoid it."""
    X, Y, A = POSE
    t0 = sp.Symbol("t0", positive=True)
    prog = Program(inputs=POSE, parameters=(t0,))
    t1 = prog.define("t1", (X + Y) ** 2 * t0 + (X + Y) * A, "Eq. T4", "named t1")
    outs = [t1 + (X + Y) ** 2 * A, t1 * (X + Y) * t0]
    text = render_kernel(
        Kernel("shadow", "Shadowing.", ("p",), [("v", outs, "two values")], plain(prog, outs))
    )
    assigned = re.findall(r"^\s+(\w+) = ", text.split("for i in prange", 1)[1], re.M)
    assert "t0" not in assigned and assigned.count("t1") == 1
    assert len([a for a in assigned if re.fullmatch(r"t\d+", a)]) > 1


def test_named_definitions_carry_their_description():
    powers, _ = _tiny_kernels()
    text = render_kernel(powers)
    assert re.search(
        r"^        # Eq\. T1\n(        t\d+ = .*\n)*        r2 = .*  # squared radius "
        r"\(m\^2\)$",
        text,
        re.M,
    )
    assert re.search(r"^        s = _sin\(alpha\)  # sin\(alpha\)$", text, re.M)
    # r2**(3/2) and r2**(-1/2) take one square root each, r2**(-3/4) two
    assert text.count("math.sqrt(") == 4


def _load(tmp_path, name, text):
    """The module ``name`` with source ``text``, written into ``tmp_path`` and imported."""
    path = tmp_path / f"{name}.py"
    path.write_text(text)
    spec = importlib.util.spec_from_file_location(name, path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_rendered_kernel_compiles_and_computes(tmp_path):
    kernels = _tiny_kernels()
    mod = _load(tmp_path, "tiny_kernels", render_module("Tiny kernels for the tests.", "", kernels))
    rng = np.random.default_rng(5)
    n = 257
    p = np.ascontiguousarray(
        np.vstack([rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(-20, 20, n)])
    )
    theta = rng.uniform(0.5, 2.0, len(PARAMETERS))
    ref_powers, ref_names = _reference(p, theta)
    out = np.empty((3, n))
    mod.powers(p, theta, out)
    assert np.max(np.abs(out - ref_powers) / np.abs(ref_powers).max(axis=1, keepdims=True)) < 1e-14
    out2 = np.empty((2, n))
    mod.names(p, theta, out2)
    assert np.max(np.abs(out2 - ref_names) / np.abs(ref_names).max(axis=1, keepdims=True)) < 1e-14


HELPERS = """
@njit(error_model="numpy")
def _program(a, b, c, scale):
    return a[0] * b + c * scale[1], a[1] - b * scale[0]
"""


def test_a_finishing_program_gets_the_quantities_and_its_results_are_stored(tmp_path):
    """A kernel with a :class:`Finish`: two derived quantities (one a tuple) and a constant
    vector go to a hand-written program in the module's helpers, its two results are stored,
    and an ordinary output beside them is still written; against NumPy."""
    X, Y, A = POSE
    l0 = P["l0"]
    prog = Program(inputs=POSE, parameters=PARAMETERS)
    r2 = prog.define("r2", X**2 + Y**2 + l0, "Eq. T5", "squared radius (m^2)")
    c = prog.define("c", sp.cos(A), "Eq. T5", "cos(alpha)")
    quantities = [("a", [r2, X * Y]), ("b", [c]), ("c", [r2 * c + Y])]
    exprs = [r2, X * Y, c, r2 * c + Y, X + A]
    finish = Finish(
        quantities,
        ["    scale_t = (scale[0], scale[1])"],
        "u, v = _program(({a}), {b}, {c}, scale_t)",
        [("uv", ["u", "v"], "the program's results")],
    )
    kernel = Kernel(
        "finished",
        "A finishing program.",
        ("p",),
        [("plain", [X + A], "x + alpha")],
        plain(prog, exprs),
        constants=(("scale", "(2,) float64, two factors"),),
        finish=finish,
    )
    text = render_module("A finishing program for the tests.", "", [kernel], HELPERS)
    assert "def finished(p, theta, scale, out_uv, out_plain):" in text
    mod = _load(tmp_path, "finished_kernel", text)
    rng = np.random.default_rng(7)
    n = 131
    p = np.ascontiguousarray(np.vstack([rng.uniform(-1, 1, (2, n)), rng.uniform(-3, 3, n)]))
    theta = rng.uniform(0.5, 2.0, len(PARAMETERS))
    scale = np.array([0.5, 3.0])
    uv, plain_out = np.empty((2, n)), np.empty((1, n))
    mod.finished(p, theta, scale, uv, plain_out)
    x_, y_, a_ = p
    rr = x_**2 + y_**2 + theta[PARAMETERS.index(l0)]
    cc = np.cos(a_)
    want = np.array([rr * cc + (rr * cc + y_) * 3.0, x_ * y_ - cc * 0.5])
    assert np.max(np.abs(uv - want)) < 1e-13 * np.max(np.abs(want))
    np.testing.assert_allclose(plain_out[0], x_ + a_, rtol=1e-15, atol=1e-15)


def test_a_row_kernel_reads_and_writes_records_and_writes_the_pose_codes(tmp_path):
    """``layout="rows"``: the inputs read from record views of (n, 3) rows, the outputs written
    into record views of (n, k) rows (a plain array for k = 1) with -0.0 as 0.0, and with
    ``pose_checks`` the reason code of each sample from the copied pose-check template:
    a non-finite input first, then alpha out of range, then x out of reach, and a valid sample
    with a non-finite output flagged to be confirmed; against NumPy."""
    from derive.codegen.backends.numba import helpers
    from pkmflex.engine import layout, poses

    X, Y, A = POSE
    prog = Program(inputs=POSE, parameters=PARAMETERS)
    s = prog.define("s", X * Y, "Eq. T6", "product (m^2)")
    checks = [X, Y, X + 2, Y + 2, X + 3, sp.Integer(1), sp.Integer(1)]  # all pass but reach
    kernel = Kernel(
        "rowwise",
        "A row kernel.",
        ("p",),
        [("two", [s, -X * 0], "x y and -0 x"), ("one", [A + Y * Y], "alpha + y^2")],
        plain(prog, [s, A + Y * Y] + checks),
        layout="rows",
        pose_checks=checks,
    )
    text = render_module(
        "A row kernel for the tests.", "", [kernel], helpers.helpers(("pose_checks",))[0]
    )
    assert "def rowwise(p, theta, lim, out_two, out_one, out_code):" in text
    assert "        x = p[i].f0" in text and "out_two[i].f1 = " in text and "out_one[i] = " in text
    mod = _load(tmp_path, "row_kernel", text)
    rng = np.random.default_rng(8)
    n = 203
    p = np.column_stack([rng.uniform(-1, 1, n), rng.uniform(-1, 1, n), rng.uniform(-1, 1, n)])
    p[7, 1] = np.nan
    p[11, 2] = np.inf
    p[[13, 14], :] = [[0.1, 1e200, 0.1], [0.9, 1e200, 0.1]]  # y^2 overflows; 14 out of reach
    theta = rng.uniform(0.5, 2.0, len(PARAMETERS))
    lim = np.array([-0.5, 0.5, 0.8, -1e300, 1e300, 0.0] + [-np.inf] * 3 + [np.inf] * 3)
    lim = np.concatenate([lim, [np.inf] * 6])  # no condition estimate, no validity flags
    two, one, code = np.empty((n, 2)), np.empty((n, 1)), np.full(n, -1, np.int8)
    with np.errstate(invalid="ignore"):
        mod.rowwise(layout.records(p), theta, lim, layout.records(two), layout.records(one), code)
    np.testing.assert_array_equal(two[:, 0], p[:, 0] * p[:, 1])
    assert (two[:, 1] == 0.0).all() and not np.signbit(two[:, 1]).any()
    np.testing.assert_array_equal(one[:, 0], p[:, 2] + p[:, 1] * p[:, 1])
    want = np.zeros(n, np.int8)
    want[13] = poses.TO_CONFIRM  # valid, but an output is not finite
    want[~(np.abs(p[:, 0]) < 0.5)] = poses.UNREACHABLE
    want[~(np.abs(p[:, 2]) <= 0.8)] = poses.ALPHA_RANGE
    want[~np.isfinite(p).all(axis=1)] = poses.NONFINITE
    assert {0, poses.UNREACHABLE, poses.ALPHA_RANGE} <= set(want.tolist())
    np.testing.assert_array_equal(code, want)


# -- the digest and the comparison of make check-generated ---------------------------------------
def _tree(root, files):
    for rel, text in files.items():
        (root / rel).parent.mkdir(parents=True, exist_ok=True)
        (root / rel).write_text(text)
    return root


def test_digest_covers_nested_sources_by_relative_path(tmp_path):
    root = _tree(tmp_path / "d", {"a.py": "A = 1\n", "sub/b.py": "B = 2\n"})
    expected = hashlib.sha256(b"a.py\0A = 1\n\0sub/b.py\0B = 2\n\0").hexdigest()
    assert emit.derivation_digest(root) == expected
    _tree(root, {"sub/__pycache__/c.py": "x", "notes.txt": "not a source"})
    assert emit.derivation_digest(root) == expected
    _tree(root, {"sub/b.py": "B = 3\n"})
    assert emit.derivation_digest(root) != expected


def test_committed_digest_is_that_of_derive():
    init = (ROOT / "generated" / "__init__.py").read_text()
    committed = re.search(r'DERIVATION_SHA256 = "([0-9a-f]{64})"', init).group(1)
    assert committed == emit.derivation_digest(), "derive/ changed: run make generate"


def _init(digest):
    return f'"""x"""\nDERIVATION_SHA256 = "{digest * 64}"\n'


def test_a_digest_only_difference_is_named_in_one_line(tmp_path):
    a = _tree(tmp_path / "a", {"__init__.py": _init("0"), "k.py": "v = 1\n"})
    b = _tree(
        tmp_path / "b",
        {"__init__.py": _init("1"), "k.py": "v = 1\n", "__pycache__/k.cpython-311.pyc": "ignored"},
    )
    assert emit.differences(a, a) == []
    assert emit.differences(a, b) == [
        "derive/ changed but the emitted kernels did not: run "
        "`make generate` to record the new digest"
    ]


def test_a_kernel_difference_is_shown_as_a_diff(tmp_path):
    a = _tree(tmp_path / "a", {"__init__.py": _init("0"), "k.py": "v = 1\n", "old.py": ""})
    b = _tree(tmp_path / "b", {"__init__.py": _init("1"), "k.py": "v = 2\n", "new.py": ""})
    diff = emit.differences(a, b)
    assert f"only in {a}: old.py" in diff and f"missing from {a}: new.py" in diff
    assert "-v = 1" in diff and "+v = 2" in diff
    assert any(line.startswith("+DERIVATION_SHA256") for line in diff)
