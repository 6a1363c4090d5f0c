"""A machine of the family as data: the two sliders, links and platform of MODEL.md and 1 to 6
struts, each with its anchor, its two joints and its own parts.

A strut rides on slider 1, on slider 2 or on the base. Its upper joint ``E_j`` is
``D_i + at`` for a slider anchor (``at`` is an offset in the base frame, default ``(0, h)``, the
paper's ``E_i``) and the fixed point ``at = (X, Y)`` for a base anchor (no default). Its lower
joint ``B_j = A + R(alpha) platform`` is a point of the platform frame (default ``(0, l0)``, the
paper's ``B``). A part value a strut does not give is that of the paper's strut with the same
anchor kind (slider1: strut 1, slider2: strut 2, base: strut 3; Table 1). The actuators are
``q1, q2, l1 ... ln``, the struts in their order.

A machine file is TOML::

    name = "wide"                 # optional
    [machine]                     # the common parameters (Table 1 names); omitted: the paper's
    d = 1.3
    [[strut]]                     # one table per strut, in actuator order
    anchor = "slider1"
    at = [0.0, 0.25]              # m
    platform = [0.0, 0.25]        # m
    l_upper = 1.0                 # m
    m_upper = 60.0                # kg
    I_upper = 7.2                 # kg m^2, about E_j

:func:`paper_machine` is the paper's machine (``paper.toml``, shipped with the package);
:func:`load_machine` reads a file; :meth:`Machine.build` makes one from Python objects. Every
problem raises :class:`~pkmflex.model.errors.MachineError`, one line naming the file (or
``<python>``), the strut where it concerns one, and the problem.
"""

from __future__ import annotations

import difflib
import importlib.resources
import math
import tomllib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from .errors import MachineError
from .parameters import DESCRIPTIONS, UNITS, Parameters

#: What a strut's upper joint rides on.
ANCHORS = ("slider1", "slider2", "base")
#: The most struts a machine of the family has.
MAX_STRUTS = 6
#: The parameters every machine has (the ``[machine]`` keys), in this order.
COMMON = (
    "l0",
    "L1",
    "L2",
    "h",
    "H",
    "d",
    "I21",
    "I22",
    "IN",
    "m11",
    "m12",
    "m21",
    "m22",
    "mN",
    "E0",
    "SA",
    "k",
    "g",
    "k_slider",
    "k_link",
)
#: A strut's part values, in this order.
PARTS = ("l_upper", "l_lower", "m_upper", "m_lower", "I_upper", "I_lower")
#: The keys of a ``[[strut]]`` table.
STRUT_KEYS = ("anchor", "at", "platform") + PARTS
#: The top-level keys of a machine file.
TOP_KEYS = ("name", "machine", "strut")

#: Per anchor kind, the paper's parameters the part values default to (in :data:`PARTS` order).
PAPER_PARTS = {
    "slider1": ("l11", "l12", "m31", "m41", "I31", "I41"),
    "slider2": ("l21", "l22", "m32", "m42", "I32", "I42"),
    "base": ("l31", "l32", "m33", "m43", "I33", "I43"),
}
PART_UNITS = {"l": "m", "m": "kg", "I": "kg m^2"}
PART_DESCRIPTIONS = {
    "l_upper": "length of the upper part, E_j to the telescopic joint",
    "l_lower": "length of the lower part, B_j to the telescopic joint",
    "m_upper": "mass of the upper part",
    "m_lower": "mass of the lower part",
    "I_upper": "inertia of the upper part about E_j",
    "I_lower": "inertia of the lower part about B_j",
}

_REAL = (int, float, np.integer, np.floating)


