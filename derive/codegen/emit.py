"""Writes the kernels of :mod:`derive.codegen.catalog` into ``generated/``, with the digest of
the derivation's sources in ``generated/__init__.py``.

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

from .catalog import kernels
from .render import INIT, count_ops, render_module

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


def main(argv=None, log=print) -> dict:
    """``main([OUTDIR])``: write the kernel modules and ``__init__.py``; return {file: lines}."""
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0] if argv else "generated")
    out.mkdir(parents=True, exist_ok=True)
    (out / "__init__.py").write_text(INIT.replace("{digest}", derivation_digest()))
    written = {}
    for fname, (title, eqs, ks, *helpers) in kernels().items():
        text = render_module(title, eqs, ks, *helpers)
        (out / fname).write_text(text)
        written[fname] = text.count("\n")
        log(f"wrote {out / fname}: " + ", ".join(f"{k.name} ({count_ops(k)} ops)" for k in ks))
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
