"""Reworded commands: a command said in other words becomes the grammars' own wording.

Since 2026 a GPSR command may be rephrased before the robot hears it (polite frames,
fillers, casual verbs, relative clauses, questions, reordered or split sentences), with its
entities kept exactly. This module maps such a sentence back onto the wording the templates
read, without a trained model:

1. **Anonymise**: after keyword substitution every arena name (a noun token) becomes a
   placeholder that says only its kinds (``Q3L``: the fourth name said, a placement), so
   the rules never see, and can never change, an arena's names.
2. **Rewrite**: the rules of ``data/rewording.yaml``, in order, rewrite the anonymised
   sentence (regular expressions over lower-case words and placeholders).
3. **Restore**: the placeholders become the names as said, and the sentence is read as
   usual. A rewriting that loses a name is refused, never read.

Each rule has a cost; the reading's confidence is the product of ``1 - cost`` of the
rules that fired (noise such as fillers and politeness costs nothing), so a reading that
needed a structural change is below full confidence and is confirmed before it runs.
"""

from __future__ import annotations

import functools
import re
import re._constants as sre_c  # the standard library's own parse of a pattern (see `_needs`)
import re._parser as sre_parse
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from world_model import yamlfile

from .paraphrase import UNNAMED_PEOPLE
from .tokens import Token
from .vocabulary import DATA_DIR, Lexicon

ARTICLES = frozenset({"the", "a", "an"})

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


_WORD = re.compile(r"[a-z']+")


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
    #: sets of strings, each of which has one string in every match (empty: none known): a
    #: sentence missing a set is not tried, which is most rules for most sentences
    needs: tuple[tuple[str, ...], ...] = ()

    @functools.cached_property
    def _needed(self) -> tuple[tuple[frozenset[str], re.Pattern[str] | None], ...]:
        """Each set of needs as whole words (looked up in the sentence's words) and the rest
        (one search of the text for any of them). A need of several words is there only if
        each of its words is: its longest word stands for it (the rules' words begin and end
        at word boundaries; a test compares the rewritings with and without this shortcut)."""
        out = []
        for needs in self.needs:
            words: set[str] = set()
            rest: set[str] = set()
            for need in needs:
                whole = _whole_words(need)
                if whole:
                    words.add(max(whole, key=len))
                else:
                    rest.add(need.replace(_EDGE, ""))
            pattern = "|".join(map(re.escape, sorted(rest, key=len, reverse=True)))
            out.append((frozenset(words), re.compile(pattern) if rest else None))
        return tuple(out)

    def may_match(self, text: str, words: frozenset[str], first: int = 0) -> bool:
        """Whether each set of needs (from the ``first`` on) has a string in the sentence."""
        for whole, rest in self._needed[first:]:
            if whole.isdisjoint(words) and (rest is None or rest.search(text) is None):
                return False
        return True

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
    confidence: float
    refusal: str = ""  # why the sentence is not to be read at all (a negation, ...)

    @property
    def changed(self) -> bool:
        return bool(self.rules)


@dataclass(frozen=True)
class _Index:
    """One stage's rules by the words that make them candidates (see `Rewriter._index_rules`)."""

    by_word: dict[str, list[int]]
    always: frozenset[int]

    def candidates(self, words: frozenset[str], start: int) -> list[int]:
        """The rules from ``start`` on that the sentence's words make candidates, the first
        last (a stack)."""
        found = {i for i in self.always if i >= start}
        for word in words:
            rules = self.by_word.get(word)
            if rules:
                found.update(i for i in rules if i >= start)
        return sorted(found, reverse=True)