@dataclass(frozen=True)
class Strut:
    """One strut of a machine: its anchor, its two joints and its two parts.

    A field left ``None`` takes its default when a :class:`Machine` is built; the values are
    checked there (the message names the strut by its place in the machine).

    Parameters
    ----------
    anchor : str
        What the upper joint ``E_j`` rides on: ``"slider1"``, ``"slider2"`` or ``"base"``.
    at : tuple of two floats, optional
        For a slider anchor, the offset of ``E_j`` from ``D_i = (c_i, q_i)`` in the base frame
        (m), default ``(0, h)``; for the base anchor, the fixed point ``E_j = (X, Y)`` (m),
        required.
    platform : tuple of two floats, optional
        The lower joint ``B_j`` in the platform frame (m), ``B_j = A + R(alpha) platform``;
        default ``(0, l0)``, the paper's ``B``.
    l_upper, l_lower : float, optional
        Lengths of the upper part (at ``E_j``) and the lower part (at ``B_j``) (m), > 0.
    m_upper, m_lower : float, optional
        Masses of the two parts (kg), >= 0.
    I_upper, I_lower : float, optional
        Rotational inertias (kg m^2), >= 0: the upper part about ``E_j``, the lower about
        ``B_j``.

    Notes
    -----
    The part values default to those of the paper's strut with the same anchor kind (Table 1):
    slider1 the paper's strut 1 (l11, l12, m31, m41, I31, I41), slider2 strut 2, base strut 3.
    """

    anchor: str
    at: tuple | None = None
    platform: tuple | None = None
    l_upper: float | None = None
    l_lower: float | None = None
    m_upper: float | None = None
    m_lower: float | None = None
    I_upper: float | None = None
    I_lower: float | None = None


