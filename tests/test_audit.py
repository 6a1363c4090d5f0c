"""The paper audit: complete, computed verdicts on Table 1 and on the asymmetric set, verdicts
that hold by construction marked, and a comparison that catches a wrong formula."""

import ast
import json
from pathlib import Path

import pytest
import sympy as sp
from reference.parameter_sets import SETS

import pkmflex as pf
from derive.audit import compare, independent, printed
from derive.model import build

ROOT = Path(__file__).resolve().parents[1]
COMMITTED = json.loads((ROOT / "generated" / "paper_audit.json").read_text())


@pytest.fixture(scope="module")
def result():
    return compare.audit()


@pytest.fixture(scope="module")
def asymmetric():
    """The audit evaluated with the asymmetric parameter set (every field distinct)."""
    return compare.audit(parameters=SETS["asymmetric"].as_dict())


def test_every_equation_has_a_verdict(result):
    eqs = result["equations"]
    assert sorted(map(int, eqs)) == list(range(1, 51))
    for k, e in eqs.items():
        assert e["status"] in compare.STATUSES, k
        assert {"status", "printed", "derived", "max_abs_diff", "note"} <= set(e), k
        if e["status"] == "erratum":
            assert e["corrected"], k
        if e["status"] in ("erratum", "convention", "not-checkable"):
            assert e["note"], k
        assert isinstance(e["by_construction"], bool), k
        # a one-line reason exactly where the verdict holds by construction
        reason = e["by_construction_reason"]
        assert (reason is not None) == e["by_construction"], k
        assert reason is None or (reason and "\n" not in reason), k
        assert e["checked_against"], k


def test_by_construction_is_counted_apart(result):
    eqs, meta = result["equations"], result["meta"]
    for status in compare.STATUSES:
        assert meta["by_construction"][status] == sum(
            e["status"] == status and e["by_construction"] for e in eqs.values()
        )
    built = sorted(int(k) for k, e in eqs.items() if e["by_construction"])
    assert built == sorted(independent.BY_CONSTRUCTION)
    # where the reference has the quantity, the verdict rests on it, not on the derivation
    for k in (2, 3, 4, 14, 15, 16, 18, 20, 31, 32, 34, 40, 43, 44, 46, 50):
        assert "reference" in eqs[str(k)]["checked_against"], k
    assert "Lagrange" in eqs["43"]["checked_against"]
    assert "Lagrange" in eqs["50"]["checked_against"]
    assert "Lagrange" in eqs["42"]["checked_against"]


def test_the_asymmetric_set_gives_the_same_verdicts(asymmetric):
    """On a set where left differs from right and g, E0, SA, k differ from Table 1, every
    equation gets the verdict it gets on Table 1 (an index or a constant typed wrong in a
    reading or in the derivation would show here)."""
    for k, e in asymmetric["equations"].items():
        ref = COMMITTED["equations"][k]
        assert (e["status"], e["by_construction"]) == (ref["status"], ref["by_construction"]), k
    assert asymmetric["meta"]["counts"] == COMMITTED["meta"]["counts"]


def test_no_unexplained_disagreement(result):
    """Every disagreement is explained by a verified convention or correction."""
    assert result["meta"]["counts"]["not-checkable"] == 0


def test_committed_audit_is_current(result):
    assert COMMITTED == json.loads(json.dumps(result, sort_keys=True))


def test_table_1_is_the_runtime_default():
    defaults = pf.Parameters.paper().as_dict()
    assert {k: defaults[k] for k in printed.TABLE_1} == printed.TABLE_1
    # beyond Table 1, k and g: the rigid slider drives and links of the stiffness model
    assert {k: v for k, v in defaults.items() if k not in printed.TABLE_1} == {
        "k_slider": float("inf"),
        "k_link": float("inf"),
    }


def _one(eq, reading, par):
    """Compare one reading as the audit does (with the independent counterpart if any)."""
    m = build()
    gv = compare.given(m)
    targets = compare.derived_targets(m, gv)
    env = compare.random_states(m, n=32, parameters=par.as_dict())
    ref = compare.independent_targets().get(eq)
    target = targets[eq] if ref is None else ref[1]
    return compare.compare(reading, gv, target, env, m.prog)


PARAMS = pytest.mark.parametrize("par", SETS.values(), ids=SETS.keys())


