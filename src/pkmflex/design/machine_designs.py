"""Design tables of the family's machines: many machines made from one base machine, for
:func:`pkmflex.sweep` with ``machine=``.

A design gives the values that differ from a base :class:`~pkmflex.model.machines.Machine`
(MODEL.md, "A family of machines"), by these names (:func:`design_columns`):

- ``struts``: how many struts the design has, the base's first ones (an integer from 1 to the
  base's count): the strut count as a design variable;
- a common parameter by its Table 1 name (:data:`~pkmflex.model.machines.COMMON`: ``d``,
  ``L1``, ``k_slider`` ...);
- ``strut<j>.<field>`` for the base's strut ``j`` (1-based): ``anchor`` (``"slider1"``,
  ``"slider2"`` or ``"base"``), ``at_x``, ``at_y`` (its anchor point ``at``, m),
  ``platform_x``, ``platform_y`` (its platform point, m) and the part values
  (:data:`~pkmflex.model.machines.PARTS`). A changed anchor keeps the strut's ``at``, read in
  the new anchor's frame (an offset from ``D_i`` on a slider, the fixed point on the base).

The forms are those of :func:`pkmflex.design.designs.design_table`: a grid spec (the Cartesian
product of the axes, the first varying slowest), a list of dicts or a pandas DataFrame.
Problems of the table itself raise ``ValueError`` in one line before any work: an unknown name,
a strut the base machine lacks (``strut5.*`` or ``struts = 5`` on a four-strut machine), an
anchor that is none of the three kinds, a value that is not a finite number, a strut count that
is not an integer, an empty table. A design that is a valid table entry but no valid machine
(two struts that coincide, a length <= 0, ``h >= H``) is kept with the machine's message, and
the sweep reports it as a row.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass, replace

import numpy as np

from ..model.errors import MachineError, shown
from ..model.machines import ANCHORS, COMMON, PART_UNITS, PARTS, Machine
from ..model.parameters import UNITS as PARAMETER_UNITS
from . import designs

#: The fields of one strut in a design table, in column order.
STRUT_FIELDS = ("anchor", "at_x", "at_y", "platform_x", "platform_y") + PARTS


def strut_column(j: int, name: str) -> str:
    """The column of field ``name`` of strut ``j`` (1-based): ``strut<j>.<name>``."""
    return f"strut{j}.{name}"


def design_columns(n_struts: int) -> tuple:
    """Every column of a machine design of up to ``n_struts`` struts, in row order: ``struts``,
    the common parameters, then each strut's :data:`STRUT_FIELDS`."""
    return (
        ("struts",)
        + COMMON
        + tuple(strut_column(j, f) for j in range(1, n_struts + 1) for f in STRUT_FIELDS)
    )


def units(n_struts: int) -> dict:
    """Unit of every design column (``-`` for the count and the anchor kind)."""
    out = {"struts": "-", **{n: PARAMETER_UNITS[n] for n in COMMON}}
    for j in range(1, n_struts + 1):
        for f in STRUT_FIELDS:
            out[strut_column(j, f)] = "-" if f == "anchor" else PART_UNITS.get(f[0], "m")
    return out