@dataclass(frozen=True)
class Machine:
    """A machine of the family, resolved and checked on construction.

    Parameters
    ----------
    common : dict
        The common parameters by their :data:`COMMON` names (SI units); a name not given (or
        ``None``) takes :meth:`Parameters.paper`'s value. Checked by :class:`Parameters`' own
        rules. After construction: every :data:`COMMON` name, as a float.
    struts : tuple
        1 to :data:`MAX_STRUTS` struts, each a :class:`Strut` or a mapping of
        :data:`STRUT_KEYS`. After construction: :class:`Strut` instances with every field
        filled (``at``, ``platform``: tuples of two floats).
    name : str, optional
        The machine's name; default the file's stem, or ``"machine"``.
    source : str
        Where the machine comes from, named by every error: the file path or ``"<python>"``.
        Not part of the comparison: a machine written and read back equals itself.

    Raises
    ------
    MachineError
        One line naming ``source``, the strut (1-based) where the problem concerns one, and
        the problem.
    """

    common: dict
    struts: tuple
    name: str | None = None
    source: str = field(default="<python>", compare=False)

    def __post_init__(self):
        source = str(self.source)
        where = f"{source}: "
        name = self.name
        if name is None:
            name = "machine" if source.startswith("<") else Path(source).stem
        if not isinstance(name, str) or not name.strip():
            raise MachineError(f"{where}name must be a non-empty string, got {_kind(name)}")
        common = _resolve_common(self.common, where)
        struts = self.struts
        if isinstance(struts, (Strut, Mapping, str, bytes)) or not hasattr(struts, "__len__"):
            raise MachineError(f"{where}struts must be a sequence of struts, got {_kind(struts)}")
        if len(struts) == 0:
            raise MachineError(f"{where}no struts; a machine has 1 to {MAX_STRUTS}")
        if len(struts) > MAX_STRUTS:
            raise MachineError(f"{where}{len(struts)} struts; a machine has at most {MAX_STRUTS}")
        resolved = tuple(_resolve_strut(s, j, common, where) for j, s in enumerate(struts, 1))
        seen = {}
        for j, s in enumerate(resolved, 1):
            key = (s.anchor, s.at, s.platform)
            if key in seen:
                raise MachineError(
                    f"{where}strut {j} coincides with strut {seen[key]}: the machine is "
                    f"singular (both on {s.anchor} at {_pair(s.at)}, platform point "
                    f"{_pair(s.platform)})"
                )
            seen[key] = j
        object.__setattr__(self, "common", common)
        object.__setattr__(self, "struts", resolved)
        object.__setattr__(self, "name", name)
        object.__setattr__(self, "source", source)

    def __hash__(self):
        return hash((tuple(self.common.items()), self.struts, self.name))

    # -- construction ------------------------------------------------------------------------
    @classmethod
    def build(cls, struts, name: str | None = None, source: str = "<python>", **common) -> Machine:
        """A machine from Python objects: ``struts`` (each a :class:`Strut` or a dict of
        :data:`STRUT_KEYS`) and the common parameters by name (the others: the paper's)."""
        return cls(common=common, struts=struts, name=name, source=source)

    @classmethod
    def from_parameters(cls, params: Parameters, name: str = "paper") -> Machine:
        """The paper's layout (MODEL.md) with the values of a :class:`Parameters` set:
        ``Machine.from_parameters(p).parameters() == p``."""
        common = {n: getattr(params, n) for n in COMMON}
        struts = [
            Strut(
                anchor,
                at=(0.0, params.H) if anchor == "base" else (0.0, params.h),
                platform=(0.0, params.l0),
                **{part: getattr(params, f) for part, f in zip(PARTS, PAPER_PARTS[anchor])},
            )
            for anchor in ANCHORS
        ]
        return cls(common=common, struts=tuple(struts), name=name, source="<python>")

    @classmethod
    def from_dict(cls, data, source: str = "<python>") -> Machine:
        """A machine from the structure of a machine file (``tomllib``'s result): an optional
        ``name``, an optional ``[machine]`` table and the ``[[strut]]`` tables."""
        where = f"{source}: "
        if not isinstance(data, Mapping):
            raise MachineError(f"{where}a machine is a table of name, machine, strut")
        for key in data:
            if key not in TOP_KEYS:
                raise MachineError(f"{where}unknown top-level key {key!r}{_suggest(key, TOP_KEYS)}")
        common = data.get("machine", {})
        if not isinstance(common, Mapping):
            raise MachineError(f"{where}machine must be a table ([machine]), got {_kind(common)}")
        for key in common:
            if key not in COMMON:
                raise MachineError(f"{where}[machine]: unknown key {key!r}{_suggest(key, COMMON)}")
        struts = data.get("strut", [])
        if not isinstance(struts, list):
            raise MachineError(
                f"{where}strut must be an array of tables ([[strut]]), got {_kind(struts)}"
            )
        return cls(common=dict(common), struts=tuple(struts), name=data.get("name"), source=source)

    # -- what the machine is -----------------------------------------------------------------
    @property
    def n_struts(self) -> int:
        return len(self.struts)

    @property
    def joints(self) -> tuple:
        """The actuator names in order: ``("q1", "q2", "l1", ..., "ln")``."""
        return ("q1", "q2") + tuple(f"l{j}" for j in range(1, self.n_struts + 1))

    @property
    def is_paper_layout(self) -> bool:
        """True iff the machine is the paper's layout: strut 1 on slider 1 and strut 2 on slider
        2, both at ``(0, h)``, strut 3 on the base at ``(0, H)``, every platform point
        ``(0, l0)`` (exact equality); the part values and common parameters are free."""
        return self._layout_mismatch() is None

    def _layout_mismatch(self) -> str | None:
        if self.n_struts != 3:
            return f"it has {self.n_struts} struts, not 3"
        h, H, l0 = self.common["h"], self.common["H"], self.common["l0"]
        want = (("slider1", (0.0, h)), ("slider2", (0.0, h)), ("base", (0.0, H)))
        for j, (s, (anchor, at)) in enumerate(zip(self.struts, want), 1):
            if s.anchor != anchor:
                return f"strut {j} is on {s.anchor}, not {anchor}"
            if s.at != at:
                return f"strut {j} is at {_pair(s.at)}, not {_pair(at)}"
            if s.platform != (0.0, l0):
                return f"strut {j} meets the platform at {_pair(s.platform)}, not (0, l0)"
        return None

    def parameters(self) -> Parameters:
        """The machine as a :class:`Parameters` set (the paper's layout only: the common values
        and the three struts' parts under the names l11 ... I43).

        Raises
        ------
        MachineError
            (a ``ValueError``) if the machine is not of the paper's layout.
        """
        why = self._layout_mismatch()
        if why is not None:
            raise MachineError(
                f"{self.source}: machine {self.name!r} is not of the paper's layout ({why}); "
                f"a Parameters set describes only that layout"
            )
        parts = {
            paper: getattr(s, part)
            for s in self.struts
            for part, paper in zip(PARTS, PAPER_PARTS[s.anchor])
        }
        return Parameters(**self.common, **parts)

    def values(self) -> dict:
        """The family's parameter names to floats: the :data:`COMMON` names, then per strut
        j = 1..n ``on{j}1``, ``on{j}2`` (1.0 if on slider 1, on slider 2, else 0.0), ``a{j}x``,
        ``a{j}y`` (``at``), ``b{j}x``, ``b{j}y`` (the platform point), ``l{j}1``, ``l{j}2``
        (upper, lower length), ``m3{j}``, ``m4{j}`` (masses), ``I3{j}``, ``I4{j}`` (inertias)."""
        out = dict(self.common)
        for j, s in enumerate(self.struts, 1):
            out[f"on{j}1"] = 1.0 if s.anchor == "slider1" else 0.0
            out[f"on{j}2"] = 1.0 if s.anchor == "slider2" else 0.0
            out[f"a{j}x"], out[f"a{j}y"] = s.at
            out[f"b{j}x"], out[f"b{j}y"] = s.platform
            out[f"l{j}1"], out[f"l{j}2"] = s.l_upper, s.l_lower
            out[f"m3{j}"], out[f"m4{j}"] = s.m_upper, s.m_lower
            out[f"I3{j}"], out[f"I4{j}"] = s.I_upper, s.I_lower
        return out

    def upper_joints(self, q1, q2) -> np.ndarray:
        """``E_j`` of every strut in the base frame (m), ``(n_struts, 2)`` plus the shape of the
        slider positions ``q1``, ``q2`` (m): ``D_i + at`` for a strut on slider i (``D_i =
        (c_i, q_i)``), ``at`` for one on the frame (MODEL.md, "A family of machines")."""
        q = np.broadcast_arrays(np.asarray(q1, dtype=np.float64), np.asarray(q2, dtype=np.float64))
        columns = (-self.common["d"] / 2, self.common["d"] / 2)
        out = []
        for s in self.struts:
            if s.anchor == "base":
                x, y = np.full_like(q[0], s.at[0]), np.full_like(q[0], s.at[1])
            else:
                i = int(s.anchor[-1]) - 1
                x, y = np.full_like(q[i], columns[i] + s.at[0]), q[i] + s.at[1]
            out.append(np.stack([x, y]))
        return np.stack(out)

    def vector(self, order) -> np.ndarray:
        """:meth:`values` as a float64 array in the name order ``order``; a name the machine
        lacks raises :class:`MachineError` (a ``ValueError``) naming it."""
        values = self.values()
        order = (order,) if isinstance(order, str) else tuple(order)
        missing = [n for n in order if n not in values]
        if missing:
            raise MachineError(
                f"{self.source}: machine {self.name!r} ({self.n_struts} struts) has no "
                f"parameter {', '.join(repr(n) for n in missing)}"
                f"{_suggest(missing[0], tuple(values)) if len(missing) == 1 else ''}"
            )
        return np.array([values[n] for n in order], dtype=np.float64)

    def check_actuators(self, actuators) -> tuple:
        """``actuators`` (names among :attr:`joints`) in joint order; raises
        :class:`MachineError` for a name the machine lacks, a name listed twice, or fewer than
        3 actuators (the platform has 3 degrees of freedom)."""
        where = f"{self.source}: "
        if isinstance(actuators, str):
            raise MachineError(
                f"{where}actuators must be a sequence of names, got the string {actuators!r}"
            )
        given = list(actuators)
        for a in given:
            if a not in self.joints:
                raise MachineError(
                    f"{where}no actuator {a!r}; the machine has {', '.join(self.joints)}"
                )
        for a in given:
            if given.count(a) > 1:
                raise MachineError(f"{where}actuator {a!r} is listed twice")
        if len(given) < 3:
            raise MachineError(
                f"{where}{len(given)} actuator(s) ({', '.join(given) or 'none'}): the platform's "
                f"3 degrees of freedom need at least 3"
            )
        return tuple(j for j in self.joints if j in given)

    # -- files -------------------------------------------------------------------------------
    def to_toml(self) -> str:
        """The machine as the text of a machine file that :func:`load_machine` reads back to an
        equal machine (every value written out, floats exactly)."""
        lines = [
            f"# pkmflex machine, {self.n_struts} struts (actuators {', '.join(self.joints)});",
            "# SI units: lengths m, masses kg, inertias kg m^2 (MODEL.md).",
            f"name = {_toml_string(self.name)}",
            "",
            "[machine]",
        ]
        lines += [_toml_line(n, self.common[n], f"{UNITS[n]}: {DESCRIPTIONS[n]}") for n in COMMON]
        for j, s in enumerate(self.struts, 1):
            at = "the fixed point E_j" if s.anchor == "base" else "E_j - D_i"
            lines += [
                "",
                f"[[strut]]  # strut {j}, actuator l{j}",
                f'anchor = "{s.anchor}"',
                _toml_line("at", s.at, f"m: {at}"),
                _toml_line("platform", s.platform, "m: B_j in the platform frame"),
            ]
            lines += [
                _toml_line(p, getattr(s, p), f"{PART_UNITS[p[0]]}: {PART_DESCRIPTIONS[p]}")
                for p in PARTS
            ]
        return "\n".join(lines) + "\n"


