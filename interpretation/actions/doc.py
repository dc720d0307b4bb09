"""``interpretation/ACTION_TYPES.md``'s table, generated from the records.

The page's prose (the conventions the executor relies on) is written by hand; the table
between the two ``action-types`` markers is `action_types_table`'s. ``python -m
interpretation.actions`` rewrites it; a test checks that the page equals it.
"""

from __future__ import annotations

from pathlib import Path

from .catalogue import Catalogue, default_catalogue

DOC_PATH = Path(__file__).resolve().parent.parent / "ACTION_TYPES.md"
BEGIN = "<!-- action-types: generated from interpretation/actions/*.yaml by `python -m interpretation.actions` -->"
END = "<!-- /action-types -->"


def action_types_table(catalogue: Catalogue | None = None) -> str:
    """One row per form of every record, in file order."""
    rows = ["| action_type | params | meaning | from |", "|---|---|---|---|"]
    for record in catalogue or default_catalogue():
        for form in record.forms:
            params = " / ".join(f"`{p.strip()}`" for p in form.params.split(" / "))
            rows.append(f"| `{record.name}` | {params} | {form.meaning} | {record.origin} |")
    return "\n".join(rows)


def with_table(page: str, catalogue: Catalogue | None = None) -> str:
    """The page with the generated table between its markers (ValueError when they are missing)."""
    start, end = page.find(BEGIN), page.find(END)
    if start < 0 or end < start:
        raise ValueError(f"the page has no {BEGIN!r} ... {END!r} markers")
    return page[:start + len(BEGIN)] + "\n" + action_types_table(catalogue) + "\n" + page[end:]
