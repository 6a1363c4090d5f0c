"""Writing results: CSV, Parquet and ``.npz`` tables, written at once or streamed in pieces.

A table is a dict of equal-length columns ``{"name [unit]": (N,) array}`` of numbers or short
strings (the layout of :meth:`SimulationResult.columns`). :func:`write` writes one at once,
:class:`TableWriter` appends pieces, :func:`read` reads any of the three formats back (numbers
bit for bit). :func:`stream_simulation` runs a simulation and its maximum payload piece by
piece and writes every piece as it is computed, so that a run of any length needs only the
memory of one piece.

Formats (:data:`FORMATS`, chosen by ``fmt`` or the file's extension):

- ``csv``: a header row of the column names, numbers in their shortest exact decimal form;
  written by pyarrow's CSV writer when pyarrow is installed (``pip install pkmflex[io]``;
  about 8x faster), else by the standard library's;
- ``parquet``: one row group per piece (needs pyarrow, ``pip install pkmflex[io]``);
- ``npz``: NumPy's zip of ``.npy`` arrays, one per column under the name without its unit,
  and ``columns``, the full names in order (numpy only).
"""

from __future__ import annotations

import csv
import os
import re
import shutil
import tempfile
import zipfile
from pathlib import Path

import numpy as np

from ..engine import memory, optional
from ..model.errors import DiskBudgetError

#: The table formats, and the extensions that select them.
FORMATS = ("csv", "parquet", "npz")
EXTENSIONS = {".csv": "csv", ".parquet": "parquet", ".pq": "parquet", ".npz": "npz"}

#: Samples per piece of :func:`stream_simulation`: about 60 MB of working memory.
PIECE = 1 << 17

#: Width of a string column in ``.npz`` (the longest label written is ``"d_alpha"``).
STRING_WIDTH = 16


def _pyarrow():
    """pyarrow with its CSV and Parquet modules loaded, or None: the standard library's csv
    writer serves then, and Parquet is refused naming the extra ``io``."""
    if optional.available("pyarrow.csv") is None or optional.available("pyarrow.parquet") is None:
        return None
    return optional.available("pyarrow")


def format_of(path, fmt: str | None = None) -> str:
    """The format of ``path``: ``fmt`` if given, else from the extension (default ``csv``).

    A ``fmt`` that contradicts a known extension (Parquet into ``x.csv``) is refused; any other
    extension takes the format given."""
    ext = Path(path).suffix.lower()
    if fmt is not None:
        if fmt not in FORMATS:
            raise ValueError(f"unknown format {fmt!r}; choose among {', '.join(FORMATS)}")
        if EXTENSIONS.get(ext, fmt) != fmt:
            raise ValueError(
                f"{path}: the extension {ext} is {EXTENSIONS[ext]}, but the format asked is "
                f"{fmt}; name the file .{fmt} or leave the format to the extension"
            )
        return fmt
    if ext and ext not in EXTENSIONS:
        raise ValueError(
            f"{path}: unknown extension {ext!r}; use .csv, .parquet or .npz, or give the format"
        )
    return EXTENSIONS.get(ext, "csv")


def _key(name: str) -> str:
    """``"tau_q1 [N]"`` -> ``"tau_q1"``: the name of a column in an ``.npz`` file."""
    return re.sub(r"\s*\[.*\]\s*$", "", name)


def _is_number(a: np.ndarray) -> bool:
    return a.dtype.kind in "biuf"


