"""Figures 2-8 through their data (figN.csv against the simulation CSVs they come from), their
titles and marks (SVG text), formats and resolution; the study's verdicts.

Truths: the per-sample simulation files written beside the figures, the S-profile's phase
times, and runs whose resolution or validity is known to be insufficient.
"""

import re
import struct

import numpy as np
import pytest

import pkmflex as pf
from pkmflex import paper, plots
from pkmflex.io import tables

pytest.importorskip("matplotlib")
pytestmark = pytest.mark.filterwarnings("ignore::pkmflex.PkmflexWarning")


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("study")
    paper.reproduce(out)
    return out


def test_fig5_shows_the_change_the_payload_makes(study):
    fig5 = tables.read(study / "fig5.csv")
    for case in paper.CASES:
        loaded = tables.read(study / f"simulation_{case}_payload.csv")["d_alpha [rad]"]
        free = tables.read(study / f"simulation_{case}_no_payload.csv")["d_alpha [rad]"]
        np.testing.assert_array_equal(fig5[f"d_alpha_{case}_difference [rad]"], loaded - free)
    # the change is what the top panel cannot show: below 5 % of the deformation itself
    diff = np.abs(fig5["d_alpha_two_difference [rad]"]).max()
    assert 0 < diff < 0.05 * np.abs(fig5["d_alpha_two_payload [rad]"]).max()
    # a force at A reaches the non-redundant machine's strut not at all: round-off only
    assert np.abs(fig5["d_alpha_none_difference [rad]"]).max() < 1e-15 * diff * 1e6


def test_fig6_names_the_limit_that_binds(study):
    fig6 = tables.read(study / "fig6.csv")
    for case in paper.CASES:
        sim = tables.read(study / f"simulation_{case}_no_payload.csv")
        assert fig6[f"binding_{case}_+X"].tolist() == sim["binding"].tolist()
        np.testing.assert_array_equal(fig6[f"fx_max_{case}_+X [N]"], sim["fx_max [N]"])
        assert set(fig6[f"binding_{case}_+X"]) == {"q1"}  # as the issue observed
    text = plots.binding_text(
        {(c, s): fig6[f"binding_{c}_{s}"] for c in paper.CASES for s in ("+X", "-X")}
    )
    assert "every sample" in text and "slider 1 force (q1)" in text
    assert "not by the deformation" in text


