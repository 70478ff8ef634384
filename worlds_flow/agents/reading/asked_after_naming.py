"""A named object introduced first, then a question or request about another object placed by
"it": "Harbour Light is a statue in Mill Park -- which bench stands nearest it?", "X is a
fountain on Y. Find the tree closest to it." The named object is no target but the anchor "it"
points back to: read as one phrase, "Which bench stands nearest the Harbour Light statue in Mill
Park?", where the introduction's class noun gives the anchor its class and what it said of where
the named object is stays said. A text that opens otherwise, or whose second clause seeks the
named object itself ("... -- which side of it is the door on?"), is left as it is."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.discourse import COMMON, CONNECTORS
from worlds_flow.agents.reading.words import object_word

_ASKED = re.compile(
    r"^(?P<lead>\s*)(?P<subject>[^\s.,;:!?()]+(?:\s+[^\s.,;:!?()]+){0,5}?)\s+(?:is|'s)\s+"
    r"(?:a|an)\s+(?P<noun>(?:[\w'-]+\s+){0,2}?[\w'-]+)"
    r"(?P<rest>\s+(?:in|inside|within|on|at|near|by|beside|outside|along|off)\s+"
    r"[^.!?;:\u2013\u2014]*?)?"
    r"\s*(?:\s-{1,2}|-{2}|[\u2013\u2014]|[.;:])\s*"
    r"(?P<ask>which|find\s+the|locate\s+the|show\s+me\s+the)\s+"
    r"(?P<sought>(?:[\w'-]+\s+){0,2}?[\w'-]+)\s+"
    r"(?P<pred>(?:[\w'-]+\s+){1,5}?)it\b(?P<tail>.*)$",
    re.I | re.S)

# Words that make a phrase a clause of its own, not a noun phrase of one object
_CLAUSE_WORDS = frozenset({"with", "of", "and", "or", "that", "which", "is", "are", "has", "it"})
# Words of the question before "it" that place nothing: "which bench is it" asks what it is
_NO_RELATION = frozenset({"is", "are", "was", "'s", "do", "does", "see"})


def _object_noun(words: list[str]) -> bool:
    """The phrase ends in an object noun (or its plural) and is no clause."""
    last = words[-1]
    return not _CLAUSE_WORDS & set(words) and (
        object_word(last) is not None or object_word(last.rstrip("s")) is not None)


def _a_name(words: list[str]) -> bool:
    """The subject is a name: it opens with no word of description or discourse ("There",
    "It", "This"; "The" only before a name), a later lower-case word is none either (a
    capitalised one is the name's: "Harbour Light"), a linking particle only inside it ("Puun
    syleilyssä", "Statue of Peace")."""
    if words[:1] in (["the"], ["The"]):
        words = words[1:]
    if not words or words[0].lower() in COMMON or words[-1] in CONNECTORS:
        return False
    return not any(w in COMMON and w not in CONNECTORS for w in words[1:])


def asked_after_naming(text: str) -> str:
    """The text with a named object introduced before a question or request about what stands
    by "it" read as that question about the named object ("X is a Y in Z -- which T stands
    nearest it?" -> "Which T stands nearest the X Y in Z?"); any other text as it is."""
    m = _ASKED.match(text)
    if m is None:
        return text
    subject = m.group("subject")
    sought = m.group("sought").lower().split()
    pred = m.group("pred").lower().split()
    if not _a_name(subject.split()) or not _object_noun(m.group("noun").lower().split()) \
            or not _object_noun(sought) or set(pred) <= _NO_RELATION or "and" in pred:
        return text
    if subject.lower().startswith("the "):
        subject = subject[4:]
    ask = m.group("ask")
    if not text.lstrip()[:1].islower():
        ask = ask[0].upper() + ask[1:]
    return (f"{m.group('lead')}{ask} {m.group('sought')} {m.group('pred')}the {subject} "
            f"{m.group('noun')}{m.group('rest') or ''}{m.group('tail')}")
