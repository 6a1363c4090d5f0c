"""Machines of the family as data: the shipped paper machine, defaults, the family's parameter
names, round trips through machine files, and every refusal's one-line message."""

import dataclasses
import math
import tomllib
from importlib import resources
from pathlib import Path

import numpy as np
import pytest
from hypothesis import assume, given
from hypothesis import strategies as st

from pkmflex.model.errors import MachineError
from pkmflex.model.machines import (
    ANCHORS,
    COMMON,
    MAX_STRUTS,
    STRUT_KEYS,
    Machine,
    Strut,
    load_machine,
    paper_machine,
)
from pkmflex.model.parameters import PARAMETER_NAMES, Parameters

PAPER = Parameters.paper()

#: Table 1's strut parts (l_i1, l_i2, m3i, m4i, I3i, I4i), the same for the three struts.
TABLE1_PARTS = (1.0, 0.5, 60.0, 20.0, 7.2, 4.27)


def _parts(s):
    return (s.l_upper, s.l_lower, s.m_upper, s.m_lower, s.I_upper, s.I_lower)


def _four():
    """Four struts, two on the base; h and l0 changed so that the defaults must follow them."""
    return Machine.build(
        [
            Strut(
                "slider1",
                at=(0.1, 0.3),
                platform=(0.05, 0.2),
                l_upper=0.9,
                l_lower=0.6,
                m_upper=50.0,
                m_lower=15.0,
                I_upper=5.0,
                I_lower=3.0,
            ),
            {"anchor": "slider2"},
            {"anchor": "base", "at": [-0.4, 2.8], "m_lower": 0.0},
            Strut("base", at=(0.4, 2.8), platform=(-0.1, 0.3), I_upper=6.5),
        ],
        name="four",
        h=0.3,
        l0=0.35,
        d=1.2,
    )


def _refusal(tmp_path, text, name="machine.toml"):
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    with pytest.raises(MachineError) as info:
        load_machine(path)
    message = str(info.value)
    assert "\n" not in message
    prefix = f"{path}: "
    assert message.startswith(prefix), message
    return message[len(prefix) :]


# -- the names --------------------------------------------------------------------------------
def test_the_names():
    assert ANCHORS == ("slider1", "slider2", "base")
    assert MAX_STRUTS == 6
    assert COMMON == tuple(
        "l0 L1 L2 h H d I21 I22 IN m11 m12 m21 m22 mN E0 SA k g k_slider k_link".split()
    )
    # the common names are Parameters' fields less the 18 of the three struts
    per_strut = {f"{p}{i}" for i in (1, 2, 3) for p in ("l", "m3", "m4", "I3", "I4")}
    per_strut |= {f"l{i}{k}" for i in (1, 2, 3) for k in (1, 2)}
    assert set(COMMON) == set(PARAMETER_NAMES) - per_strut
    assert [n for n in PARAMETER_NAMES if n in COMMON] == list(COMMON)
    assert STRUT_KEYS == (
        "anchor",
        "at",
        "platform",
        "l_upper",
        "l_lower",
        "m_upper",
        "m_lower",
        "I_upper",
        "I_lower",
    )
    assert [f.name for f in dataclasses.fields(Strut)] == list(STRUT_KEYS)
    assert issubclass(MachineError, ValueError)


# -- the paper's machine ----------------------------------------------------------------------
def test_the_paper_machine_is_table_1():
    m = paper_machine()
    assert m.name == "paper"
    assert m.is_paper_layout
    assert m.parameters() == PAPER
    assert m.joints == ("q1", "q2", "l1", "l2", "l3") and m.n_struts == 3
    assert [s.anchor for s in m.struts] == ["slider1", "slider2", "base"]
    assert [s.at for s in m.struts] == [(0.0, 0.25), (0.0, 0.25), (0.0, 3.0)]
    assert all(s.platform == (0.0, 0.25) for s in m.struts)
    assert all(_parts(s) == TABLE1_PARTS for s in m.struts)
    assert m.common == {n: getattr(PAPER, n) for n in COMMON}
    assert m.common["k_slider"] == math.inf and m.common["k_link"] == math.inf