@dataclass(frozen=True)
class MachineDesignTable:
    """Machines of a design table, made from one base machine.

    Attributes
    ----------
    base : Machine
    machines : tuple
        One :class:`Machine` per design, or None where the design is no valid machine.
    problems : (D,) str
        ``""`` for a valid machine, else why :class:`Machine` refuses it.
    varied : tuple of str
        The columns the table gives.
    given : tuple of dict
        Each design's values as the table gave them.
    """

    base: Machine
    machines: tuple
    problems: np.ndarray
    varied: tuple
    given: tuple

    def __len__(self) -> int:
        return len(self.machines)

    def part(self, lo: int, hi: int) -> MachineDesignTable:
        """Designs ``lo:hi`` as a table of their own."""
        return MachineDesignTable(
            self.base, self.machines[lo:hi], self.problems[lo:hi], self.varied, self.given[lo:hi]
        )

    def columns(self, rows) -> dict:
        """The design columns of designs ``rows`` (D,) (indices into the table), ``{name: (D,)}``:
        every value of each design's machine, NaN (``""`` for the anchor) for a strut it lacks;
        for a design that is no machine, the values the table gave."""
        names = design_columns(self.base.n_struts)
        out = {n: np.full(len(rows), np.nan) for n in names}
        for j in range(1, self.base.n_struts + 1):
            out[strut_column(j, "anchor")] = np.full(len(rows), "", dtype=object)
        for r, i in enumerate(rows):
            for name, v in self.values(i).items():
                out[name][r] = v
        out["struts"] = out["struts"].astype(np.int64)
        for j in range(1, self.base.n_struts + 1):
            key = strut_column(j, "anchor")
            out[key] = out[key].astype(str)
        return out

    def values(self, i: int) -> dict:
        """Design ``i``'s columns: its machine's values, or (no valid machine) the base's
        with the values the table gave."""
        if self.machines[i] is not None:
            return _values(self.machines[i])
        given = self.given[i]
        n = given.get("struts", self.base.n_struts)
        kept = {
            k: v
            for k, v in _values(self.base).items()
            if not k.startswith("strut") or k == "struts" or int(k[5:].split(".")[0]) <= n
        }
        return {**kept, **given}

    def digest_bytes(self) -> bytes:
        """Bytes that change with any design (for a resumable sweep's manifest)."""
        parts = [self.base.to_toml()]
        parts += [
            m.to_toml() if m is not None else f"invalid: {p}"
            for m, p in zip(self.machines, self.problems)
        ]
        return "\n".join(parts).encode()


def _values(machine: Machine) -> dict:
    """The design columns of ``machine``."""
    out = {"struts": machine.n_struts, **machine.common}
    for j, s in enumerate(machine.struts, 1):
        fields = (s.anchor, *s.at, *s.platform, *(getattr(s, p) for p in PARTS))
        out.update({strut_column(j, f): v for f, v in zip(STRUT_FIELDS, fields)})
    return out


def _check_name(name, base: Machine) -> None:
    """Refuse a column that is no design variable of ``base``, in one line."""
    if name == "struts" or name in COMMON:
        return
    head, dot, field = str(name).partition(".")
    if dot and head.startswith("strut") and head[5:].isdigit() and field in STRUT_FIELDS:
        j = int(head[5:])
        if 1 <= j <= base.n_struts:
            return
        raise ValueError(
            f"the design table names strut {j} ({name}), but machine {base.name!r} has "
            f"{base.n_struts} struts: describe a strut {j} in its machine file "
            f"(pkmflex params --template --struts {max(j, 1)})"
        )
    raise ValueError(
        f"unknown design variable {shown(name)}; a machine design takes struts, the common "
        f"parameters ({', '.join(COMMON)}) and strut<j>.<field> with the fields "
        f"{', '.join(STRUT_FIELDS)}"
    )


def _value(name, v, where: str, base: Machine):
    """One checked value of column ``name``: an anchor kind, a strut count or a real number."""
    if isinstance(v, np.generic):
        v = v.item()
    if name.endswith(".anchor"):
        if not isinstance(v, str) or v not in ANCHORS:
            raise ValueError(
                f"{where}: {name} = {shown(v)} is not an anchor kind; choose among "
                f"{', '.join(ANCHORS)}"
            )
        return v
    if isinstance(v, (bool, np.bool_)) or not isinstance(v, numbers.Real):
        raise ValueError(f"{where}: {name} must be a real number, got {type(v).__name__} {v!r}")
    x = float(v)
    if name == "struts":
        if not (x.is_integer() and 1 <= x <= base.n_struts):
            raise ValueError(
                f"{where}: struts = {x:g}; a design keeps 1 to {base.n_struts} of machine "
                f"{base.name!r}'s struts (an integer): describe more in its machine file"
            )
        return int(x)
    if not math.isfinite(x) and not (x == math.inf and name in ("k_slider", "k_link")):
        raise ValueError(f"{where}: {name} = {x} is not finite")
    return x


