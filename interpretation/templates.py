"""Templates (thesis figure 3-3): expected syntax, scoring and conceptual dependency.

The templates are data (``data/templates.yaml``, documented there). This
module reads them and scores one clause against one template: slots are
matched in order to the clause's tokens, implicit arguments come from the
context earlier clauses left, and the conceptual dependency's ``-Slot-``
references become the task params.
"""

from __future__ import annotations

import functools
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from world_model import yamlfile

from .tokens import Token
from .vocabulary import DATA_DIR

TEMPLATES_PATH = DATA_DIR / "templates.yaml"

DEFAULT_WEIGHTS = {"vrb": 1.0, "noun": 1.0, "pron": 1.0, "prep": 0.5, "context": 1.0}


class TemplateError(ValueError):
    """A templates file that does not have the documented form."""


@dataclass(frozen=True, slots=True)
class Slot:
    """One param of a template: what token it expects and where else its value may come from."""

    name: str
    syntax: str
    verbs: frozenset[str] = frozenset()
    types: frozenset[str] = frozenset()
    words: frozenset[str] = frozenset()
    not_words: frozenset[str] = frozenset()
    optional: bool = False
    context: str | None = None
    refers: str | None = None
    says: str = ""
    missing: str = ""
    weight: float = 1.0
    described: bool | None = None  # True: only a described person; False: never one

    def accepts(self, tok: Token) -> bool:
        """Whether a token can fill this slot."""
        if tok.tag != self.syntax:
            return False
        if self.described is not None and bool(tok.attrs) != self.described:
            return False
        if self.verbs and not (self.verbs & tok.verbs):
            return False
        if self.types and not (self.types & tok.types):
            return False
        if self.words and tok.word not in self.words:
            return False
        return tok.word not in self.not_words

    def accepts_context(self, value: ContextValue) -> bool:
        """Whether an earlier clause's value can fill this slot."""
        if self.types and value.types and not (self.types & value.types):
            return False
        return value.word not in self.not_words


@dataclass(frozen=True, slots=True)
class ContextValue:
    """What an earlier clause provided: a keyword, its noun types, and which clause."""

    word: str
    types: frozenset[str]
    clause: int


@dataclass(frozen=True)
class Template:
    """One template: its slots, its conceptual dependency and what it provides."""

    name: str
    description: str
    params: tuple[Slot, ...]
    conceptual_dependency: tuple[tuple[str, tuple[str, ...]], ...]
    provides: tuple[tuple[str, str], ...] = ()
    absorbable: bool = False
    verb_classes: frozenset[str] = frozenset()
    structure: Any = None  # the 2024 structure name (or a map, see templates.yaml) ...
    follow_up: Any = None  # ... and the follow-up name it is after an earlier clause
    joins: str | None = None

    def tasks(self, bindings: Mapping[str, str], attrs: Mapping[str, tuple[str, ...]] | None = None,
              ) -> list[tuple[str, tuple[str, ...]]] | None:
        """The conceptual dependency with its slots filled; None if a required one is empty.
        ``-Slot+-`` is the description the slot's token carries (none: nothing)."""
        out = []
        for action_type, params in self._compiled:
            values: list[str] = []
            for kind, ref in params:
                if kind == _LITERAL:
                    values.append(ref)
                elif kind == _DESCRIPTION:
                    if attrs:
                        values.extend(attrs.get(ref, ()))
                else:
                    value = bindings.get(ref)
                    if value is None:
                        if kind == _OPTIONAL:
                            continue
                        return None
                    values.append(value)
            out.append((action_type, tuple(values)))
        return out

    @functools.cached_property
    def referring(self) -> tuple[Slot, ...]:
        """The slots a pronoun fills ("it", "them"), standing for an earlier clause's value."""
        return tuple(slot for slot in self.params if slot.refers)

    @functools.cached_property
    def referring_names(self) -> frozenset[str]:
        return frozenset(slot.name for slot in self.referring)

    @functools.cached_property
    def _compiled(self) -> tuple[tuple[str, tuple[tuple[int, str], ...]], ...]:
        """The conceptual dependency's params as (kind, slot or word), read once."""
        return tuple((action_type, tuple(_param_kind(p) for p in params))
                     for action_type, params in self.conceptual_dependency)


