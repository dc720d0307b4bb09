"""Command grammars as data: the GPSRCmdGen text format and SRGS XML, one model.

GPSRCmdGen format (``FormatSpecification.txt``): ``$Rule = a | (b | c)``, a
rule may be defined several times (its alternatives add up), wildcards in
braces (``{placement 1}``, ``{name female}``, ``{void meta: ...}``),
comments after ``#``, ``%``, ``;`` or ``//`` and in ``/* */``.

SRGS XML (the thesis's grammar): ``<rule id>`` with ``<one-of>``, ``<item>``,
``<ruleref uri="#id"/>`` and text. Its vocabulary lists (``_rooms``,
``_placements``, ``_names``...) are one arena's words; they become wildcards
so the arena the commands are generated for supplies them.
"""

from __future__ import annotations

import re
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path

# Wildcard aliases of the format specification: name -> (kind, type)
WILDCARD_ALIASES = {
    "beacon": ("beacon", None),
    "placement": ("placement", None),
    "room": ("room", None),
    "aobject": ("object", "alike"),
    "kobject": ("object", "known"),
    "female": ("name", "female"),
    "male": ("name", "male"),
}
LOCATION_TYPES = {"room": "room", "placement": "placement", "beacon": "beacon"}

# SRGS vocabulary rules of the thesis grammar -> the wildcard an arena fills.
SRGS_VOCABULARY = {
    "_rooms": ("room", None),
    "_placements": ("placement", None),
    "_locations": ("location", None),
    "_names": ("name", None),
    "_males": ("name", "male"),
    "_females": ("name", "female"),
    "_objects": ("object", None),
    "_kobjects": ("object", None),
}


class GrammarError(ValueError):
    """A grammar file that cannot be read."""


@dataclass(frozen=True)
class Literal:
    """Words said as they are."""

    text: str


@dataclass(frozen=True)
class RuleRef:
    """A non-terminal: expands to one of the rule's alternatives."""

    name: str


@dataclass(frozen=True)
class Wildcard:
    """A slot the arena's vocabulary fills: kind (room, placement, beacon, location, name,
    object, category, gesture, question, void), optional type, id, obfuscation mark (``?``:
    the command says something vaguer, see ``expand.obfuscate``) and the ``meta:`` note (for
    the referee: "The object is not there")."""

    kind: str
    type: str | None = None
    id: str | None = None
    obfuscated: bool = False
    raw: str = ""
    meta: str = ""


@dataclass(frozen=True)
class Group:
    """A parenthesised choice: one of its alternatives."""

    alternatives: tuple[tuple[Element, ...], ...]


Element = Literal | RuleRef | Wildcard | Group


@dataclass
class Grammar:
    """Rules by name, each a list of alternatives (sequences of elements)."""

    name: str
    root: str
    rules: dict[str, list[tuple[Element, ...]]] = field(default_factory=dict)


# --- GPSRCmdGen text format ---------------------------------------------------------

# a wildcard may hold one nested wildcard in its note: {object meta:Replace with {aobject}}
_TOKEN = re.compile(r"\$\w+|\{(?:[^{}]|\{[^{}]*\})*\}|\(|\)|\||[^\s$(){}|]+")


def _strip_comments(text: str) -> str:
    text = re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
    lines = []
    for line in text.splitlines():
        line = re.split(r"//|[#%;]", line, maxsplit=1)[0]
        lines.append(line)
    return "\n".join(lines)


def parse_wildcard(body: str) -> Wildcard:
    """``{placement 1}``, ``{name female}``, ``{room 1 meta: ...}``, ``{kobject?}``."""
    inner = body.strip()[1:-1]
    inner, _, meta = inner.partition("meta:")
    inner = inner.strip()
    obfuscated = inner.endswith("?")
    inner = inner.rstrip("?").strip()
    parts = inner.split()
    if not parts:
        raise GrammarError(f"empty wildcard {body}")
    head = parts[0].lower().rstrip("?")
    kind, wtype = WILDCARD_ALIASES.get(head, (head, None))
    wid = None
    for p in parts[1:]:
        p = p.rstrip("?").lower()
        if p.isdigit():
            wid = p
        elif kind == "location" and p in LOCATION_TYPES:
            kind = LOCATION_TYPES[p]
        else:
            wtype = p
    return Wildcard(kind=kind, type=wtype, id=wid, obfuscated=obfuscated, raw=body, meta=meta.strip())


