"""Ground truth of a generated command, from its derivation (``data/ground_truth.yaml``).

Independent of the interpreter: it reads the rule tree the generator built,
not the words, with a mapping table of its own. Also derives the facts a
simulator needs to stage a world in which the command makes sense: which
object is on which placement, which person is at which place.
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from world_model import yamlfile

from ..actions import Catalogue, default_catalogue
from ..tasks import TaskList
from ..vocabulary import DATA_DIR, canonical

TRUTH_PATH = DATA_DIR / "ground_truth.yaml"

UNNAMED_PEOPLE = ("man", "man_call")


class TruthError(ValueError):
    """A derivation the mapping table cannot turn into tasks."""


@dataclass(frozen=True)
class _Case:
    when: tuple[str, ...]
    when_text: tuple[str, ...]
    obfuscated: tuple[str, ...]
    after: tuple[str, ...]
    tasks: tuple[tuple[str, tuple[str, ...]], ...]
    sets: tuple[tuple[str, str], ...]
    prepares: bool

    def fits(self, wildcards: dict[str, list[dict[str, Any]]], said: set[str], previous: str | None) -> bool:
        return (all(k in wildcards for k in self.when)
                and all(w in said for w in self.when_text)
                and all(any(n.get("obfuscated") for n in wildcards.get(k, ())) for k in self.obfuscated)
                and (not self.after or previous in self.after))


@dataclass
class TruthTable:
    """Task rule name -> cases, read from the mapping file; ``first``: a marker word (a
    param) -> the tasks a task list with it begins with (asking the operator)."""

    rules: dict[str, list[_Case]] = field(default_factory=dict)
    first: dict[str, tuple[tuple[str, tuple[str, ...]], ...]] = field(default_factory=dict)

    @classmethod
    def load(cls, path: Path | str = TRUTH_PATH) -> TruthTable:
        with open(path, encoding="utf-8") as fh:
            data = yamlfile.safe_load(fh)
        rules: dict[str, list[_Case]] = {}
        for name, cases in data["task_rules"].items():
            rules[str(name)] = [
                _Case(
                    when=tuple(c.get("when", ())),
                    when_text=tuple(c.get("when_text", ())),
                    obfuscated=tuple(c.get("obfuscated", ())),
                    after=tuple(c.get("after", ())),
                    tasks=tuple((str(a), tuple(str(p) for p in ps)) for a, ps in c["tasks"]),
                    sets=tuple((str(k), str(v)) for k, v in (c.get("sets") or {}).items()),
                    prepares=bool(c.get("prepares", False)),
                )
                for c in cases
            ]
        first = {str(word): tuple((str(a), tuple(str(p) for p in ps)) for a, ps in tasks)
                 for word, tasks in (data.get("first") or {}).items()}
        return cls(rules, first)

    def tasks_of(self, derivation: dict[str, Any], hidden: bool = False) -> TaskList:
        """The task list a derivation means: what the command says (an obfuscated wildcard's
        vaguer word), or with ``hidden`` what the world has (the value it stands for; for
        staging)."""
        nodes = list(self._task_nodes(derivation))
        context: dict[str, tuple[str, int]] = {}
        produced: list[list[tuple[str, tuple[str, ...]]]] = []
        prepared: list[bool] = []
        for index, node in enumerate(nodes):
            wildcards = _wildcards(node)
            said = set(_words(node, keep_verbs=True))
            previous = nodes[index - 1]["rule"] if index else None
            case = next((c for c in self.rules[node["rule"]] if c.fits(wildcards, said, previous)), None)
            if case is None:
                raise TruthError(f"no case of {node['rule']} fits")
            used_from: set[int] = set()

            def value(ref: str, node: dict[str, Any] = node, wildcards: dict[str, list[dict[str, Any]]] = wildcards,
                      used_from: set[int] = used_from) -> str:
                if ref == "$info":
                    return canonical(" ".join(_words(node)))
                if ref.startswith("$"):
                    kind, _, nth = ref[1:].partition(".")
                    found = wildcards.get(kind, [])
                    position = int(nth or 1) - 1
                    if position >= len(found):
                        raise TruthError(f"{node['rule']}: no {{{kind}}} #{position + 1} in its derivation")
                    chosen = found[position]
                    return str(chosen.get("hidden", chosen["value"]) if hidden else chosen["value"])
                if ref.startswith("@"):
                    key = ref[1:]
                    if key not in context:
                        raise TruthError(f"{node['rule']}: nothing earlier set {key}")
                    word, source = context[key]
                    used_from.add(source)
                    return word
                return ref

            tasks = [(a, tuple(value(p) for p in ps)) for a, ps in case.tasks]
            for source in used_from:
                if source == index - 1 and prepared[source]:
                    produced[source] = []
            produced.append(tasks)
            prepared.append(case.prepares)
            for key, ref in case.sets:
                context[key] = (value(ref), index)
        tasks = [task for group in produced for task in group]
        said = set() if hidden else {p for _, ps in tasks for p in ps}
        ahead = [t for word, first in self.first.items() if word in said for t in first]
        return TaskList.of([*ahead, *tasks])

    def _task_nodes(self, node: dict[str, Any]) -> Any:
        if "rule" in node and node["rule"] in self.rules:
            yield node
            return
        for child in node.get("children", ()):
            yield from self._task_nodes(child)


def walk(tree: dict[str, Any]) -> Iterator[dict[str, Any]]:
    """Every node of a derivation, depth first, in the order said."""
    stack = [tree]
    while stack:
        node = stack.pop()
        yield node
        stack.extend(reversed(node.get("children", ())))


def _wildcards(node: dict[str, Any]) -> dict[str, list[dict[str, Any]]]:
    """The wildcard nodes of a subtree by kind, in the order said."""
    found: dict[str, list[dict[str, Any]]] = {}
    for n in walk(node):
        kind = n.get("wildcard")
        if kind:
            found.setdefault(kind, []).append(n)
    return found


def _words(node: dict[str, Any], keep_verbs: bool = False) -> list[str]:
    """The words of a subtree, leaving out verb rules (``$vb...``) and the question wildcard."""
    if not keep_verbs and node.get("rule", "").startswith("vb"):
        return []
    if "text" in node:
        return [node["text"]]
    if "wildcard" in node:
        return [] if node["wildcard"] in ("question", "void") else [node["value"]]
    out: list[str] = []
    for child in node.get("children", ()):
        out.extend(_words(child, keep_verbs))
    return out


@dataclass(frozen=True)
class Staging:
    """What must be true in the world for the command to make sense."""

    objects: dict[str, str]
    people: dict[str, str]


def staging_of(tasks: TaskList, arena: Any, catalogue: Catalogue | None = None) -> Staging:
    """Objects on placements and people at places, as the task list presumes them (the
    ``staging`` rules of each task's record: the first that fits).

    An object looked for in a room is put on a placement of that room (its
    category's usual place when that is in the room), or stays the room when
    the room has no placement (it is then on the floor). Unnamed people
    (``man``, ``man_call``) are keyed by those words.
    """
    records = catalogue or default_catalogue()
    objects: dict[str, str] = {}
    people: dict[str, str] = {}
    placements = arena.placements
    for t in tasks:
        record = records.get(t.action_type)
        rule = next((r for r in record.staging if r.when.matches(t.params)), None) if record else None
        if rule is None:
            continue
        thing, place = rule.bind(t.params)
        if thing is None or place is None:
            continue
        if rule.person:
            people.setdefault(thing, place)
        elif thing in arena.objects:
            objects.setdefault(thing, _placement_for(thing, place, arena, placements))
        elif thing in arena.people or thing in UNNAMED_PEOPLE:
            people.setdefault(thing, place)
    return Staging(objects, people)


def _placement_for(obj: str, place: str, arena: Any, placements: dict[str, Any]) -> str:
    if place in placements:
        return place
    if place in arena.rooms:
        category = arena.categories.get(arena.objects[obj].category)
        default = getattr(category, "default_location", None)
        if default in placements and placements[default].room == place:
            return str(default)
        # a placement the robot may not take from (a bed) is no place to stage a thing to fetch
        in_room = sorted(n for n, loc in placements.items() if loc.room == place and loc.manipulable)
        if in_room:
            return in_room[0]
    return place
