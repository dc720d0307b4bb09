"""The decomposition data: how each action_type splits into subtasks, by its params.

Built from the action catalogue (``interpretation/actions/``: each record's
``decomposition`` holds the thesis's decompositions, the variants it forgot and those of
the action types the interpreter added); `Decomposition.variant_for` picks the variant for
a task from the number and the kind of its params. `Subtask` and `Variant` are the
catalogue's, named here too for the executor's modules.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path

from gpsr_smach.errors import DecompositionError
from interpretation.actions import (
    COMMAND_POSITION,
    PERSON_WORDS,
    Catalogue,
    CatalogueError,
    KindOf,
    Subtask,
    Variant,
    default_catalogue,
    load_catalogue,
)

__all__ = ["COMMAND_POSITION", "PERSON_WORDS", "Decomposition", "KindOf", "Subtask", "Variant"]


@dataclass(frozen=True)
class Decomposition:
    """All variants, by action_type, and the catalogue they come from."""

    variants: Mapping[str, tuple[Variant, ...]]
    source: str = ""
    catalogue: Catalogue = field(default_factory=default_catalogue)

    @classmethod
    def from_catalogue(cls, catalogue: Catalogue | None = None) -> Decomposition:
        cat = catalogue or default_catalogue()
        return cls({r.name: r.variants for r in cat}, str(cat.directory), cat)

    @classmethod
    def load(cls, directory: str | Path | None = None) -> Decomposition:
        """From a catalogue folder (default: the shipped one); `DecompositionError` for a bad record."""
        if directory is None:
            return cls.from_catalogue()
        try:
            return cls.from_catalogue(load_catalogue(directory))
        except CatalogueError as exc:
            raise DecompositionError(str(exc)) from None

    @property
    def action_types(self) -> tuple[str, ...]:
        return tuple(self.variants)

    def variant_for(self, action_type: str, params: Sequence[str], kind_of: KindOf) -> Variant | None:
        for variant in self.variants.get(action_type, ()):
            if variant.matches(params, kind_of):
                return variant
        return None
