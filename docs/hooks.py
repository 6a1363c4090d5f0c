"""MkDocs hooks: pages made from the repository's own files at build time, so that the site and
the repository never hold two copies of a text.

- ``index.md`` from ``README.md`` (its links into ``docs/`` made relative to the site),
- ``theory.md`` from ``MODEL.md``,
- ``audit.md`` from ``generated/AUDIT.md`` (the paper audit, emitted by ``make generate``).
"""

from __future__ import annotations

import re
from pathlib import Path

from mkdocs.structure.files import File

ROOT = Path(__file__).resolve().parent.parent

#: Site page -> (repository file, title when the file has none).
PAGES = {
    "index.md": "README.md",
    "theory.md": "MODEL.md",
    "audit.md": "generated/AUDIT.md",
}

#: Repository links that are site pages.
LINKS = {"MODEL.md": "theory.md", "generated/AUDIT.md": "audit.md", "README.md": "index.md"}


def _site_links(text: str, page: str) -> str:
    """Links of ``page`` (a site page at the top of the site) to ``docs/...`` and to the files
    that are site pages, rewritten to the site's pages."""

    def repl(m):
        label, target = m.group(1), m.group(2)
        path, _, anchor = target.partition("#")
        if path.startswith("docs/"):
            path = path[len("docs/") :]
        path = LINKS.get(path, path)
        return f"[{label}]({path}{'#' + anchor if anchor else ''})"

    return re.sub(r"\[([^\]]+)\]\(([^)\s]+)\)", repl, text)


def on_files(files, config):
    for page, source in PAGES.items():
        text = (ROOT / source).read_text(encoding="utf-8")
        files.append(File.generated(config, page, content=_site_links(text, page)))
    return files
