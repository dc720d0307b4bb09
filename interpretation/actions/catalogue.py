"""The action catalogue: one record per action_type, one YAML file each in this folder.

An action type is the contract between understanding and execution: the interpreter
produces tasks of it, the compiler decomposes them into skill states. Its record holds
everything known about it, so adding one is one file (plus the templates that produce it):

- ``forms``: its params and what they mean (``interpretation/ACTION_TYPES.md``'s table);
- ``decomposition``: the subtask variants, each with its preconditions (``requires``) and
  the goal that, already holding, makes the task done (``done_if``);
- ``confirm``, ``explain``, ``announce``: what the robot says when it confirms the command,
  explains the plan, and announces a task it cannot do ("I cannot hand over the coke ...");
- ``staging``: what a generated command with this task presumes about the world;
- ``evaluation``: the skills the evaluation's fake runner calls for it;
- ``roles``: the parts code relies on it to play (see `Role`), so code names no action type.

The format is documented in ``interpretation/actions/README.md``. `load_catalogue` reads a
folder (the shipped one by default) and raises `CatalogueError` naming the file and the
entry of a bad record; `default_catalogue` is the shipped folder, read once.
"""

from __future__ import annotations

import enum
import functools
import re
from collections.abc import Callable, Collection, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from world_model import yamlfile

ACTIONS_DIR = Path(__file__).resolve().parent

KindOf = Callable[[str], "str | Collection[str]"]
"""A param word -> its kind (or kinds): person, object, place, room, current_loc, other..."""

WordStyle = Callable[[str, str], str]
"""(param word, style) -> the words the robot says for it (see `STYLES`)."""

#: How a ``{N:style}`` placeholder words a param (each consumer supplies the wording).
STYLES: Mapping[str, str] = {
    "": "the word as people say it (kitchen_table -> kitchen table)",
    "person": "a person's name, or 'a person' / 'the calling person' for man / man_call",
    "place": "'in the kitchen' for a room, 'at the desk' otherwise",
    "from": "'in the kitchen' for a room, 'from the desk' otherwise",
    "pronoun": "her / him / them, by the person's gender",
    "thing": "'it' when an earlier phrase named this object, else 'the coke'",
    "robot": "the operator's words as the robot says them (your name -> my name)",
    "title": "the word title-cased (anna -> Anna)",
}


class CatalogueError(ValueError):
    """A record that does not have the documented form (names the file and the entry)."""


class Role(enum.StrEnum):
    """A part an action type plays that code relies on, instead of naming the action type."""

    #: [place]: takes the robot to a place, nothing more (a belief check goes there this way).
    GO_TO_PLACE = "go_to_place"
    #: [object, place] / [object]: takes the object; the robot holds it once the task succeeded
    #: (the evaluation's fake runner relies on that).
    TAKE_OBJECT = "take_object"
    #: [person, place]: finds that person there ([place]: anyone); with a name, a later
    #: "hand it to ..." names them, and a belief check looks for a person this way.
    FIND_PERSON = "find_person"
    #: hands the held object to the person an earlier task found, who must then be approached
    #: (a subtask with ``only_if: meets``).
    HAND_OVER = "hand_over"
    #: talks with the person an earlier task found (listens to them, answers them), who must
    #: then be approached so they are heard (a subtask with ``only_if: meets``).
    TALK_TO = "talk_to"
    #: the robot no longer holds the object once the task succeeded (delivered, handed over,
    #: put down): a later taking of that object is a new one (the interpreter relies on it).
    RELEASE_OBJECT = "release_object"


#: Roles several action types play (code asks `Catalogue.has_role`, never `with_role`).
SHARED_ROLES = frozenset({Role.RELEASE_OBJECT})

#: The conditions a subtask may be kept on (``only_if``): ``meets`` — a later task of the plan
#: deals with the person this task finds in person (a role `MEETING_ROLES`).
ONLY_IF = frozenset({"meets"})
#: The roles of a later task for which ``only_if: meets`` keeps a subtask.
MEETING_ROLES = (Role.HAND_OVER, Role.TALK_TO)


_ROLES = {r.value: r for r in Role}
_REF = re.compile(r"\{(next\.)?(\d+)(?::([a-z]*))?\}")
_RECORD_KEYS = frozenset({"name", "from", "forms", "roles", "decomposition", "confirm", "explain",
                          "announce", "staging", "evaluation"})
