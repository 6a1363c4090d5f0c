"""The templates of the package files of ``generated/``: ``__init__.py`` (the digest of the
derivation's sources) and ``machine.py`` (the machine description of
:mod:`derive.codegen.description`, as plain Python literals).

Both texts are deterministic: the description is ordered (dicts keep their insertion order,
which the description fixes), strings are printed with double quotes, and a tuple or dict is
written on one line where it fits in 100 columns, one item per line otherwise.
"""

from __future__ import annotations

import json
import textwrap

from . import helpers

#: This file, as the emitted files name it.
TEMPLATE = helpers.template_name(__file__)

INIT = f'''"""Kernels emitted by ``derive/codegen/emit.py``: do not edit; run ``make generate``.

Template: {TEMPLATE}
"""
#: SHA-256 of the derivation's sources (derive/**/*.py) these files were emitted from.
DERIVATION_SHA256 = "{{digest}}"

# Numba caches compiled kernels next to these files, keyed by file; loaded under another module
# name (``generated.chain`` instead of ``pkmflex.generated.chain``) a cache entry breaks every
# later run, so only the installed name may import them.
if __name__ != "{{package}}":
    raise ImportError(f"import the kernels as {{package}}, not as {{__name__}}")
'''

FAMILY_INIT = f'''"""The kernels of the family's machines (MODEL.md, "A family of machines"),
one package per strut count: ``struts<n>`` runs every machine with n struts, its anchors and
platform points in ``theta``. Emitted by ``derive/codegen/emit.py``: do not edit; run
``make generate``.

Template: {TEMPLATE}
"""
'''

MACHINE_HEADER = f'''"""The machine description: the names and widths of the emitted kernels.

Emitted by ``derive/codegen/emit.py`` from ``derive/codegen/description.py`` (the derivation's
symbols, its position analysis and the catalog of kernels): do not edit; run ``make generate``.
Plain Python literals, no imports.

Template: {TEMPLATE}
"""
'''

WIDTH = 100


def render_init(digest: str, package: str = "pkmflex.generated") -> str:
    """``generated/__init__.py`` (or a family package's, ``package`` its installed name) with
    the digest of the derivation's sources."""
    return INIT.replace("{digest}", digest).replace("{package}", package)


def render_family_init() -> str:
    """``generated/family/__init__.py``."""
    return FAMILY_INIT


def _fill(items, pad) -> str:
    """``items`` packed into lines of at most ``WIDTH`` columns, each after ``pad``."""
    lines, line = [], ""
    for item in items:
        if line and len(pad) + len(line) + len(item) + 2 > WIDTH:
            lines.append(line.rstrip())
            line = ""
        line += f"{item}, "
    lines.append(line.rstrip())
    return "".join(f"{pad}{ln}\n" for ln in lines)


def _comment(text, prefix="#: ") -> str:
    """``text`` as comment lines of at most ``WIDTH`` columns."""
    return "".join(
        f"{ln}\n"
        for ln in textwrap.wrap(text, WIDTH, initial_indent=prefix, subsequent_indent=prefix)
    )


def literal(value, indent: int = 0, room: int = WIDTH) -> str:
    """``value`` (str, int, float, bool, None, tuple, dict of those) as a Python literal,
    starting at column ``indent`` with ``room`` columns left on its first line."""
    if isinstance(value, str):
        return json.dumps(value)
    if value is None or isinstance(value, (bool, int, float)):
        return repr(value)
    if isinstance(value, tuple):
        items = [literal(v, indent + 4) for v in value]
        flat = "(" + ", ".join(items) + ("," if len(items) == 1 else "") + ")"
        if "\n" not in flat and len(flat) <= room:
            return flat
        pad = " " * (indent + 4)
        if all(v is None or isinstance(v, (str, int, float)) for v in value):
            return "(\n" + _fill(items, pad) + " " * indent + ")"
        inner = [literal(v, indent + 4, WIDTH - indent - 5) for v in value]
        return "(\n" + "".join(f"{pad}{v},\n" for v in inner) + " " * indent + ")"
    if isinstance(value, dict):
        items = [f"{literal(k)}: {literal(v, indent + 4)}" for k, v in value.items()]
        flat = "{" + ", ".join(items) + "}"
        if "\n" not in flat and len(flat) <= room:
            return flat
        pad = " " * (indent + 4)
        lines = []
        for k, v in value.items():
            key = f"{literal(k)}: "
            lines.append(f"{pad}{key}{literal(v, indent + 4, WIDTH - indent - 5 - len(key))},\n")
        return "{\n" + "".join(lines) + " " * indent + "}"
    raise TypeError(f"no literal for {type(value).__name__}")


def render_machine(description: dict, docs: dict, comments: dict) -> str:
    """``generated/machine.py``: each name of ``description`` under its ``docs`` line;
    ``comments``: {name: {item: comment}} written beside the items of a tuple, one a line."""
    text = MACHINE_HEADER
    for name, value in description.items():
        text += "\n" + (_comment(docs[name]) if name in docs else "")
        if name in comments:
            notes = comments[name]
            lines = [
                f"    {literal(v)},  # {j}: {notes[v]}" if v in notes else f"    {literal(v)},"
                for j, v in enumerate(value)
            ]
            text += f"{name} = (\n" + "\n".join(lines) + "\n)\n"
        else:
            text += f"{name} = {literal(value, 0, WIDTH - len(name) - 3)}\n"
    return text
