"""Reworded commands: a command said in other words becomes the grammars' own wording.

Since 2026 a GPSR command may be rephrased before the robot hears it (polite frames,
fillers, casual verbs, relative clauses, questions, reordered or split sentences), with its
entities kept exactly. This module maps such a sentence back onto the wording the templates
read, without a trained model:

1. **Anonymise**: after keyword substitution every arena name (a noun token) becomes a
   placeholder that says only its kinds (``Q3L`` is the third token, a placement), so the
   rules never see, and can never change, an arena's names.
2. **Rewrite**: the rules of ``data/rewording.yaml``, in order, rewrite the anonymised
   sentence (regular expressions over lower-case words and placeholders).
3. **Restore**: the placeholders become the names as said, and the sentence is read as
   usual. A rewriting that loses or repeats a name is refused, never read.

Each rule has a cost; the reading's confidence is the product of ``1 - cost`` of the
rules that fired (noise such as fillers and politeness costs nothing), so a reading that
needed a structural change is below full confidence and is confirmed before it runs.
"""

from __future__ import annotations

import re
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from world_model import yamlfile

from .tokens import Token
from .vocabulary import DATA_DIR, Lexicon

ARTICLES = frozenset({"the", "a", "an"})

#: People the lexicon names without a name ("a person", "the calling person").
UNNAMED_PEOPLE = frozenset({"man", "man_call"})

REWORDING_PATH = DATA_DIR / "rewording.yaml"

#: One letter per noun type: a placeholder names its token's kinds (``Q3LB``: a location
#: that is a placement and a beacon). Upper case, so a rule cannot mistake one for a word.
KIND_LETTERS = {
    "person": "P", "object": "O", "category": "C", "room": "R", "placement": "L",
    "beacon": "B", "exit": "X", "unknown_room": "U", "trash_bin": "X",
    "information": "T", "question": "A", "person_info": "I", "comparison": "M",
    "gesture": "G", "posture": "G", "clothes": "W", "colour": "K", "garment": "K",
}
OTHER_LETTER = "N"

#: The macros a rule's pattern may use: ``{place}`` matches any placeholder with one of
#: those letters.
MACROS = {
    "noun": "A-Z", "person": "P", "thing": "OC", "object": "O", "category": "C",
    "place": "RLBXU", "room": "RU", "placement": "L", "location": "LB", "talk": "T",
    "question": "A", "info": "I", "comparison": "M", "look": "GWK", "clothes": "W",
    "described": "D", "pose": "G", "worn": "W",
}
#: Macros that are not a set of letters: a person said without a name or a description
#: ("the person": letters PH), and a stretch of words with no name and no sentence mark.
FIXED_MACROS = {"someone": r"\bQ\d+PH\b", "named": r"\bQ\d+P\b", "gap": r"(?:(?!Q\d)[^.;!?])*?"}

#: Why a rewriting is refused when a rule lost a name (a rules file's mistake, not the operator's).
LOST = "I could not put that command in my own words without losing part of it; please say it more simply."

_PLACEHOLDER = re.compile(r"Q(\d+)[A-Z]+")
_ARTICLE = re.compile(r"\b(?:the|a|an) (?=Q\d)")
_MACRO = re.compile(r"\{([a-z_]+)(?::([a-z_]+))?\}")


class RewordingError(ValueError):
    """A rewording file that does not have the documented form."""


@dataclass(frozen=True)
class Rule:
    """One rewriting: a regular expression and its replacement (a template, or a table of
    words), with its style and cost; or, with ``refuse``, a reason not to read the command."""

    name: str
    style: str
    cost: float
    pattern: re.Pattern[str]
    replace: str = ""
    words: dict[str, str] | None = None
    refuse: str = ""

    def apply(self, text: str) -> str:
        table = self.words
        if table is not None:
            return self.pattern.sub(lambda m: table[m.group(0)], text)
        return self.pattern.sub(self.replace, text)


@dataclass(frozen=True)
class Rewording:
    """A sentence after the rules: its text, the rules that fired, and their confidence."""

    text: str
    rules: tuple[str, ...]
    styles: tuple[str, ...]
    confidence: float
    refusal: str = ""  # why the sentence is not to be read at all (a negation, ...)

    @property
    def changed(self) -> bool:
        return bool(self.rules)