def test_the_paper_file_writes_every_common_value_out_with_its_name():
    res = resources.files("pkmflex.model").joinpath("paper.toml")
    assert paper_machine().source == str(res)
    text = res.read_text(encoding="utf-8")
    data = tomllib.loads(text)
    assert list(data["machine"]) == list(COMMON)
    assert data["strut"][2]["at"] == [0.0, 3.0]  # H as a number
    lines = {ln.split("=")[0].strip(): ln for ln in text.splitlines() if "=" in ln}
    for n in COMMON:
        value, comment = lines[n].split("#", 1)
        assert comment.strip().startswith(f"{n} ("), lines[n]


def test_the_toml_files_are_package_data():
    pyproject = tomllib.loads((Path(__file__).parents[1] / "pyproject.toml").read_text())
    assert "*.toml" in pyproject["tool"]["setuptools"]["package-data"]["pkmflex.model"]


def test_the_paper_machine_from_its_defaults():
    built = Machine.build(
        [Strut("slider1"), {"anchor": "slider2"}, {"anchor": "base", "at": (0, 3)}], name="paper"
    )
    assert built == paper_machine()
    assert built.source == "<python>"
    assert hash(built) == hash(paper_machine())
    assert len({built, paper_machine()}) == 1


def test_the_part_defaults_come_from_the_paper_strut_of_the_anchor_kind(monkeypatch):
    """Distinct values per paper strut (Table 1 has one value for all three) show the mapping."""
    distinct = PAPER.replace(
        **{f"l{i}1": 1.0 + i for i in (1, 2, 3)},
        **{f"l{i}2": 0.1 * i for i in (1, 2, 3)},
        **{f"m3{i}": 10.0 * i for i in (1, 2, 3)},
        **{f"m4{i}": 100.0 * i for i in (1, 2, 3)},
        **{f"I3{i}": 1000.0 * i for i in (1, 2, 3)},
        **{f"I4{i}": 10000.0 * i for i in (1, 2, 3)},
    )
    monkeypatch.setattr(Parameters, "paper", classmethod(lambda cls: distinct))
    m = Machine.build([Strut("base", at=(0.0, 3.0)), Strut("slider2"), Strut("slider1")])
    assert _parts(m.struts[0]) == (4.0, 0.30000000000000004, 30.0, 300.0, 3000.0, 30000.0)
    assert _parts(m.struts[1]) == (3.0, 0.2, 20.0, 200.0, 2000.0, 20000.0)
    assert _parts(m.struts[2]) == (2.0, 0.1, 10.0, 100.0, 1000.0, 10000.0)


def test_a_paper_layout_with_other_values_gives_its_parameters():
    m = Machine.build(
        [Strut("slider1"), Strut("slider2", m_lower=25.0), Strut("base", at=(0, 2.5), l_upper=1.2)],
        H=2.5,
        mN=170.0,
    )
    assert m.is_paper_layout
    assert m.parameters() == PAPER.replace(H=2.5, mN=170.0, m42=25.0, l31=1.2)


@pytest.mark.parametrize(
    "struts, why",
    [
        (
            [Strut("slider1"), Strut("slider2"), Strut("base", at=(0, 3)), Strut("base", (1, 3))],
            "it has 4 struts, not 3",
        ),
        (
            [Strut("slider2"), Strut("slider1"), Strut("base", at=(0, 3))],
            "strut 1 is on slider2, not slider1",
        ),
        (
            [Strut("slider1"), Strut("slider2"), Strut("base", at=(0, 2.9))],
            "strut 3 is at (0.0, 2.9), not (0.0, 3.0)",
        ),
        (
            [Strut("slider1", at=(0.0, 0.3)), Strut("slider2"), Strut("base", at=(0, 3))],
            "strut 1 is at (0.0, 0.3), not (0.0, 0.25)",
        ),
        (
            [Strut("slider1"), Strut("slider2", platform=(0.1, 0.25)), Strut("base", at=(0, 3))],
            "strut 2 meets the platform at (0.1, 0.25), not (0, l0)",
        ),
    ],
)
def test_only_the_paper_layout_has_parameters(struts, why):
    m = Machine.build(struts, name="other")
    assert not m.is_paper_layout
    with pytest.raises(ValueError) as info:
        m.parameters()
    assert str(info.value) == (
        f"<python>: machine 'other' is not of the paper's layout ({why}); "
        "a Parameters set describes only that layout"
    )


