"""Questions about the robot's beliefs, answered with data and with an English sentence.

Each question returns a frozen dataclass whose fields carry the answer for
programs (the executor, tests, traces) and whose `sentence` is what the robot
says, with the evidence behind it, as the thesis's Open Challenge asked:
"I saw the coke on the desk 2 minutes ago", "I don't know where the soup is".
All questions read only the `WorldModel`; none changes it.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from world_model.arena import Arena, ObjectSpec, Pose2D
from world_model.attributes import Comparison, extreme_object
from world_model.beliefs import (
    ACTED,
    CLOTHES_ATTRIBUTES,
    COUNTED_OBJECTS,
    COUNTED_PEOPLE,
    HELD_BY_PERSON,
    HELD_BY_ROBOT,
    LOST,
    NOT_FOUND,
    OBJECT,
    PERSON,
    PERSON_ATTRIBUTES,
    PRIOR,
    SEEN,
    STATUS_EXPECTED,
    STATUS_GIVEN,
    STATUS_HELD,
    STATUS_LOST,
    STATUS_MISSING,
    STATUS_SEEN,
    TOLD,
    Counting,
    Item,
    Perception,
    Provenance,
)
from world_model.world import WorldModel

#: Evidence older than this (simulated seconds) counts as old for `uncertain`.
OLD_EVIDENCE = 300.0


def describe_age(seconds: float | None) -> str:
    """How long ago, in words: "just now", "40 seconds ago", "2 minutes ago", "an hour ago"."""
    if seconds is None:
        return "some time ago"
    s = max(0.0, seconds)
    if s < 10:
        return "just now"
    if s < 90:
        return f"{int(round(s))} seconds ago"
    minutes = int(round(s / 60.0))
    if minutes < 60:
        return f"{minutes} minutes ago"
    hours = int(round(s / 3600.0))
    return "an hour ago" if hours == 1 else f"{hours} hours ago"


def _the(arena: Arena, name: str) -> str:
    """A thing's name as spoken with its article ("the coke", "anna")."""
    if name in arena.people:
        return arena.display(name).title()
    if arena.resolve(name) is None:  # a person's track id ("person_1")
        return arena.display(name)
    return f"the {arena.display(name)}"


def _named(model: WorldModel, name: str) -> bool:
    """Whether a person is known by name (an arena person, or a name learnt), not a track id."""
    if name in model.arena.people:
        return True
    item = model.item(name)
    return item is not None and item.type == PERSON and "name" in item.attributes


def _who(model: WorldModel, name: str) -> str:
    """A person as spoken: their name ("Anna", a name learnt: "Jack"), or "a person I don't
    know" for a track id; other things as `_the` says them."""
    item = model.item(name)
    if item is not None and item.type == PERSON:
        return model.arena.display(item.name).title() if _named(model, item.name) else "a person I don't know"
    return _the(model.arena, name)


def _article(words: str) -> str:
    return f"an {words}" if words[:1] in "aeiou" else f"a {words}"


def _garment(garment: str, plural: bool = False) -> str:
    said = garment.replace("_", "-") if garment == "t_shirt" else garment.replace("_", " ")
    return said + "s" if plural else said


def clothes_phrase(attributes: Mapping[str, str], plural: bool = False) -> str:
    """What a person wears, as said: "a red jacket", "an orange t-shirt", "a red top", "a
    jacket" ("red jackets" for several); "" when neither colour nor garment is known."""
    colour, garment = attributes.get("colour", ""), attributes.get("garment", "")
    if not colour and not garment:
        return ""
    words = " ".join(w for w in (colour.replace("_", " "), _garment(garment or "top", plural)) if w)
    return words if plural else _article(words)


def _doing(attributes: Mapping[str, str]) -> list[str]:
    """A person's posture and gesture as said ("sitting", "raising left arm")."""
    return [attributes[k].replace("_", " ") for k in ("posture", "gesture") if attributes.get(k)]


def person_description(model: WorldModel, name: str) -> str:
    """Who a person is and what the robot judged of them: "Anna, sitting and waving, wearing
    a red jacket", "a person I don't know, standing"."""
    item = model.item(name)
    who = _who(model, name)
    if item is None or item.type != PERSON:
        return who
    attrs = dict(item.attributes)
    parts = [who]
    doing = _doing(attrs)
    if doing:
        parts.append(" and ".join(doing))
    wears = clothes_phrase(attrs)
    if wears:
        parts.append(f"wearing {wears}")
    return ", ".join(parts)