def load_machine(path) -> Machine:
    """The machine of the TOML file ``path`` (read as data only: nothing in it is evaluated).

    Raises
    ------
    MachineError
        One line naming the file: it is missing or unreadable, not TOML, or describes no valid
        machine.
    """
    try:
        raw = Path(path).read_bytes()
    except FileNotFoundError:
        raise MachineError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise MachineError(f"{path}: is a directory, not a machine file") from None
    except OSError as exc:
        raise MachineError(f"{path}: cannot be read: {exc.strerror or exc}") from None
    return _from_text(raw, str(path))


def paper_machine() -> Machine:
    """The paper's machine (the package's ``paper.toml``): struts 1 and 2 on the sliders, strut 3
    on the base at ``(0, H)``, the values of Table 1; ``paper_machine().parameters()`` is
    :meth:`Parameters.paper`."""
    resource = importlib.resources.files(__package__).joinpath("paper.toml")
    return _from_text(resource.read_bytes(), str(resource))


# -- helpers ----------------------------------------------------------------------------------
def _from_text(raw: bytes, source: str) -> Machine:
    try:
        data = tomllib.loads(raw.decode("utf-8"))
    except UnicodeDecodeError as exc:
        raise MachineError(f"{source}: not a UTF-8 text file: {exc}") from None
    except tomllib.TOMLDecodeError as exc:
        raise MachineError(
            f"{source}: not a valid TOML file: {' '.join(str(exc).split())}"
        ) from None
    return Machine.from_dict(data, source)


