"""Structures a map names but does not tag: "the courtyard" of a palace whose yards are drawn
with their names only (Comitéhof: tourism=attraction) beside yards of the same word tagged
man_made=courtyard (Apothekenhof, Brunnenhof). The word the map's own tagged structures end
their names in (German "-hof") is the map's name for the structure; an untagged object named
with it is one of them. The ending is learnt from the map, no language's word list."""

from __future__ import annotations

from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import find_objects

HEAD_MIN = 3  # letters of the shortest name ending taken for a structure's word
HEAD_NAMES = 2  # tagged names that must share an ending for it to be the structure's word
TAGGED_LIMIT = 500  # tagged structures read for their names


def _last_word(o: WorldObject) -> str:
    return o.name.split()[-1].lower() if o.name and o.name.split() else ""


def structure_heads(sws: StructuredWorldState, noun: str) -> frozenset[str]:
    """The name endings (of ``HEAD_MIN`` letters or more) that ``HEAD_NAMES`` or more of the
    objects the map tags man_made=<noun> share in their names' last words: "hof" for
    Apothekenhof and Brunnenhof; none when no two tagged names end alike."""
    if not noun.isalpha():
        return frozenset()
    seen: dict[str, set[str]] = {}
    for o, _s in find_objects(sws, tags={"man_made": noun}, limit=TAGGED_LIMIT):
        w = _last_word(o)
        for i in range(len(w) - HEAD_MIN + 1):
            seen.setdefault(w[i:], set()).add(w)
    return frozenset(h for h, words in seen.items() if len(words) >= HEAD_NAMES and h.isalpha())


def named_as(o: WorldObject, heads: frozenset[str]) -> bool:
    """An object with a name and no use of its own (class poi: a tourism=attraction outline)
    whose name's last word ends in one of ``heads``: the structure the map names so."""
    w = _last_word(o)
    return o.cls == "poi" and "man_made" not in o.tags and any(
        w[i:] in heads for i in range(len(w) - HEAD_MIN + 1))
