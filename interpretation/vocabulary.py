"""What words the interpreter knows: the grammar's lexicon plus an arena's nouns.

The lexicon (``data/lexicon.yaml``) is the language of the commands: verbs
with their classes, talk phrases, unnamed people and function words. The
arena gives every noun: rooms, placements, beacons, objects, categories,
names, gestures and aliases. Nothing about a particular arena is written in
code: a new arena file gives a new vocabulary.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from world_model import yamlfile

DATA_DIR = Path(__file__).parent / "data"
LEXICON_PATH = DATA_DIR / "lexicon.yaml"

# Noun types, as in the thesis's syntax (figure 3-2) plus the arena's kinds.
NOUN_TYPES = (
    "person",
    "room",
    "placement",
    "beacon",
    "object",
    "category",
    "gesture",
    "posture",
    "colour",
    "garment",
    "clothes",
    "person_info",
    "comparison",
    "question",
    "information",
)


def canonical(phrase: str) -> str:
    """A phrase as a param word: lower case, apostrophes dropped, words joined by '_'."""
    return "_".join(phrase.lower().replace("'", "").replace("_", " ").split())


def display(word: str) -> str:
    """A param word as people say it (``kitchen_table`` -> ``kitchen table``)."""
    return word.replace("_", " ")


@dataclass(frozen=True)
class Entry:
    """One phrase the matcher substitutes by a keyword (the thesis's keyword substitution).

    ``tag`` is the syntax tag (``vrb`` or ``noun``); ``types`` the noun types
    (a location can be both a placement and a beacon); ``verbs`` the verb
    classes of a verb.
    """

    phrase: str
    word: str
    tag: str
    types: frozenset[str] = frozenset()
    verbs: frozenset[str] = frozenset()
    attrs: tuple[str, ...] = ()  # a described person's description: (gesture,), (colour, garment)


@dataclass(frozen=True)
class Describe:
    """How a described person is worded (lexicon ``describe``): templates with ``{person}``,
    ``{value}`` (a gesture or posture phrase), ``{colour}`` and ``{garment}``."""

    person_words: tuple[str, ...] = ()
    gesture: tuple[str, ...] = ()
    posture: tuple[str, ...] = ()
    clothes: tuple[str, ...] = ()
    worn: tuple[str, ...] = ()


@dataclass(frozen=True)
class Lexicon:
    """The grammar's words, read from a YAML data file."""

    verbs: dict[str, frozenset[str]]
    information: dict[str, tuple[str, ...]]
    questions: dict[str, tuple[str, ...]]
    people: dict[str, tuple[str, ...]]
    prepositions: frozenset[str]
    pronouns: dict[str, str]
    sequence: frozenset[str]
    fillers: frozenset[str]
    gestures: dict[str, tuple[str, ...]] = field(default_factory=dict)
    postures: dict[str, tuple[str, ...]] = field(default_factory=dict)
    colours: dict[str, tuple[str, ...]] = field(default_factory=dict)
    garments: dict[str, tuple[str, ...]] = field(default_factory=dict)
    person_info: dict[str, tuple[str, ...]] = field(default_factory=dict)
    comparisons: dict[str, tuple[str, ...]] = field(default_factory=dict)
    describe: Describe = Describe()
    trash: tuple[str, ...] = ()
    places: dict[str, tuple[str, ...]] = field(default_factory=dict)
    unsaid: dict[str, tuple[str, ...]] = field(default_factory=dict)

    @classmethod
    def load(cls, path: Path | str = LEXICON_PATH) -> Lexicon:
        """Read a lexicon file (the package's by default)."""
        with open(path, encoding="utf-8") as fh:
            data = yamlfile.safe_load(fh)
        pronouns: dict[str, str] = {}
        for word, phrases in data.get("pronouns", {}).items():
            for p in phrases:
                pronouns[str(p).lower()] = str(word)
        return cls(
            verbs={str(k).lower(): frozenset(v) for k, v in data.get("verbs", {}).items()},
            information=_phrase_table(data.get("information", {})),
            questions=_phrase_table(data.get("questions", {})),
            people=_phrase_table(data.get("people", {})),
            prepositions=frozenset(str(p).lower() for p in data.get("prepositions", [])),
            pronouns=pronouns,
            sequence=frozenset(str(p).lower() for p in data.get("sequence", [])),
            fillers=frozenset(str(p).lower() for p in data.get("fillers", [])),
            gestures=_phrase_table(data.get("gestures", {})),
            postures=_phrase_table(data.get("postures", {})),
            colours=_phrase_table(data.get("colours", {})),
            garments=_phrase_table(data.get("garments", {})),
            person_info=_phrase_table(data.get("person_info", {})),
            comparisons=_phrase_table(data.get("comparisons", {})),
            describe=Describe(**{str(k): tuple(str(p).lower() for p in v)
                                 for k, v in (data.get("describe") or {}).items()}),
            trash=tuple(str(p).lower() for p in data.get("trash", [])),
            places=_phrase_table(data.get("places", {})),
            unsaid=_phrase_table(data.get("unsaid", {})),
        )

    def value_of(self, table: str, phrase: str) -> str | None:
        """The canonical value a phrase of a word table says (``gestures``: "rising left arm"
        -> raising_left_arm), or None."""
        phrase = " ".join(phrase.lower().split())
        for value, phrases in getattr(self, table).items():
            if phrase in phrases:
                return str(value)
        return None

    def function_words(self) -> dict[str, tuple[str, str]]:
        """Every single function word -> (syntax tag, word)."""
        table: dict[str, tuple[str, str]] = {}
        for w in self.fillers:
            table[w] = ("det", w)
        for w in self.sequence:
            table[w] = ("seq", w)
        for w in self.prepositions:
            table[w] = ("prep", w)
        for w, meaning in self.pronouns.items():
            table[w] = ("pron", meaning)
        return table


def _phrase_table(raw: Mapping[str, Iterable[str]]) -> dict[str, tuple[str, ...]]:
    return {str(k): tuple(str(p).lower() for p in v) for k, v in raw.items()}


def _names(collection: Any) -> list[str]:
    """Names from a mapping keyed by name, or a sequence of named things or strings."""
    if collection is None:
        return []
    if isinstance(collection, Mapping):
        return [str(k) for k in collection]
    out = []
    for item in collection:
        out.append(str(getattr(item, "name", item)))
    return out


@dataclass
class Vocabulary:
    """Every phrase the interpreter substitutes, with its keyword, tag and types.

    Built once per arena; the token matcher is compiled from ``entries``.
    ``kinds`` maps each canonical noun word to its noun types, for paraphrases
    and error messages.
    """

    lexicon: Lexicon
    entries: dict[str, Entry] = field(default_factory=dict)
    kinds: dict[str, frozenset[str]] = field(default_factory=dict)
    genders: dict[str, str] = field(default_factory=dict)
    arena_name: str = ""

    def add(self, phrase: str, word: str, tag: str, types: Iterable[str] = (),
            verbs: Iterable[str] = (), attrs: tuple[str, ...] = ()) -> None:
        """Add a phrase; a phrase already known gets the new types added to its own."""
        phrase = " ".join(phrase.lower().replace("_", " ").split())
        if not phrase:
            return
        old = self.entries.get(phrase)
        new_types = frozenset(types)
        new_verbs = frozenset(verbs)
        if old is not None:
            if old.word != word and old.tag == tag == "noun":
                # two names spelled alike: the first (the arena's own name) wins
                return
            new_types |= old.types
            new_verbs |= old.verbs
            if old.tag == "noun":
                tag, word = old.tag, old.word
        self.entries[phrase] = Entry(phrase, word, tag, new_types, new_verbs, attrs or
                                     (old.attrs if old is not None else ()))
        if tag == "noun":
            self.kinds[word] = self.kinds.get(word, frozenset()) | new_types

    def add_noun(self, name: str, noun_type: str) -> None:
        """Add an arena noun under its display form and its canonical form."""
        word = canonical(name)
        self.add(display(word), word, "noun", (noun_type,))

    @classmethod
    def from_arena(cls, arena: Any, lexicon: Lexicon | None = None) -> Vocabulary:
        """Build the vocabulary of an arena (``world_model.arena.Arena``)."""
        lex = lexicon or Lexicon.load()
        vocab = cls(lexicon=lex, arena_name=str(getattr(arena, "name", "")))
        vocab._add_lexicon()
        for name in _names(getattr(arena, "rooms", None)):
            vocab.add_noun(name, "room")
        for name in _names(getattr(arena, "placements", None)):
            vocab.add_noun(name, "placement")
        for name in _names(getattr(arena, "beacons", None)):
            vocab.add_noun(name, "beacon")
        for name in _names(getattr(arena, "objects", None)):
            vocab.add_noun(name, "object")
        for name in _names(getattr(arena, "categories", None)):
            vocab.add_noun(name, "category")
        people = getattr(arena, "people", None) or {}
        for name in _names(people):
            vocab.add_noun(name, "person")
        if isinstance(people, Mapping):
            for name, spec in people.items():
                gender = getattr(spec, "gender", None)
                if gender:
                    vocab.genders[canonical(name)] = str(gender)
        categories = getattr(arena, "categories", None)
        if isinstance(categories, Mapping):
            for name, spec in categories.items():
                for form in (getattr(spec, "singular", None), getattr(spec, "plural", None)):
                    if form:
                        vocab.add(str(form), canonical(name), "noun", ("category",))
        trash = getattr(arena, "trash_bin", None)
        if trash:
            bin_types = vocab.kinds.get(canonical(str(trash)), frozenset()) | {"trash_bin"}
            vocab.kinds[canonical(str(trash))] = bin_types
            for phrase in lex.trash:
                vocab.add(phrase, canonical(str(trash)), "noun", bin_types)
        aliases = getattr(arena, "aliases", None) or {}
        for alias, target in aliases.items():
            word = canonical(str(target))
            types = vocab.kinds.get(word)
            if types:
                vocab.add(str(alias), word, "noun", types)
        vocab._add_attributes()
        return vocab

    def _add_lexicon(self) -> None:
        lex = self.lexicon
        for phrase, classes in lex.verbs.items():
            self.add(phrase, canonical(phrase), "vrb", verbs=classes)
        for table, noun_type in ((lex.information, "information"), (lex.questions, "question"),
                                 (lex.people, "person"), (lex.places, "exit"),
                                 (lex.unsaid, "unknown_room")):
            for word, phrases in table.items():
                for phrase in phrases:
                    self.add(phrase, word, "noun", (noun_type,))
                    first, _, rest = phrase.partition(" ")
                    if first in ("the", "a", "an") and rest:
                        self.add(rest, word, "noun", (noun_type,))

    def _add_attributes(self) -> None:
        """The description and comparison words; after the arena's names, so an object the
        arena calls "orange" stays the object (the colour is said within its phrases)."""
        lex = self.lexicon
        for table, noun_type in ((lex.gestures, "gesture"), (lex.postures, "posture"),
                                 (lex.colours, "colour"), (lex.garments, "garment"),
                                 (lex.person_info, "person_info"), (lex.comparisons, "comparison")):
            for word, phrases in table.items():
                for phrase in phrases:
                    self.add(phrase, word, "noun", (noun_type,))
        self._add_descriptions()

    def _add_descriptions(self) -> None:
        """Described people as one keyword each: "person raising their left arm" is the
        person ``man`` with the description (raising_left_arm,)."""
        lex = self.lexicon
        d = lex.describe
        person = ("person",)
        for kind, table in (("gesture", lex.gestures), ("posture", lex.postures)):
            for value, phrases in table.items():
                for phrase in phrases:
                    for form in _with_articles(getattr(d, kind)):
                        for who in d.person_words:
                            self.add(form.format(person=who, value=phrase), "man", "noun", person,
                                     attrs=(value,))
        for colour, colour_phrases in lex.colours.items():
            for garment, garment_phrases in lex.garments.items():
                for cp in colour_phrases:
                    for gp in garment_phrases:
                        for form in _with_articles(d.clothes):
                            for who in d.person_words:
                                self.add(form.format(person=who, colour=cp, garment=gp), "man",
                                         "noun", person, attrs=(colour, garment))
                        for form in d.worn:
                            self.add(form.format(colour=cp, garment=gp), f"{colour}_{garment}",
                                     "noun", ("clothes",), attrs=(colour, garment))

    def types_of(self, word: str) -> frozenset[str]:
        """The noun types of a canonical noun word (empty if unknown)."""
        return self.kinds.get(word, frozenset())


def _with_articles(forms: Iterable[str]) -> list[str]:
    """The forms, and those that begin with the person word also after "a" and "the": "a
    person sitting" is one described person, not "a person" and then "sitting" (the longest
    phrase wins, and "a person" alone is as long as "person sitting")."""
    out = list(forms)
    out += [f"{article} {form}" for form in forms if form.startswith("{person}") for article in ("a", "the")]
    return out