def test_force_figures_hold_both_machines(study):
    fig3 = tables.read(study / "fig3.csv")
    one = tables.read(study / "simulation_one_no_payload.csv")
    none = tables.read(study / "simulation_none_no_payload.csv")
    for j in ("q1", "q2", "l1", "l2"):
        np.testing.assert_array_equal(fig3[f"tau_one_{j} [N]"], one[f"tau_{j} [N]"])
    for j in ("q1", "q2", "l2"):
        np.testing.assert_array_equal(fig3[f"tau_none_{j} [N]"], none[f"tau_{j} [N]"])
    for k in range(2, 9):
        assert (study / f"fig{k}.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def svg_text(tmp_path_factory):
    import matplotlib

    out = tmp_path_factory.mktemp("svg")
    runs = paper.run(study=pf.PaperStudy(n=201))
    with matplotlib.rc_context({"svg.fonttype": "none"}):  # text as text
        paper.figures.paper_figures(
            out,
            {c: runs[c] for c in paper.CASES},
            "Fx = 2000 N at A",
            "at A",
            fmt="svg",
            phases=runs["trajectory"].phases,
        )
    return {k: (out / f"fig{k}.svg").read_text() for k in range(2, 9)}, runs


def test_titles_say_what_is_plotted_and_phases_are_marked(svg_text):
    svg, runs = svg_text
    assert "Angular deformation of the platform about A" in svg[2]
    assert "link and joint" not in svg[2]
    assert "its change by the payload" in svg[5] and "with - without payload" in svg[5]
    for k in (3, 4, 7, 8):
        assert "slider force (kN)" in svg[k] and "strut force (N)" in svg[k]
        assert "against none (dashed)" in svg[k]
    assert "the limit that binds" in svg[6] and "binding limit" in svg[6]
    phases = runs["trajectory"].phases
    assert len(phases) == 7
    for k in range(2, 9):
        assert "phases of the S-profile" in svg[k]
        assert all(name in re.sub(r"\s+", " ", svg[k]) for *_, name in phases if len(name) < 20)


def _png_width(path):
    return struct.unpack(">I", path.read_bytes()[16:20])[0]


def test_dpi_and_formats(tmp_path):
    t = np.linspace(0.0, 1.0, 50)
    curves = {"one": 1e-5 * np.sin(t)}
    for dpi in (60, 120):
        plots.deformation_figure(tmp_path / f"d{dpi}.png", t, curves, "d", dpi=dpi)
    assert _png_width(tmp_path / "d120.png") / _png_width(tmp_path / "d60.png") == pytest.approx(
        2.0, rel=0.02
    )
    plots.deformation_figure(tmp_path / "d.pdf", t, curves, "d")
    assert (tmp_path / "d.pdf").read_bytes()[:5] == b"%PDF-"
    with pytest.raises(ValueError, match="unknown figure format"):
        paper.figures.paper_figures(tmp_path, {}, "", "", fmt="gif")


# -- the study's verdicts -------------------------------------------------------------------------
def _conclusions(n, params=None):
    runs = paper.run(params, pf.PaperStudy(n=n))
    return paper.summary(runs)[1]


def test_the_default_run_concludes():
    lines = _conclusions(1001)
    verdicts = [ln for ln in lines if ln.startswith("Conclusion")]
    assert len(verdicts) == 2 and all(ln.split(": ")[1].startswith("HOLDS") for ln in verdicts)
    assert not any(ln.startswith("Not conclusive") for ln in lines)


def test_the_summary_states_the_pose_finding_beside_the_verdicts():
    """Truth: strut 3's length along the path from the geometry (E_3 = (0, H), B = A + R(alpha)
    (0, l0)) against Table 1's telescopic range [max(l31, l32), l31 + l32]."""
    n = 1001
    runs = paper.run(None, pf.PaperStudy(n=n))
    lines = paper.summary(runs)[1]
    prm = pf.Parameters.paper()
    x, y, a = runs["trajectory"].p.T
    l3 = np.hypot(x - prm.l0 * np.sin(a), prm.H - (y + prm.l0 * np.cos(a)))
    outside = (l3 < max(prm.l31, prm.l32)) | (l3 > prm.l31 + prm.l32)
    assert outside.sum() == n  # the paper's case two: at every sample
    found = [ln for ln in lines if ln.startswith("Pose finding")]
    assert found == [
        f"Pose finding: case two: strut out of telescopic range at {n} of {n} samples "
        f"(the first: l3 = {l3[0]:.6g} m outside [max(l31, l32), l31 + l32] = "
        f"[{max(prm.l31, prm.l32):g}, {prm.l31 + prm.l32:g}] m)."
    ]
    verdicts = [ln for ln in lines if ln.startswith("Conclusion")]
    assert all(ln.endswith("but see the pose findings (case two).") for ln in verdicts)


def test_a_coarse_run_does_not_conclude():
    lines = _conclusions(3)
    verdicts = [ln for ln in lines if ln.startswith("Conclusion")]
    assert all("NOT CONCLUSIVE" in ln for ln in verdicts)
    why = [ln for ln in lines if ln.startswith("Not conclusive")]
    assert why and "too coarse" in why[0]
    # the shortest phase (constant acceleration, a/j - ... = 0.02 s) needs 10 samples
    need = int(re.search(r"use at least n = (\d+)", why[0]).group(1))
    dt = (0.8 / 1.2 + 1.2 / 10 + 10 / 100) / (need - 1)
    assert 0.02 / dt >= paper.MIN_SAMPLES_PER_PHASE
    assert not any(ln.startswith("Not conclusive") for ln in _conclusions(need))


def test_a_run_outside_the_models_validity_does_not_conclude():
    lines = _conclusions(1001, pf.Parameters.paper().replace(E0=2.1e-11))
    assert any("outside the model's validity" in ln for ln in lines)
    assert all("NOT CONCLUSIVE" in ln for ln in lines if ln.startswith("Conclusion"))


def test_reproduce_reports_progress_over_the_whole_run(tmp_path):
    calls = []
    paper.reproduce(
        tmp_path,
        study=pf.PaperStudy(n=101),
        progress=lambda done, total: calls.append((done, total)),
    )
    totals = {t for _, t in calls}
    assert totals == {19 * 101}  # 12 passes, the figures, 6 files
    done = [d for d, _ in calls]
    assert done == sorted(done) and done[-1] == 19 * 101
    assert done[-7:] == [k * 101 for k in range(13, 20)]  # writing included


def test_curves_drawn_over_each_other_are_named_as_one_line():
    """Truth: arrays built equal, nearly equal (1e-12 of the scale) and different by hand."""
    from pkmflex.paper.figures import coinciding

    a = np.linspace(0.0, 1e4, 50)
    curves = {"p": a, "q": a + 1e-8, "r": a * 1.01, "s": a.copy(), "u": a * 1.01}
    curves["r"][3] = np.nan
    curves["u"][3] = np.nan
    assert coinciding(curves) == [("p", "q", "s"), ("r", "u")]
    assert coinciding({"p": a, "r": a * 1.01}) == []
