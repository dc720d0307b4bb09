"""An arena's words in the data files the official RoboCup@Home command generator reads
(RoboCupAtHome/CommandGenerator since 2024), so its commands can be drawn in any arena of ours.

The generator reads four markdown tables from a data folder: ``names/names.md`` (one name a
row), ``maps/room_names.md`` (one room a row), ``maps/location_names.md`` (number, location,
category; a placement is marked ``(p)``) and ``objects/objects.md`` (one ``# Class plural
(singular)`` section per category, one object a row, words joined by ``_``). Facts of that
format; this writer is ours. ``python -m interpretation.generate --write-cmdgen-data DIR``.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from ..vocabulary import display


def cmdgen_files(arena: Any) -> dict[str, str]:
    """The four files' paths (relative) and texts."""
    names = ["| Names |", "|-------|"] + [f"| {display(n).title()} |" for n in sorted(arena.people)]
    rooms = ["| Room names |", "|------------|"] + [f"| {display(r)} |" for r in sorted(arena.rooms)]
    locations = ["| Location ID | Name | Category |", "|---|---|---|"]
    for i, (name, loc) in enumerate(sorted(arena.locations.items()), start=1):
        mark = " (p)" if loc.is_placement else ""
        category = display(getattr(loc, "category", None) or "")
        locations.append(f"| {i} | {display(name)}{mark} | {category} |")
    objects: list[str] = []
    for cat, spec in sorted(arena.categories.items()):
        objects += [f"# Class {spec.plural} ({spec.singular})", "",
                    "| Objectname |", "|------------|"]
        objects += [f"| {o} |" for o, obj in sorted(arena.objects.items()) if obj.category == cat]
        objects.append("")
    return {
        "names/names.md": "\n".join(names) + "\n",
        "maps/room_names.md": "\n".join(rooms) + "\n",
        "maps/location_names.md": "\n".join(locations) + "\n",
        "objects/objects.md": "\n".join(objects) + "\n",
    }


def write_cmdgen_data(arena: Any, folder: Path | str) -> list[Path]:
    """Write the four files under ``folder``; the paths written."""
    out = []
    for relative, text in cmdgen_files(arena).items():
        path = Path(folder) / relative
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        out.append(path)
    return out
