"""The action catalogue: one record per action_type (``interpretation/actions/<name>.yaml``).

See `catalogue` for the records and ``README.md`` here for their format. Everything that
needs to know about an action type (the interpreter's paraphrase and generator, the
compiler, the explanations, the evaluation) reads it from here; no other module names one.
"""

from __future__ import annotations

from .catalogue import (
    ACTIONS_DIR,
    MEETING_ROLES,
    ONLY_IF,
    SHARED_ROLES,
    STYLES,
    ActionType,
    Catalogue,
    CatalogueError,
    Evaluation,
    Form,
    KindOf,
    Phrase,
    Ref,
    Role,
    StagingRule,
    Subtask,
    Variant,
    When,
    WordStyle,
    action_for,
    default_catalogue,
    first_phrase,
    load_catalogue,
    load_record,
    parse_record,
)
from .kinds import COMMAND_POSITION, EXIT, PERSON_WORDS, Marker, is_marker, param_kinds, word_kinds

__all__ = [
    "ACTIONS_DIR", "STYLES", "ActionType", "Catalogue", "CatalogueError", "Evaluation", "Form", "KindOf", "MEETING_ROLES", "ONLY_IF",
    "Phrase", "Ref", "Role", "SHARED_ROLES", "StagingRule", "Subtask", "Variant", "When", "WordStyle", "action_for",
    "default_catalogue", "first_phrase", "load_catalogue", "load_record", "parse_record",
    "COMMAND_POSITION", "EXIT", "PERSON_WORDS", "Marker", "is_marker", "param_kinds", "word_kinds",
]