def _pronoun(model: WorldModel, name: str, subject: bool = True) -> str:
    item = model.item(name)
    gender = item.attributes.get("gender") if item is not None else None
    if gender == "female":
        return "she" if subject else "her"
    if gender == "male":
        return "he" if subject else "him"
    return "they" if subject else "them"


def _teller(p: Provenance) -> str:
    who = p.by or "someone"
    return "The operator" if who == "operator" else who.replace("_", " ").title()


def _at(arena: Arena, place: str | None) -> str:
    """"on the desk", "in the kitchen"."""
    if place is None:
        return "somewhere"
    if place in arena.locations:
        return f"on the {arena.display(place)}"
    return f"in the {arena.display(place)}"


def _age(now: float, p: Provenance) -> float | None:
    return None if p.time is None else now - p.time


def _name_of(arena: Arena, model: WorldModel, word: str) -> str:
    canon = arena.resolve(word)
    if canon is not None:
        return canon
    item = model.item(word)
    return item.name if item is not None else "_".join(word.strip().lower().split())


# --------------------------------------------------------------------------- where is X


@dataclass(frozen=True)
class WhereAnswer:
    """Where the robot believes a thing is, and why."""

    subject: str
    known: bool
    status: str | None
    zone: str | None
    room: str | None
    holder: str | None
    source: str | None
    age: float | None
    provenance: Provenance | None
    sentence: str


def where_is(model: WorldModel, name: str, now: float | None = None) -> WhereAnswer:
    """Where is X (object or person), with the evidence and how old it is."""
    arena = model.arena
    now = model.now if now is None else now
    subject = _name_of(arena, model, name)
    item = model.item(name)
    if item is None:
        return WhereAnswer(subject, False, None, None, None, None, None, None, None,
                           f"I don't know anything called {arena.display(subject)}.")
    the = _who(model, item.name) if item.type == PERSON and _named(model, item.name) else _the(arena, item.name)
    p = item.provenance
    age = _age(now, p)
    holder = item.possession.holder if item.possession and item.possession.kind != "placement" else None
    sentence = _where_sentence(model, item, the, now)
    return WhereAnswer(item.name, item.known, item.status, item.zone, item.room, holder, p.source, age, p, sentence)


def _where_sentence(model: WorldModel, item: Item, the: str, now: float) -> str:
    arena = model.arena
    p = item.provenance
    when = describe_age(_age(now, p))
    if item.status == STATUS_HELD:
        return f"I am holding {the}; I took it {when}."
    if item.status == STATUS_GIVEN and item.possession is not None:
        holder = item.possession.holder
        return f"I gave {the} to {_the(arena, holder)} {when}."
    if item.status == STATUS_SEEN and p.source == ACTED:
        return f"I put {the} {_at(arena, item.zone)} {when}."
    if item.status == STATUS_SEEN:
        return f"I saw {the} {_at(arena, item.zone)} {when}."
    if item.status == STATUS_EXPECTED and p.source == TOLD:
        sentence = f"{_teller(p)} told me {when} that {the} is {_at(arena, item.zone)}"
        sentence += f", but {item.doubt}." if item.doubt else "; I have not seen it there myself."
        return sentence
    if item.status == STATUS_EXPECTED and p.source == PRIOR:
        if item.type == PERSON:
            return (f"{the} is usually {_at(arena, item.zone)}, but I have not seen "
                    f"{_pronoun(model, item.name, subject=False)} yet.")
        return f"{the.capitalize()} is usually {_at(arena, item.zone)}, but I have not checked yet."
    if item.status == STATUS_EXPECTED:
        return f"I believe {the} is {_at(arena, item.zone)}."
    sentence = f"I don't know where {the} is."
    last = item.last_known
    if last is not None and last.provenance.source in (SEEN, ACTED, TOLD):
        verb = {SEEN: "saw", ACTED: "left", TOLD: "was told about"}[last.provenance.source]
        sentence += (f" I last {verb} it {_at(arena, last.zone or last.room)}"
                     f" {describe_age(_age(now, last.provenance))}")
        if item.status == STATUS_MISSING and p.source == NOT_FOUND:
            sentence += f", but it was not there when I looked {when}."
        elif item.status == STATUS_LOST:
            sentence += f", and lost sight of {_pronoun(model, item.name, subject=False)} {when}."
        else:
            sentence += "."
    elif item.status == STATUS_MISSING:
        sentence += f" It was not {_at(arena, (last.zone if last else None))} when I looked {when}."
    elif item.status == STATUS_LOST:
        sentence = f"I lost sight of {the} {when}; I don't know where {_pronoun(model, item.name)} is."
    return sentence


