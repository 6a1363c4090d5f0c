"""Execute every notebook of ``notebooks/`` (jupytext percent scripts); a failing cell fails.

The scripts are converted with jupytext and run by nbclient (the engine nbmake uses) in a
temporary folder, with ``PKMFLEX_ROOT`` pointing at the repository. Run as a script,
``python tests/test_notebooks.py OUTDIR`` renders the executed notebooks into OUTDIR
(``make notebooks``).
"""
import os
import sys
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted((ROOT / "notebooks").glob("[0-9][0-9]_*.py"))


def execute(script: Path, out_dir: Path, timeout: int = 600) -> Path:
    """Convert ``script`` to .ipynb in ``out_dir``, execute it there, write it; return its path."""
    import jupytext
    import nbformat
    from nbclient import NotebookClient

    os.environ["PKMFLEX_ROOT"] = str(ROOT)
    os.environ.setdefault("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    nb = jupytext.read(script)
    NotebookClient(nb, timeout=timeout, kernel_name="python3",
                   resources={"metadata": {"path": str(out_dir)}}).execute()
    out = out_dir / (script.stem + ".ipynb")
    nbformat.write(nb, out)
    return out


@pytest.mark.parametrize("script", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_executes(script, tmp_path):
    assert execute(script, tmp_path).exists()


def test_all_parts_have_a_notebook():
    assert [p.stem[:2] for p in NOTEBOOKS] == ["01", "02", "03", "04", "05"]


if __name__ == "__main__":
    target = Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "notebooks").resolve()
    target.mkdir(parents=True, exist_ok=True)
    for nb_script in NOTEBOOKS:
        t0 = time.perf_counter()
        path = execute(nb_script, target)
        print(f"wrote {path} ({time.perf_counter() - t0:.1f} s)")