_WHEN_KEYS = frozenset({"count", "first", "second", "third", "first_is", "next", "next_count", "same_first"})
_PRECONDITIONS = frozenset({"holding", "person_found", "free_hand", "skill"})
_DONE_KINDS = frozenset({"holding", "at"})
_RELEASE_MODES = frozenset({"place", "handover"})


def _param(value: Any, params: Sequence[str]) -> Any:
    """``$N`` -> the task's N-th param (None when it has fewer); anything else as it is."""
    if isinstance(value, str) and value.startswith("$") and value[1:].isdigit():
        i = int(value[1:]) - 1
        return params[i] if 0 <= i < len(params) else None
    return value


@dataclass(frozen=True)
class When:
    """The condition of a variant or a phrase, on the task's params (and the next task)."""

    counts: tuple[int, ...] | None = None   # how many params
    first: str | None = None                # the kind of param 1
    second: str | None = None               # the kind of param 2
    third: str | None = None                # the kind of param 3
    first_is: str | None = None             # param 1 is this word
    next: str | None = None                 # the next task's action_type
    next_counts: tuple[int, ...] | None = None
    same_first: bool = False                # the next task's param 1 is this task's
    _on_words: bool = field(init=False, repr=False, compare=False)  # more than a count to check
    _kinds: tuple[tuple[str, int], ...] = field(init=False, repr=False, compare=False)  # (kind, param index)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_on_words", self.first is not None or self.second is not None
                           or self.third is not None or self.first_is is not None or self.next is not None)
        object.__setattr__(self, "_kinds", tuple((k, i) for i, k in enumerate((self.first, self.second, self.third))
                                                 if k is not None))

    def matches(self, params: Sequence[str], kind_of: KindOf | None = None,
                next_action: str | None = None, next_params: Sequence[str] = ()) -> bool:
        if self.counts is not None and len(params) not in self.counts:
            return False
        if not self._on_words:
            return True
        if self.next is not None:
            if next_action != self.next:
                return False
            if self.next_counts is not None and len(next_params) not in self.next_counts:
                return False
            if self.same_first and (not params or not next_params or next_params[0] != params[0]):
                return False
        if self.first_is is not None and (not params or params[0] != self.first_is):
            return False
        for kind, at in self._kinds:
            if kind_of is None or len(params) <= at:
                return False
            found = kind_of(params[at])
            if (found != kind) if isinstance(found, str) else (kind not in found):
                return False
        return True


@dataclass(frozen=True)
class Subtask:
    """One step of a decomposition: a thesis subtask name and its args ($N resolved)."""

    name: str
    args: tuple[str | None, ...] = ()
    only_if: str | None = None

    def arg(self, i: int) -> str | None:
        return self.args[i] if i < len(self.args) else None


@dataclass(frozen=True)
class Ref:
    """A ``{N:style}`` placeholder of a phrase: param N (1-based) of this or the next task."""

    param: int
    style: str = ""
    of_next: bool = False


@dataclass(frozen=True)
class Phrase:
    """One wording of a task, used when its condition holds and every param it names is there."""

    when: When
    text: str
    parts: tuple[str | Ref, ...]
    names_object: int | None = None  # a later ``{N:thing}`` of this param says "it"
    # derived from `parts` (the paraphrase runs for every command: no work repeated there):
    # the text before the first placeholder, then (param index, of next, style, text after)
    _lead: str = field(init=False, repr=False, compare=False)
    _pieces: tuple[tuple[int, bool, str, str], ...] = field(init=False, repr=False, compare=False)
    _needs: int = field(init=False, repr=False, compare=False)
    _needs_next: int = field(init=False, repr=False, compare=False)
    #: A phrase about this task and the next one (both are said by it).
    pairs: bool = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        lead, pieces, tails = "", [], []
        for part in self.parts:
            if isinstance(part, Ref):
                pieces.append(part)
                tails.append("")
            elif pieces:
                tails[-1] += part
            else:
                lead += part
        refs = [p for p in self.parts if isinstance(p, Ref)]
        object.__setattr__(self, "_lead", lead)
        object.__setattr__(self, "_pieces", tuple((r.param - 1, r.of_next, r.style, tail)
                                                  for r, tail in zip(pieces, tails, strict=True)))
        object.__setattr__(self, "_needs", max((r.param for r in refs if not r.of_next), default=0))
        object.__setattr__(self, "_needs_next", max((r.param for r in refs if r.of_next), default=0))
        object.__setattr__(self, "pairs", self.when.next is not None)

    def applies(self, params: Sequence[str], kind_of: KindOf | None = None,
                next_action: str | None = None, next_params: Sequence[str] = ()) -> bool:
        if len(params) < self._needs or len(next_params) < self._needs_next:
            return False
        return self.when.matches(params, kind_of, next_action, next_params)

    def render(self, params: Sequence[str], word: WordStyle, next_params: Sequence[str] = ()) -> str:
        out = self._lead
        for index, of_next, style, tail in self._pieces:
            out += word((next_params if of_next else params)[index], style) + tail
        return out