class TableWriter:
    """Write a table in pieces: ``with TableWriter(path) as w: w.write(columns)``.

    Every piece must have the same column names in the same order. The pieces go to a hidden
    file beside ``path`` (``.<name>.<random>.partial``), renamed to ``path`` when the writer is
    closed (on leaving the ``with`` block): ``path`` never holds a half-written table. On an
    exception (an interrupt included) the partial file is removed.

    Parameters
    ----------
    path : str or Path
        The file to write; its folder must exist.
    fmt : {"csv", "parquet", "npz"}, optional
        Default: from the extension (:func:`format_of`).
    """

    def __init__(self, path, fmt: str | None = None):
        self.path = Path(path)
        self.fmt = format_of(path, fmt)
        self.rows = 0
        self._names = None
        self._arrow = _pyarrow()
        if self.fmt == "parquet" and self._arrow is None:
            raise ImportError(f"writing Parquet needs pyarrow: {optional.hint('pyarrow')}")
        if not self.path.parent.is_dir():
            raise FileNotFoundError(2, "no such folder", str(self.path.parent))
        self._sink = None
        self._tmp = None
        self._partial = None

    def __enter__(self):
        return self

    def __exit__(self, kind, value, tb):
        if kind is None:
            self.close()
        else:
            self.abort()
        return False

    # -- space ------------------------------------------------------------------------------
    def require_space(self, rows: int, columns: dict) -> int:
        """Refuse a table of ``rows`` rows with the columns of ``columns`` (a piece) that would
        not fit on the disk of ``path``'s folder: an estimate from above per format (CSV: 25
        characters a number; ``.npz``: 8 bytes a number, 4 a character, twice, for the parts
        and the zip of them). Returns the estimate (bytes).

        Raises
        ------
        DiskBudgetError
            Naming the file, the estimate and the free space; nothing is written.
        """
        per_row = 0
        for a in (np.asarray(v) for v in columns.values()):
            if _is_number(a):
                per_row += {"csv": 25, "parquet": 9, "npz": 16}[self.fmt]
            else:
                per_row += {"csv": 9, "parquet": 9, "npz": 8 * STRING_WIDTH}[self.fmt]
        need = int(rows) * per_row
        free = shutil.disk_usage(self.path.parent).free
        if need > free:
            raise DiskBudgetError(
                f"{self.path}: {rows:.4g} rows of {len(columns)} columns in {self.fmt} would "
                f"need about {memory.human(need)} of disk, more than the {memory.human(free)} "
                "free there; write fewer samples, or to another folder"
                + ("" if self.fmt != "csv" else ", or as .npz or .parquet (smaller than CSV)")
            )
        return need

    # -- pieces -----------------------------------------------------------------------------
    def write(self, columns: dict) -> None:
        """Append a piece ``{name: (m,) array}`` (equal lengths)."""
        names = list(columns)
        arrays = [np.asarray(columns[k]) for k in names]
        lengths = {a.shape[0] for a in arrays}
        if len(lengths) > 1:
            raise ValueError(f"columns differ in length: {sorted(lengths)}")
        if self._names is None:
            self._names = names
            self._open(arrays)
        elif names != self._names:
            raise ValueError("every piece must have the columns of the first, in order")
        getattr(self, f"_write_{self.fmt}")(arrays)
        self.rows += lengths.pop() if lengths else 0

    def _open(self, arrays):
        fd, partial = tempfile.mkstemp(
            prefix=f".{self.path.name}.", suffix=".partial", dir=self.path.parent
        )
        os.close(fd)
        self._partial = Path(partial)
        if self.fmt == "csv" and self._arrow is not None:
            pa = self._arrow
            schema = pa.schema(
                [
                    (n, pa.float64() if _is_number(a) else pa.string())
                    for n, a in zip(self._names, arrays)
                ]
            )
            # strings are quoted, numbers never
            opts = pa.csv.WriteOptions(include_header=True, quoting_style="needed")
            self._schema = schema
            self._sink = pa.csv.CSVWriter(str(self._partial), schema, write_options=opts)
        elif self.fmt == "csv":
            self._sink = open(self._partial, "w", newline="", encoding="utf-8")
            self._csv = csv.writer(self._sink)
            self._csv.writerow(self._names)
        elif self.fmt == "parquet":
            pa = self._arrow
            self._schema = pa.schema(
                [
                    (n, pa.float64() if _is_number(a) else pa.string())
                    for n, a in zip(self._names, arrays)
                ]
            )
            self._sink = pa.parquet.ParquetWriter(str(self._partial), self._schema)
        else:
            where = dict(prefix=f".{self.path.name}.", suffix=".parts", dir=self.path.parent)
            self._tmp = Path(tempfile.mkdtemp(**where))
            self._dtypes = [
                np.dtype(np.float64) if _is_number(a) else np.dtype(f"<U{STRING_WIDTH}")
                for a in arrays
            ]
            self._parts = [open(self._tmp / f"{k}.bin", "wb") for k in range(len(arrays))]

    def _arrow_batch(self, arrays):
        pa = self._arrow
        cols = [
            pa.array(np.asarray(a, dtype=np.float64))
            if _is_number(a)
            else pa.array(a.astype(str).tolist(), type=pa.string())
            for a in arrays
        ]
        return pa.record_batch(cols, schema=self._schema)

    def _write_csv(self, arrays):
        if self._arrow is not None:
            self._sink.write_batch(self._arrow_batch(arrays))
            return
        text = [
            [repr(float(v)) for v in a.tolist()] if _is_number(a) else a.astype(str) for a in arrays
        ]
        self._csv.writerows(zip(*text))

    def _write_parquet(self, arrays):
        self._sink.write_batch(self._arrow_batch(arrays))

    def _write_npz(self, arrays):
        for a, dt, fh in zip(arrays, self._dtypes, self._parts):
            fh.write(np.ascontiguousarray(a, dtype=dt).tobytes())

    # -- end ----------------------------------------------------------------------------------
    def close(self) -> None:
        """Finish the file (an empty table if nothing was written)."""
        if self._names is None:
            self._names = []
            self._open([])
        if self.fmt == "npz":
            self._finish_npz()
        else:
            self._sink.close()
        self._sink = None
        os.replace(self._partial, self.path)
        self._partial = None

    def abort(self) -> None:
        """Close and remove the partial file."""
        try:
            if self._sink is not None:
                self._sink.close()
            for fh in getattr(self, "_parts", []):
                fh.close()
        finally:
            if self._tmp is not None:
                shutil.rmtree(self._tmp, ignore_errors=True)
            if self._partial is not None:
                remove_quietly(self._partial)
                self._partial = None

    def _finish_npz(self):
        try:
            for fh in self._parts:
                fh.close()
            with zipfile.ZipFile(self._partial, "w", zipfile.ZIP_STORED, allowZip64=True) as zf:
                header = np.array(self._names, dtype=str)
                with zf.open("columns.npy", "w", force_zip64=True) as out:
                    np.lib.format.write_array(out, header, allow_pickle=False)
                for k, (name, dt) in enumerate(zip(self._names, self._dtypes)):
                    with zf.open(f"{_key(name)}.npy", "w", force_zip64=True) as out:
                        np.lib.format.write_array_header_2_0(
                            out,
                            {
                                "descr": np.lib.format.dtype_to_descr(dt),
                                "fortran_order": False,
                                "shape": (self.rows,),
                            },
                        )
                        with open(self._tmp / f"{k}.bin", "rb") as part:
                            shutil.copyfileobj(part, out, 1 << 22)
        finally:
            shutil.rmtree(self._tmp, ignore_errors=True)