@dataclass
class Match:
    """How well a clause fits a template, and what it binds."""

    template: Template
    score: float
    weight: float
    bindings: dict[str, str]
    types: dict[str, frozenset[str]]
    context_used: list[ContextValue] = field(default_factory=list)
    attrs: dict[str, tuple[str, ...]] = field(default_factory=dict)
    unused: tuple[Token, ...] = ()  # named words (nouns) of the clause no slot took
    trace: tuple[tuple[str, int | str], ...] = ()  # how each slot was filled (see `rebind`)

    unused_at: tuple[int, ...] = ()  # where the unused named words are

    def tasks(self) -> list[tuple[str, tuple[str, ...]]] | None:
        """The template's tasks with this match's bindings."""
        return self.template.tasks(self.bindings, self.attrs)

    def structure(self, first: bool) -> str | None:
        """The 2024 structure (``first`` clause) or follow-up this match is, if it is one."""
        name = self.template.structure if first or self.template.follow_up is None \
            else self.template.follow_up
        if not isinstance(name, dict):  # a plain name (YAML gives a map as a dict)
            return None if name is None else str(name)
        said = {slot.name for slot in self.template.params
                if slot.syntax != "context" and slot.name in self.bindings}
        types = {t for slot in said for t in self.types.get(slot, ())}
        for key, value in name.items():
            if (key in said or key == "default" or key in types
                    or (key == "described" and self.attrs)
                    or (key == "clothes" and any(len(a) == 2 for a in self.attrs.values()))):
                return str(value)
        return None


@dataclass
class Miss:
    """A template the clause could not fill: the slot that stayed empty, how far it got."""

    template: Template
    slot: Slot
    weight: float
    bindings: dict[str, str]
    reason: str  # "missing" | "refers"


