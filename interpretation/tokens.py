"""Keyword substitution: a command's text becomes a stream of tokens.

A blank spaCy English pipeline tokenizes; one ``PhraseMatcher`` on the lower
case form, compiled once per vocabulary, finds every known phrase, multi-word
ones included (``look for`` -> ``look_for``, ``kitchen table`` ->
``kitchen_table``); the longest phrase is kept (spaCy's ``filter_spans`` rule). Words outside the
vocabulary are function words (tagged by the lexicon), a slip of a function
word (``form`` for ``from``, corrected), punctuation, or unknown.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import spacy
from spacy.matcher import PhraseMatcher

from .vocabulary import Entry, Vocabulary

# Punctuation that separates actions; any other symbol is not understood.
SEQUENCE_MARKS = frozenset({",", ".", ";", ":", "!", "?"})


@dataclass(frozen=True, slots=True)
class Token:
    """One keyword of the command.

    ``text`` is what was said, ``word`` the keyword it stands for (canonical,
    ``look_for``), ``tag`` the syntax tag (``vrb``, ``noun``, ``prep``,
    ``pron``, ``seq``, ``det`` for words that carry nothing, ``unk``), ``types``
    a noun's types, ``verbs`` a verb's classes, ``corrected`` the word as
    heard when it was a slip that was corrected.
    """

    text: str
    word: str
    tag: str
    types: frozenset[str] = frozenset()
    verbs: frozenset[str] = frozenset()
    corrected: str | None = None
    attrs: tuple[str, ...] = ()  # a described person's description (see `vocabulary.Entry`)
    # `reading_shape`, set by the tokenizer once for each token it reuses
    shape: tuple[Any, ...] | None = field(default=None, compare=False, repr=False)

    def to_dict(self) -> dict[str, object]:
        """Plain data for JSON output."""
        out: dict[str, object] = {"text": self.text, "word": self.word, "tag": self.tag}
        if self.types:
            out["types"] = sorted(self.types)
        if self.verbs:
            out["verbs"] = sorted(self.verbs)
        if self.corrected is not None:
            out["corrected"] = self.corrected
        if self.attrs:
            out["attrs"] = list(self.attrs)
        return out


def reading_shape(token: Token, words: frozenset[str]) -> tuple[Any, ...]:
    """What a reading depends on in a token, its arena name left out: tag, types, verb
    classes, whether it carries a description, and its word when ``words`` (the templates')
    has it. Clauses whose tokens have the same shapes are read alike (see `Interpreter`)."""
    return (token.tag, token.types, token.verbs, bool(token.attrs),
            token.word if token.word in words else "")


def _damerau1(a: str, b: str) -> bool:
    """True when a and b differ by at most one edit (insert, delete, substitute, swap)."""
    if a == b:
        return True
    la, lb = len(a), len(b)
    if abs(la - lb) > 1:
        return False
    if la == lb:
        diff = [i for i in range(la) if a[i] != b[i]]
        if len(diff) == 1:
            return True
        return (len(diff) == 2 and diff[1] == diff[0] + 1
                and a[diff[0]] == b[diff[1]] and a[diff[1]] == b[diff[0]])
    if la > lb:
        a, b = b, a
    # b is one longer: deleting one char of b must give a
    i = 0
    while i < len(a) and a[i] == b[i]:
        i += 1
    return a[i:] == b[i + 1:]


class Tokenizer:
    """Turns text into tokens with one vocabulary; build once, call per command."""

    # corrected slips are only tried on words at least this long ("tp" is not "to")
    MIN_SLIP_LENGTH = 3
    MAX_CACHED = 50_000

    def __init__(self, vocabulary: Vocabulary, shape_words: frozenset[str] = frozenset()) -> None:
        """``shape_words``: the words whose identity a reading depends on (the templates'),
        kept in each token's `Token.shape`; other words are left out of it."""
        self.vocabulary = vocabulary
        self._shape_words = shape_words
        self.nlp = spacy.blank("en")
        self.matcher = PhraseMatcher(self.nlp.vocab, attr="LOWER")
        self._entries: dict[int, Entry] = {}
        make_doc = self.nlp.make_doc
        for i, entry in enumerate(vocabulary.entries.values()):
            key = f"E{i}"
            self.matcher.add(key, [make_doc(entry.phrase)])
            self._entries[self.nlp.vocab.strings[key]] = entry
        self._function = vocabulary.lexicon.function_words()
        # slips are corrected to content-bearing function words only
        # sorted: the lexicon's word lists are sets, and which slip a word is taken for must
        # not depend on the process's hash seed
        self._slip_targets = sorted(
            w for w, (tag, _) in self._function.items()
            if (tag in ("prep", "pron", "seq") and len(w) >= 2) or w == "the"
        )
        self._slips: dict[str, str | None] = {}
        self._tokens: dict[object, Token] = {}

    def _slip(self, lower: str) -> str | None:
        """The function word a slightly misspoken word most likely is, or None."""
        if lower in self._slips:
            return self._slips[lower]
        found = None
        if len(lower) >= self.MIN_SLIP_LENGTH and lower.isalpha():
            # of the words one edit away, one as long as the word said wins (a swap or a
            # changed letter: "form" is "from", not "for")
            near = [t for t in self._slip_targets if t[0] == lower[0] and _damerau1(lower, t)]
            if near:
                found = min(near, key=lambda t: (abs(len(t) - len(lower)), t))
        if len(self._slips) < 10_000:
            self._slips[lower] = found
        return found

    def _word(self, surface: str, lower: str) -> Token:
        """A word no phrase matched: a function word, a mark, a corrected slip or unknown."""
        function = self._function
        known = function.get(lower)
        if known is not None:
            return Token(surface, known[1], known[0])
        if lower in SEQUENCE_MARKS:
            return Token(surface, lower, "seq")
        if lower in ("'s", "'"):
            return Token(surface, lower, "det")
        slip = self._slip(lower)
        if slip is not None:
            tag, word = function[slip]
            return Token(surface, word, tag, corrected=surface)
        return Token(surface, lower, "unk")

    def _remember(self, key: object, token: Token) -> Token:
        """The token with its shape, kept: tokens are immutable, so one is reused for every
        command that says the same words (bounded, so new words cannot grow it without end)."""
        token = replace(token, shape=reading_shape(token, self._shape_words))
        if len(self._tokens) < self.MAX_CACHED:
            self._tokens[key] = token
        return token

    def tokenize(self, text: str) -> list[Token]:
        """Keyword substitution of one command."""
        doc = self.nlp.make_doc(text)
        toks = list(doc)
        n = len(toks)
        by_start: dict[int, tuple[int, int]] = {}
        matches = self.matcher(doc)
        if matches:
            # the longest phrase wins, then the earliest (spaCy's filter_spans rule), on the
            # matcher's (id, start, end) triples: no Span objects to build
            taken = bytearray(n)
            for match_id, start, end in sorted(matches, key=lambda m: (m[1] - m[2], m[1])):
                if not any(taken[start:end]):
                    taken[start:end] = b"\x01" * (end - start)
                    by_start[start] = (match_id, end)
        tokens: list[Token] = []
        cache = self._tokens
        i = 0
        while i < n:
            found = by_start.get(i)
            if found is not None:
                match_id, end = found
                last = toks[end - 1]
                surface = text[toks[i].idx:last.idx + len(last.text)]
                key = (match_id, surface)
                token = cache.get(key)
                if token is None:
                    entry = self._entries[match_id]
                    token = self._remember(key, Token(surface, entry.word, entry.tag, entry.types,
                                                      entry.verbs, attrs=entry.attrs))
                tokens.append(token)
                i = end
                continue
            surface = toks[i].text
            i += 1
            token = cache.get(surface)
            if token is None:
                if surface.isspace():
                    continue
                token = self._remember(surface, self._word(surface, surface.lower()))
            tokens.append(token)
        return tokens
