"""The Python examples of the README and of the documentation's pages run as written, in the
order a reader meets them (the README, then the pages of ``mkdocs.yml``'s navigation), in one
namespace: a page continues the tour of the pages before it."""

import re
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
README = ROOT / "README.md"


def pages():
    """The README and the documentation's Markdown pages, in the navigation's order."""
    nav = re.findall(r":\s*([\w/\-]+\.md)\s*$", (ROOT / "mkdocs.yml").read_text(), re.M)
    return [README] + [ROOT / "docs" / p for p in nav if (ROOT / "docs" / p).is_file()]


def test_readme_and_documentation_python_examples_run(tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)  # the examples write files
    namespace = {}
    ran = 0
    for page in pages():
        for code in re.findall(r"```python\n(.*?)```", page.read_text(), re.S):
            exec(compile(code, str(page), "exec"), namespace)
            ran += 1
    assert ran >= 10
    assert namespace["pay"].fx_max.shape == (1001,)  # the README's run along the path
    assert (tmp_path / "one.csv").is_file()