def first_phrase(phrases: Sequence[Phrase], params: Sequence[str], kind_of: KindOf | None = None,
                 next_action: str | None = None, next_params: Sequence[str] = ()) -> Phrase | None:
    """The first phrase whose condition holds (records list the specific ones first)."""
    n, n_next = len(params), len(next_params)
    failed = None
    for phrase in phrases:  # `Phrase.applies`, inlined: this runs for every task of every command
        when = phrase.when
        if when is failed or n < phrase._needs or n_next < phrase._needs_next:
            continue  # (a record's equal conditions are one object: one that failed fails again)
        if when.matches(params, kind_of, next_action, next_params):
            return phrase
        failed = when
    return None


@dataclass(frozen=True)
class Variant:
    """The subtasks of one action_type for params of a given count / first kind, with its
    preconditions (``requires``: unmet, the task is skipped) and its done condition
    (``done_if``: already true, the task ends succeeded without doing anything)."""

    action_type: str
    when: When
    subtasks: tuple[Subtask, ...]
    requires: Mapping[str, Any] = field(default_factory=dict)
    done_if: Mapping[str, str] = field(default_factory=dict)
    done_message: Phrase | None = None

    @property
    def counts(self) -> tuple[int, ...] | None:
        return self.when.counts

    @property
    def first(self) -> str | None:
        return self.when.first

    def matches(self, params: Sequence[str], kind_of: KindOf) -> bool:
        return self.when.matches(params, kind_of)

    def bind(self, params: Sequence[str]) -> tuple[list[Subtask], dict[str, Any]]:
        """The subtasks and preconditions with $N replaced by the task's params."""
        subtasks = [Subtask(s.name, tuple(_param(a, params) for a in s.args), s.only_if)
                    for s in self.subtasks]
        return subtasks, {k: _param(v, params) for k, v in self.requires.items()}

    def bind_done(self, params: Sequence[str]) -> dict[str, Any]:
        """The done condition with $N replaced by the task's params."""
        return {k: _param(v, params) for k, v in self.done_if.items()}


@dataclass(frozen=True)
class Form:
    """One way the action type's params go, and what the task then means (for the docs)."""

    params: str
    meaning: str


@dataclass(frozen=True)
class StagingRule:
    """What a generated command with this task presumes: ``thing`` is at ``at`` (an object on a
    placement of that place, a person there); ``person``: the thing is a person in any case."""

    when: When
    thing: str
    at: str
    person: bool = False

    def bind(self, params: Sequence[str]) -> tuple[str | None, str | None]:
        return _param(self.thing, params), _param(self.at, params)


@dataclass(frozen=True)
class Evaluation:
    """What the evaluation's fake runner does for a task: the skills it calls in turn, and
    what a release there is (a placing counts in table 5-14's place_object row, a handover
    does not)."""

    skills: tuple[str, ...] = ()
    release: str = "place"
    #: What the evaluation stages so that such a task can succeed, by name (a kind of
    #: ``gpsr_smach/evaluation/presumed.py``; "" for nothing beyond the generator's staging).
    presumes: str = ""
    #: How the evaluation judges such a task from the simulator's truth and what the robot
    #: said, by name (a check of ``gpsr_smach/evaluation/judge.py``; "": its outcome only).
    judge: str = ""


