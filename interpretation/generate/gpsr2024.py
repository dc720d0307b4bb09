"""The 2024-2026 GPSR command set as data: its structures filled with an arena's words, the
generator that draws them, and the ground truth of a filled structure.

``data/gpsr2024/command_set.yaml`` gives the structures (23 main, 14 follow-ups), the verb
classes and the word lists; ``data/gpsr2024/truth.yaml`` what each part means as tasks and how
the generator draws. `SlotWords` is every way an arena and the lists fill each slot (text said,
canonical values); the generator picks from it, and the strict matcher (``match2024``) reads a
line back with the same table, so both give the same truth for the same words.
"""

from __future__ import annotations

import random
import re
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from world_model import yamlfile

from ..tasks import TaskList
from ..vocabulary import DATA_DIR, Lexicon, canonical, display
from .truth import TruthError

COMMAND_SET_PATH = DATA_DIR / "gpsr2024" / "command_set.yaml"
TRUTH_PATH = DATA_DIR / "gpsr2024" / "truth.yaml"

_SLOT = re.compile(r"\{([a-z_0-9:]+)\}")
#: Slots that name a place (a second one, ``loc2``, is another place than those said before).
PLACE_SLOTS = frozenset({"room", "loc", "plcmt", "loc_or_room", "in_room_or_at_loc"})
PERSON_WORDS = ("persons", "person")


@dataclass(frozen=True)
class Part:
    """A main structure or a follow-up: its words and slots in order, and the follow-up slot
    it ends in (None: it ends the command)."""

    name: str
    text: str
    elements: tuple[str, ...]  # a literal word, or "{slot}"
    then: str | None = None
    category: str | None = None  # main structures: people | objects | both


@dataclass(frozen=True)
class Filler:
    """One way to fill a slot: the words said and the canonical values they mean."""

    text: str
    values: tuple[str, ...]
    kind: str = ""  # for a place: room | loc; for obj_or_cat: obj | cat

    @property
    def words(self) -> tuple[str, ...]:
        return tuple(self.text.split())


@dataclass(frozen=True)
class CommandSet:
    """The structures, follow-ups, verbs and lists of ``command_set.yaml`` with the truth and
    drawing weights of ``truth.yaml``."""

    verbs: Mapping[str, tuple[str, ...]]
    lists: Mapping[str, tuple[str, ...]]
    main: Mapping[str, Part]
    follow_ups: Mapping[str, Mapping[str, Part]]  # slot -> name -> part
    truth: Mapping[str, Mapping[str, Any]]
    weights: Mapping[str, Mapping[str, int]]
    at_loc: Mapping[str, tuple[str, ...]]

    @classmethod
    def load(cls, path: Path | str = COMMAND_SET_PATH, truth: Path | str = TRUTH_PATH) -> CommandSet:
        data = _read(path)
        table = _read(truth)
        main = {str(n): _part(str(n), spec) for n, spec in data["main"].items()}
        follow_ups = {str(slot): {str(n): _part(str(n), spec) for n, spec in parts.items()}
                      for slot, parts in data["follow_ups"].items()}
        names = set(main) | {n for parts in follow_ups.values() for n in parts}
        missing = sorted(names - set(table["parts"]))
        if missing:
            raise TruthError(f"{truth}: no truth for {', '.join(missing)}")
        return cls(
            verbs={str(k): tuple(str(v) for v in vs) for k, vs in data["verbs"].items()},
            lists={str(k): tuple(str(v) for v in vs) for k, vs in data["lists"].items()},
            main=main, follow_ups=follow_ups, truth=table["parts"],
            weights={str(k): dict(v) for k, v in table.get("weights", {}).items()},
            at_loc={str(k): tuple(v) for k, v in table.get("at_loc", {}).items()},
        )

    def part(self, name: str) -> Part:
        if name in self.main:
            return self.main[name]
        for parts in self.follow_ups.values():
            if name in parts:
                return parts[name]
        raise KeyError(name)

    @property
    def names(self) -> list[str]:
        """Every structure and follow-up name."""
        return list(self.main) + [n for parts in self.follow_ups.values() for n in parts]


def _read(path: Path | str) -> Any:
    with open(path, encoding="utf-8") as fh:
        return yamlfile.safe_load(fh)


def _part(name: str, spec: Mapping[str, Any]) -> Part:
    text = str(spec["text"])
    elements = tuple(w for w in _SLOT.sub(lambda m: f" {{{m.group(1)}}} ", text).split())
    return Part(name, text, elements, spec.get("then"), spec.get("category"))


