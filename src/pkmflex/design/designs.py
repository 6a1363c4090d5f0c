"""Design tables: many parameter sets at once, for :func:`pkmflex.sweep`.

A design is a parameter set given by the values that differ from a base
:class:`~pkmflex.Parameters` (default: the paper's). :func:`design_table` reads

- a grid spec, ``{"L1": np.linspace(0.9, 1.4, 11), "d": [1.0, 1.2]}``: the Cartesian product of
  the axes, the first axis varying slowest (a scalar is an axis of one value);
- a list of dicts, one partial parameter set each (or of :class:`~pkmflex.Parameters`);
- a pandas DataFrame, one design per row, its columns parameter names;

and checks them: an unknown parameter name, a value that is not a real number or not finite,
and an empty table or grid axis raise ``ValueError`` naming the design and the parameter. A
design that is a valid table entry but not a valid machine (a length <= 0, ``h >= H``, columns
too far apart) is kept, with the message of :class:`~pkmflex.Parameters`: the sweep reports it
as a row, it does not abort.
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass

import numpy as np

from ..engine import optional
from ..model.errors import shown
from ..model.parameters import MAY_BE_RIGID, PARAMETER_NAMES, UNITS, Parameters


@dataclass(frozen=True)
class DesignTable:
    """Parameter sets as one array.

    Attributes
    ----------
    values : (D, 36) float64
        Every design's parameters in :data:`~pkmflex.PARAMETER_NAMES` order (SI units).
    varied : tuple of str
        The parameters given by the table (the others are the base's).
    problems : (D,) str
        ``""`` for a valid machine, else why :class:`~pkmflex.Parameters` refuses it.
    """

    values: np.ndarray
    varied: tuple
    problems: np.ndarray

    def __len__(self) -> int:
        return int(self.values.shape[0])

    def parameters(self, i: int) -> Parameters:
        """Design ``i`` as :class:`~pkmflex.Parameters` (``ValueError`` if it is invalid)."""
        return Parameters(**dict(zip(PARAMETER_NAMES, self.values[i].tolist())))

    def part(self, lo: int, hi: int) -> DesignTable:
        """Designs ``lo:hi`` as a table of their own."""
        return DesignTable(self.values[lo:hi], self.varied, self.problems[lo:hi])


def _unknown(names):
    bad = [n for n in names if n not in PARAMETER_NAMES]
    if bad:
        raise ValueError(
            f"unknown parameter name(s) {', '.join(map(repr, bad))} in the design "
            f"table; the parameters are {', '.join(PARAMETER_NAMES)}"
        )


def _number(value, where, name):
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        raise ValueError(f"{where} must be a real number, got {type(value).__name__} {value!r}")
    v = float(value)
    # +inf is a rigid element where the parameters allow it (k_slider, k_link)
    if not math.isfinite(v) and not (v == math.inf and name in MAY_BE_RIGID):
        raise ValueError(f"{where} = {v} is not finite")
    return v


def _grid(spec: dict, base: np.ndarray):
    if not spec:
        raise ValueError("the design grid is empty: give at least one parameter axis")
    _unknown(spec)
    axes = []
    for name, values in spec.items():
        a = np.atleast_1d(np.asarray(values, dtype=object))
        if a.ndim != 1:
            raise ValueError(
                f"grid axis {name} must be a number or a 1-D sequence, got shape {a.shape}"
            )
        if a.size == 0:
            raise ValueError(
                f"grid axis {name} is empty (a grid needs at least one value per axis)"
            )
        axes.append(
            np.array([_number(v, f"grid axis {name}, value {k}", name) for k, v in enumerate(a)])
        )
    mesh = np.meshgrid(*axes, indexing="ij")
    values = np.repeat(base[None, :], mesh[0].size, axis=0)
    for name, m in zip(spec, mesh):
        values[:, PARAMETER_NAMES.index(name)] = m.ravel()
    return values, tuple(spec)


def _rows(rows, base: np.ndarray):
    if len(rows) == 0:
        raise ValueError("the design table is empty")
    values = np.repeat(base[None, :], len(rows), axis=0)
    varied = []
    for i, row in enumerate(rows):
        if isinstance(row, Parameters):
            row = row.as_dict()
        if not isinstance(row, dict):
            raise ValueError(
                f"design {i} must be a dict of parameter values or a Parameters, "
                f"got {type(row).__name__}"
            )
        _unknown(row)
        for name, v in row.items():
            values[i, PARAMETER_NAMES.index(name)] = _number(
                v, f"design {i}: parameter {name}", name
            )
            if name not in varied:
                varied.append(name)
    return values, tuple(n for n in PARAMETER_NAMES if n in varied)


def _frame(df, base: np.ndarray):
    if len(df) == 0 or len(df.columns) == 0:
        raise ValueError("the design table is empty")
    names = [str(c) for c in df.columns]
    _unknown(names)
    values = np.repeat(base[None, :], len(df), axis=0)
    for name, col in zip(names, df.columns):
        raw = df[col].to_numpy()
        for i, v in enumerate(raw):
            if isinstance(v, np.generic):
                v = v.item()
            values[i, PARAMETER_NAMES.index(name)] = _number(
                v, f"design {i}: parameter {name}", name
            )
    return values, tuple(names)


def design_table(designs, base: Parameters | None = None) -> DesignTable:
    """Read ``designs`` (grid spec, list of dicts or DataFrame) into a :class:`DesignTable`.

    Parameters
    ----------
    designs : dict, list of dict or Parameters, pandas.DataFrame or DesignTable
        See the module docstring.
    base : Parameters, optional
        Values of the parameters a design does not give (default: :meth:`Parameters.paper`).

    Raises
    ------
    ValueError
        On an unknown parameter name, a non-numeric or non-finite value, or an empty table.
    """
    if isinstance(designs, DesignTable):
        return designs
    base = Parameters.paper() if base is None else base
    if not isinstance(base, Parameters):
        raise TypeError(f"base must be a Parameters, got {type(base).__name__}")
    b = base.to_vector()
    if isinstance(designs, dict):
        values, varied = _grid(designs, b)
    elif isinstance(designs, (list, tuple)):
        values, varied = _rows(designs, b)
    elif hasattr(designs, "columns") and hasattr(designs, "to_numpy"):
        values, varied = _frame(designs, b)
    else:
        raise TypeError(
            "designs must be a grid spec (dict of axes), a list of dicts or a "
            f"pandas DataFrame, got {type(designs).__name__}"
        )
    return DesignTable(values, varied, machine_problems(values))


def machine_problems(values: np.ndarray) -> np.ndarray:
    """(D,) str: ``""`` where a row of ``values`` (D, 36) is a valid :class:`Parameters`, else
    the message with which :class:`Parameters` refuses it (only those rows are built)."""
    idx = {n: k for k, n in enumerate(PARAMETER_NAMES)}
    v = values
    ok = (v > 0).all(axis=1)
    ok &= v[:, idx["h"]] < v[:, idx["H"]]
    ok &= v[:, idx["d"]] < v[:, idx["L1"]] + v[:, idx["L2"]]
    out = np.full(v.shape[0], "", dtype=object)
    for i in np.flatnonzero(~ok):
        try:
            Parameters(**dict(zip(PARAMETER_NAMES, v[i].tolist())))
        except (TypeError, ValueError) as exc:
            out[i] = str(exc)
    return out.astype(str)


def parse_axis(text: str, check_name=None, words=()):
    """``"L1=0.9:1.4:11"`` (11 values from 0.9 to 1.4), ``"d=1.0,1.2"`` or ``"h=0.3"`` ->
    ``(name, values)``, the form of ``pkmflex sweep --grid``.

    ``check_name(name)`` raises for a name that is no design variable (default: one of
    :data:`~pkmflex.PARAMETER_NAMES`); a name ending in one of ``words`` takes words
    (``strut4.anchor=slider1,base``), returned as strings.

    Raises ``ValueError`` on an unknown name, a malformed range, a count below 1 or a value that
    is not a finite number.
    """
    name, sep, rest = text.partition("=")
    name = name.strip()
    if not sep or not name or not rest.strip():
        raise ValueError(
            f"a grid axis is NAME=LOW:HIGH:COUNT, NAME=V1,V2,... or NAME=VALUE, got {shown(text)}"
        )
    (check_name or (lambda n: _unknown([n])))(name)
    if words and name.endswith(tuple(words)):
        return name, np.array([w.strip() for w in rest.split(",")], dtype=object)

    def num(s):
        try:
            v = float(s)
        except ValueError:
            raise ValueError(f"grid axis {name}: not a number: {s!r}") from None
        if not math.isfinite(v) and not (v == math.inf and name in MAY_BE_RIGID):
            raise ValueError(f"grid axis {name}: {s!r} is not finite")
        return v

    if ":" in rest:
        parts = rest.split(":")
        if len(parts) != 3:
            raise ValueError(f"grid axis {name}: a range is LOW:HIGH:COUNT, got {shown(rest)}")
        lo, hi = num(parts[0]), num(parts[1])
        try:
            count = int(parts[2])
        except ValueError:
            raise ValueError(
                f"grid axis {name}: the count must be an integer, got {parts[2]!r}"
            ) from None
        if count < 1:
            raise ValueError(f"grid axis {name}: the count must be at least 1, got {count}")
        return name, np.linspace(lo, hi, count)
    return name, np.array([num(s) for s in rest.split(",")])


__all__ = ["DesignTable", "design_table", "machine_problems", "parse_axis", "UNITS"]


def read_designs(path):
    """A design table from a CSV or Parquet file (one design per row, columns parameter
    names), as a pandas DataFrame for :func:`design_table`. Needs pandas (and pyarrow for
    Parquet): ``pip install pkmflex[sweep]``."""
    pd = optional.require("pandas", "reading a design table", extra="sweep")
    text = str(path)
    if text.endswith(".parquet"):
        return pd.read_parquet(path)
    if text.endswith(".csv"):
        return pd.read_csv(path)
    raise ValueError(f"a design table is a .csv or .parquet file, got {text}")
