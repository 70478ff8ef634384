"""A place said first, then what is sought in it set off by a dash or a colon: "the pocket park
at X -- the tree in it nearest Y", "the small garden on Elm Road: the bench in it closest to
Oak Street". The place is no target but the whole that holds it ("it" points back to it): read
as one phrase, "the tree in the pocket park at X nearest Y", whose relations stay where they
were said. A full stop is left alone: a second sentence may describe a feature of the target
("The garden on Elm Road. The pond in it is round")."""

from __future__ import annotations

import re

from worlds_flow.agents.reading.words import object_word

_SET_OFF = re.compile(
    r"^(?P<lead>\s*)(?P<place>(?:the|a|an)\s+[^.!?;:\u2013\u2014]+?)\s*"
    r"(?:\s-{1,2}|-{2}|[\u2013\u2014]|:)\s*"
    r"(?P<det>the|a|an|one)\s+(?P<sought>(?:[\w'-]+\s+){0,3}?[\w'-]+)\s+"
    r"(?P<rel>in|inside|within)\s+(?:it|there)\b(?P<rest>.*)$",
    re.I | re.S)

# Words that make the set-off phrase a clause of its own, not the sought object's noun phrase
_CLAUSE_WORDS = frozenset({"with", "of", "and", "or", "that", "which", "is", "has"})


def contents_set_off(text: str) -> str:
    """The text with a place set off before what is sought in it ("the X -- the Y in it Z")
    read as "the Y in the X Z"; any other text as it is. The sought phrase ends in an object
    noun or "one" ("the tree", "the tallest one"), and the place opens with an article, so a
    name set off by a dash ("the garden beside it -- Praca X") is no such place."""
    m = _SET_OFF.match(text)
    if m is None:
        return text
    words = m.group("sought").lower().split()
    last = words[-1]
    if _CLAUSE_WORDS & set(words) or (
            last != "one" and object_word(last) is None and object_word(last.rstrip("s")) is None):
        return text  # "the house -- the one with a door in it": "it" is the one's
    place = m.group("place")
    place = place[0].lower() + place[1:]
    det = m.group("det")
    if m.group("lead") == "" and not text[:1].islower():
        det = det[0].upper() + det[1:]
    return f"{m.group('lead')}{det} {m.group('sought')} {m.group('rel')} {place}{m.group('rest')}"
