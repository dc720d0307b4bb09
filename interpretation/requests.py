"""Questions and requests: what the robot is asked besides commands (the Open Challenge).

Whenever the robot listens, a sentence may be a question about its world
("where is the coke?"), about itself ("what time is it?"), one of the arena's
questions, a request to explain the plan, to check a belief ("is the coke with
anna?"), a confirmation ("robot yes") or the end of the session ("that is all").
These are read here from the templates of ``data/requests.yaml`` (patterns
with slots for arena names, as the command templates are data), before the
command interpreter is tried.

``RequestInterpreter(arena).interpret(text)`` returns a `Request`, a
`RequestError` (a pattern fitted but a name is unknown: the reason says which,
so the robot can tell the person) or ``None`` (not a request: read it as a
command). It never raises for any input.
"""

from __future__ import annotations

import difflib
import re
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from world_model import yamlfile

REQUESTS_PATH = Path(__file__).with_name("data") / "requests.yaml"

#: What a request asks for; the params each kind takes are in data/requests.yaml.
REQUEST_KINDS = (
    "confirm", "end_session", "explain_plan", "verify_holder", "verify_location", "where_is",
    "who_has", "what_is_at", "how_many_people", "describe_what_you_see", "about_person",
    "uncertain", "robot_fact", "arena_question",
)

#: Kinds that are questions the robot answers from what it knows, at any time.
QUESTION_KINDS = frozenset({"where_is", "who_has", "what_is_at", "how_many_people",
                            "describe_what_you_see", "about_person", "uncertain",
                            "robot_fact", "arena_question"})
#: Kinds that make the robot go and look before it answers.
VERIFY_KINDS = frozenset({"verify_holder", "verify_location"})

#: How close a sentence must be to one of the arena's questions to count as it (0..1).
ARENA_QUESTION_SIMILARITY = 0.85

_LEADING = ("hey robot", "robot", "please", "can you tell me", "could you tell me",
            "can you please tell me", "would you tell me", "i want to know", "i would like to know",
            "do you know", "tell me please")
_TRAILING = ("please", "robot", "now")
_ARTICLES = ("the", "a", "an", "my", "your")


class RequestTemplateError(ValueError):
    """A malformed request template file; the message names the template."""


@dataclass(frozen=True)
class Request:
    """A request understood: its kind, its params (arena names), and the template that read it."""

    text: str
    kind: str
    params: tuple[str, ...]
    template: str

    ok = True

    @property
    def is_question(self) -> bool:
        return self.kind in QUESTION_KINDS

    def to_dict(self) -> dict[str, Any]:
        return {"ok": True, "text": self.text, "kind": self.kind, "params": list(self.params),
                "template": self.template}


@dataclass(frozen=True)
class RequestError:
    """A sentence that has the shape of a request but names something unknown. Returned, not raised."""

    text: str
    reason: str
    template: str

    ok = False

    def to_dict(self) -> dict[str, Any]:
        return {"ok": False, "text": self.text, "error": self.reason, "template": self.template}


@dataclass(frozen=True)
class SlotSpec:
    """A slot of a request pattern: which arena kinds it accepts and how to name it."""

    name: str
    kinds: tuple[str, ...]
    says: str
    optional: bool = False


@dataclass(frozen=True)
class RequestTemplate:
    """One request template: compiled patterns, slots, and the request it produces."""

    name: str
    kind: str
    params: tuple[str, ...]
    patterns: tuple[re.Pattern[str], ...]
    slots: dict[str, SlotSpec]


def normalize_sentence(text: str, robot_name: str = "") -> str:
    """Lower case, no punctuation but apostrophes, single spaces, fillers at the ends dropped
    (the robot's name, when given, is one: "justina, where is the coke")."""
    s = text.lower().replace("’", "'")
    s = re.sub(r"[^a-z0-9' ]+", " ", s)
    s = " ".join(s.split())
    name = " ".join(re.sub(r"[^a-z0-9' ]+", " ", robot_name.lower()).split())
    leading = (name, f"hey {name}", *_LEADING) if name else _LEADING
    changed = True
    while changed and s:
        changed = False
        for lead in leading:
            if s == lead:
                break
            if s.startswith(lead + " "):
                s, changed = s[len(lead) + 1:], True
        for trail in _TRAILING:
            if s.endswith(" " + trail):
                s, changed = s[: -len(trail) - 1], True
    return s


