"""The hand-written code the Numba kernels call, taken from the backend's template files.

- ``pose_checks`` (:file:`pose_checks.py`, its text after the first marker line): the
  per-sample pose checks every module with row kernels carries (each kernel must have its
  helper in its own file: Numba's cache, keyed by file, sees only changes to that file);
  ``pose_column_pass`` (after the second marker): the column pass, in ``generated/chain.py``
  only. Each ``S.<name>`` there is written as the slot of ``<name>`` in
  :data:`derive.codegen.description.POSE_LIMITS`, ``N_LIM`` as their count, and the reason
  codes must be those of :data:`derive.codegen.description.REASON_CODES`.
- ``vector_programs`` (:file:`vector_programs.py`, after its marker): the per-sample programs
  of the force distributions, in ``generated/distribution.py``; :func:`finish_text` writes the
  call of its ``_sample2`` for a :class:`~derive.codegen.catalog.Finish` that names it.
"""

from __future__ import annotations

import ast
import dataclasses
import re
from pathlib import Path

from ...description import POSE_LIMITS, REASON_CODES

HERE = Path(__file__).resolve().parent
#: The repository root: template names are relative to it.
ROOT = HERE.parents[3]

POSE_TEMPLATE = HERE / "pose_checks.py"
POSE_MARKER = "# -- copied into generated/ from here "
POSE_COLUMN_MARKER = "# -- the column pass, copied into generated/chain.py only, from here "
FAMILY_POSE_TEMPLATE = HERE / "family_pose_checks.py"
FAMILY_POSE_MARKER = "# -- copied into generated/family/ from here "
PROGRAMS_TEMPLATE = HERE / "vector_programs.py"
PROGRAMS_MARKER = "# -- copied into generated/distribution.py from here "


def template_name(path) -> str:
    """``path`` as the emitted files name it: relative to the repository, with slashes."""
    return Path(path).resolve().relative_to(ROOT).as_posix()


def _template(path, marker, end=None):
    """The text of a template after its marker line (and before the line ``end``)."""
    text = path.read_text().split(marker, 1)[1]
    if end is not None:
        text = text.split(end, 1)[0]
    return text.lstrip("-").lstrip("\n").rstrip() + "\n"


_SLOT = re.compile(r"\bS\.([A-Za-z_]\w*)")
_COUNT = re.compile(r"\bN_LIM\b")


def pose_check_text(text: str) -> str:
    """``text`` of the pose-check template with every ``S.<name>`` written as the slot of
    ``<name>`` in ``POSE_LIMITS`` and ``N_LIM`` as their count; a ValueError for a name that is
    not a slot."""

    def slot(m):
        if m.group(1) not in POSE_LIMITS:
            raise ValueError(f"{POSE_TEMPLATE.name}: S.{m.group(1)} is no slot of POSE_LIMITS")
        return str(POSE_LIMITS.index(m.group(1)))

    return _COUNT.sub(str(len(POSE_LIMITS)), _SLOT.sub(slot, text))


def template_reason_codes(text: str) -> dict:
    """{name: code} of the module-level integer constants ``_NAME = ...`` in ``text``."""
    codes = {}
    for node in ast.parse(text).body:
        if not isinstance(node, ast.Assign) or len(node.targets) != 1:
            continue
        try:
            target, value = node.targets[0], ast.literal_eval(node.value)
        except ValueError:
            continue
        names = target.elts if isinstance(target, ast.Tuple) else [target]
        values = value if isinstance(value, tuple) else (value,)
        for n, v in zip(names, values, strict=True):
            if isinstance(v, int) and n.id.startswith("_"):
                codes[n.id[1:]] = v
    return codes


def _pose_checks() -> str:
    text = pose_check_text(_template(POSE_TEMPLATE, POSE_MARKER, POSE_COLUMN_MARKER))
    if template_reason_codes(text) != REASON_CODES:
        raise ValueError(
            f"{POSE_TEMPLATE.name}: reason codes {template_reason_codes(text)} are not "
            f"REASON_CODES {REASON_CODES} of derive/codegen/description.py"
        )
    return text


#: The slots the family's column pass names: those every machine shares (its struts' slots
#: are counted from ``l1_lo``, the first of them).
_SHARED_SLOTS = POSE_LIMITS[: POSE_LIMITS.index("l1_lo") + 1]


def _family_pose_checks() -> str:
    text = _template(FAMILY_POSE_TEMPLATE, FAMILY_POSE_MARKER)
    for name in _SLOT.findall(text):
        if name not in _SHARED_SLOTS:
            raise ValueError(
                f"{FAMILY_POSE_TEMPLATE.name}: S.{name} is no slot every machine shares"
            )
    codes = template_reason_codes(text)
    if any(REASON_CODES.get(k) != v for k, v in codes.items()):
        raise ValueError(
            f"{FAMILY_POSE_TEMPLATE.name}: reason codes {codes} are not those of REASON_CODES "
            f"{REASON_CODES} of derive/codegen/description.py"
        )
    return pose_check_text(text)


#: {name: (template file, its text)} of the helpers a module can name.
HELPERS = {
    "pose_checks": (POSE_TEMPLATE, _pose_checks),
    "pose_column_pass": (
        POSE_TEMPLATE,
        lambda: pose_check_text(_template(POSE_TEMPLATE, POSE_COLUMN_MARKER)),
    ),
    "vector_programs": (PROGRAMS_TEMPLATE, lambda: _template(PROGRAMS_TEMPLATE, PROGRAMS_MARKER)),
    "family_pose_column_pass": (FAMILY_POSE_TEMPLATE, _family_pose_checks),
}


def helpers(names) -> tuple[str, tuple]:
    """(the text of the helpers ``names``, in order, the names of their template files)."""
    text = "\n\n".join(HELPERS[n][1]() for n in names)
    templates = tuple(dict.fromkeys(template_name(HELPERS[n][0]) for n in names))
    return text, templates


def _sample2(finish, strategy):
    """The call of the template's ``_sample2`` on the redundancy chain's quantities."""
    setup = [
        "    inv_lim = (1.0 / lim[0], 1.0 / lim[1], 1.0 / lim[2], 1.0 / lim[3], 1.0 / lim[4])",
        "    wts_t = (wts[0], wts[1], wts[2], wts[3], wts[4])",
    ]
    call = (
        "v0, v1, v2, v3, v4, da, s, mg = _sample2(({tau_mn}), ({P}), {a0}, {b}, inv_lim, "
        f"wts_t, {strategy})"
    )
    return setup, call


#: The per-sample programs a :class:`~derive.codegen.catalog.Finish` can name.
PROGRAMS = {"sample2": _sample2}


def finish_text(finish):
    """``finish`` with the text of its program's setup and call (itself if it has the text)."""
    if finish is None or not finish.program:
        return finish
    name, option = finish.program
    setup, call = PROGRAMS[name](finish, option)
    return dataclasses.replace(finish, setup=setup, call=call)