# -- the family's parameter names -------------------------------------------------------------
def test_values_of_a_four_strut_machine():
    expected = {
        "l0": 0.35,
        "L1": 1.15,
        "L2": 1.15,
        "h": 0.3,
        "H": 3.0,
        "d": 1.2,
        "I21": 105.6,
        "I22": 105.6,
        "IN": 10.12,
        "m11": 120.0,
        "m12": 120.0,
        "m21": 220.0,
        "m22": 220.0,
        "mN": 150.0,
        "E0": 2.1e11,
        "SA": 1.5e-3,
        "k": 1.0e8,
        "g": 9.8,
        "k_slider": math.inf,
        "k_link": math.inf,
        # strut 1: everything given
        "on11": 1.0,
        "on12": 0.0,
        "a1x": 0.1,
        "a1y": 0.3,
        "b1x": 0.05,
        "b1y": 0.2,
        "l11": 0.9,
        "l12": 0.6,
        "m31": 50.0,
        "m41": 15.0,
        "I31": 5.0,
        "I41": 3.0,
        # strut 2: all defaults, at (0, h) and platform (0, l0) with this machine's h and l0
        "on21": 0.0,
        "on22": 1.0,
        "a2x": 0.0,
        "a2y": 0.3,
        "b2x": 0.0,
        "b2y": 0.35,
        "l21": 1.0,
        "l22": 0.5,
        "m32": 60.0,
        "m42": 20.0,
        "I32": 7.2,
        "I42": 4.27,
        # strut 3: on the base, a massless lower part
        "on31": 0.0,
        "on32": 0.0,
        "a3x": -0.4,
        "a3y": 2.8,
        "b3x": 0.0,
        "b3y": 0.35,
        "l31": 1.0,
        "l32": 0.5,
        "m33": 60.0,
        "m43": 0.0,
        "I33": 7.2,
        "I43": 4.27,
        # strut 4
        "on41": 0.0,
        "on42": 0.0,
        "a4x": 0.4,
        "a4y": 2.8,
        "b4x": -0.1,
        "b4y": 0.3,
        "l41": 1.0,
        "l42": 0.5,
        "m34": 60.0,
        "m44": 20.0,
        "I34": 6.5,
        "I44": 4.27,
    }
    m = _four()
    values = m.values()
    assert values == expected
    assert list(values) == list(expected)  # the order: common, then strut by strut
    assert all(type(v) is float for v in values.values())
    assert m.joints == ("q1", "q2", "l1", "l2", "l3", "l4") and m.n_struts == 4
    assert all(isinstance(s, Strut) and type(s.at) is tuple for s in m.struts)


def test_vector_in_a_given_order():
    m = _four()
    v = m.vector(["b4x", "L1", "on22", "m43", "a3x"])
    assert v.dtype == np.float64
    assert v.tolist() == [-0.1, 1.15, 1.0, 0.0, -0.4]
    assert m.vector(list(m.values())).tolist() == list(m.values().values())
    with pytest.raises(ValueError) as info:
        m.vector(["L1", "l51"])
    assert str(info.value) == (
        "<python>: machine 'four' (4 struts) has no parameter 'l51'; did you mean 'l41'?"
    )
    with pytest.raises(ValueError, match=r"no parameter 'a5x', 'b5y'$"):
        m.vector(["a5x", "b5y"])


