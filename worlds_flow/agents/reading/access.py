"""The target's way in: "The main gate is on Bristol Road", "you drive into it from Vicarage
Road". An entrance lies on the target's edge, so the place it is on, or the road one comes in
from, locates the target itself. Token-level tests here; `others.OtherSentenceReader` turns them
into anchors."""

from __future__ import annotations

from collections.abc import Callable

from worlds_flow.agents.reading.tokens import Tok

# Nouns of a way in; "way" only as "the way in"
_ENTRANCE_NOUNS = {"entrance", "entrances", "gate", "gates", "access", "entry", "door", "doors",
                   "gateway", "way"}
_ENTRANCE_MODS = {"the", "its", "their", "main", "front", "back", "rear", "side", "only",
                  "vehicle", "car", "pedestrian", "north", "south", "east", "west", "big",
                  "large", "small", "iron", "double"}
_ENTRANCE_VERBS = {"is", "are", "faces", "face", "opens", "open", "leads", "lies"}
# Verbs of coming in ("you drive into it from X")
_ACCESS_VERBS = {"drive", "drives", "driven", "turn", "turns", "pull", "pulls", "get", "gets",
                 "come", "comes", "enter", "enters", "entered", "access", "accessed", "reach",
                 "reached", "approach", "approached", "go", "walk", "walks"}


def entrance_verb(toks: list[Tok], start: int = 0) -> int | None:
    """The index of the verb of a sentence (or of its clause from token start) whose subject is
    the target's way in ("The main gate is on X", "Its entrance faces X", "The way in is from
    X"); None otherwise."""
    k = start
    while k < len(toks) and toks[k].low in _ENTRANCE_MODS:
        k += 1
    if k >= len(toks) or toks[k].low not in _ENTRANCE_NOUNS:
        return None
    k += 1
    if toks[k - 1].low == "way":
        if k >= len(toks) or toks[k].low != "in":
            return None
        k += 1
    return k if k < len(toks) and toks[k].low in _ENTRANCE_VERBS else None


def joined_entrance_verb(toks: list[Tok]) -> int | None:
    """The verb of a clause about the target's way in joined after another clause ("The car
    park is at the back and the entrance faces X"): what the way in is on locates the target
    as it does when its own sentence says it."""
    for k, t in enumerate(toks[1:], 1):
        if t.low in ("and", "but", ";", ",", "while", "whilst") and k + 1 < len(toks) and \
                toks[k + 1].low not in ("its", "their"):  # ("and its gate": the subject's)
            verb = entrance_verb(toks, k + 1)
            if verb is not None:
                return verb
    return None


def is_entrance_noun(word: str) -> bool:
    """A noun of a way in ("gate", "entrance"): "in the main gate of X" goes into X, so what
    follows its "of" is the place the relation is to (a gate lies on its place's edge)."""
    return word in _ENTRANCE_NOUNS and word != "way"


def comes_in_from(toks: list[Tok], k: int, is_target: Callable[[int], bool]) -> bool:
    """Token k ("from", "off") ends a clause of coming into the target: an access verb, then
    the target itself ("you drive into it from X", "we turn into the car park off X")."""
    j = k - 1
    while j >= 0 and not toks[j].punct:
        j -= 1
    verb = next((i for i in range(j + 1, k) if toks[i].low in _ACCESS_VERBS), None)
    return verb is not None and any(is_target(i) for i in range(verb + 1, k))


# Who may go in, as the map's access=* tags it, said before the target's noun
_ACCESS_WORDS = {"private": "private"}


def is_access_word(word: str) -> bool:
    """A word of who may go in ("private"), as `access_of` reads it."""
    return word in _ACCESS_WORDS


def access_of(toks: list[Tok], start: int, end: int) -> str | None:
    """"a private garden", "the private pool behind X": a word of who may go in within the
    target's noun phrase (after its article) is the map's access tag; None otherwise."""
    k = start - 1
    while k >= 0 and k >= start - 3 and not toks[k].punct and toks[k].low not in (
            "the", "a", "an", "this", "that", "its", "their"):
        k -= 1
    for t in toks[max(k, 0):end]:
        if t.low in _ACCESS_WORDS:
            return _ACCESS_WORDS[t.low]
    return None