class Rewriter:
    """The rules of one rewording file, compiled against the lexicon's verbs."""

    def __init__(self, lexicon: Lexicon, path: Path | str = REWORDING_PATH) -> None:
        with open(path, encoding="utf-8") as fh:
            data = yamlfile.safe_load(fh)
        if not isinstance(data, dict) or not isinstance(data.get("rules"), list):
            raise RewordingError(f"{path}: needs a 'rules' list")
        self.path = Path(path)
        verbs = _verb_macros(lexicon)
        raws = data["rules"]
        split = next((i for i, raw in enumerate(raws) if isinstance(raw, dict) and raw.get("stage") == "structure"),
                     len(raws))
        self.word_rules = tuple(_rule(raw, verbs, path) for raw in raws[:split])
        self.structure_rules = tuple(_rule(raw, verbs, path) for raw in raws[split + 1:])
        self._cache: dict[tuple[str, int], Rewording] = {}

    def anonymise(self, tokens: list[Token]) -> tuple[str, list[Token]]:
        """The sentence with each noun a placeholder, and the nouns by placeholder number.
        A name said twice is one placeholder twice, so a rule can tell it is the same; an
        article before a name is left out."""
        words: list[str] = []
        nouns: list[Token] = []
        numbers: dict[tuple[str, frozenset[str], tuple[str, ...]], int] = {}
        for i, tok in enumerate(tokens):
            if tok.tag == "det" and tok.word in ARTICLES and i + 1 < len(tokens) and tokens[i + 1].tag == "noun":
                continue  # "the kitchen" and "kitchen" read alike; rules need not say both
            if tok.tag == "noun":
                key = (tok.word, tok.types, tok.attrs)
                number = numbers.get(key)
                if number is None:
                    number = numbers[key] = len(nouns)
                    nouns.append(tok)
                letters = "".join(dict.fromkeys(KIND_LETTERS.get(t, OTHER_LETTER)
                                                for t in sorted(tok.types))) or OTHER_LETTER
                if tok.attrs:
                    letters += "D"
                elif tok.word in UNNAMED_PEOPLE:
                    letters += "H"
                words.append(f"Q{number}{letters}")
            else:
                words.append(tok.text.lower())
        return " ".join(words), nouns

    def reword(self, tokens: list[Token],
               tokenize: Callable[[str], list[Token]]) -> tuple[Rewording, list[Token]]:
        """The rewritten sentence (placeholders in it) and the nouns they stand for.

        Two stages: the word rules first (fillers, politeness, contractions, "whoever"), after
        which the sentence is tokenized again, so that words they joined become one name
        ("whoever's waving" -> "the person who is waving", one described person); then the
        structure rules over the new placeholders."""
        anonymous, nouns = self.anonymise(tokens)
        first = self._stage(anonymous, self.word_rules)
        if first.refusal:
            return first, nouns
        if first.changed:
            restored = restore(first.text, nouns)
            if restored is None:
                return Rewording(first.text, first.rules, first.styles, 0.0, refusal=LOST), nouns
            anonymous, nouns = self.anonymise(tokenize(restored))
        second = self._stage(anonymous, self.structure_rules)
        if second.changed and not second.refusal:
            # a rule late in the list may leave what an earlier one reads ("who is at" gone,
            # "find out the name of ... and tell it to ..." is seen): one more pass
            again = self._stage(second.text, self.structure_rules)
            if again.changed:
                second = Rewording(again.text, second.rules + again.rules,
                                   tuple(dict.fromkeys(second.styles + again.styles)),
                                   round(second.confidence * again.confidence, 4), again.refusal)
        if not first.changed:
            return second, nouns
        return Rewording(second.text, first.rules + second.rules,
                         tuple(dict.fromkeys(first.styles + second.styles)),
                         round(first.confidence * second.confidence, 4), second.refusal), nouns

    def _stage(self, anonymous: str, rules: tuple[Rule, ...]) -> Rewording:
        key = (anonymous, len(rules))
        known = self._cache.get(key)
        if known is None:
            known = self._rewrite(anonymous, rules)
            if len(self._cache) < 20_000:
                self._cache[key] = known
        return known

    def _rewrite(self, text: str, rules: tuple[Rule, ...]) -> Rewording:
        fired: list[str] = []
        styles: list[str] = []
        confidence = 1.0
        for rule in rules:
            if rule.refuse:
                if rule.pattern.search(text):
                    return Rewording(text.strip(), (rule.name,), (rule.style,), 0.0, refusal=rule.refuse)
                continue
            new = rule.apply(text)
            for _ in range(3):  # a rule may apply again where it left what it matches
                if new == text:
                    break
                again = rule.apply(new)
                if again == new:
                    break
                new = again
            if new != text:
                text = _ARTICLE.sub("", " ".join(new.split()))
                fired.append(rule.name)
                if rule.style not in styles:
                    styles.append(rule.style)
                confidence *= 1.0 - rule.cost
        return Rewording(text, tuple(fired), tuple(styles), round(confidence, 4))