def test_check_actuators():
    m = paper_machine()
    src = m.source
    assert m.check_actuators(["l2", "q2", "q1"]) == ("q1", "q2", "l2")
    assert m.check_actuators(("l3", "l1", "l2", "q2", "q1")) == m.joints
    assert _four().check_actuators(["l4", "l1", "l3"]) == ("l1", "l3", "l4")
    cases = [
        (["q1", "q2", "l5"], "no actuator 'l5'; the machine has q1, q2, l1, l2, l3"),
        (["q1", "l1", "q1"], "actuator 'q1' is listed twice"),
        (
            ["q1", "l1"],
            "2 actuator(s) (q1, l1): the platform's 3 degrees of freedom need at least 3",
        ),
        ([], "0 actuator(s) (none): the platform's 3 degrees of freedom need at least 3"),
        ("q1q2l1", "actuators must be a sequence of names, got the string 'q1q2l1'"),
    ]
    for actuators, text in cases:
        with pytest.raises(MachineError) as info:
            m.check_actuators(actuators)
        assert str(info.value) == f"{src}: {text}"


# -- files ------------------------------------------------------------------------------------
def _odd():
    return Machine.build(
        [
            Strut("slider2", at=(-0.0, 1 / 3), platform=(1e-300, 5e-324), I_lower=0.0),
            Strut("base", at=(-1.5e-7, 12345.678901234567), m_upper=1e300),
        ],
        name='odd "one" \\ \u00e9\n\ttab',
        g=0.0,
        k_slider=7.5e9,
        E0=2.0000000000000004e11,
        SA=1 / 7,
    )


@pytest.mark.parametrize("make", [paper_machine, _four, _odd])
def test_to_toml_loads_back_equal(tmp_path, make):
    m = make()
    path = tmp_path / "back.toml"
    path.write_text(m.to_toml(), encoding="utf-8")
    back = load_machine(path)
    assert back == m
    assert back.source == str(path)
    assert back.name == m.name
    assert back.values() == m.values()
    assert [math.copysign(1.0, s.at[0]) for s in back.struts] == [
        math.copysign(1.0, s.at[0]) for s in m.struts
    ]
    assert back.to_toml() == m.to_toml()


finite = st.floats(-10.0, 10.0, allow_nan=False)
positive = st.floats(1e-6, 1e6, allow_nan=False)


@st.composite
def _struts(draw):
    n = draw(st.integers(1, MAX_STRUTS))
    out = []
    for _ in range(n):
        anchor = draw(st.sampled_from(ANCHORS))
        out.append(
            Strut(
                anchor,
                at=(draw(finite), draw(finite)),
                platform=(draw(finite), draw(finite)),
                l_upper=draw(positive),
                l_lower=draw(positive),
                m_upper=draw(st.floats(0.0, 1e6)),
                I_lower=draw(st.floats(0.0, 1e6)),
            )
        )
    return out


@given(struts=_struts(), l0=positive, k_link=st.sampled_from([math.inf, 3.3e8]))
def test_any_machine_round_trips_through_its_text(struts, l0, k_link):
    try:
        m = Machine.build(struts, name="random", l0=l0, k_link=k_link)
    except MachineError as exc:
        assume("coincides" not in str(exc))
        raise
    assert Machine.from_dict(tomllib.loads(m.to_toml()), "t.toml") == m


def test_the_default_name_is_the_file_stem(tmp_path):
    path = tmp_path / "wide.toml"
    path.write_text('[machine]\nd = 1.3\n[[strut]]\nanchor = "slider1"\n')
    m = load_machine(path)
    assert m.name == "wide" and m.common["d"] == 1.3 and m.n_struts == 1
    assert Machine.build([Strut("slider1")]).name == "machine"
    assert Machine.build([Strut("slider1")], L1=None).common["L1"] == 1.15  # None: the default


def test_load_refuses_a_missing_file_a_directory_and_bad_text(tmp_path):
    missing = tmp_path / "nope.toml"
    with pytest.raises(MachineError) as info:
        load_machine(missing)
    assert str(info.value) == f"{missing}: no such file"
    with pytest.raises(MachineError) as info:
        load_machine(tmp_path)
    assert str(info.value) == f"{tmp_path}: is a directory, not a machine file"
    assert _refusal(tmp_path, "[machine\nL1 = 1.0\n").startswith("not a valid TOML file: ")
    assert _refusal(tmp_path, "L1 = \n") == (
        "not a valid TOML file: Invalid value (at line 1, column 6)"
    )
    bad = tmp_path / "latin.toml"
    bad.write_bytes(b'name = "\xe9"\n')
    with pytest.raises(MachineError, match=rf"^{bad}: not a UTF-8 text file: "):
        load_machine(bad)