@dataclass(frozen=True)
class TemplateSet:
    """All templates with the scoring constants."""

    templates: tuple[Template, ...]
    threshold: float
    leftover_weight: dict[str, float]
    #: key -> keys that describe what it names (``person`` -> ``person_place``): a clause
    #: providing the key without them makes their earlier values stale
    tied: dict[str, tuple[str, ...]] = field(default_factory=dict)
    #: a param word -> the tasks a task list with it begins with (asking the operator)
    first: dict[str, tuple[tuple[str, tuple[str, ...]], ...]] = field(default_factory=dict)
    #: a reading of other tasks scoring within this much of the best makes a clause ambiguous
    ambiguity_margin: float = 0.1

    @classmethod
    def load(cls, path: Path | str = TEMPLATES_PATH) -> TemplateSet:
        """Read a templates file (the package's by default)."""
        with open(path, encoding="utf-8") as fh:
            data = yamlfile.safe_load(fh)
        if not isinstance(data, dict) or not isinstance(data.get("templates"), list):
            raise TemplateError(f"{path}: needs a 'templates' list")
        templates = tuple(_template(t, path) for t in data["templates"])
        return cls(
            templates=templates,
            threshold=float(data.get("threshold", 0.75)),
            leftover_weight={str(k): float(v) for k, v in data.get("leftover_weight", {}).items()},
            tied={str(k): tuple(str(v) for v in vs) for k, vs in (data.get("tied") or {}).items()},
            first={str(word): tuple((str(a), tuple(str(p) for p in ps)) for a, ps in tasks)
                   for word, tasks in (data.get("first") or {}).items()},
            ambiguity_margin=float(data.get("ambiguity_margin", 0.1)),
        )

    @property
    def slot_words(self) -> frozenset[str]:
        """Every word a template's slot asks for or refuses by word (a reading depends on
        these words, not on the arena's names: `tokens.reading_shape`)."""
        return frozenset(w for t in self.templates for slot in t.params
                         for w in slot.words | slot.not_words)

    def unknown_action_types(self, known: Iterable[str]) -> list[str]:
        """The action types the templates produce that are not ``known`` (the catalogue's)."""
        names = set(known)
        produced = {a for t in self.templates for a, _ in t.conceptual_dependency}
        produced |= {a for tasks in self.first.values() for a, _ in tasks}
        return sorted(produced - names)

    def ahead(self, pairs: Iterable[tuple[str, tuple[str, ...]]]) -> list[tuple[str, tuple[str, ...]]]:
        """The tasks a task list of these (action_type, params) begins with (``first``)."""
        said = {p for _, params in pairs for p in params}
        return [task for word, tasks in self.first.items() if word in said for task in tasks]

    def for_verbs(self, verb_classes: frozenset[str]) -> list[Template]:
        """The templates whose verb slot accepts one of these verb classes."""
        return [t for t in self.templates if not t.verb_classes or t.verb_classes & verb_classes]

    def match(self, template: Template, tokens: tuple[Token, ...],
              context: Mapping[str, ContextValue]) -> Match | Miss:
        """Score one clause against one template (greedy, slots in order)."""
        pos = 0
        n = len(tokens)
        used = [False] * n
        matched = 0.0
        bindings: dict[str, str] = {}
        types: dict[str, frozenset[str]] = {}
        attrs: dict[str, tuple[str, ...]] = {}
        context_used: list[ContextValue] = []
        trace: list[tuple[str, int | str]] = []  # per bound slot: a token's index or a context key
        for slot in template.params:
            if slot.syntax == "context":
                cv = context.get(slot.context or "")
                if cv is None or not slot.accepts_context(cv):
                    return Miss(template, slot, matched, bindings, "missing")
                bindings[slot.name] = cv.word
                types[slot.name] = cv.types
                context_used.append(cv)
                trace.append((slot.name, slot.context or ""))
                matched += slot.weight
                continue
            j = pos
            while j < n and not slot.accepts(tokens[j]):
                j += 1
            if j < n:
                tok = tokens[j]
                used[j] = True
                pos = j + 1
                matched += slot.weight
                if slot.refers:
                    cv = context.get(slot.refers)
                    if cv is None:
                        return Miss(template, slot, matched, bindings, "refers")
                    bindings[slot.name] = cv.word
                    types[slot.name] = cv.types
                    # a pronoun names what the earlier clause dealt with, it does not repeat
                    # that clause's task: it is not an implicit argument (nothing absorbed)
                    trace.append((slot.name, slot.refers))
                else:
                    bindings[slot.name] = tok.word
                    types[slot.name] = tok.types
                    if tok.attrs:
                        attrs[slot.name] = tok.attrs
                    trace.append((slot.name, j))
                continue
            if slot.context:
                cv = context.get(slot.context)
                if cv is not None and slot.accepts_context(cv):
                    bindings[slot.name] = cv.word
                    types[slot.name] = cv.types
                    context_used.append(cv)
                    trace.append((slot.name, slot.context))
                    matched += slot.weight
                    continue
            if slot.optional:
                continue
            return Miss(template, slot, matched, bindings, "missing")
        leftover = 0.0
        lw = self.leftover_weight
        unused: list[int] = []
        for k in range(n):
            if not used[k]:
                leftover += lw.get(tokens[k].tag, 1.0)
                if tokens[k].tag == "noun":
                    unused.append(k)
        total = matched + leftover
        score = matched / total if total > 0 else 0.0
        return Match(template, score, matched, bindings, types, context_used, attrs,
                     tuple(tokens[k] for k in unused), tuple(trace), tuple(unused))

    def rebind(self, like: Match, tokens: tuple[Token, ...],
               context: Mapping[str, ContextValue]) -> Match:
        """The match of a clause of the same shape as ``like``'s (see the interpreter): the
        same slots take the tokens at the same places and the same context keys, so only the
        words are read again; score, weight and the unused places are ``like``'s."""
        bindings: dict[str, str] = {}
        types: dict[str, frozenset[str]] = {}
        attrs: dict[str, tuple[str, ...]] = {}
        context_used: list[ContextValue] = []
        for name, at in like.trace:
            if isinstance(at, int):
                tok = tokens[at]
                bindings[name] = tok.word
                types[name] = tok.types
                if tok.attrs:
                    attrs[name] = tok.attrs
            else:
                cv = context[at]
                bindings[name] = cv.word
                types[name] = cv.types
                if name not in like.template.referring_names:
                    context_used.append(cv)
        unused = tuple(tokens[k] for k in like.unused_at)
        return Match(like.template, like.score, like.weight, bindings, types, context_used, attrs,
                     unused, like.trace, like.unused_at)