def write(path, columns: dict, fmt: str | None = None, piece: int = PIECE) -> None:
    """Write a table ``{name: (N,) array}`` to ``path`` (format from ``fmt`` or the extension),
    ``piece`` rows at a time (bounded memory beyond the columns)."""
    names = list(columns)
    arrays = {k: np.asarray(columns[k]) for k in names}
    n = {a.shape[0] for a in arrays.values()}
    if len(n) > 1:
        raise ValueError(f"columns differ in length: {sorted(n)}")
    n = n.pop() if n else 0
    with TableWriter(path, fmt) as w:
        for lo in range(0, max(n, 1), piece):
            w.write({k: a[lo : lo + piece] for k, a in arrays.items()})


def read(path, fmt: str | None = None) -> dict:
    """Read a table written by :func:`write`: ``{name: (N,) float64 or str array}``."""
    fmt = format_of(path, fmt)
    if fmt == "npz":
        with np.load(path, allow_pickle=False) as z:
            names = z["columns"].tolist()
            return {n: z[_key(n)] for n in names}
    if fmt == "parquet":
        pa = _pyarrow()
        if pa is None:
            raise ImportError(f"reading Parquet needs pyarrow: {optional.hint('pyarrow')}")
        table = pa.parquet.read_table(str(path))
        return {n: _from_arrow(table.column(n)) for n in table.column_names}
    with open(path, newline="", encoding="utf-8") as fh:
        rows = list(csv.reader(fh))
    if not rows:
        raise ValueError(f"{path} is empty")
    names, body = rows[0], rows[1:]
    out = {}
    for j, name in enumerate(names):
        raw = [r[j] for r in body]
        try:
            out[name] = np.array([float(v) for v in raw])
        except ValueError:
            out[name] = np.array(raw, dtype=str)
    return out


def _from_arrow(col):
    values = col.to_numpy()
    return values.astype(str) if values.dtype.kind == "O" else values.astype(np.float64)


def remove_quietly(path) -> None:
    """Remove ``path`` if it exists (a partial output after an error)."""
    try:
        os.unlink(path)
    except OSError:
        pass


def write_csv(path, columns: dict) -> None:
    """Write named columns (equal length; numbers or strings) as CSV with a header row
    (:func:`write`: pyarrow's writer when installed)."""
    write(path, columns, "csv")


def read_csv(path) -> dict:
    """Read a CSV written by :func:`write_csv`: ``{name: (N,) float array or str array}``."""
    return read(path, "csv")