# -- refusals ---------------------------------------------------------------------------------
S = '[[strut]]\nanchor = "slider1"\n'
BASE = '[[strut]]\nanchor = "base"\nat = [0.0, 3.0]\n'
REFUSALS = [
    # unknown keys, with the closest known one
    (S + "[[strutt]]\n", "unknown top-level key 'strutt'; did you mean 'strut'?"),
    ("[machine]\nL3 = 1.0\n" + S, "[machine]: unknown key 'L3'; did you mean 'L2'?"),
    ("[machine]\nmn = 1.0\n" + S, "[machine]: unknown key 'mn'; did you mean 'mN'?"),
    (S + "l_uper = 1.0\n", "strut 1: unknown key 'l_uper'; did you mean 'l_upper'?"),
    (
        S + "zzz = 1\n",
        "strut 1: unknown key 'zzz'; the keys are anchor, at, platform, l_upper, l_lower, "
        "m_upper, m_lower, I_upper, I_lower",
    ),
    # wrong types
    (S + 'l_upper = "1.0"\n', "strut 1: l_upper must be a number, got a string '1.0'"),
    (S + "m_lower = true\n", "strut 1: m_lower must be a number, got a boolean True"),
    ('[machine]\nL1 = "1.15"\n' + S, "parameter L1 must be a real number, got str '1.15'"),
    (S + "at = [0.0]\n", "strut 1: at must be two numbers [x, y] (m), got an array [0.0]"),
    (S + "at = 0.25\n", "strut 1: at must be two numbers [x, y] (m), got a number 0.25"),
    (
        S + 'platform = [0.0, "B"]\n',
        "strut 1: each coordinate of platform must be a number, got a string 'B'",
    ),
    ("name = 3\n" + S, "name must be a non-empty string, got a number 3"),
    ("machine = 1\n" + S, "machine must be a table ([machine]), got a number 1"),
    (
        '[strut]\nanchor = "base"\n',
        "strut must be an array of tables ([[strut]]), got a table {'anchor': 'base'}",
    ),
    # non-finite numbers
    (S + "m_upper = nan\n", "strut 1: m_upper = nan is not finite"),
    (S + "I_lower = inf\n", "strut 1: I_lower = inf is not finite"),
    (S + "at = [inf, 0.25]\n", "strut 1: at = [inf, 0.25] is not finite"),
    (
        "[machine]\nE0 = inf\n" + S,
        "parameter E0 = inf is not finite (only k_slider and k_link may be inf: rigid)",
    ),
    ("[machine]\nH = nan\n" + S, "parameter H = nan is not finite"),
    # parts
    (S + "l_lower = 0.0\n", "strut 1: l_lower = 0.0 m: zero length; a part length must be > 0"),
    (
        S + "l_upper = -1\n",
        "strut 1: l_upper = -1.0 m: negative length; a part length must be > 0",
    ),
    (S + "m_lower = -1.0\n", "strut 1: m_lower = -1.0 kg must be >= 0"),
    (S + "I_upper = -0.5\n", "strut 1: I_upper = -0.5 kg m^2 must be >= 0"),
    # the struts
    ("[machine]\nL1 = 1.2\n", "no struts; a machine has 1 to 6"),
    (S * 7, "7 struts; a machine has at most 6"),
    (
        S + '[[strut]]\nanchor = "slider3"\n',
        "strut 2: unknown anchor 'slider3'; choose among slider1, slider2, base",
    ),
    (
        S + "[[strut]]\nanchor = 2\n",
        "strut 2: unknown anchor 2; choose among slider1, slider2, base",
    ),
    (S + "[[strut]]\nl_upper = 1.0\n", "strut 2: no anchor; choose among slider1, slider2, base"),
    (
        S + '[[strut]]\nanchor = "base"\n',
        "strut 2: a strut on the base needs its fixed point: at = [X, Y] (m), "
        "the paper's is [0.0, H]",
    ),
    (
        S + BASE + S,
        "strut 3 coincides with strut 1: the machine is singular (both on slider1 at "
        "(0.0, 0.25), platform point (0.0, 0.25))",
    ),
    (
        BASE + S + BASE.replace("at = [0.0, 3.0]", "at = [0.0, 3.0]\nm_upper = 1.0"),
        "strut 3 coincides with strut 1: the machine is singular (both on base at "
        "(0.0, 3.0), platform point (0.0, 0.25))",
    ),
    # common parameters refused by Parameters' rules
    ("[machine]\nL1 = -1.0\n" + S, "parameter L1 = -1.0 m must be > 0"),
    ("[machine]\ng = -9.8\n" + S, "parameter g = -9.8 m/s^2 must be >= 0"),
    (
        "[machine]\nh = 3.5\n" + S,
        "parameter h = 3.5 m must be below the column height H = 3.0 m",
    ),
    (
        "[machine]\nd = 2.5\n" + S,
        "parameter d = 2.5 m: the columns are too far apart for the links to meet "
        "(L1 + L2 = 2.3 m); no pose is reachable",
    ),
]


