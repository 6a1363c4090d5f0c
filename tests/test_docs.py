"""The documentation site builds from the repository, offline and with warnings as errors, and
holds what a user browses for: every guide page, the theory, the audit, the gallery's figures
and the API reference from the docstrings.

Truths: MkDocs' own build (``mkdocs build --strict``) and the files it writes.
"""

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
MKDOCS = Path(sys.executable).with_name("mkdocs")


@pytest.fixture(scope="module")
def site(tmp_path_factory):
    if not MKDOCS.exists():
        pytest.skip("mkdocs is not installed (pip install -e '.[docs]')")
    out = tmp_path_factory.mktemp("site")
    r = subprocess.run(
        [str(MKDOCS), "build", "--strict", "--site-dir", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=600,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    return out


def test_the_site_builds_strictly_with_every_page(site):
    nav = re.findall(r":\s*([\w/\-]+)\.md\s*$", (ROOT / "mkdocs.yml").read_text(), re.M)
    assert len(nav) >= 14
    for page in nav:
        html = site / ("index.html" if page == "index" else f"{page}/index.html")
        assert html.is_file(), page


def test_the_site_holds_the_theory_the_audit_the_gallery_and_the_api(site):
    theory = (site / "theory" / "index.html").read_text()
    assert "A family of machines" in theory  # MODEL.md's own section, not a copy
    audit = (site / "audit" / "index.html").read_text()
    assert "Eq. 30" in audit
    gallery = (site / "gallery" / "index.html").read_text()
    images = re.findall(r'<img[^>]+src="\.\./(figures/[\w.]+\.png)"', gallery)
    assert len(images) >= 13 and all((site / img).is_file() for img in images)
    api = (site / "api" / "index.html").read_text()
    for name in ("actuator_forces", "workspace_map", "SimulationResult", "MachineError"):
        assert name in api, name
    home = (site / "index.html").read_text()
    assert 'href="guide/kinematics-dynamics/"' in home  # the README's links, made the site's


def test_the_readme_is_a_newcomers_page():
    lines = (ROOT / "README.md").read_text().splitlines()
    assert len(lines) <= 300, len(lines)
    heads = [ln for ln in lines if ln.startswith("## ")]
    for want in ("## Set up and run", "## Installing", "## Documentation", "## Layout"):
        assert want in heads, want