# --------------------------------------------------------------------------- what is on / in


@dataclass(frozen=True)
class ContentsAnswer:
    """What the robot believes is on a placement or in a room."""

    place: str
    objects: tuple[str, ...]
    people: tuple[str, ...]
    confirmed: tuple[str, ...]
    sentence: str


def what_is_at(model: WorldModel, place: str) -> ContentsAnswer:
    """What is on a placement, or in a room (objects and people)."""
    arena = model.arena
    canon = arena.resolve(place)
    if canon not in arena.locations and canon not in arena.rooms:
        return ContentsAnswer(_name_of(arena, model, place), (), (), (),
                              f"I know no place called {arena.display(_name_of(arena, model, place))}.")
    assert canon is not None
    is_room = canon in arena.rooms
    objects, people, confirmed = [], [], []
    for item in model.items():
        if not item.known or item.status in (STATUS_HELD, STATUS_GIVEN):
            continue
        here = item.zone == canon or (is_room and item.room == canon)
        if item.type == OBJECT and here:
            objects.append(item.name)
            if item.status == STATUS_SEEN:
                confirmed.append(item.name)
        elif item.type == PERSON and is_room and here and item.status == STATUS_SEEN:
            people.append(item.name)
    where = _at(arena, canon)
    parts = [_the(arena, o) for o in objects] + [_the(arena, p) for p in people]
    if not parts:
        sentence = f"As far as I know there is nothing {where}."
    else:
        sentence = f"{where.capitalize()} I believe there {'is' if len(parts) == 1 else 'are'} {_join(parts)}."
        unconfirmed = [o for o in objects if o not in confirmed]
        if unconfirmed and confirmed:
            sentence += f" I have seen {_join([_the(arena, o) for o in confirmed])} myself."
        elif unconfirmed and objects:
            sentence += " I have not checked myself."
    return ContentsAnswer(canon, tuple(objects), tuple(people), tuple(confirmed), sentence)


def _join(words: list[str], comma: str = ",") -> str:
    """"a, b and c" (with ``comma`` ";" when the words have commas of their own: "a, b; and c")."""
    if len(words) <= 1:
        return "".join(words)
    last = f"{comma} and " if comma != "," else " and "
    return f"{comma} ".join(words[:-1]) + last + words[-1]


def _judged(model: WorldModel, name: str) -> bool:
    item = model.item(name)
    return item is not None and any(item.attributes.get(k) for k in ("posture", "gesture", "colour", "garment"))


# --------------------------------------------------------------------------- how many people


@dataclass(frozen=True)
class CountAnswer:
    """How many people the robot has seen (in a room, or anywhere)."""

    room: str | None
    count: int
    names: tuple[str, ...]
    sentence: str


def how_many_people(model: WorldModel, room: str | None = None) -> CountAnswer:
    """People the robot saw and still believes in `room`; without a room, everyone it has seen."""
    arena = model.arena
    canon = None
    if room is not None:
        canon = arena.resolve(room)
        if canon not in arena.rooms:
            return CountAnswer(room, 0, (), f"I know no room called {room}.")
    names = []
    for item in model.items(PERSON):
        ever_seen = item.provenance.source == SEEN or (
            item.last_known is not None and item.last_known.provenance.source == SEEN)
        if canon is None and ever_seen:
            names.append(item.name)
        elif canon is not None and item.status == STATUS_SEEN and item.room == canon:
            names.append(item.name)
    n = len(names)
    people = "one person" if n == 1 else f"{n} people"
    if canon is None:
        sentence = f"I have seen {people}." if n else "I have not seen anybody yet."
    else:
        sentence = f"I saw {people} in the {arena.display(canon)}." if n else \
            f"I have not seen anybody in the {arena.display(canon)}."
    return CountAnswer(canon, n, tuple(names), sentence)


# --------------------------------------------------------------------------- who has X


@dataclass(frozen=True)
class HolderAnswer:
    """Who (or what) has an object: the robot, a person, a placement, or nobody known."""

    subject: str
    holder: str | None
    holder_kind: str | None
    provenance: Provenance | None
    sentence: str