@pytest.mark.parametrize("text, expected", REFUSALS)
def test_a_bad_file_is_refused_in_one_line(tmp_path, text, expected):
    assert _refusal(tmp_path, text) == expected


def test_what_the_rules_accept():
    m = Machine.build(
        [Strut("base", at=(0.0, 3.0), m_upper=0.0, I_upper=0.0)], g=0.0, k_slider=math.inf
    )
    assert m.common["g"] == 0.0 and m.struts[0].m_upper == 0.0
    # the same at on different anchors, or a different platform point, is not a coincidence
    m = Machine.build([Strut("slider1"), Strut("slider2"), Strut("slider1", platform=(0.1, 0.25))])
    assert m.n_struts == 3


@pytest.mark.parametrize(
    "call, expected",
    [
        (
            lambda: Machine.build([Strut("slider3")]),
            "strut 1: unknown anchor 'slider3'; choose among slider1, slider2, base",
        ),
        (
            lambda: Machine.build([Strut("slider1")], L3=1.0),
            "unknown machine parameter 'L3'; did you mean 'L2'?",
        ),
        (
            lambda: Machine.build([Strut("slider1"), 3]),
            "strut 2 must be a Strut or a table of anchor, at, platform, l_upper, l_lower, "
            "m_upper, m_lower, I_upper, I_lower, got a number 3",
        ),
        (
            lambda: Machine.build([{"anchor": "base", "at": (0, 3), "I_uper": 1.0}]),
            "strut 1: unknown key 'I_uper'; did you mean 'I_upper'?",
        ),
        (
            lambda: Machine.build([Strut("slider1", at=np.array([0.0, np.nan]))]),
            "strut 1: at = [0.0, nan] is not finite",
        ),
        (lambda: Machine.build(Strut("slider1")), "struts must be a sequence of struts, got "),
        (lambda: Machine.build([]), "no struts; a machine has 1 to 6"),
        (lambda: Machine.build([Strut("slider1")], name=""), "name must be a non-empty string"),
        (
            lambda: Machine.build([Strut("slider1")], mN=10**400),
            "int too large to convert to float",
        ),
    ],
)
def test_python_input_is_refused_the_same_way(call, expected):
    with pytest.raises(MachineError) as info:
        call()
    assert str(info.value).startswith(f"<python>: {expected}"), str(info.value)
    assert "\n" not in str(info.value)


def test_a_machine_is_immutable_and_compared_without_its_source():
    m = paper_machine()
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.name = "other"
    with pytest.raises(dataclasses.FrozenInstanceError):
        m.struts[0].anchor = "base"
    assert dataclasses.replace(m, source="elsewhere.toml") == m
    assert dataclasses.replace(m, name="other") != m
    assert Machine.build(list(m.struts), name="paper", L1=1.2) != m