@PARAMS
def test_a_sign_error_is_caught(par):
    """Flip one sign in an equation that matches: the comparison must reject it."""
    good = printed.EQUATIONS[10].printed
    r = _one(10, good, par)
    assert r["ok"] and r["match"]
    bad = lambda G: {k: -v for k, v in good(G).items()}
    r = _one(10, bad, par)
    assert r["ok"] and not r["match"] and r["max_abs_diff"] > 0.1


def test_a_left_right_swap_is_caught_on_the_asymmetric_set_only():
    """Eq. 5 read with L_1 for L_2: Table 1 (L_1 = L_2) cannot tell, the asymmetric set does."""
    swapped = lambda G: {"": sp.Matrix([[printed.y + printed.L(1) * printed.cb(2)]])}
    assert _one(5, swapped, SETS["table1"])["match"]
    assert not _one(5, swapped, SETS["asymmetric"])["match"]


@PARAMS
def test_a_small_error_in_a_small_quantity_is_caught(par):
    """A 1 % error in the strut deformation (micrometres) is far above the tolerance."""
    corr = printed.EQUATIONS[45].corrected[1]
    assert _one(45, corr, par)["match"]
    off = lambda G: {k: v * 1.01 for k, v in corr(G).items()}
    assert not _one(45, off, par)["match"]


@PARAMS
def test_the_generalized_force_is_checked_against_lagrange(par):
    """Eq. 43 compares the sum over the derived wrenches with Lagrange's Q, not with the
    derivation's own Q: dropping one body's wrench (the platform's) is caught."""
    read = printed.EQUATIONS[43].corrected[1]
    assert _one(43, read, par)["match"]

    def without_platform(G):
        Hp, Gp = G.H["platform"], G.G["platform"]
        return {"": read(G)[""] + Hp.T * G.F["platform"] + Gp.T * G.M["platform"]}

    assert not _one(43, without_platform, par)["match"]


def test_the_references_share_nothing_with_the_model():
    """derive/reference and tests/reference/bodies.py import nothing of derive.model or of
    pkmflex."""
    files = sorted((ROOT / "derive" / "reference").glob("*.py"))
    files.append(ROOT / "tests" / "reference" / "bodies.py")
    for path in files:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.ImportFrom):
                names = [("." * node.level) + (node.module or "")]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            else:
                continue
            for name in names:
                assert not any(bad in name for bad in ("model", "pkmflex", "codegen", "audit")), (
                    path.name,
                    name,
                )


def test_dimension_check():
    L, xd, xdd = printed.P["L1"], sp.Symbol("xd", real=True), sp.Symbol("xdd", real=True)
    assert compare.dimension(xdd * L + xd**2) == (0, 2, -2)
    with pytest.raises(compare.DimensionError):
        compare.dimension(xdd * L + xd)


def test_readme_quotes_the_audit_counts():
    """The counts in the documentation's derivation page are those the audit computed, by
    construction apart."""
    import re

    meta = COMMITTED["meta"]
    counts, built = meta["counts"], meta["by_construction"]
    text = (ROOT / "docs" / "derivation.md").read_text()
    m = re.search(
        r"(\d+) equations match, (\d+) are errata\*\*.*?\*\*(\d+) agree after a stated "
        r"convention\*\*.*?(\d+) are not checkable",
        text,
        re.S,
    )
    assert m, "README audit summary not found"
    assert tuple(map(int, m.groups())) == (
        counts["match"],
        counts["erratum"],
        counts["convention"],
        counts["not-checkable"],
    )
    m = re.search(
        r"\*\*(\d+) of the (\d+) verdicts hold by construction\*\* \((\d+) match, "
        r"(\d+) errata, (\d+) convention\)",
        text,
    )
    assert m, "README by-construction count not found"
    assert tuple(map(int, m.groups())) == (
        sum(built.values()),
        sum(counts.values()),
        built["match"],
        built["erratum"],
        built["convention"],
    )
    listed = re.search(r"hold by construction\*\* \([^)]*\): Eqs\. ([\d,\s]+)", text)
    assert listed and [int(v) for v in listed[1].split(",")] == sorted(
        int(k) for k, e in COMMITTED["equations"].items() if e["by_construction"]
    )