def who_has(model: WorldModel, obj: str, now: float | None = None) -> HolderAnswer:
    arena = model.arena
    now = model.now if now is None else now
    item = model.item(obj)
    subject = _name_of(arena, model, obj)
    if item is None or item.type != OBJECT:
        return HolderAnswer(subject, None, None, None, f"I know no object called {arena.display(subject)}.")
    the = _the(arena, item.name)
    poss = item.possession
    when = describe_age(_age(now, item.provenance))
    if poss is None or not item.known:
        return HolderAnswer(item.name, None, None, item.provenance, f"I don't know who has {the}.")
    if poss.kind == HELD_BY_ROBOT:
        return HolderAnswer(item.name, "robot", poss.kind, item.provenance, f"I have {the}.")
    if poss.kind == HELD_BY_PERSON:
        return HolderAnswer(item.name, poss.holder, poss.kind, item.provenance,
                            f"{_the(arena, poss.holder)} has {the}; I gave it to "
                        f"{_pronoun(model, poss.holder, subject=False)} {when}.")
    return HolderAnswer(item.name, poss.holder, poss.kind, item.provenance,
                        f"Nobody has {the}; it is {_at(arena, poss.holder)}.")


# --------------------------------------------------------------------------- describe what you see


@dataclass(frozen=True)
class DescriptionAnswer:
    """What the last perception reported."""

    perception: Perception | None
    objects: tuple[str, ...]
    people: tuple[str, ...]
    sentence: str


def describe_what_you_see(model: WorldModel, now: float | None = None) -> DescriptionAnswer:
    arena = model.arena
    now = model.now if now is None else now
    last = model.last_perception
    if last is None:
        return DescriptionAnswer(None, (), (), "I have not looked at anything yet.")
    parts = [_the(arena, o) for o in last.objects]
    # each person with what the robot judged of them; strangers it judged nothing of, together
    described = [p for p in last.people if _named(model, p) or _judged(model, p)]
    strangers = [p for p in last.people if p not in described]
    parts += [person_description(model, p) for p in described]
    if strangers:
        parts.append("a person I don't know" if len(strangers) == 1 else f"{len(strangers)} people I don't know")
    where = f" {_at(arena, last.place)}" if last.place else ""
    when = describe_age(now - last.time)
    if parts:
        sentence = f"When I looked{where} {when} I saw {_join(parts, ';' if any(',' in x for x in parts) else ',')}."
    else:
        sentence = f"When I looked{where} {when} I saw nothing I know."
    if last.missing:
        sentence += f" I did not see {_join([_the(arena, m) for m in last.missing])}."
    return DescriptionAnswer(last, last.objects, last.people, sentence)


# --------------------------------------------------------------------------- about a person


@dataclass(frozen=True)
class PersonAnswer:
    """What the robot knows about a person."""

    name: str
    known: bool
    gender: str | None
    room: str | None
    pose: Pose2D | None
    attributes: dict[str, str]
    has: tuple[str, ...]
    provenance: Provenance | None
    sentence: str


def about_person(model: WorldModel, name: str, now: float | None = None) -> PersonAnswer:
    arena = model.arena
    now = model.now if now is None else now
    item = model.item(name)
    subject = _name_of(arena, model, name)
    if item is None or item.type != PERSON:
        return PersonAnswer(subject, False, None, None, None, {}, (), None,
                            f"I know nobody called {arena.display(subject)}.")
    attrs = dict(item.attributes)
    has = tuple(o.name for o in model.items(OBJECT)
                if o.possession is not None and o.possession.kind == HELD_BY_PERSON
                and o.possession.holder == item.name and o.status == STATUS_GIVEN)
    display = _who(model, item.name)
    pronoun = _pronoun(model, item.name).capitalize()
    facts = [where_is(model, item.name, now).sentence]
    extras = [attrs[k] for k in ("posture", "gesture") if k in attrs and item.status == STATUS_SEEN]
    if extras:
        facts.append(f"{pronoun} was {' and '.join(e.replace('_', ' ') for e in extras)}.")
    wears = clothes_phrase(attrs)
    if wears:
        behind = any(item.evidence[k].from_front is False for k in CLOTHES_ATTRIBUTES if k in item.evidence)
        facts.append(f"{pronoun} {'was' if pronoun != 'They' else 'were'} wearing {wears}"
                     + (f", as far as I could tell from behind {_pronoun(model, item.name, subject=False)}."
                        if behind else "."))
    if has:
        facts.append(f"{pronoun} has {_join([_the(arena, o) for o in has])}.")
    if "gender" in attrs and item.name in arena.people:
        facts.insert(0, f"{display} is a {'woman' if attrs['gender'] == 'female' else 'man'}.")
    return PersonAnswer(item.name, item.known, attrs.get("gender"), item.room if item.known else None,
                        item.pose if item.known else None, attrs, has, item.provenance, " ".join(facts))