class SlotWords:
    """Every filler of every slot for one arena: the arena's names and the command set's lists,
    with the canonical values the lexicon gives them."""

    def __init__(self, arena: Any, command_set: CommandSet, lexicon: Lexicon | None = None) -> None:
        lex = lexicon or Lexicon.load()
        self.command_set = command_set
        self.trash_bin: str | None = getattr(arena, "trash_bin", None)
        say = display
        rooms = [Filler(say(n), (n,), "room") for n in sorted(arena.rooms)]
        locs = [Filler(say(n), (n,), "loc") for n in sorted(arena.locations)]
        plcmts = [Filler(say(n), (n,), "loc") for n in sorted(arena.placements)]
        objs = [Filler(say(n), (n,), "obj") for n in sorted(arena.objects)]
        cats = sorted(arena.categories.items())
        cat_sing = [Filler(display(spec.singular), (n,), "cat") for n, spec in cats]
        cat_plur = [Filler(display(spec.plural), (n,), "cat") for n, spec in cats]
        lists = command_set.lists
        gestures = [self._described(p, lex, "gestures") for p in lists["gesture_person"]]
        poses = [self._described(p, lex, "postures") for p in lists["pose_person"]]
        gestures_pl = [self._described(p, lex, "gestures") for p in lists["gesture_persons"]]
        poses_pl = [self._described(p, lex, "postures") for p in lists["pose_persons"]]
        colours = [(c, _value(lex, "colours", c)) for c in lists["colours"]]
        garments = [(g, _value(lex, "garments", g)) for g in lists["garments"]]
        garments_pl = [(g, _value(lex, "garments", g)) for g in lists["garments_plural"]]
        self.table: dict[str, list[Filler]] = {
            "room": rooms, "loc": locs, "plcmt": plcmts, "obj": objs,
            "cat_sing": cat_sing, "cat_plur": cat_plur,
            "name": [Filler(say(n), (n,)) for n in sorted(arena.people)],
            "loc_or_room": locs + rooms,
            "obj_or_cat": objs + cat_sing,
            "in_room_or_at_loc": [Filler(f"in the {f.text}", f.values, "room") for f in rooms]
            + [Filler(f"at the {f.text}", f.values, "loc") for f in locs],
            "gesture_person": gestures, "pose_person": poses,
            "gesture_persons": gestures_pl, "pose_persons": poses_pl,
            "gesture_or_pose_person": gestures + poses,
            "gesture_or_pose_persons": gestures_pl + poses_pl,
            "person_info": [Filler(p, (canonical(p),)) for p in lists["person_info"]],
            "obj_comp": [Filler(p, (canonical(p),)) for p in lists["obj_comp"]],
            "talk": [Filler(p, (_value(lex, "information", p),)) for p in lists["talk"]],
            "question": [Filler(p, (_value(lex, "questions", p),)) for p in lists["question"]],
            "colour_garment": [Filler(f"{c} {g}", (cv, gv)) for c, cv in colours for g, gv in garments],
            "colour_garments": [Filler(f"{c} {g}", (cv, gv)) for c, cv in colours
                                for g, gv in garments_pl],
            "art": [Filler("a", ()), Filler("an", ())],
        }
        for slot, verbs in command_set.verbs.items():
            self.table[f"verb:{slot}"] = [Filler(v, ()) for v in verbs]

    @staticmethod
    def _described(phrase: str, lex: Lexicon, table: str) -> Filler:
        """"person raising their left arm" -> values (raising_left_arm,)."""
        words = [w for w in phrase.split() if w not in PERSON_WORDS]
        return Filler(phrase, (_value(lex, table, " ".join(words)),))

    def fillers(self, slot: str) -> list[Filler]:
        """The fillers of a slot (``loc2`` as ``loc``); KeyError for a slot nothing fills."""
        found = self.table.get(slot)
        if found is None:
            found = self.table[_base(slot)]
        return found


def _base(slot: str) -> str:
    """``loc2_or_room2`` -> ``loc_or_room``: a second place fills as the first."""
    return "_or_".join(p[:-1] if p.endswith("2") else p for p in slot.split("_or_"))


def _value(lex: Lexicon, table: str, phrase: str) -> str:
    value = lex.value_of(table, phrase)
    if value is None and table in ("information", "questions"):
        value = lex.value_of(table, f"a {phrase}") or lex.value_of(table, f"the {phrase}")
    if value is None:
        raise TruthError(f"the lexicon's {table} has no value for '{phrase}'")
    return value


@dataclass(frozen=True)
class FilledPart:
    """A part with its slots filled (slot -> filler)."""

    name: str
    fillers: Mapping[str, Filler] = field(default_factory=dict)

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name,
                "fillers": {k: {"text": f.text, "values": list(f.values)} for k, f in self.fillers.items()}}


def structure_name(parts: Sequence[FilledPart]) -> str:
    """``takeObjFromPlcmt+deliverObjToMe``."""
    return "+".join(p.name for p in parts)