def _parse_body(tokens: list[str], pos: int, closing: str | None) -> tuple[
        tuple[tuple[Element, ...], ...], int]:
    alternatives: list[tuple[Element, ...]] = []
    current: list[Element] = []
    while pos < len(tokens):
        tok = tokens[pos]
        if tok == ")":
            if closing != ")":
                raise GrammarError("unbalanced ')'")
            alternatives.append(tuple(current))
            return tuple(alternatives), pos + 1
        if tok == "|":
            alternatives.append(tuple(current))
            current = []
            pos += 1
            continue
        if tok == "(":
            group, pos = _parse_body(tokens, pos + 1, ")")
            current.append(Group(group))
            continue
        if tok.startswith("$"):
            current.append(RuleRef(tok[1:]))
        elif tok.startswith("{"):
            current.append(parse_wildcard(tok))
        else:
            current.append(Literal(tok))
        pos += 1
    if closing is not None:
        raise GrammarError("missing ')'")
    alternatives.append(tuple(current))
    return tuple(alternatives), pos


def parse_gpsr(text: str, name: str = "grammar") -> Grammar:
    """Read a grammar in the GPSRCmdGen format."""
    text = _strip_comments(text.lstrip("\ufeff"))
    grammar = Grammar(name=name, root="Main")
    for raw in text.splitlines():
        line = raw.strip()
        if not line:
            continue
        m = re.match(r"^\$(\w+)\s*=\s*(.*)$", line)
        if not m:
            raise GrammarError(f"{name}: not a rule: {line!r}")
        rule, body = m.group(1), m.group(2)
        alternatives, _ = _parse_body(_TOKEN.findall(body), 0, None)
        grammar.rules.setdefault(rule, []).extend(alternatives)
    if "Main" not in grammar.rules:
        raise GrammarError(f"{name}: no $Main rule")
    return grammar


# --- SRGS XML ------------------------------------------------------------------------

_NS = "{http://www.w3.org/2001/06/grammar}"


def _local(tag: str) -> str:
    return tag[len(_NS):] if tag.startswith(_NS) else tag


def _words(text: str | None) -> list[Element]:
    return [Literal(w) for w in (text or "").split()]


def _sequence(node: ET.Element) -> tuple[Element, ...]:
    """The elements of a <rule> or <item>: its text, children and their tails, in order."""
    out: list[Element] = _words(node.text)
    for child in node:
        tag = _local(child.tag)
        if tag == "ruleref":
            ref = child.get("uri", "").lstrip("#")
            if ref in SRGS_VOCABULARY:
                kind, wtype = SRGS_VOCABULARY[ref]
                out.append(Wildcard(kind=kind, type=wtype, raw=f"#{ref}"))
            else:
                out.append(RuleRef(ref))
        elif tag == "one-of":
            out.append(Group(tuple(_sequence(item) for item in child if _local(item.tag) == "item")))
        elif tag == "item":
            out.append(Group((_sequence(child),)))
        out.extend(_words(child.tail))
    return tuple(out)


def parse_srgs(text: str, name: str = "grammar", root: str | None = None) -> Grammar:
    """Read an SRGS XML grammar; ``root`` overrides the grammar's own root rule."""
    try:
        tree = ET.fromstring(text)
    except ET.ParseError as exc:
        raise GrammarError(f"{name}: not XML: {exc}") from None
    grammar = Grammar(name=name, root=root or tree.get("root") or "main")
    for rule in tree:
        if _local(rule.tag) != "rule":
            continue
        rid = rule.get("id", "")
        if rid in SRGS_VOCABULARY:
            continue
        grammar.rules[rid] = [_sequence(rule)]
    if grammar.root not in grammar.rules:
        raise GrammarError(f"{name}: no root rule {grammar.root!r}")
    return grammar


def load_grammar(path: Path | str, name: str | None = None, root: str | None = None) -> Grammar:
    """Read a grammar file: ``.grxml``/``.xml`` as SRGS, anything else as GPSRCmdGen."""
    p = Path(path)
    text = p.read_text(encoding="utf-8-sig")
    label = name or p.stem
    if p.suffix in (".grxml", ".xml"):
        return parse_srgs(text, label, root)
    return parse_gpsr(text, label)