class Rewriter:
    """The rules of one rewording file, compiled against the lexicon's verbs."""

    def __init__(self, lexicon: Lexicon, path: Path | str = REWORDING_PATH) -> None:
        with open(path, encoding="utf-8") as fh:
            data = yamlfile.safe_load(fh)
        if not isinstance(data, dict) or not isinstance(data.get("rules"), list):
            raise RewordingError(f"{path}: needs a 'rules' list")
        verbs = _verb_macros(lexicon)
        raws = data["rules"]
        split = next((i for i, raw in enumerate(raws) if isinstance(raw, dict) and raw.get("stage") == "structure"),
                     len(raws))
        self.word_rules = tuple(_rule(raw, verbs, path) for raw in raws[:split])
        self.structure_rules = tuple(_rule(raw, verbs, path) for raw in raws[split + 1:])
        self._cache: dict[tuple[str, int], Rewording] = {}
        self._index_rules()

    def _index_rules(self) -> None:
        """Each stage's rules by the words their first set of needs has (a rule whose needs
        are not words is always a candidate), so a sentence looks up its own few words;
        built with the rules, not by the first command that reaches one."""
        self._indexes: dict[int, _Index] = {}
        for rules in (self.word_rules, self.structure_rules):
            by_word: dict[str, list[int]] = {}
            always: set[int] = set()
            for i, rule in enumerate(rules):
                needed = rule._needed
                if not needed or needed[0][1] is not None:
                    always.add(i)
                    continue
                for word in needed[0][0]:
                    by_word.setdefault(word, []).append(i)
            self._indexes[id(rules)] = _Index(by_word, frozenset(always))

    def forget(self) -> None:
        """Drop the rewritings kept so far (a benchmark reads each sentence as new)."""
        self._cache.clear()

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
                return Rewording(first.text, first.rules, 0.0, refusal=LOST), nouns
            anonymous, nouns = self.anonymise(tokenize(restored))
        second = self._stage(anonymous, self.structure_rules)
        if not first.changed:
            return second, nouns
        return _then(first, second), nouns

    def again(self, rewording: Rewording) -> Rewording:
        """One more pass of the structure rules over a rewording (a rule late in the list may
        leave what an earlier one reads: "who is at" gone, "find out the name of ... and tell
        it to ..." is seen); the interpreter asks for it when the first reading fails."""
        if rewording.refusal or not rewording.changed:
            return rewording
        more = self._stage(rewording.text, self.structure_rules)
        return _then(rewording, more) if more.changed else rewording

    def _stage(self, anonymous: str, rules: tuple[Rule, ...]) -> Rewording:
        key = (anonymous, id(rules))
        known = self._cache.get(key)
        if known is None:
            known = self._rewrite(anonymous, rules)
            if len(self._cache) < 20_000:
                self._cache[key] = known
        return known

    def _rewrite(self, text: str, rules: tuple[Rule, ...]) -> Rewording:
        fired: list[str] = []
        confidence = 1.0
        index = self._indexes[id(rules)]
        words = frozenset(text.split())
        queue = index.candidates(words, 0)
        while queue:
            rule_at = queue.pop()
            rule = rules[rule_at]
            # an indexed rule's first set of needs is met already: its word is in the sentence
            if not rule.may_match(text, words, 0 if rule_at in index.always else 1):
                continue
            if rule.refuse:
                if rule.pattern.search(text):
                    return Rewording(text.strip(), (rule.name,), 0.0, refusal=rule.refuse)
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
                confidence *= 1.0 - rule.cost
                words = frozenset(text.split())
                queue = index.candidates(words, rule_at + 1)
        return Rewording(text, tuple(fired), round(confidence, 4))

def _then(first: Rewording, second: Rewording) -> Rewording:
    """Two rewordings one after the other."""
    return Rewording(second.text, first.rules + second.rules,
                     round(first.confidence * second.confidence, 4), second.refusal)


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
        return Rule(name, str(raw["style"]), cost, pattern, words=words, needs=_needs(pattern.pattern))
    if "match" not in raw or not ("to" in raw or "refuse" in raw):
        raise RewordingError(f"{path}: rule {name}: needs match with to (or refuse), or words")
    try:
        pattern = re.compile(_expand(str(raw["match"]), verbs, path))
    except re.error as exc:
        raise RewordingError(f"{path}: rule {name}: {exc}") from exc
    return Rule(name, str(raw["style"]), cost, pattern, str(raw.get("to", "")),
                refuse=str(raw.get("refuse", "")), needs=_needs(pattern.pattern))