def _resolve_common(given, where: str) -> dict:
    """Every :data:`COMMON` name to a float, checked by :class:`Parameters`' own rules."""
    if not isinstance(given, Mapping):
        raise MachineError(f"{where}the common parameters must be a mapping, got {_kind(given)}")
    for key in given:
        if key not in COMMON:
            raise MachineError(
                f"{where}unknown machine parameter {key!r}{_suggest(str(key), COMMON)}"
            )
    paper = Parameters.paper()
    values = {n: v for n, v in given.items() if v is not None}
    try:
        checked = paper.replace(**values)
    except (TypeError, ValueError, OverflowError) as exc:
        raise MachineError(f"{where}{exc}") from None
    return {n: getattr(checked, n) for n in COMMON}


def _resolve_strut(item, j: int, common: dict, where: str) -> Strut:
    """Strut ``j`` (1-based) with every field filled and checked."""
    at_strut = f"{where}strut {j}: "
    if isinstance(item, Strut):
        given = {k: getattr(item, k) for k in STRUT_KEYS}
    elif isinstance(item, Mapping):
        for key in item:
            if key not in STRUT_KEYS:
                raise MachineError(f"{at_strut}unknown key {key!r}{_suggest(str(key), STRUT_KEYS)}")
        given = dict(item)
    else:
        raise MachineError(
            f"{where}strut {j} must be a Strut or a table of {', '.join(STRUT_KEYS)}, "
            f"got {_kind(item)}"
        )
    anchor = given.get("anchor")
    if anchor is None:
        raise MachineError(f"{at_strut}no anchor; choose among {', '.join(ANCHORS)}")
    if not isinstance(anchor, str) or anchor not in ANCHORS:
        raise MachineError(
            f"{at_strut}unknown anchor {anchor!r}; choose among {', '.join(ANCHORS)}"
        )
    at = given.get("at")
    if at is not None:
        at = _point(at, "at", at_strut)
    elif anchor == "base":
        raise MachineError(
            f"{at_strut}a strut on the base needs its fixed point: at = [X, Y] (m), "
            f"the paper's is [0.0, H]"
        )
    else:
        at = (0.0, common["h"])
    platform = given.get("platform")
    platform = (0.0, common["l0"]) if platform is None else _point(platform, "platform", at_strut)
    paper = Parameters.paper()
    parts = {}
    for part, paper_name in zip(PARTS, PAPER_PARTS[anchor]):
        v = given.get(part)
        parts[part] = getattr(paper, paper_name) if v is None else _part(v, part, at_strut)
    return Strut(anchor=anchor, at=at, platform=platform, **parts)


def _number(v, what: str, where: str) -> float:
    if isinstance(v, bool) or not isinstance(v, _REAL):
        raise MachineError(f"{where}{what} must be a number, got {_kind(v)}")
    try:
        return float(v)
    except OverflowError:
        raise MachineError(f"{where}{what} = {v} is too large for a float") from None


