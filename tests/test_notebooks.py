"""Execute every notebook of ``notebooks/`` (jupytext percent scripts); a failing cell fails.

The scripts are converted with jupytext and run by nbclient (the engine nbmake uses) with the
repository root as the kernel's working directory, so they import ``derive`` and
``notebooks.auditview`` as they are, without changing ``sys.path``. Run as a script,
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
    """Convert ``script`` to .ipynb, execute it in the repository root, write it into ``out_dir``;
    return its path."""
    import jupytext
    import nbformat
    from nbclient import NotebookClient

    os.environ.setdefault("MPLBACKEND", "module://matplotlib_inline.backend_inline")
    nb = jupytext.read(script)
    NotebookClient(
        nb, timeout=timeout, kernel_name="python3", resources={"metadata": {"path": str(ROOT)}}
    ).execute()
    out = out_dir / (script.stem + ".ipynb")
    nbformat.write(nb, out)
    return out


@pytest.mark.parametrize("script", NOTEBOOKS, ids=[p.stem for p in NOTEBOOKS])
def test_notebook_executes(script, tmp_path):
    assert execute(script, tmp_path).exists()


def test_all_parts_have_a_notebook():
    assert [p.stem[:2] for p in NOTEBOOKS] == ["01", "02", "03", "04", "05", "06", "07"]


def test_notebooks_leave_sys_path_alone():
    """They import derive and notebooks.auditview from the working directory."""
    for path in [*NOTEBOOKS, ROOT / "notebooks" / "auditview.py"]:
        assert "sys.path" not in path.read_text(), path.name


if __name__ == "__main__":
    target = Path(sys.argv[1] if len(sys.argv) > 1 else ROOT / "notebooks").resolve()
    target.mkdir(parents=True, exist_ok=True)
    for nb_script in NOTEBOOKS:
        t0 = time.perf_counter()
        path = execute(nb_script, target)
        print(f"wrote {path} ({time.perf_counter() - t0:.1f} s)")