# --------------------------------------------------------------------------- what is uncertain


@dataclass(frozen=True)
class UncertainBelief:
    """One belief the robot should not rely on, and why."""

    name: str
    reason: str
    provenance: Provenance
    attribute: str | None = None  # the attribute in doubt (a person's colour), None: the whole belief


def _uncertain_attributes(item: Item, now: float, max_age: float, old_already: bool) -> list[UncertainBelief]:
    """A person's attributes not to rely on: clothes judged only from behind, and (unless the
    whole belief is already doubted) posture, gesture or clothes judged long ago."""
    found: list[UncertainBelief] = []
    behind = [k for k in CLOTHES_ATTRIBUTES if k in item.evidence and item.evidence[k].from_front is False]
    if behind:
        found.append(UncertainBelief(item.name, f"{' and '.join(behind)} judged only from behind",
                                     item.evidence[behind[0]].provenance, attribute=behind[0]))
    if old_already:
        return found
    for key in PERSON_ATTRIBUTES:
        evidence = item.evidence.get(key)
        age = _age(now, evidence.provenance) if evidence is not None else None
        if evidence is not None and age is not None and age > max_age:
            found.append(UncertainBelief(item.name, f"{key} judged {describe_age(age)}", evidence.provenance,
                                         attribute=key))
    return found


@dataclass(frozen=True)
class UncertainAnswer:
    beliefs: tuple[UncertainBelief, ...] = field(default_factory=tuple)
    sentence: str = ""


def uncertain(model: WorldModel, now: float | None = None, max_age: float = OLD_EVIDENCE,
              include_priors: bool = False) -> UncertainAnswer:
    """Beliefs whose evidence is contradicted, old, lost, or (with `include_priors`) never
    checked; and a person's attributes judged only from behind (clothes) or long ago."""
    now = model.now if now is None else now
    found: list[UncertainBelief] = []
    for item in model.items():
        if item.type not in (OBJECT, PERSON):
            continue
        p = item.provenance
        age = _age(now, p)
        flagged = len(found)
        if item.doubt:
            found.append(UncertainBelief(item.name, f"contradicted: {item.doubt}", p))
        elif item.status == STATUS_LOST or p.source == LOST:
            found.append(UncertainBelief(item.name, "lost sight of", p))
        elif item.known and p.source in (SEEN, TOLD, ACTED) and age is not None and age > max_age:
            found.append(UncertainBelief(item.name, f"evidence is old ({describe_age(age)})", p))
        elif include_priors and item.known and p.source == PRIOR:
            found.append(UncertainBelief(item.name, "never checked (prior from the arena file)", p))
        if item.type == PERSON:
            found += _uncertain_attributes(item, now, max_age, old_already=len(found) > flagged)
    if not found:
        sentence = "I am not unsure about anything I know."
    else:
        lines = [f"{_who(model, b.name)} ({b.reason})" for b in found]
        sentence = f"I am unsure about {_join(lines)}."
    return UncertainAnswer(tuple(found), sentence)


# --------------------------------------------------------------------------- what was counted


@dataclass(frozen=True)
class CountedAnswer:
    """What the robot counted at a place (every look there merged; each thing once)."""

    place: str
    what: Counting
    counted: bool
    count: int
    names: tuple[str, ...]
    looks: int
    provenance: Provenance | None
    sentence: str


def _counting(arena: Arena, what: Counting | str) -> Counting | None:
    """A count's subject from a word: "" or "objects" for any object, "people" (or "person"),
    a category word; None for a word that is neither."""
    if isinstance(what, Counting):
        return what
    word = "_".join(what.strip().lower().split())
    if word in ("", COUNTED_OBJECTS, "object", "things"):
        return Counting.objects()
    if word in (COUNTED_PEOPLE, "person", "persons"):
        return Counting.people()
    canon = arena.resolve(word)
    return Counting.objects(canon) if canon in arena.categories else None


def counted_noun(arena: Arena, what: Counting, n: int) -> str:
    """What was counted, as said after the number: "drinks", "drink", "objects", "people
    sitting", "people wearing red jackets", "person waving"."""
    if what.kind == COUNTED_OBJECTS:
        if not what.category:
            return "object" if n == 1 else "objects"
        category = arena.categories.get(what.category)
        word = (category.singular if n == 1 else category.plural) if category else what.category
        return arena.display(word)
    words = ["person" if n == 1 else "people", *_doing(what.filters)]
    wears = clothes_phrase(what.filters, plural=n != 1)
    if wears:
        words.append(f"wearing {wears}")
    return " ".join(words)