@dataclass(frozen=True)
class ActionType:
    """One record of the catalogue (see the module docstring)."""

    name: str
    source: Path
    origin: str
    forms: tuple[Form, ...]
    variants: tuple[Variant, ...]
    roles: frozenset[Role] = frozenset()
    confirm: tuple[Phrase, ...] = ()
    explain: tuple[Phrase, ...] = ()
    announce: tuple[Phrase, ...] = ()
    staging: tuple[StagingRule, ...] = ()
    evaluation: Evaluation = field(default_factory=Evaluation)
    #: The confirm phrases that can fit a task of N params (N < 6), for `confirm_phrase`.
    _confirm_by_count: Mapping[int, tuple[Phrase, ...]] = field(init=False, repr=False, compare=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_confirm_by_count", {
            n: tuple(p for p in self.confirm if p._needs <= n and (p.when.counts is None or n in p.when.counts))
            for n in range(6)})

    def confirm_phrase(self, params: Sequence[str], kind_of: KindOf | None = None,
                       next_action: str | None = None, next_params: Sequence[str] = ()) -> Phrase | None:
        """The first ``confirm`` phrase that fits the task (and the next one)."""
        candidates = self._confirm_by_count.get(len(params))
        return first_phrase(self.confirm if candidates is None else candidates, params, kind_of, next_action,
                            next_params)

    @property
    def needs_holding(self) -> bool:
        """Whether some variant requires the robot to hold an object (it hands something over)."""
        return any("holding" in v.requires for v in self.variants)

    def variant_for(self, params: Sequence[str], kind_of: KindOf) -> Variant | None:
        for variant in self.variants:
            if variant.matches(params, kind_of):
                return variant
        return None


@dataclass(frozen=True)
class Catalogue:
    """All records, by action_type, read from one folder."""

    records: Mapping[str, ActionType]
    directory: Path = ACTIONS_DIR

    def __contains__(self, name: object) -> bool:
        return name in self.records

    def __iter__(self) -> Iterator[ActionType]:
        return iter(self.records.values())

    def __len__(self) -> int:
        return len(self.records)

    def __getitem__(self, name: str) -> ActionType:
        return self.records[name]

    def get(self, name: str) -> ActionType | None:
        return self.records.get(name)

    @property
    def names(self) -> tuple[str, ...]:
        return tuple(self.records)

    def has_role(self, name: str, role: Role) -> bool:
        record = self.records.get(name)
        return record is not None and role in record.roles

    def with_role(self, role: Role) -> ActionType:
        """The one action type that plays ``role``; `CatalogueError` when none or several do."""
        found = [r for r in self.records.values() if role in r.roles]
        if len(found) != 1:
            names = ", ".join(r.name for r in found) or "none"
            raise CatalogueError(f"{self.directory}: one action type must have the role {role.value}, "
                                 f"found {names}")
        return found[0]


# ---------------------------------------------------------------------------- loading


def load_catalogue(directory: str | Path | None = None) -> Catalogue:
    """Read every ``*.yaml`` record of a folder (default: the shipped one)."""
    where = Path(directory) if directory is not None else ACTIONS_DIR
    files = sorted(where.glob("*.yaml"))
    if not files:
        raise CatalogueError(f"{where}: no action type records (*.yaml) in this folder")
    records = {}
    for path in files:
        record = load_record(path)
        records[record.name] = record
    return Catalogue(records, where)


@functools.cache
def _shipped() -> Catalogue:
    return load_catalogue(ACTIONS_DIR)


def default_catalogue() -> Catalogue:
    """The shipped catalogue, read once (records are immutable)."""
    return _shipped()


def action_for(role: Role, catalogue: Catalogue | None = None) -> str:
    """The name of the action type that plays ``role`` (for code that builds a task itself)."""
    return (catalogue or default_catalogue()).with_role(role).name


def load_record(path: Path) -> ActionType:
    """One record file; `CatalogueError` naming the file and the entry when it is malformed."""
    try:
        data = yamlfile.safe_load(path.read_text(encoding="utf-8"))
    except (OSError, yaml.YAMLError) as exc:
        raise CatalogueError(f"{path}: {exc}") from None
    return parse_record(data, path)


def parse_record(data: Any, path: Path) -> ActionType:
    """A record from its YAML data (``path`` names it in errors)."""
    if not isinstance(data, dict):
        raise CatalogueError(f"{path}: a record is a mapping (name, forms, decomposition, ...)")
    unknown = set(data) - _RECORD_KEYS
    if unknown:
        raise CatalogueError(f"{path}: unknown keys {sorted(unknown)} (known: {sorted(_RECORD_KEYS)})")
    name = data.get("name")
    if not isinstance(name, str) or not re.fullmatch(r"[a-z][a-z0-9_]*", name):
        raise CatalogueError(f"{path}: `name` must be the action_type, lower case with underscores")
    if name != path.stem:
        raise CatalogueError(f"{path}: the file of action type '{name}' must be called {name}.yaml")
    origin = str(data.get("from", "new"))
    forms = tuple(_form(path, i, f) for i, f in enumerate(_list(path, data, "forms", required=True), 1))
    variants = tuple(_variant(path, name, i, v)
                     for i, v in enumerate(_list(path, data, "decomposition", required=True), 1))
    roles = []
    for r in _list(path, data, "roles"):
        if r not in _ROLES:
            raise CatalogueError(f"{path}: roles: unknown role {r!r} (known: {sorted(_ROLES)})")
        roles.append(_ROLES[r])
    return ActionType(
        name=name, source=path, origin=origin, forms=forms, variants=variants, roles=frozenset(roles),
        confirm=_phrases(path, "confirm", data, allow_next=True),
        explain=_phrases(path, "explain", data),
        announce=_phrases(path, "announce", data),
        staging=tuple(_staging(path, i, s) for i, s in enumerate(_list(path, data, "staging"), 1)),
        evaluation=_evaluation(path, data.get("evaluation")),
    )


