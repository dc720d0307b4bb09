"""The interpreter: text -> tokens -> syntax -> clauses -> templates -> task list.

Built once per arena (the phrase matcher is compiled here); ``interpret`` then
only tokenizes, matches and scores. It never raises for any input: a command
it cannot understand gives an ``InterpretationError`` with a reason.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .actions import Catalogue, Role, default_catalogue
from .paraphrase import UNNAMED_PEOPLE, paraphrase
from .results import ClauseReading, Interpretation, InterpretationError, InterpretationResult
from .rewording import LOST, Rewording, Rewriter, restore
from .syntax import Clause, clauses, syntax_tags
from .tasks import TaskList
from .templates import ContextValue, Match, Miss, Template, TemplateError, TemplateSet
from .tokens import Token, Tokenizer, reading_shape
from .vocabulary import NOUN_TYPES, Lexicon, Vocabulary, display

MAX_CHARS = 1000
MAX_CLAUSES = 12

_WILDCARD_TYPES = frozenset(NOUN_TYPES)


@dataclass
class _ClauseOutcome:
    match: Match
    tasks: list[tuple[str, tuple[str, ...]]]
    absorbed: bool = False


class _Failure(Exception):
    """Internal: a reading that failed, with the reason (never leaves this module)."""

    def __init__(self, reason: str, readings: list[ClauseReading] | None = None) -> None:
        super().__init__(reason)
        self.reason = reason
        self.readings = readings or []


def _structure(matches: list[Match]) -> str:
    """The 2024 structure and follow-ups of a reading ("" when a clause is none of them)."""
    names: list[str] = []
    for i, m in enumerate(matches):
        if m.template.joins is not None and names:
            names[-1] = m.template.joins
            continue
        name = m.structure(first=i == 0)
        if name is None:
            return ""
        names.append(name)
    return "+".join(names)


def _kept(token: Token, params: set[str]) -> bool:
    """Whether a task list keeps what a name said: the name itself (a person without one
    needs none), and all of a description ("wearing red shirts": red and shirt)."""
    if token.attrs:
        return set(token.attrs) <= params
    return token.word in params or token.word in UNNAMED_PEOPLE


#: Words before a name said again that make it the same one ("the comb", "that comb").
_DEFINITE = frozenset({"the", "that", "this", "those", "these", "said"})


def _said_again(tokens: list[Token]) -> frozenset[str]:
    """The names said a second time with "the" ("... bring the comb to me": that comb)."""
    nouns = [t.word for t in tokens if t.tag == "noun"]
    if len(set(nouns)) == len(nouns):
        return frozenset()
    seen: set[str] = set()
    again: set[str] = set()
    for i, tok in enumerate(tokens):
        if tok.tag != "noun":
            continue
        if tok.word in seen and i > 0 and tokens[i - 1].text.lower() in _DEFINITE:
            again.add(tok.word)
        seen.add(tok.word)
    return frozenset(again)


def _without_retaking(pairs: list[tuple[str, tuple[str, ...]]], again: frozenset[str],
                      catalogue: Catalogue) -> list[tuple[str, tuple[str, ...]]]:
    """The task list without a second taking of an object the robot still holds and
    the command names again as that one ("take the comb from the desk and bring the comb to
    me": one taking, not two; "a comb" again is another one)."""
    if not again:
        return pairs
    held: set[str] = set()
    out = []
    for action_type, params in pairs:
        if catalogue.has_role(action_type, Role.TAKE_OBJECT) and params:
            if params[0] in held and params[0] in again and len(params) == 1:
                continue
            held.add(params[0])
        elif catalogue.has_role(action_type, Role.RELEASE_OBJECT):
            held.difference_update(params)
        out.append((action_type, params))
    return out


class Interpreter:
    """Understands commands with one arena's vocabulary.

    ``Interpreter(arena).interpret(text)`` returns an ``InterpretationResult``
    (task list, template, score, tokens, syntax, paraphrase) or an
    ``InterpretationError`` (reason). ``fallback`` is an optional callable
    (see ``interpretation.fallback``) tried when the grammar path fails; its
    results are marked ``low_confidence``. ``catalogue`` is the action catalogue the
    templates' action types come from (default: the shipped one); every template must name
    action types of it (`TemplateError` otherwise).
    """

    def __init__(
        self,
        arena: Any,
        *,
        templates: TemplateSet | Path | str | None = None,
        lexicon: Lexicon | Path | str | None = None,
        fallback: Callable[[Interpreter, str], InterpretationResult | None] | None = None,
        catalogue: Catalogue | None = None,
    ) -> None:
        lex = lexicon if isinstance(lexicon, Lexicon) else (
            Lexicon.load(lexicon) if lexicon is not None else Lexicon.load()
        )
        self.vocabulary = Vocabulary.from_arena(arena, lex)
        if isinstance(templates, TemplateSet):
            self.templates = templates
        else:
            self.templates = TemplateSet.load(templates) if templates else TemplateSet.load()
        self.catalogue = catalogue or default_catalogue()
        unknown = self.templates.unknown_action_types(self.catalogue.names)
        if unknown:
            raise TemplateError(f"templates name action types with no record in {self.catalogue.directory}: "
                                + ", ".join(unknown))
        self.fallback = fallback
        self._candidates: dict[frozenset[str], list[Template]] = {}
        self._slot_words = self.templates.slot_words
        self.tokenizer = Tokenizer(self.vocabulary, self._slot_words)
        self.rewriter = Rewriter(lex)
        self._readings: dict[tuple[Any, ...], Match] = {}  # clause shape -> how one was read

    # -- public -----------------------------------------------------------------

    def interpret(self, text: Any) -> Interpretation:
        """Interpret one command; never raises."""
        try:
            return self._interpret(text)
        except Exception as exc:  # noqa: BLE001 - the contract: nothing escapes to the caller
            shown = text if isinstance(text, str) else repr(text)
            return InterpretationError(
                text=shown[:MAX_CHARS],
                reason=f"I could not understand that command (internal error: {type(exc).__name__}).",
            )

    def tokenize(self, text: str) -> list[Token]:
        """Keyword substitution only (for tools and the fallback)."""
        return self.tokenizer.tokenize(text)

    def read_tokens(self, text: str, tokens: list[Token]) -> Interpretation:
        """Interpret an already-substituted token stream (the fallback builds one)."""
        syntax = tuple(syntax_tags(tokens))
        try:
            return self._read(text, tokens, syntax)
        except _Failure as failure:
            return InterpretationError(text, failure.reason, tuple(tokens), syntax,
                                       tuple(failure.readings))

    # -- the pipeline -------------------------------------------------------------

    def _interpret(self, text: Any) -> Interpretation:
        if not isinstance(text, str):
            return InterpretationError(repr(text)[:MAX_CHARS], "A command must be text.")
        stripped = text.strip()
        if not stripped:
            return InterpretationError(text, "I did not hear a command. Please tell me what to do.")
        if len(stripped) > MAX_CHARS:
            return InterpretationError(
                text[:MAX_CHARS],
                f"That is too long for one command ({len(stripped)} characters). "
                "Please give me one to three things to do at a time.",
            )
        tokens = self.tokenizer.tokenize(stripped)
        result = self._read_reworded(stripped, tokens)
        if not result.ok and self.fallback is not None:
            proposal = self.fallback(self, stripped)
            if proposal is not None:
                return proposal
        return result

    def _read_reworded(self, text: str, tokens: list[Token]) -> Interpretation:
        """Read the command as said when every word of it is used (the grammars' own wording);
        else in the grammars' wording (see `rewording`), with the confidence that leaves. A
        reading whose tasks leave out a name the command said is an error, never a plan."""
        plain: Interpretation | None = None
        if not any(t.tag == "unk" for t in tokens):  # an unknown word is never used: score < 1
            plain = self._read_as_said(text, tokens)
            if plain.ok and plain.score >= 1.0:  # type: ignore[union-attr]
                return plain
        rewording, nouns = self.rewriter.reword(tokens, self.tokenizer.tokenize)
        if rewording.refusal and rewording.refusal != LOST:
            return InterpretationError(text, rewording.refusal, tuple(tokens), tuple(syntax_tags(tokens)))
        reworded = self._read_rewording(text, rewording, nouns)
        if reworded is not None and not reworded.ok:
            more = self.rewriter.again(rewording)  # one more pass of the rules, then read again
            if more is not rewording:
                rewording = more
                reworded = self._read_rewording(text, rewording, nouns) or reworded
        if reworded is not None and reworded.ok:
            return reworded
        if plain is None:
            plain = self._read_as_said(text, tokens)
        if plain.ok and reworded is not None and rewording.confidence < 1.0:
            # the sentence was built otherwise than the grammars build theirs ("... after you
            # take it"), and read as said it leaves words out: that reading is not to be trusted
            return InterpretationError(text, f"I understood part of that, but not how it fits "
                                       f"together: {reworded.reason} Please say it more simply.",  # type: ignore[union-attr]
                                       reworded.tokens, reworded.syntax, reworded.clauses)
        return plain  # both failed: the reason speaks of the words as said

    def _read_as_said(self, text: str, tokens: list[Token]) -> Interpretation:
        """The reading of the words as said; a word left over makes it less than sure."""
        result = self.read_tokens(text, tokens)
        if isinstance(result, InterpretationResult):
            result.confidence = result.score
        return result

    def _read_rewording(self, text: str, rewording: Rewording, nouns: list[Token]) -> Interpretation | None:
        """The reading of a rewording with its names restored (None: nothing to read, the
        rules changed nothing or a name would be lost)."""
        if not rewording.changed or rewording.refusal:
            return None
        restored = restore(rewording.text, nouns)
        if restored is None:
            return None
        result = self.read_tokens(text, self.tokenizer.tokenize(restored))
        if isinstance(result, InterpretationResult):
            result.confidence = round(result.score * rewording.confidence, 4)
            result.reworded = restored
            result.rewording = rewording.rules
        return result

    def _read(self, text: str, tokens: list[Token], syntax: tuple[str, ...]) -> Interpretation:
        parts = clauses(tokens)
        if not parts:
            raise _Failure("I did not hear a command. Please tell me what to do.")
        if len(parts) > MAX_CLAUSES:
            raise _Failure(f"That is {len(parts)} things at once; please give me at most "
                           f"{MAX_CLAUSES} at a time.")
        context: dict[str, ContextValue] = {}
        outcomes: list[_ClauseOutcome] = []
        for index, clause in enumerate(parts):
            try:
                outcome = self._read_clause(index, clause, context)
            except _Failure as failure:
                failure.readings = [ClauseReading(c.text, o.match.template.name, o.match.score)
                                    for c, o in zip(parts, outcomes, strict=False)]
                raise
            for cv in outcome.match.context_used:
                if cv.clause == index - 1 and outcomes[cv.clause].match.template.absorbable:
                    outcomes[cv.clause].absorbed = True
            outcomes.append(outcome)
            provided = dict(outcome.match.template.provides)
            for key, slot in provided.items():
                value = outcome.match.bindings.get(slot)
                if value is not None:
                    context[key] = ContextValue(value, outcome.match.types.get(slot, frozenset()),
                                                index)
                    for stale in self.templates.tied.get(key, ()):
                        if stale not in provided:
                            context.pop(stale, None)
        readings = [ClauseReading(c.text, o.match.template.name, o.match.score, o.absorbed)
                    for c, o in zip(parts, outcomes, strict=True)]
        pairs = _without_retaking([task for o in outcomes if not o.absorbed for task in o.tasks],
                                  _said_again(tokens), self.catalogue)
        params = {p for _, ps in pairs for p in ps}
        lost = [t for t in tokens if t.tag == "noun" and t.word not in params and not _kept(t, params)]
        if lost:
            # a shorter plan than was asked is never run: every name said is in the tasks
            shown = ", ".join(f"'{t.text}'" for t in dict.fromkeys(lost))
            raise _Failure(f"I understood part of that, but not what {shown} "
                           f"{'is' if len(lost) == 1 else 'are'} for in it; please say it another way.",
                           readings)
        pairs[:0] = self.templates.ahead(pairs)
        task_list = TaskList.of(pairs)
        return InterpretationResult(
            text=text,
            tasks=task_list,
            template="+".join(o.match.template.name for o in outcomes),
            score=min(o.match.score for o in outcomes),
            tokens=tuple(tokens),
            syntax=syntax,
            wording=functools.partial(paraphrase, task_list, self.vocabulary, self.catalogue),
            clauses=tuple(readings),
            structure=_structure([o.match for o in outcomes]),
        )

    def _templates_for(self, verbs: frozenset[str]) -> list[Template]:
        found = self._candidates.get(verbs)
        if found is None:
            found = self.templates.for_verbs(verbs)
            self._candidates[verbs] = found
        return found

    def _read_clause(self, index: int, clause: Clause,
                     context: dict[str, ContextValue]) -> _ClauseOutcome:
        toks = clause.tokens
        if not clause.has_verb:
            raise _Failure(self._no_verb_reason(clause))
        candidates = self._templates_for(clause.verb_classes)
        if not candidates:
            verb = next(t.text for t in toks if t.tag == "vrb")
            raise _Failure(f"I know the verb '{verb}', but I have no plan for '{clause.text}' yet.")
        shape = self._shape(toks, context)
        known = self._readings.get(shape)
        if known is not None:
            # a clause of this shape was read before: its one best template fills the same
            # slots from the same places, so only the words are read again
            m = self.templates.rebind(known, toks, context)
            tasks = m.tasks()
            if tasks is not None:
                self._check_pronouns(clause, m)
                return _ClauseOutcome(m, tasks)
        matches: list[Match] = []
        misses: list[Miss] = []
        for template in candidates:
            found = self.templates.match(template, toks, context)
            if isinstance(found, Match):
                matches.append(found)
            else:
                misses.append(found)
        best: Match | None = None
        for m in matches:
            if best is None or (m.score, m.weight) > (best.score, best.weight):
                best = m
        if best is None or best.score < self.templates.threshold:
            raise _Failure(self._diagnose(clause, context, best, misses))
        if best.unused:
            # a named word the reading leaves out would be a shorter task list than was asked
            shown = ", ".join(f"'{t.text}'" for t in best.unused)
            raise _Failure(f"I understood part of '{clause.text}', but not what {shown} "
                           f"{'means' if len(best.unused) == 1 else 'mean'} there.")
        tasks = best.tasks()
        if tasks is None:
            raise _Failure(f"I understood '{clause.text}' only in part.")
        self._check_pronouns(clause, best)
        tied = False
        margin = self.templates.ambiguity_margin
        for m in matches:
            if m is best:
                continue
            same = m.score == best.score and m.weight == best.weight
            close = 0.0 < best.score - m.score < margin and m.score >= self.templates.threshold
            if same or close:
                tied = True
                if m.tasks() != tasks:
                    raise _Failure(
                        f"'{clause.text}' can mean two things to me ({best.template.name} or "
                        f"{m.template.name}); please say it another way."
                    )
        if not tied and len(self._readings) < 10_000:
            self._readings[shape] = best
        return _ClauseOutcome(best, tasks)

    def _check_pronouns(self, clause: Clause, match: Match) -> None:
        """"her" / "him" must fit the gender of the named person they stand for (the arena's)."""
        for slot in match.template.referring:
            if slot.name not in match.bindings:
                continue
            word = match.bindings[slot.name]
            gender = self.vocabulary.genders.get(word)
            pron = next((t for t in clause.tokens if t.tag == "pron" and slot.accepts(t)), None)
            if gender and pron is not None and (pron.word, gender) in (("her", "male"), ("him", "female")):
                raise _Failure(f"'{pron.text}' cannot stand for {display(word).title()} in "
                               f"'{clause.text}': please say whom you mean.")

    def _shape(self, toks: tuple[Token, ...], context: dict[str, ContextValue]) -> tuple[Any, ...]:
        """What a reading depends on, with the arena's names left out: each token's tag,
        types, verb classes, description and (for the words templates name) word; and the
        context's keys and types. Two clauses of one shape are read by the same template."""
        words = self._slot_words
        return (tuple(t.shape or reading_shape(t, words) for t in toks),
                tuple((k, cv.types, cv.word if cv.word in words else "") for k, cv in context.items()))

    # -- reasons a person can act on ------------------------------------------------

    def _no_verb_reason(self, clause: Clause) -> str:
        for t in clause.tokens:
            if t.tag == "noun":
                if t.word in UNNAMED_PEOPLE:  # "a person": no name to quote
                    return f"I understood '{UNNAMED_PEOPLE[t.word]}' but not what to do with them."
                kind = next((k for k in NOUN_TYPES if k in t.types), "thing")
                return (f"I understood the {kind} '{display(t.word)}' but not what to do "
                        "with it.")
        unknown = [t.text for t in clause.tokens if t.tag == "unk"]
        if unknown:
            return self._unknown_words_reason(unknown)
        return f"I did not understand what to do in '{clause.text}'."

    @staticmethod
    def _unknown_words_reason(unknown: list[str]) -> str:
        symbols = [u for u in unknown if not any(c.isalnum() for c in u)]
        words = [u for u in unknown if u not in symbols]
        if words:
            shown = ", ".join(f"'{w[:40]}'" for w in dict.fromkeys(words))
            plural = "words" if len(dict.fromkeys(words)) > 1 else "word"
            return f"I don't know the {plural} {shown}."
        shown = " ".join(dict.fromkeys(s[:10] for s in symbols))
        return f"I don't understand the characters '{shown}' in a command."

    def _diagnose(self, clause: Clause, context: dict[str, ContextValue],
                  best: Match | None, misses: list[Miss]) -> str:
        if not any(t.tag == "unk" for t in clause.tokens):
            # a "slip" corrected to a pronoun ("ham" -> "him") in a clause that does not fit was
            # more likely a word the robot does not know (slips to "from", "to" rarely mislead)
            clause = Clause(tuple(Token(t.text, t.text.lower(), "unk") if t.corrected and t.tag == "pron" else t
                                  for t in clause.tokens))
        unknown = [t for t in clause.tokens if t.tag == "unk"]
        if unknown:
            # Would the clause fit if the unknown word were a noun? Then say what kind.
            wild = tuple(
                Token(t.text, t.text.lower(), "noun", _WILDCARD_TYPES)
                if t.tag == "unk" and t.text.isalpha() else t
                for t in clause.tokens
            )
            fits = [(m.score, template, m) for template in self._templates_for(clause.verb_classes)
                    for m in [self.templates.match(template, wild, context)]
                    if isinstance(m, Match) and m.score >= self.templates.threshold]
            # the best-fitting templates say what kind of thing it should be; when they differ
            # (a placement to put it on, a person to hand it to), no kind is named
            top = max((f[0] for f in fits), default=0.0)
            words = {t.text.lower() for t in unknown}
            kinds = {slot.says for score, template, m in fits if score >= top
                     for slot in template.params if slot.says and m.bindings.get(slot.name) in words}
            positions = [i for i, t in enumerate(clause.tokens) if t.tag == "unk"]
            one_run = positions == list(range(positions[0], positions[-1] + 1))
            if kinds and (one_run or len(unknown) == 1):
                phrase = " ".join(t.text for t in unknown)[:40]
                if len(kinds) == 1:
                    return f"I don't know the {kinds.pop()} '{phrase}'."
                return f"I don't know who or what '{phrase}' is."
            return self._unknown_words_reason([t.text for t in unknown])
        if misses:
            miss = max(misses, key=lambda x: x.weight)
            if best is None or miss.weight >= best.weight:
                if miss.reason == "refers":
                    pron = next((t.text for t in clause.tokens
                                 if t.tag == "pron" and miss.slot.accepts(t)), "it")
                    return (f"I don't know what '{pron}' stands for in '{clause.text}': "
                            "please name it.")
                what = miss.slot.missing or f"the {miss.slot.says or miss.slot.name.lower()}"
                for name, value in miss.bindings.items():
                    what = what.replace(f"-{name}-", display(value))
                return f"I understood '{clause.text}' but not {what}."
        if best is not None:
            used = set(best.bindings.values())
            extra = [t.text for t in clause.tokens if t.word not in used and t.tag != "prep"]
            if extra:
                shown = ", ".join(f"'{e}'" for e in extra)
                return f"I understood part of '{clause.text}', but not what {shown} means there."
        return f"I did not understand '{clause.text}'."
