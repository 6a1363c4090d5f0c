"""Show the paper audit (generated/paper_audit.json) in a notebook: printed, corrected and
derived forms of an equation side by side, and a table of verdicts."""

import json
from pathlib import Path

from IPython.display import Markdown, Math, display

#: The audit the notebooks show: generated/paper_audit.json of this repository.
AUDIT_FILE = Path(__file__).resolve().parents[1] / "generated" / "paper_audit.json"


def load() -> dict:
    """The audit's entries by equation number (str)."""
    return json.loads(AUDIT_FILE.read_text())["equations"]


def show(audit, numbers):
    """Printed and derived forms of the given equations, with the audit's verdict."""
    for k in numbers:
        e = audit[str(k)]
        built = " (holds by construction)" if e.get("by_construction") else ""
        display(
            Markdown(
                f"**Eq. {k}** ({e['quantity']}): **{e['status']}**{built}"
                + (
                    ""
                    if e["max_abs_diff"] in (None, 0.0)
                    else f", largest difference {e['max_abs_diff']:g}"
                )
            )
        )
        display(Markdown("printed:"), Math(e["printed"]))
        if e["corrected"]:
            display(Markdown("corrected:"), Math(e["corrected"]))
        display(Markdown("derived:"), Math(e["derived"]))
        if e["note"]:
            display(Markdown(f"> {e['note']}"))
        if e.get("by_construction"):
            display(Markdown(f"> By construction: {e['by_construction_reason']}"))


def verdicts(audit, numbers):
    """A table of the verdicts of the given equations."""
    rows = ["| Eq. | quantity | verdict | max abs diff |", "|---:|---|---|---:|"]
    for k in numbers:
        e = audit[str(k)]
        d = "" if e["max_abs_diff"] is None else f"{e['max_abs_diff']:g}"
        built = " (by construction)" if e.get("by_construction") else ""
        rows.append(f"| {k} | {e['quantity']} | {e['status']}{built} | {d} |")
    display(Markdown("\n".join(rows)))