def _list(path: Path, data: Mapping[str, Any], key: str, required: bool = False) -> list[Any]:
    value = data.get(key)
    if value is None and not required:
        return []
    if not isinstance(value, list) or (required and not value):
        raise CatalogueError(f"{path}: `{key}` must be a {'non-empty ' if required else ''}list")
    return value


def _counts(where: str, value: Any, key: str) -> tuple[int, ...] | None:
    if value is None:
        return None
    counts = value if isinstance(value, list) else [value]
    if not counts or not all(isinstance(c, int) and not isinstance(c, bool) and c >= 0 for c in counts):
        raise CatalogueError(f"{where}: `{key}` must be a number of params or a list of them")
    return tuple(counts)


def _when(where: str, value: Any) -> When:
    if value is None:
        return When()
    if not isinstance(value, dict):
        raise CatalogueError(f"{where}: `when` must be a mapping")
    unknown = set(value) - _WHEN_KEYS
    if unknown:
        raise CatalogueError(f"{where}: `when` has unknown keys {sorted(unknown)} (known: {sorted(_WHEN_KEYS)})")

    def word(key: str) -> str | None:
        v = value.get(key)
        if v is not None and not isinstance(v, str):
            raise CatalogueError(f"{where}: `when.{key}` must be a word")
        return v
    if (value.get("next_count") is not None or value.get("same_first")) and value.get("next") is None:
        raise CatalogueError(f"{where}: `next_count` and `same_first` need `next` (the next task's action_type)")
    return When(_counts(where, value.get("count"), "count"), word("first"), word("second"), word("third"),
                word("first_is"), word("next"), _counts(where, value.get("next_count"), "next_count"),
                bool(value.get("same_first", False)))


def _phrase(where: str, text: Any, when: When, names_object: Any = None) -> Phrase:
    if not isinstance(text, str) or not text:
        raise CatalogueError(f"{where}: `say` must be a non-empty text")
    parts: list[str | Ref] = []
    at = 0
    for m in _REF.finditer(text):
        if m.start() > at:
            parts.append(text[at:m.start()])
        style = m.group(3) or ""
        if style not in STYLES:
            raise CatalogueError(f"{where}: unknown style '{style}' in {m.group(0)} (known: "
                                 f"{sorted(s for s in STYLES if s)})")
        if int(m.group(2)) < 1:
            raise CatalogueError(f"{where}: params count from 1, got {m.group(0)}")
        if m.group(1) and when.next is None:
            raise CatalogueError(f"{where}: {m.group(0)} names the next task, but `when` has no `next`")
        parts.append(Ref(int(m.group(2)), style, bool(m.group(1))))
        at = m.end()
    if at < len(text):
        parts.append(text[at:])
    if any(isinstance(p, str) and ("{" in p or "}" in p) for p in parts):
        raise CatalogueError(f"{where}: a placeholder is {{N}}, {{N:style}} or {{next.N:style}}: {text!r}")
    if names_object is not None and not (isinstance(names_object, int) and names_object >= 1):
        raise CatalogueError(f"{where}: `names_object` is the number of a param")
    return Phrase(when, text, tuple(parts), names_object)


def _phrases(path: Path, key: str, data: Mapping[str, Any], allow_next: bool = False) -> tuple[Phrase, ...]:
    out = []
    conditions: dict[When, When] = {}  # equal conditions become one object (see `first_phrase`)
    for i, entry in enumerate(_list(path, data, key), 1):
        where = f"{path}: {key} {i}"
        if isinstance(entry, str):
            entry = {"say": entry}
        if not isinstance(entry, dict) or set(entry) - {"when", "say", "names_object"}:
            raise CatalogueError(f"{where}: a phrase is a text or {{when, say, names_object}}")
        parsed = _when(where, entry.get("when"))
        when = conditions.setdefault(parsed, parsed)
        if when.next is not None and not allow_next:
            raise CatalogueError(f"{where}: only confirm phrases may name the next task")
        out.append(_phrase(where, entry.get("say"), when, entry.get("names_object")))
    return tuple(out)


