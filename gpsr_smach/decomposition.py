"""The decomposition data: how each action_type splits into subtasks, by its params.

Loaded from ``decomposition.yaml`` next to this module (the thesis's decompositions and
those of the action types the interpreter added); `Decomposition.variant_for` picks the
variant for a task from the number and the kind of its params.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from gpsr_smach.errors import DecompositionError

DEFAULT_PATH = Path(__file__).with_name("decomposition.yaml")

#: Param words that name a person without naming anyone in particular.
PERSON_WORDS = frozenset({"man", "man_call", "person", "woman", "operator", "me"})
COMMAND_POSITION = "current_loc"

KindOf = Callable[[str], str]
"""A param word -> its kind: person, object, place, current_loc or other."""


@dataclass(frozen=True)
class Subtask:
    """One step of a decomposition: a thesis subtask name and its args ($N resolved)."""

    name: str
    args: tuple[str | None, ...] = ()
    only_if: str | None = None

    def arg(self, i: int) -> str | None:
        return self.args[i] if i < len(self.args) else None


@dataclass(frozen=True)
class Variant:
    """The subtasks of one action_type for params of a given count / first kind."""

    action_type: str
    counts: tuple[int, ...] | None
    first: str | None
    subtasks: tuple[Subtask, ...]
    requires: Mapping[str, Any] = field(default_factory=dict)

    def matches(self, params: Sequence[str], kind_of: KindOf) -> bool:
        if self.counts is not None and len(params) not in self.counts:
            return False
        if self.first is not None and (not params or kind_of(params[0]) != self.first):
            return False
        return True

    def bind(self, params: Sequence[str]) -> tuple[list[Subtask], dict[str, Any]]:
        """The subtasks and preconditions with $N replaced by the task's params."""
        def value(arg: Any) -> Any:
            if isinstance(arg, str) and arg.startswith("$") and arg[1:].isdigit():
                i = int(arg[1:]) - 1
                return params[i] if 0 <= i < len(params) else None
            return arg
        subtasks = [Subtask(s.name, tuple(value(a) for a in s.args), s.only_if) for s in self.subtasks]
        requires = {k: value(v) for k, v in self.requires.items()}
        return subtasks, requires


@dataclass(frozen=True)
class Decomposition:
    """All variants, by action_type."""

    variants: Mapping[str, tuple[Variant, ...]]
    source: str = ""

    @classmethod
    def load(cls, path: str | Path | None = None) -> Decomposition:
        where = Path(path) if path is not None else DEFAULT_PATH
        try:
            data = yaml.safe_load(where.read_text(encoding="utf-8"))
        except (OSError, yaml.YAMLError) as exc:
            raise DecompositionError(f"{where}: {exc}") from None
        return cls.parse(data, str(where))

    @classmethod
    def parse(cls, data: Any, source: str = "") -> Decomposition:
        if not isinstance(data, dict):
            raise DecompositionError(f"{source}: a mapping of action_type -> variants expected")
        variants: dict[str, tuple[Variant, ...]] = {}
        for action_type, entries in data.items():
            if not isinstance(entries, list) or not entries:
                raise DecompositionError(f"{source}: {action_type}: a list of variants expected")
            variants[str(action_type)] = tuple(
                _variant(str(action_type), i, e, source) for i, e in enumerate(entries, 1))
        return cls(variants, source)

    @property
    def action_types(self) -> tuple[str, ...]:
        return tuple(self.variants)

    def variant_for(self, action_type: str, params: Sequence[str], kind_of: KindOf) -> Variant | None:
        for variant in self.variants.get(action_type, ()):
            if variant.matches(params, kind_of):
                return variant
        return None


def _variant(action_type: str, index: int, entry: Any, source: str) -> Variant:
    where = f"{source}: {action_type} variant {index}"
    if not isinstance(entry, dict) or not isinstance(entry.get("subtasks"), list):
        raise DecompositionError(f"{where}: needs `subtasks:` (a list)")
    when = entry.get("when") or {}
    if not isinstance(when, dict):
        raise DecompositionError(f"{where}: `when` must be a mapping")
    count = when.get("count")
    counts = None if count is None else tuple(count if isinstance(count, list) else [count])
    if counts is not None and not all(isinstance(c, int) for c in counts):
        raise DecompositionError(f"{where}: `count` must be an integer or a list of integers")
    subtasks = []
    for raw in entry["subtasks"]:
        only_if = None
        if isinstance(raw, dict):
            only_if = raw.get("only_if")
            raw = raw.get("subtask")
        if not isinstance(raw, list) or not raw or not isinstance(raw[0], str):
            raise DecompositionError(f"{where}: a subtask is [name, args...], got {raw!r}")
        subtasks.append(Subtask(raw[0], tuple(None if a is None else str(a) for a in raw[1:]), only_if))
    requires = entry.get("requires") or {}
    if not isinstance(requires, dict):
        raise DecompositionError(f"{where}: `requires` must be a mapping")
    first = when.get("first")
    return Variant(action_type, counts, None if first is None else str(first), tuple(subtasks), dict(requires))