def restore(text: str, nouns: list[Token]) -> str | None:
    """The rewritten sentence with the names as said; None when a name was lost (a rule may
    move a name, or say it again where the sentence left it understood, never drop one; "that
    person", said again for someone already described, may become "them")."""
    seen = {int(m.group(1)) for m in _PLACEHOLDER.finditer(text)}
    needed = {i for i, tok in enumerate(nouns) if tok.attrs or tok.word not in UNNAMED_PEOPLE}
    if not needed <= seen or not seen <= set(range(len(nouns))):
        return None
    return _PLACEHOLDER.sub(lambda m: nouns[int(m.group(1))].text, text)


def _verb_macros(lexicon: Lexicon) -> dict[str, str]:
    """``{v:take}``: the lexicon's verb phrases of the class; ``{verb}``: all of them."""
    by_class: dict[str, set[str]] = {}
    for phrase, classes in lexicon.verbs.items():
        for c in classes:
            by_class.setdefault(c, set()).add(phrase)
    out = {c: _alternation(ps) for c, ps in by_class.items()}
    out[""] = _alternation({p for ps in by_class.values() for p in ps})
    return out


def _alternation(phrases: set[str]) -> str:
    return "(?:" + "|".join(re.escape(p) for p in sorted(phrases, key=lambda p: (-len(p), p))) + ")"


def _expand(pattern: str, verbs: dict[str, str], path: Path | str) -> str:
    def one(m: re.Match[str]) -> str:
        name, arg = m.group(1), m.group(2)
        if name == "v":
            if arg not in verbs:
                raise RewordingError(f"{path}: no verb class '{arg}' in the lexicon")
            return r"\b" + verbs[arg] + r"\b"
        if name == "verb":
            return r"\b" + verbs[""] + r"\b"
        if name in FIXED_MACROS and arg is None:
            return FIXED_MACROS[name]
        if name in MACROS and arg is None:
            return rf"\bQ\d+[A-Z]*[{MACROS[name]}][A-Z]*\b"
        raise RewordingError(f"{path}: unknown macro '{m.group(0)}' in {pattern!r}")
    return _MACRO.sub(one, pattern)


def _rule(raw: Any, verbs: dict[str, str], path: Path | str) -> Rule:
    if not isinstance(raw, dict) or not {"name", "style"} <= set(raw):
        raise RewordingError(f"{path}: every rule needs a name and a style: {raw!r}")
    name = str(raw["name"])
    cost = float(raw.get("cost", 0.0))
    if not 0.0 <= cost < 1.0:
        raise RewordingError(f"{path}: rule {name}: cost must be in [0, 1)")
    if "words" in raw:
        table = raw["words"]
        if not isinstance(table, dict) or not table:
            raise RewordingError(f"{path}: rule {name}: words is a table of word: replacement")
        words = {str(k): str(v) for k, v in table.items()}
        pattern = re.compile(r"(?<![\w'])(?:" + "|".join(map(re.escape, sorted(words, key=len, reverse=True)))
                             + r")(?![\w'])")
        return Rule(name, str(raw["style"]), cost, pattern, words=words)
    if "match" not in raw or not ("to" in raw or "refuse" in raw):
        raise RewordingError(f"{path}: rule {name}: needs match with to (or refuse), or words")
    try:
        pattern = re.compile(_expand(str(raw["match"]), verbs, path))
    except re.error as exc:
        raise RewordingError(f"{path}: rule {name}: {exc}") from exc
    return Rule(name, str(raw["style"]), cost, pattern, str(raw.get("to", "")),
                refuse=str(raw.get("refuse", "")))
