"""Parameter checks: hard errors naming the field, consistency findings, TOML files."""

import math
import warnings

import numpy as np
import pytest

import pkmflex as pf
from pkmflex.engine import consistency

PAPER = pf.Parameters.paper()


@pytest.fixture
def fresh_warnings():
    """Forget which parameter sets have already warned (warnings are once per set)."""
    consistency._WARNED.clear()
    yield
    consistency._WARNED.clear()


# -- hard checks --------------------------------------------------------------------------------
@pytest.mark.parametrize("name", pf.PARAMETER_NAMES)
@pytest.mark.parametrize("value", [0.0, -1.0, math.nan, math.inf, -math.inf])
def test_every_field_must_be_finite_and_positive(name, value):
    if value == math.inf and name in ("k_slider", "k_link"):
        assert getattr(PAPER.replace(**{name: value}), name) == math.inf  # rigid
        return
    if name == "g" and value == 0.0:
        assert PAPER.replace(g=0.0).g == 0.0  # a machine in the horizontal plane
        return
    with pytest.raises(ValueError, match=rf"\b{name} = "):
        PAPER.replace(**{name: value})


@pytest.mark.parametrize("value", ["1.0", None, True, [1.0], 1j])
def test_every_field_must_be_a_real_number(value):
    with pytest.raises(TypeError, match="mN"):
        PAPER.replace(mN=value)


def test_numpy_and_integer_values_are_accepted_as_floats():
    par = PAPER.replace(mN=np.float32(150.5), H=3, d=np.int64(1))
    assert type(par.mN) is float and par.mN == 150.5 and par.H == 3.0 and par.d == 1.0


def test_slider_shorter_than_its_column():
    with pytest.raises(ValueError, match=r"h = 3.0 m.*H = 3.0"):
        PAPER.replace(h=3.0)


def test_columns_close_enough_for_the_links_to_meet(fresh_warnings):
    # |x - c1| < L1 and |x - c2| < L2 have a common x only if d < L1 + L2
    with pytest.raises(ValueError, match=r"d = 2.3 m.*no pose is reachable"):
        PAPER.replace(d=2.3)
    par = PAPER.replace(d=2.29)  # reachable only near x = 0
    with pytest.warns(pf.PkmflexWarning) as record:
        robot = pf.Manipulator(par, actuators=("q1", "q2", "l2"))
    assert len(record) == 1
    assert any("out of reach of link 1" in f for f in pf.paper.consistency_findings(par))
    assert robot.check_poses([0.0, 0.4, 0.0]).valid.all()


# -- consistency findings -----------------------------------------------------------------------
def test_the_paper_set_loads_without_warnings():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        par = pf.Parameters.paper()
        pf.Manipulator.paper_case("two")
        pf.Manipulator(par, actuators=("q1", "q2", "l2"))


def test_paper_findings():
    findings = pf.paper.consistency_findings(PAPER)
    text = "\n".join(findings)
    # I3i = 7.2 kg m^2 about E_i, but m3i (l_i1/2)^2 = 60 * 0.5^2 = 15 kg m^2
    for i in (1, 2, 3):
        assert any(f.startswith(f"I3{i} = 7.2 ") and "15 kg m^2" in f for f in findings), text
    # I2i = 105.6 >= 220 * 0.575^2 = 72.7; I4i = 4.27 >= 20 * 0.25^2; IN = 10.12 >= 150 * 0.125^2
    for name in ("I21", "I22", "I41", "I42", "I43", "IN"):
        assert not any(f.startswith(name + " ") for f in findings), text
    # strut 3 spans E_3 = (0, 3) to B, about 3 - 0.4 - 0.25 m away: beyond l31 + l32 = 1.5 m
    assert any(f.startswith("strut 3") and "longer than its two parts" in f for f in findings)
    assert not any(f.startswith(("strut 1", "strut 2", "slider")) for f in findings), text
    assert len(findings) == 4


def test_findings_for_a_consistent_set_are_empty():
    # strut 3 lengthened to span 2.35-2.38 m; its inertias raised to m r^2 at the least
    par = PAPER.replace(I31=15.0, I32=15.0, l31=2.0, l32=1.0, I33=60.0, I43=5.0)
    assert pf.paper.consistency_findings(par) == []
    assert (
        len(pf.paper.consistency_findings(PAPER.replace(I31=15.0, I32=15.0, l31=2.0, l32=1.0))) == 2
    )


