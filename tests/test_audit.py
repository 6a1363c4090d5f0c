"""The paper audit: complete, computed verdicts, and a comparison that catches a wrong formula."""
import json
from pathlib import Path

import pytest
import sympy as sp

from derive.audit import compare, printed
from derive.model import build

import pkmflex as pf

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def result():
    return compare.audit()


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


def test_no_unexplained_disagreement(result):
    """Every disagreement is explained by a verified convention or correction."""
    assert result["meta"]["counts"]["not-checkable"] == 0


def test_committed_audit_is_current(result):
    committed = json.loads((ROOT / "generated" / "paper_audit.json").read_text())
    assert committed == json.loads(json.dumps(result, sort_keys=True))


def test_table_1_is_the_runtime_default():
    defaults = pf.Parameters.paper().as_dict()
    assert {k: defaults[k] for k in printed.TABLE_1} == printed.TABLE_1
    # beyond Table 1, k and g: the rigid slider drives and links of the stiffness model
    assert {k: v for k, v in defaults.items() if k not in printed.TABLE_1} == {
        "k_slider": float("inf"), "k_link": float("inf")}


def _one(eq, reading):
    m = build()
    gv = compare.given(m)
    targets = compare.derived_targets(m, gv)
    env = compare.random_states(m, n=32)
    return compare.compare(reading, gv, targets[eq], env, m.prog)


def test_a_sign_error_is_caught():
    """Flip one sign in an equation that matches: the comparison must reject it."""
    good = printed.EQUATIONS[10].printed
    r = _one(10, good)
    assert r["ok"] and r["match"]
    bad = lambda G: {k: -v for k, v in good(G).items()}
    r = _one(10, bad)
    assert r["ok"] and not r["match"] and r["max_abs_diff"] > 0.1


def test_a_small_error_in_a_small_quantity_is_caught():
    """A 1 % error in the strut deformation (micrometres) is far above the tolerance."""
    corr = printed.EQUATIONS[45].corrected[1]
    assert _one(45, corr)["match"]
    off = lambda G: {k: v * 1.01 for k, v in corr(G).items()}
    assert not _one(45, off)["match"]


def test_dimension_check():
    L, xd, xdd = printed.P["L1"], sp.Symbol("xd", real=True), sp.Symbol("xdd", real=True)
    assert compare.dimension(xdd * L + xd ** 2) == (0, 2, -2)
    with pytest.raises(compare.DimensionError):
        compare.dimension(xdd * L + xd)


def test_readme_quotes_the_audit_counts():
    """The counts in the README are those the audit computed."""
    import json
    import re
    from pathlib import Path

    root = Path(__file__).resolve().parent.parent
    counts = json.loads((root / "generated" / "paper_audit.json").read_text())["meta"]["counts"]
    text = (root / "README.md").read_text()
    m = re.search(r"(\d+) equations match, (\d+) are errata\*\*.*?\*\*(\d+) agree after a stated "
                  r"convention\*\*.*?(\d+) are not checkable", text, re.S)
    assert m, "README audit summary not found"
    assert tuple(map(int, m.groups())) == (counts["match"], counts["erratum"],
                                           counts["convention"], counts["not-checkable"])