def count_at(model: WorldModel, place: str, what: Counting | str = "", now: float | None = None) -> CountedAnswer:
    """How many of `what` (objects of a category, people matching a description) the robot
    counted at `place`, over all its looks there: "I counted 3 drinks on the bookcase just now."."""
    arena = model.arena
    now = model.now if now is None else now
    canon = arena.resolve(place)
    subject = _counting(arena, what)
    if canon not in arena.locations and canon not in arena.rooms:
        subject = subject or Counting.objects()
        return CountedAnswer(_name_of(arena, model, place), subject, False, 0, (), 0, None,
                             f"I know no place called {arena.display(_name_of(arena, model, place))}.")
    assert canon is not None
    if subject is None:
        return CountedAnswer(canon, Counting.objects(), False, 0, (), 0, None,
                             f"I do not know what {arena.display(str(what))} are.")
    item = model.count(canon, subject)
    where = _at(arena, canon)
    if item is None:
        return CountedAnswer(canon, subject, False, 0, (), 0, None,
                             f"I have not counted the {counted_noun(arena, subject, 2)} {where} yet.")
    n = item.num
    number = "no" if n == 0 else str(n)
    sentence = (f"I counted {number} {counted_noun(arena, subject, n)} {where} "
                f"{describe_age(_age(now, item.provenance))}.")
    names = tuple(m.name for m in item.members if m.name)
    return CountedAnswer(canon, subject, True, n, names, int(item.attributes.get("views", "1")), item.provenance,
                         sentence)


# --------------------------------------------------------------------------- the biggest, the heaviest ...


@dataclass(frozen=True)
class ExtremeAnswer:
    """Which object the robot saw at a place wins a comparison ("the heaviest drink")."""

    place: str
    comparison: str
    category: str | None
    looked: bool
    candidates: tuple[str, ...]
    winner: str | None
    sentence: str


def extreme_at(model: WorldModel, comparison: Comparison | str, place: str, category: str = "") -> ExtremeAnswer:
    """The biggest, heaviest, thinnest ... of the objects (of `category`, "" for any) the robot
    believes it saw on a placement (or in a room), judged by the arena's shapes, sizes and
    masses (`attributes.extreme_object`): "The heaviest drink I saw on the bookcase is the
    coke."; "I have not looked at the desk yet." when it never looked there."""
    arena = model.arena
    canon = arena.resolve(place)
    word = str(comparison).strip().lower()
    cat = arena.resolve(category) if category else None
    if canon not in arena.locations and canon not in arena.rooms:
        return ExtremeAnswer(_name_of(arena, model, place), word, cat, False, (), None,
                             f"I know no place called {arena.display(_name_of(arena, model, place))}.")
    assert canon is not None
    try:
        which = Comparison(word)
    except ValueError:
        return ExtremeAnswer(canon, word, cat, False, (), None, f"I cannot tell which is the {word}.")
    if category and cat not in arena.categories:
        return ExtremeAnswer(canon, which, None, False, (), None,
                             f"I do not know what {arena.display(category)} are.")
    noun = arena.display(arena.categories[cat].singular) if cat else "object"
    nouns = arena.display(arena.categories[cat].plural) if cat else "objects"
    where = _at(arena, canon)
    if model.looked_at(canon) is None:
        return ExtremeAnswer(canon, which, cat, False, (), None,
                             f"I have not looked {'at' if canon in arena.locations else 'in'} the "
                             f"{arena.display(canon)} yet.")
    is_room = canon in arena.rooms
    specs: list[ObjectSpec] = []
    for item in model.items(OBJECT):
        here = item.zone == canon or (is_room and item.room == canon)
        spec = arena.objects.get(item.name)
        if here and item.status == STATUS_SEEN and spec is not None and (cat is None or spec.category == cat):
            specs.append(spec)
    best = extreme_object(which, specs)
    candidates = tuple(sorted(s.name for s in specs))
    if best is None:
        return ExtremeAnswer(canon, which, cat, True, (), None, f"I saw no {nouns} {where}.")
    if len(specs) == 1:
        sentence = f"The only {noun} I saw {where} is {_the(arena, best.name)}."
    else:
        sentence = f"The {which} {noun} I saw {where} is {_the(arena, best.name)}."
    return ExtremeAnswer(canon, which, cat, True, candidates, best.name, sentence)