def _rows_of(designs, base: Machine) -> list:
    """The designs as a list of ``{column: value}`` dicts, checked."""
    if isinstance(designs, dict):
        if not designs:
            raise ValueError("the design grid is empty: give at least one axis")
        axes = []
        for name, values in designs.items():
            _check_name(name, base)
            a = np.atleast_1d(np.asarray(values, dtype=object))
            if a.ndim != 1 or a.size == 0:
                raise ValueError(f"grid axis {name} must be a non-empty 1-D sequence of values")
            axes.append(
                [_value(name, v, f"grid axis {name}, value {k}", base) for k, v in enumerate(a)]
            )
        index = np.indices([len(a) for a in axes]).reshape(len(axes), -1).T
        names = list(designs)
        return [{n: axes[k][i] for k, (n, i) in enumerate(zip(names, row))} for row in index]
    if isinstance(designs, (list, tuple)):
        rows = list(designs)
    elif hasattr(designs, "columns") and hasattr(designs, "to_dict"):
        rows = designs.to_dict("records")
    else:
        raise TypeError(
            "designs must be a grid spec (dict of axes), a list of dicts or a pandas DataFrame, "
            f"got {type(designs).__name__}"
        )
    if not rows:
        raise ValueError("the design table is empty")
    out = []
    for i, row in enumerate(rows):
        if not isinstance(row, dict):
            raise ValueError(
                f"design {i} must be a dict of design values, got {type(row).__name__}"
            )
        for name in row:
            _check_name(name, base)
        out.append({n: _value(n, v, f"design {i}", base) for n, v in row.items()})
    return out


def _machine(row: dict, base: Machine) -> Machine:
    """The machine of one design: ``base`` with the row's values (MachineError if invalid)."""
    n = row.get("struts", base.n_struts)
    common = {**base.common, **{k: v for k, v in row.items() if k in COMMON}}
    struts = []
    for j, s in enumerate(base.struts[:n], 1):
        get = {f: row[strut_column(j, f)] for f in STRUT_FIELDS if strut_column(j, f) in row}
        at = (get.pop("at_x", s.at[0]), get.pop("at_y", s.at[1]))
        platform = (get.pop("platform_x", s.platform[0]), get.pop("platform_y", s.platform[1]))
        struts.append(replace(s, at=at, platform=platform, **get))
    return Machine(common=common, struts=tuple(struts), name=base.name, source=base.source)


def machine_design_table(designs, base: Machine) -> MachineDesignTable:
    """Read ``designs`` (grid spec, list of dicts or DataFrame of the columns of
    :func:`design_columns`) into a :class:`MachineDesignTable` of machines made from ``base``.

    Raises
    ------
    ValueError
        On a problem of the table itself (see the module docstring), in one line.
    TypeError
        If ``base`` is not a Machine or ``designs`` not one of the forms.
    """
    if isinstance(designs, MachineDesignTable):
        return designs
    if not isinstance(base, Machine):
        raise TypeError(f"machine must be a Machine (or a machine file), got {type(base).__name__}")
    rows = _rows_of(designs, base)
    machines, problems = [], []
    for row in rows:
        try:
            machines.append(_machine(row, base))
            problems.append("")
        except MachineError as exc:
            machines.append(None)
            problems.append(str(exc).removeprefix(f"{base.source}: "))
    varied = tuple(dict.fromkeys(n for row in rows for n in row))
    return MachineDesignTable(
        base, tuple(machines), np.array(problems, dtype=str), varied, tuple(rows)
    )


def parse_axis(text: str, base: Machine):
    """A grid axis of a machine design, ``pkmflex sweep --machine FILE --grid``:
    ``strut4.at_x=-0.3:0.3:7``, ``struts=3,4``, ``strut4.anchor=slider1,base`` -> ``(name,
    values)``; the values are checked by :func:`machine_design_table`."""
    return designs.parse_axis(text, lambda n: _check_name(n, base), words=(".anchor",))