def test_parallel_axis_finding_is_strict_at_the_bound():
    # a point mass at the centre: I = m r^2 exactly is possible
    assert not any(
        f.startswith("IN ")
        for f in pf.paper.consistency_findings(PAPER.replace(IN=150.0 * 0.125**2))
    )
    assert any(
        f.startswith("IN ")
        for f in pf.paper.consistency_findings(PAPER.replace(IN=0.99 * 150.0 * 0.125**2))
    )


def test_strut_shorter_than_its_longer_part():
    # strut 1 is 1.09 to 1.18 m long on the paper's path
    findings = pf.paper.consistency_findings(PAPER.replace(l11=1.2, l12=0.6))
    assert any(f.startswith("strut 1 must shorten to 1.09") and "l11 = 1.2" in f for f in findings)


def test_slider_driven_off_its_column():
    # q_i = 0.4 + sqrt(1.15^2 - (x -+ 0.585)^2) reaches 1.535 m, above H - h = 1.25 m
    findings = pf.paper.consistency_findings(PAPER.replace(H=1.5))
    for i in (1, 2):
        assert any(
            f.startswith(f"slider {i} is driven off its column") and "1.535" in f for f in findings
        ), findings


def test_findings_at_given_poses():
    assert not any(
        "strut 3" in f for f in pf.paper.consistency_findings(PAPER, poses=[0.0, 1.7, 0.0])
    )
    # l3 = 3 - 1.0 - 0.25 = 1.75 m > 1.5 m
    assert any(
        f.startswith("strut 3 must reach 1.75 m on the given poses")
        for f in pf.paper.consistency_findings(PAPER, poses=[[0.0, 1.0, 0.0]])
    )
    # |0.6 - c1| = 0.6 + 0.585 > L1 = 1.15
    far = pf.paper.consistency_findings(PAPER, poses=[[0.0, 0.4, 0.0], [0.6, 0.4, 0.0]])
    assert any("1 of 2 poses (the given poses) are out of reach of link 1" in f for f in far)
    with pytest.raises(ValueError, match="poses"):
        pf.paper.consistency_findings(PAPER, poses=[[np.nan, 0.4, 0.0]])


def test_findings_are_warned_in_one_short_line_once_and_only_about_the_values_given(
    fresh_warnings,
):
    """Truth: the parallel-axis bound m31 (l11/2)^2 by hand, and the paper set's own findings
    (Table 1's), which a change of an unrelated value must not repeat."""
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pf.Manipulator(PAPER.replace(mN=151.0))  # Table 1's findings only: nothing to say
        pf.Manipulator(PAPER)
    heavy = PAPER.replace(m31=80.0)  # I31 = 7.2 < 80 * 0.5^2 = 20: a number of its own
    assert 80.0 * (PAPER.l11 / 2) ** 2 > PAPER.I31
    own = pf.paper.own_findings(heavy)
    assert len(own) == 1 and own[0].startswith("I31 = 7.2 kg m^2 is below m31 (l11/2)^2 = 20")
    with pytest.warns(pf.PkmflexWarning) as record:
        pf.Manipulator(heavy)
    assert len(record) == 1
    message = str(record[0].message)
    assert message == (
        "1 consistency finding(s) about the parameters given; "
        "`pkmflex check-params --params FILE` lists them"
    )
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        pf.Manipulator(heavy)  # once per process: no repeat, nor for another set
        pf.Manipulator(PAPER.replace(m32=90.0))


# -- TOML files -------------------------------------------------------------------------------
def test_toml_round_trip_is_exact(tmp_path, fresh_warnings):
    par = PAPER.replace(E0=2.0e11 / 3.0, SA=1.0e-5, k=1.0e20, mN=0.1 + 0.2)
    path = tmp_path / "p.toml"
    par.to_toml(path)
    back = pf.Parameters.from_toml(path)
    assert back == par
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        PAPER.to_toml(path)
        assert pf.Parameters.from_toml(path) == PAPER


def _write(tmp_path, text):
    path = tmp_path / "bad.toml"
    path.write_text(text, encoding="utf-8")
    return path


def _paper_lines(**changes):
    d = {**PAPER.as_dict(), **changes}
    return "\n".join(f"{k} = {v}" for k, v in d.items() if v is not None) + "\n"