def _part(v, part: str, where: str) -> float:
    unit = PART_UNITS[part[0]]
    x = _number(v, part, where)
    if not math.isfinite(x):
        raise MachineError(f"{where}{part} = {x} is not finite")
    if part[0] == "l" and x <= 0.0:
        kind = "zero" if x == 0.0 else "negative"
        raise MachineError(f"{where}{part} = {x} {unit}: {kind} length; a part length must be > 0")
    if x < 0.0:
        raise MachineError(f"{where}{part} = {x} {unit} must be >= 0")
    return x


def _point(v, what: str, where: str) -> tuple:
    if isinstance(v, np.ndarray):
        v = v.tolist()
    if not isinstance(v, (list, tuple)) or len(v) != 2:
        raise MachineError(f"{where}{what} must be two numbers [x, y] (m), got {_kind(v)}")
    x, y = (_number(c, f"each coordinate of {what}", where) for c in v)
    if not (math.isfinite(x) and math.isfinite(y)):
        raise MachineError(f"{where}{what} = [{x}, {y}] is not finite")
    return (x, y)


def _suggest(key: str, known) -> str:
    """``"; did you mean 'x'?"`` for the closest known key, or the list of the known keys."""
    folded = [k for k in known if k.lower() == key.lower()]
    close = folded or difflib.get_close_matches(key, known, n=1, cutoff=0.5)
    if close:
        return f"; did you mean {close[0]!r}?"
    return f"; the keys are {', '.join(known)}"


def _kind(v) -> str:
    """``v`` with what it is, for a message: ``a string '1.0'``, ``an array [1.0]``."""
    kinds = {bool: "a boolean", str: "a string", list: "an array", tuple: "an array"}
    if isinstance(v, Mapping):
        return f"a table {dict(v)!r}"
    if isinstance(v, _REAL) and not isinstance(v, bool):
        return f"a number {v!r}"
    return f"{kinds.get(type(v), type(v).__name__)} {v!r}"


def _pair(p) -> str:
    return f"({p[0]!r}, {p[1]!r})"


def _toml_line(key: str, value, comment: str) -> str:
    """``key = value  # comment``, the value a float or a pair of floats."""
    if isinstance(value, tuple):
        text = f"[{_toml_float(value[0])}, {_toml_float(value[1])}]"
    else:
        text = _toml_float(value)
    return f"{key} = {text}".ljust(28) + f"# {comment}"


def _toml_float(x: float) -> str:
    """``x`` as a TOML float that reads back exactly (``repr``: shortest round trip; inf)."""
    return repr(float(x))


def _toml_string(s: str) -> str:
    """``s`` as a TOML basic string."""
    out = []
    for c in s:
        if c in '"\\':
            out.append("\\" + c)
        elif ord(c) < 0x20 or ord(c) == 0x7F:
            out.append(f"\\u{ord(c):04X}")
        else:
            out.append(c)
    return '"' + "".join(out) + '"'


class MachineParameters(Mapping):
    """A machine's parameter values by their family names (:meth:`Machine.values`), also as
    attributes (``p.L1``, ``p.l41``, ``p.on12``): what the runtime's checks read of a machine
    of the family, where a :class:`Parameters` set describes the paper's layout only.

    Parameters
    ----------
    machine : Machine
    """

    def __init__(self, machine: Machine):
        self._machine = machine
        self._values = machine.values()

    @property
    def machine(self) -> Machine:
        return self._machine

    def __getattr__(self, name):
        try:
            return self.__dict__["_values"][name]
        except KeyError:
            raise AttributeError(
                f"machine {self._machine.name!r} has no parameter {name!r}"
            ) from None

    def as_dict(self) -> dict:
        """Every value by its family name (:meth:`Machine.values`), as
        :meth:`Parameters.as_dict` gives the paper's set's."""
        return dict(self._values)

    def __getitem__(self, name):
        return self._values[name]

    def __iter__(self):
        return iter(self._values)

    def __len__(self):
        return len(self._values)

    def __hash__(self):
        return hash(self._machine)

    def __eq__(self, other):
        return isinstance(other, MachineParameters) and other._machine == self._machine

    def __repr__(self):
        return f"MachineParameters({self._machine.name!r}, {self._machine.n_struts} struts)"