def _needs(pattern: str) -> tuple[tuple[str, ...], ...]:
    """Sets of strings, each with one string in every match of ``pattern``, read from the
    standard library's parse of it (the most telling few); empty when it cannot tell (the
    rule is then always tried)."""
    try:
        found = _needs_of(sre_parse.parse(pattern))
    except Exception:  # noqa: BLE001 - an unusual construct: no shortcut, not a wrong one
        return ()
    found.sort(key=lambda ss: -min(map(len, ss)))
    return tuple(tuple(sorted(ss)) for ss in found[:3])


def _needs_of(items: Any) -> list[set[str]]:
    """For a sequence: sets of strings, one of each set in its every match. A stretch of the
    sequence made of literals and of alternatives of literals spells a set of strings (one is
    there); a required group, alternative or lookahead is looked into."""
    found: list[set[str]] = []

    def consider(strings: set[str] | None) -> None:
        if strings and not any(x.strip(" " + _EDGE) == "" for x in strings):
            found.append(strings)

    span: set[str] | None = None
    for op, arg in list(items) + [(None, None)]:
        spelled = _strings(op, arg) if op is not None else None
        if spelled is not None:
            span = {a + b for a in (span or {""}) for b in spelled}
            if len(span) <= _MAX_STRINGS:
                continue
            spelled = None
        if span:
            consider(span)
        span = None
        if op is sre_c.SUBPATTERN:
            found.extend(_needs_of(arg[-1]))
        elif op is sre_c.BRANCH:
            branches = [_needs_of(b) for b in arg[1]]
            if all(branches):  # each branch's most telling set: one of their union is there
                consider(set().union(*(max(b, key=lambda ss: min(map(len, ss))) for b in branches)))
        elif op in (sre_c.MAX_REPEAT, sre_c.MIN_REPEAT) and arg[0] >= 1:
            found.extend(_needs_of(arg[2]))
        elif op is sre_c.ASSERT and arg[0] == 1:  # a lookahead: what it sees is there
            found.extend(_needs_of(arg[1]))
    return found


_MAX_STRINGS = 256
_EDGE = "\x01"


def _whole_words(need: str) -> list[str]:
    """The words of a spelled need that are whole words of any text it is in: those with a
    space or a word edge on both sides (a need's first and last pieces may be parts of a
    word, as "u" is of "um" in ``u+m+``)."""
    pieces = re.split(f"([ {_EDGE}])", need)
    out = []
    for i in range(0, len(pieces), 2):
        before = i > 0
        after = i + 1 < len(pieces)
        if before and after and _WORD.fullmatch(pieces[i]):
            out.append(pieces[i])
    return out


def _strings(op: Any, arg: Any) -> set[str] | None:
    """The strings one parsed item spells, when it is made of literals only (else None)."""
    if op is sre_c.LITERAL:
        return {chr(arg)}
    if op is sre_c.AT:  # a word's edge or the text's: spelled as a mark (see `_whole_words`)
        return {_EDGE}
    if op in (sre_c.ASSERT, sre_c.ASSERT_NOT):  # zero-width: spells nothing
        return {""}
    if op is sre_c.SUBPATTERN:
        return _spell(arg[-1])
    if op is sre_c.BRANCH:
        out: set[str] = set()
        for branch in arg[1]:
            spelled = _spell(branch)
            if spelled is None:
                return None
            out |= spelled
        return out if len(out) <= _MAX_STRINGS else None
    if op is sre_c.MAX_REPEAT and arg[0] == 0 and arg[1] == 1:  # optional
        spelled = _spell(arg[2])
        return None if spelled is None else spelled | {""}
    if op is sre_c.IN and all(o is sre_c.LITERAL for o, _ in arg):
        return {chr(a) for _, a in arg}
    return None


def _spell(items: Any) -> set[str] | None:
    out = {""}
    for op, arg in items:
        spelled = _strings(op, arg)
        if spelled is None:
            return None
        out = {a + b for a in out for b in spelled}
        if len(out) > _MAX_STRINGS:
            return None
    return out
