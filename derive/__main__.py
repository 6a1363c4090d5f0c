"""``python -m derive OUTDIR``: emit every kernel and the paper audit into OUTDIR.

``python -m derive --check DIR`` emits into a temporary folder (removed afterwards, whatever
happens) and compares it with DIR: exit status 0 if DIR is up to date, 1 otherwise, with the
difference printed (``make check-generated``).
"""

import os
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

from .audit import compare
from .codegen import emit


def _audit(out: Path, log) -> dict:
    """The paper audit into ``out`` (in a worker process: ``compare.main`` looked up there)."""
    return compare.main([str(out)], log=log)


def generate(out: Path, log=print) -> str:
    """Write the kernels and the audit into ``out``; return a one-sentence summary.

    The paper audit and the family's packages are derived in worker processes beside the
    paper's kernels (independent derivations: the same files in any order)."""
    t0 = time.perf_counter()
    with ProcessPoolExecutor(max_workers=os.cpu_count() or 1) as pool:
        audit = pool.submit(_audit, out, log)
        written = emit.main([str(out)], log=log, pool=pool)
        result = audit.result()
    c = result["meta"]["counts"]
    return (
        f"Re-derived the model and wrote {len(written)} kernel modules "
        f"({sum(written.values())} lines) and the paper audit into {out}/ in "
        f"{time.perf_counter() - t0:.1f} s: of Eqs. 1-50, {c['match']} match the paper, "
        f"{c['erratum']} are errata, {c['convention']} agree after a stated convention and "
        f"{c['not-checkable']} could not be checked. `git diff {out}/` shows what changed."
    )


def check(target: Path) -> int:
    """0 if ``target`` holds what the derivation emits now, else 1 (the difference printed)."""
    with tempfile.TemporaryDirectory(prefix="pkmflex-gen-") as tmp:
        generate(Path(tmp), log=emit.quiet)
        diff = emit.differences(target, Path(tmp))
    if not diff:
        print(f"{target}/ is up to date")
        return 0
    print("\n".join(diff))
    if len(diff) > 1:
        print(f"{target}/ differs from what derive/ emits: run `make generate`")
    return 1


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if argv[:1] == ["--check"]:
        return check(Path(argv[1] if len(argv) > 1 else "generated"))
    print(generate(Path(argv[0] if argv else "generated")))
    return 0


if __name__ == "__main__":
    sys.exit(main())
