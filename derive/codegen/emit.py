"""Writes the kernels of :mod:`derive.codegen.catalog` into ``generated/``, with the digest of
the derivation's sources in ``generated/__init__.py`` and the machine description
(:mod:`derive.codegen.description`) in ``generated/machine.py``, all in the text of the backend
:data:`BACKEND` (``derive/codegen/backends/numba/``).

``python -m derive.codegen.emit OUTDIR`` writes the kernels alone; ``python -m derive OUTDIR``
(``make generate``) also runs the paper audit. The output is byte-identical run to run and for
every ``PYTHONHASHSEED`` (SymPy pinned, symbol sets ordered before printing).
"""

from __future__ import annotations

import difflib
import hashlib
import re
import sys
from pathlib import Path

from ..model.layout import PAPER
from . import description
from .backends import numba as BACKEND
from .catalog import family_layouts, kernels
from .cse import count_ops

#: The folder whose sources the digest covers: derive/.
DERIVE = Path(__file__).resolve().parents[1]

_DIGEST_LINE = re.compile(r'^DERIVATION_SHA256 = "[0-9a-f]{64}"$', re.M)


def derivation_digest(root: Path = DERIVE) -> str:
    """SHA-256 over every ``*.py`` below ``root`` (relative path and content, sorted by path)."""
    h = hashlib.sha256()
    files = sorted(
        (p.relative_to(root).as_posix(), p)
        for p in root.rglob("*.py")
        if "__pycache__" not in p.parts
    )
    for rel, path in files:
        h.update(rel.encode() + b"\0" + path.read_bytes() + b"\0")
    return h.hexdigest()


def _write_package(out: Path, layout, package: str, digest: str, log) -> dict:
    """Write the kernels of ``layout``'s machine, ``__init__.py`` and ``machine.py`` into
    ``out`` (installed as ``package``); return {kernel module: lines}."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "__init__.py").write_text(BACKEND.render_init(digest, package))
    modules = kernels(layout)
    written = {}
    for fname, module in modules.items():
        text = BACKEND.render_module(module)
        (out / fname).write_text(text)
        written[str(out / fname)] = text.count("\n")
        log(
            f"wrote {out / fname}: "
            + ", ".join(f"{k.name} ({count_ops(k)} ops)" for k in module.kernels)
        )
    desc = description.describe(modules, layout)
    notes = {"POSE_LIMITS": description.pose_limit_docs(desc["STRUTS"])}
    (out / "machine.py").write_text(BACKEND.render_machine(desc, description.DOCS, notes))
    log(f"wrote {out / 'machine.py'}: {len(desc['KERNELS'])} kernels described")
    return written


def quiet(*_):
    """A log that says nothing (picklable, for the worker processes)."""


def main(argv=None, log=print, pool=None) -> dict:
    """``main([OUTDIR])``: write the paper's machine's kernel modules, ``__init__.py`` and
    ``machine.py`` into OUTDIR, and those of the family's machines into
    ``OUTDIR/family/struts<n>/``; return {kernel module: lines}. ``pool``: an executor the
    family's packages are derived in, each on its own (independent derivations, the same files
    whatever the order); ``log`` must then be picklable (``print`` or :func:`quiet`)."""
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0] if argv else "generated")
    digest = derivation_digest()
    family = out / "family"
    family.mkdir(parents=True, exist_ok=True)
    (family / "__init__.py").write_text(BACKEND.render_family_init())
    jobs = [
        (family / layout.name, layout, f"pkmflex.generated.family.{layout.name}", digest, log)
        for layout in reversed(family_layouts())  # the largest first: the pool ends sooner
    ]
    futures = [pool.submit(_write_package, *job) for job in jobs] if pool else []
    written = _write_package(out, PAPER, "pkmflex.generated", digest, log)
    for done in futures if pool else (_write_package(*job) for job in jobs):
        written |= done.result() if pool else done
    return written


def differences(committed: Path, fresh: Path) -> list[str]:
    """How ``committed`` differs from a fresh emission ``fresh`` (``__pycache__`` ignored).

    An empty list if they are identical; a single explanatory line if only the derivation
    digest differs (derive/ changed but no emitted file did); otherwise unified diffs and the
    names of missing or extra files.
    """

    def files(root):
        return {
            p.relative_to(root).as_posix()
            for p in root.rglob("*")
            if p.is_file() and "__pycache__" not in p.parts
        }

    old, new = files(committed), files(fresh)
    lines = [f"only in {committed}: {f}" for f in sorted(old - new)]
    lines += [f"missing from {committed}: {f}" for f in sorted(new - old)]
    changed = [
        f for f in sorted(old & new) if (committed / f).read_bytes() != (fresh / f).read_bytes()
    ]
    if not lines and changed == ["__init__.py"]:
        a, b = ((d / "__init__.py").read_text() for d in (committed, fresh))
        if _DIGEST_LINE.sub("", a) == _DIGEST_LINE.sub("", b):
            return [
                "derive/ changed but the emitted kernels did not: run `make generate` to "
                "record the new digest"
            ]
    for f in changed:
        a = (committed / f).read_text().splitlines(keepends=True)
        b = (fresh / f).read_text().splitlines(keepends=True)
        lines += [
            ln.rstrip("\n")
            for ln in difflib.unified_diff(a, b, f"{committed.name}/{f}", f"emitted/{f}")
        ]
    return lines


if __name__ == "__main__":
    main()