def truth_of(parts: Sequence[FilledPart], command_set: CommandSet, trash_bin: str | None) -> TaskList:
    """The ground-truth task list of a filled command (``truth.yaml``)."""
    sets: dict[str, str] = {}
    out: list[list[tuple[str, tuple[str, ...]]]] = []
    prepared: set[str] = set()  # keys the part before set, when it only prepares
    for part in parts:
        spec = command_set.truth[part.name]
        tasks: list[tuple[str, tuple[str, ...]]] = []
        used: set[str] = set()
        for action_type, params in spec.get("tasks") or ():
            values: list[str] = []
            for p in params:
                values.extend(_param(str(p), part, sets, used, trash_bin))
            tasks.append((str(action_type), tuple(values)))
        if out and used & prepared:
            out[-1] = []  # the part before only took the robot there: this one goes there
        out.append(tasks)
        new = {str(k): _param(str(v), part, sets, set(), trash_bin) for k, v in (spec.get("sets") or {}).items()}
        sets.update({k: v[0] for k, v in new.items() if v})
        prepared = set(new) if spec.get("prepares") else set()
    return TaskList.of([t for tasks in out for t in tasks])


def _param(p: str, part: FilledPart, sets: Mapping[str, str], used: set[str],
           trash_bin: str | None) -> tuple[str, ...]:
    if p.startswith("$"):
        filler = part.fillers.get(p[1:])
        if filler is None:
            raise TruthError(f"{part.name}: the truth names ${p[1:]}, which the part does not fill")
        return filler.values
    if p == "@trash":
        if trash_bin is None:
            raise TruthError(f"{part.name}: the arena has no trash bin")
        return (trash_bin,)
    if p.startswith("@"):
        if p[1:] not in sets:
            raise TruthError(f"{part.name}: nothing earlier set {p}")
        used.add(p[1:])
        return (sets[p[1:]],)
    return (p,)


def render(parts: Sequence[FilledPart], command_set: CommandSet) -> str:
    """The command's words: every slot's filler in place; every {art} is the article of the
    first slot after the first {art} (as the official generator picks one for the command)."""
    elements = [(e, part) for part in parts for e in command_set.part(part.name).elements]
    article = None
    for i, (e, _) in enumerate(elements):
        if e == "{art}":
            nxt = next(((x, p) for x, p in elements[i + 1:] if x.startswith("{")), None)
            if nxt is not None:
                text = nxt[1].fillers[nxt[0][1:-1]].text
                article = "an" if text[:1] in "aeiou" else "a"
            break
    words = []
    for e, part in elements:
        if e == "{art}":
            words.append(article or "a")
        elif e.startswith("{"):
            words.append(part.fillers[e[1:-1]].text)
        else:
            words.append(e)
    return " ".join(words)


class Generator:
    """Draws commands of the 2024-2026 set in one arena, as the later revision of the official
    generator draws them (``truth.yaml`` weights); seeded."""

    def __init__(self, arena: Any, command_set: CommandSet | None = None) -> None:
        self.command_set = command_set or CommandSet.load()
        self.words = SlotWords(arena, self.command_set)

    def draw(self, rng: random.Random, structure: str | None = None) -> list[FilledPart]:
        """One command's parts (``structure``: this main structure)."""
        cs = self.command_set
        category = rng.choice(("people", "objects"))
        if structure is None:
            names = [n for n, p in cs.main.items() if p.category in (category, "both")]
            weights = [cs.weights.get(category, {}).get(n, 1) for n in names]
            structure = rng.choices(names, weights=weights)[0]
        elif cs.main[structure].category in ("people", "objects"):
            category = str(cs.main[structure].category)
        part = cs.main[structure]
        parts: list[Part] = [part]
        while part.then is not None:
            options = list(cs.follow_ups[part.then])
            if part.then == "atLoc":
                options = [o for o in options if o in cs.at_loc.get(category, options)]
            if self.words.trash_bin is None:
                options = [o for o in options if "@trash" not in _refs(cs.truth[o])]
            part = cs.follow_ups[part.then][rng.choice(options)]
            parts.append(part)
        return self._fill(parts, rng)

    def _fill(self, parts: Iterable[Part], rng: random.Random) -> list[FilledPart]:
        said: set[str] = set()
        out = []
        for part in parts:
            fillers: dict[str, Filler] = {}
            for e in part.elements:
                if not e.startswith("{"):
                    continue
                slot = e[1:-1]
                options = self.words.fillers(slot)
                if _base(slot) in PLACE_SLOTS or _base(slot) == "plcmt":
                    options = [f for f in options if f.values[0] not in said] or options
                choice = rng.choice(options)
                fillers[slot] = choice
                if _base(slot) in PLACE_SLOTS or _base(slot) == "plcmt":
                    said.add(choice.values[0])
            out.append(FilledPart(part.name, fillers))
        return out

    def text_and_truth(self, parts: Sequence[FilledPart]) -> tuple[str, TaskList]:
        return render(parts, self.command_set), truth_of(parts, self.command_set, self.words.trash_bin)


def _refs(spec: Mapping[str, Any]) -> set[str]:
    return {str(p) for _, params in spec.get("tasks") or () for p in params}