def test_k_and_g_are_optional_integers_are_numbers(tmp_path):
    path = _write(tmp_path, _paper_lines(k=None, g=None, H=3))
    par = pf.Parameters.from_toml(path)
    assert par == PAPER


@pytest.mark.parametrize(
    "text, pattern",
    [
        (_paper_lines(mass="1.0"), r"unknown key\(s\): mass"),
        (_paper_lines(mN='"150"'), r"mN must be a number, got a string '150'"),
        (_paper_lines(mN="true"), r"mN must be a number, got a boolean True"),
        (_paper_lines(mN="[150.0]"), r"mN must be a number, got an array"),
        (_paper_lines(mN="1979-05-27"), r"mN must be a number, got date"),
        (_paper_lines() + "[extra]\nx = 1\n", r"unknown key\(s\): extra"),
        (_paper_lines(mN="-150.0"), r"mN = -150.0 kg must be > 0"),
        (_paper_lines(mN="inf"), r"mN = inf is not finite"),
        (_paper_lines(mN="nan"), r"mN = nan is not finite"),
        (_paper_lines(h="3.5"), r"h = 3.5 m must be below"),
        (_paper_lines(mN="150.0 kg"), r"not a valid TOML file"),
        ("mN = 1\nmN = 2\n", r"not a valid TOML file"),
    ],
)
def test_bad_files_are_reported_by_name(tmp_path, text, pattern):
    path = _write(tmp_path, text)
    with pytest.raises(pf.ParameterFileError, match=pattern) as exc:
        pf.Parameters.from_toml(path)
    assert str(path) in str(exc.value)
    assert isinstance(exc.value, ValueError)


@pytest.mark.parametrize(
    "text, pattern",
    [
        (_paper_lines(mN=None, IN=None), r"missing key\(s\): IN, mN"),
        ("", r"missing key\(s\): l0, L1, L2"),
    ],
)
def test_strict_files_must_give_every_field(tmp_path, text, pattern):
    path = _write(tmp_path, text)
    with pytest.raises(pf.ParameterFileError, match=pattern):
        pf.Parameters.from_toml(path, strict=True)


def test_a_partial_file_takes_the_other_fields_from_the_base(tmp_path):
    path = _write(tmp_path, "mN = 180.0\nk = 5e7\n")
    assert pf.Parameters.from_toml(path) == PAPER.replace(mN=180.0, k=5e7)
    base = PAPER.replace(L1=1.2, g=0.0)
    assert pf.Parameters.from_toml(path, base=base) == base.replace(mN=180.0, k=5e7)
    assert pf.Parameters.from_toml(_write(tmp_path, "")) == PAPER
    (tmp_path / "dir.toml").mkdir()
    with pytest.raises(pf.ParameterFileError, match="dir.toml: is a directory"):
        pf.Parameters.from_toml(tmp_path / "dir.toml")


def test_several_problems_are_reported_together(tmp_path):
    path = _write(tmp_path, _paper_lines(mN=None, mass="1.0", IN='"x"'))
    with pytest.raises(pf.ParameterFileError) as exc:
        pf.Parameters.from_toml(path, strict=True)
    msg = str(exc.value)
    assert "unknown key(s): mass" in msg and "missing key(s): mN" in msg and "IN must be" in msg


def test_file_content_is_never_evaluated(tmp_path):
    marker = tmp_path / "marker"
    payload = f"__import__('pathlib').Path({str(marker)!r}).touch()"
    for text in (
        _paper_lines(mN=repr(payload).replace("'", '"')),
        _paper_lines(mN="0.0 + 150.0"),
        _paper_lines() + f"# {payload}\n",
    ):
        path = _write(tmp_path, text)
        try:
            pf.Parameters.from_toml(path)
        except pf.ParameterFileError:
            pass
        assert not marker.exists()


def test_binary_and_missing_files(tmp_path):
    path = tmp_path / "bin.toml"
    path.write_bytes(b"\xff\xfe\x00mN = 1\n")
    with pytest.raises(pf.ParameterFileError, match="bin.toml"):
        pf.Parameters.from_toml(path)
    with pytest.raises(FileNotFoundError):
        pf.Parameters.from_toml(tmp_path / "absent.toml")