def _compile_pattern(pattern: str, where: str) -> re.Pattern[str]:
    """A pattern of the file as an anchored regex: {slot} -> named group, [w] -> optional."""
    try:
        return re.compile("^" + _translate(" ".join(pattern.lower().split())) + "$")
    except (re.error, ValueError) as exc:
        raise RequestTemplateError(f"{where}: bad pattern {pattern!r} ({exc})") from None


def _translate(text: str) -> str:
    """Regex text for a pattern fragment; an optional part [..] takes the space before it along."""
    out: list[str] = []
    i = 0
    while i < len(text):
        c = text[i]
        if c == "{":
            end = text.index("}", i)
            out.append(f"(?P<{text[i + 1:end]}>.+?)")
            i = end + 1
        elif c == "[":
            end = text.index("]", i)
            inner = _translate(text[i + 1:end])
            if out and out[-1] == " ":
                out[-1] = f"(?: {inner})?"
            else:
                out.append(f"(?:{inner} )?")
                if end + 1 < len(text) and text[end + 1] == " ":
                    end += 1
            i = end + 1
        elif c == "(":
            end = text.index(")", i)
            out.append("(?:" + "|".join(re.escape(a.strip()) for a in text[i + 1:end].split("|")) + ")")
            i = end + 1
        else:
            out.append(" " if c == " " else re.escape(c))
            i += 1
    return "".join(out)


def load_request_templates(path: Path | str = REQUESTS_PATH) -> list[RequestTemplate]:
    """Read the request templates; a malformed entry raises `RequestTemplateError` naming it."""
    raw = yamlfile.safe_load(Path(path).read_text(encoding="utf-8"))
    if not isinstance(raw, dict) or not isinstance(raw.get("templates"), list):
        raise RequestTemplateError(f"{path}: expected a mapping with a 'templates' list")
    out: list[RequestTemplate] = []
    for i, entry in enumerate(raw["templates"]):
        where = f"{path}: templates[{i}]"
        if not isinstance(entry, dict) or not {"name", "request", "patterns"} <= set(entry):
            raise RequestTemplateError(f"{where}: needs name, request and patterns")
        name = str(entry["name"])
        where = f"{path}: template '{name}'"
        req = entry["request"]
        if not (isinstance(req, list) and len(req) == 2 and isinstance(req[1], list)):
            raise RequestTemplateError(f"{where}: request must be [kind, [params]]")
        kind = str(req[0])
        if kind not in REQUEST_KINDS:
            raise RequestTemplateError(f"{where}: unknown request kind {kind!r}")
        slots: dict[str, SlotSpec] = {}
        for slot, spec in (entry.get("slots") or {}).items():
            spec = spec or {}
            slots[str(slot)] = SlotSpec(str(slot), tuple(str(k) for k in spec.get("kinds", ())),
                                        str(spec.get("says", slot)), bool(spec.get("optional", False)))
        patterns = tuple(_compile_pattern(str(p), where) for p in entry["patterns"])
        for p in patterns:
            unknown = set(p.groupindex) - set(slots)
            if unknown:
                raise RequestTemplateError(f"{where}: pattern uses undeclared slot(s) {sorted(unknown)}")
        out.append(RequestTemplate(name, kind, tuple(str(x) for x in req[1]), patterns, slots))
    return out