def _form(path: Path, index: int, entry: Any) -> Form:
    if not isinstance(entry, dict) or not isinstance(entry.get("params"), str) \
            or not isinstance(entry.get("meaning"), str):
        raise CatalogueError(f"{path}: forms {index}: needs `params` (text, e.g. \"[object, place]\") "
                             "and `meaning` (text)")
    return Form(entry["params"], " ".join(entry["meaning"].split()))


def _variant(path: Path, action_type: str, index: int, entry: Any) -> Variant:
    where = f"{path}: decomposition variant {index}"
    if not isinstance(entry, dict) or not isinstance(entry.get("subtasks"), list):
        raise CatalogueError(f"{where}: needs `subtasks:` (a list)")
    unknown = set(entry) - {"when", "subtasks", "requires", "done_if"}
    if unknown:
        raise CatalogueError(f"{where}: unknown keys {sorted(unknown)}")
    when = _when(where, entry.get("when"))
    if when.next is not None:
        raise CatalogueError(f"{where}: a variant's `when` cannot name the next task")
    subtasks = []
    for raw in entry["subtasks"]:
        only_if = None
        if isinstance(raw, dict):
            only_if = raw.get("only_if")
            if only_if not in ONLY_IF:
                raise CatalogueError(f"{where}: `only_if` is one of {sorted(ONLY_IF)}, got {only_if!r}")
            raw = raw.get("subtask")
        if not isinstance(raw, list) or not raw or not isinstance(raw[0], str):
            raise CatalogueError(f"{where}: a subtask is [name, args...], got {raw!r}")
        subtasks.append(Subtask(raw[0], tuple(None if a is None else str(a) for a in raw[1:]), only_if))
    requires = entry.get("requires") or {}
    if not isinstance(requires, dict) or set(requires) - _PRECONDITIONS:
        raise CatalogueError(f"{where}: `requires` is a mapping of {sorted(_PRECONDITIONS)}")
    skill = requires.get("skill")
    if skill is not None and not (isinstance(skill, str) and re.fullmatch(r"[a-z][a-z0-9_]*", skill)):
        raise CatalogueError(f"{where}: `requires.skill` is the name of a skill (count_objects), got {skill!r}")
    done = entry.get("done_if") or {}
    if not isinstance(done, dict):
        raise CatalogueError(f"{where}: `done_if` must be a mapping")
    done = dict(done)
    message = done.pop("message", None)
    if set(done) - _DONE_KINDS or (done and message is None):
        raise CatalogueError(f"{where}: `done_if` is one of {sorted(_DONE_KINDS)} with a `message`")
    return Variant(action_type, when, tuple(subtasks), dict(requires), {k: str(v) for k, v in done.items()},
                   _phrase(f"{where}: done_if", message, when) if message is not None else None)


def _staging(path: Path, index: int, entry: Any) -> StagingRule:
    where = f"{path}: staging {index}"
    if not isinstance(entry, dict) or not isinstance(entry.get("at"), str) \
            or not (isinstance(entry.get("put"), str) or isinstance(entry.get("person"), str)):
        raise CatalogueError(f"{where}: needs `at` and `put` (an object or a person) or `person`")
    person = entry.get("person")
    return StagingRule(_when(where, entry.get("when")), str(person or entry["put"]), entry["at"],
                       person is not None)


def _evaluation(path: Path, entry: Any) -> Evaluation:
    if entry is None:
        return Evaluation()
    where = f"{path}: evaluation"
    if not isinstance(entry, dict) or set(entry) - {"skills", "release", "presumes", "judge"}:
        raise CatalogueError(f"{where}: a mapping of skills, release, presumes and judge")
    skills = entry.get("skills") or []
    if not isinstance(skills, list) or not all(isinstance(s, str) for s in skills):
        raise CatalogueError(f"{where}: `skills` is a list of skill names")
    release = str(entry.get("release", "place"))
    if release not in _RELEASE_MODES:
        raise CatalogueError(f"{where}: `release` is one of {sorted(_RELEASE_MODES)}")
    names = {key: entry.get(key, "") for key in ("presumes", "judge")}
    for key, value in names.items():
        if not isinstance(value, str):
            raise CatalogueError(f"{where}: `{key}` is one name")
    return Evaluation(tuple(skills), release, names["presumes"], names["judge"])
