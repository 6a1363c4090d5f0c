"""``python -m derive OUTDIR``: emit every kernel and the paper audit into OUTDIR."""
import sys
import time
from pathlib import Path

from . import audit, emit


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    out = Path(argv[0] if argv else "generated")
    t0 = time.perf_counter()
    emit.main([str(out)])
    audit.main([str(out)])
    print(f"generated {out} in {time.perf_counter() - t0:.1f} s")


if __name__ == "__main__":
    main()