_LITERAL, _SLOT, _OPTIONAL, _DESCRIPTION = range(4)


def _param_kind(p: str) -> tuple[int, str]:
    """A conceptual dependency param: -Slot-, -Slot?- (left out when empty), -Slot+- (the
    slot's description) or a literal word."""
    if len(p) > 3 and p[0] == "-" and p[-2:] == "+-":
        return _DESCRIPTION, p[1:-2]
    if len(p) > 2 and p[0] == "-" and p[-1] == "-":
        ref = p[1:-1]
        return (_OPTIONAL, ref.rstrip("?")) if ref.endswith("?") else (_SLOT, ref)
    return _LITERAL, p


def _frozen(value: Any) -> frozenset[str]:
    if value is None:
        return frozenset()
    if isinstance(value, str):
        return frozenset([value])
    return frozenset(str(v) for v in value)


def _template(raw: Any, path: Path | str) -> Template:
    if not isinstance(raw, dict) or "name" not in raw:
        raise TemplateError(f"{path}: every template needs a name")
    name = str(raw["name"])
    slots = []
    for p in raw.get("params", []):
        if not isinstance(p, dict) or "slot" not in p or "syntax" not in p:
            raise TemplateError(f"{path}: template {name}: every param needs slot and syntax")
        syntax = str(p["syntax"])
        slots.append(
            Slot(
                name=str(p["slot"]),
                syntax=syntax,
                verbs=_frozen(p.get("verbs")),
                types=_frozen(p.get("types")),
                words=_frozen(p.get("words")),
                not_words=_frozen(p.get("not_words")),
                optional=bool(p.get("optional", False)),
                context=p.get("context"),
                refers=p.get("refers"),
                says=str(p.get("says", "")),
                missing=str(p.get("missing", "")),
                weight=float(p.get("weight", DEFAULT_WEIGHTS.get(syntax, 1.0))),
                described=None if p.get("described") is None else bool(p["described"]),
            )
        )
    cd = []
    for item in raw.get("conceptual_dependency", []):
        if not isinstance(item, list) or len(item) != 2 or not isinstance(item[1], list):
            raise TemplateError(f"{path}: template {name}: tasks are [action_type, [params]]")
        cd.append((str(item[0]), tuple(str(x) for x in item[1])))
    provides = tuple(
        (str(k), str(v).strip("-")) for k, v in (raw.get("provides") or {}).items()
    )
    verb_classes: frozenset[str] = frozenset()
    for s in slots:
        if s.syntax == "vrb":
            verb_classes = s.verbs
            break
    return Template(
        name=name,
        description=str(raw.get("description", "")),
        params=tuple(slots),
        conceptual_dependency=tuple(cd),
        provides=provides,
        absorbable=bool(raw.get("absorbable", False)),
        verb_classes=verb_classes,
        structure=raw.get("structure"),
        follow_up=raw.get("follow_up"),
        joins=None if raw.get("joins") is None else str(raw["joins"]),
    )