class RequestInterpreter:
    """Reads questions and requests with one arena's names; build once, call per sentence."""

    def __init__(self, arena: Any, templates: list[RequestTemplate] | Path | str | None = None) -> None:
        self.arena = arena
        if isinstance(templates, list):
            self.templates = templates
        else:
            self.templates = load_request_templates(templates or REQUESTS_PATH)
        self._robot_name = str((getattr(arena, "robot_facts", None) or {}).get("name", ""))
        self._questions = [normalize_sentence(q.text) for q in getattr(arena, "questions", ())]

    def interpret(self, text: Any) -> Request | RequestError | None:
        """A `Request`, a `RequestError`, or None when the sentence is not a request. Never raises."""
        try:
            return self._interpret(text)
        except Exception as exc:  # noqa: BLE001 - bad input must never crash the dialogue
            return RequestError(str(text)[:200], f"I could not understand that question ({type(exc).__name__}).", "")

    def _interpret(self, text: Any) -> Request | RequestError | None:
        if not isinstance(text, str):
            return None
        sentence = normalize_sentence(text, self._robot_name)
        if not sentence:
            return None
        asked = self._arena_question(sentence)
        if asked is not None:
            return Request(text, "arena_question", (str(asked),), "arena_question")
        first_error: RequestError | None = None
        for template in self.templates:
            for pattern in template.patterns:
                m = pattern.match(sentence)
                if m is None:
                    continue
                found = self._bind(template, m.groupdict(), text)
                if isinstance(found, Request):
                    return found
                if first_error is None:
                    first_error = found
        return first_error

    def _arena_question(self, sentence: str) -> int | None:
        best, best_ratio = None, 0.0
        for i, q in enumerate(self._questions):
            ratio = difflib.SequenceMatcher(None, sentence, q).ratio()
            if ratio > best_ratio:
                best, best_ratio = i, ratio
        return best if best_ratio >= ARENA_QUESTION_SIMILARITY else None

    def _bind(self, template: RequestTemplate, groups: dict[str, str | None], text: str) -> Request | RequestError:
        values: dict[str, str | None] = {}
        for slot, spec in template.slots.items():
            said = groups.get(slot)
            if said is None:
                if not spec.optional:
                    return RequestError(text, f"I understood the question but not which {spec.says} you mean.",
                                        template.name)
                values[slot] = None
                continue
            resolved = self._resolve(said, spec)
            if isinstance(resolved, RequestError):
                return RequestError(text, resolved.reason, template.name)
            values[slot] = resolved
        params: list[str] = []
        for p in template.params:
            m = re.fullmatch(r"-(\w+?)(\?)?-", p)
            if m is None:
                params.append(p)
                continue
            value = values.get(m.group(1))
            if value is None:
                if m.group(2):
                    continue
                return RequestError(text, f"I understood the question but not the {m.group(1)}.", template.name)
            params.append(value)
        return Request(text, template.kind, tuple(params), template.name)

    def _named_by_last_word(self, word: str, kinds: Any) -> list[str]:
        """The arena's names of the given kinds whose last word is ``word`` ("table")."""
        if " " in word or not word:
            return []
        names = [*self.arena.rooms, *self.arena.locations, *self.arena.objects, *self.arena.people]
        return sorted({n for n in names if self.arena.display(n).split()[-1:] == [word]
                       and (not kinds or self.arena.kind_of(n) in kinds)})

    def _resolve(self, said: str, spec: SlotSpec) -> str | RequestError:
        words = said.split()
        while len(words) > 1 and words[0] in _ARTICLES:
            words = words[1:]
        phrase = " ".join(words)
        canon = self.arena.resolve(phrase)
        if canon is None:
            # "the table": the one table of its kind, or ask which of several is meant
            named = self._named_by_last_word(phrase, spec.kinds)
            if len(named) == 1:
                return named[0]
            if named:
                shown = [f"the {self.arena.display(n)}" for n in named]
                listed = ", ".join(shown[:-1]) + " or " + shown[-1]
                return RequestError(said, f"Which {phrase} do you mean: {listed}?", "")
            return RequestError(said, f"I know no {spec.says} called '{phrase}'.", "")
        kind = self.arena.kind_of(canon)
        if spec.kinds and kind not in spec.kinds:
            return RequestError(said, f"'{phrase}' is a {kind}, not a {spec.says}.", "")
        return str(canon)
