"""What the target's ground is laid with, as the map's surface=* tags it: "an asphalt car park",
"car parks with asphalt surface", "a gravel-surfaced yard". Said of a place one stands on (a car
park, a square, a pitch), not of a building ("a concrete building" is its material)."""

from __future__ import annotations

from worlds_flow.agents.reading.tokens import Tok

# Surface words as the map's surface=* values. Not "paved": it is what a square or a walk is
# ("the paved pedestrian square"), no tag that tells one apart from its neighbours.
SURFACE_WORDS = {"asphalt": "asphalt", "tarmac": "asphalt", "tarmacked": "asphalt",
                 "gravel": "gravel", "gravelled": "gravel", "graveled": "gravel",
                 "cobbled": "sett", "cobblestone": "sett", "cobblestones": "sett",
                 "unpaved": "unpaved"}
# Classes of ground one stands on, that carry a surface tag
GROUND_CLASSES = frozenset({"parking", "plaza", "pitch", "road"})
_SURFACE_NOUNS = {"surface", "surfaced", "surfacing"}
_CLAUSE_END = {".", ";", "!", "?"}
_ARTICLES = {"the", "a", "an", "this", "that", "its", "their"}
_AFTER = 12  # how far after the head a "with asphalt surface" or "is gravel" may stand


def surface_of(toks: list[Tok], start: int, end: int) -> str | None:
    """The surface said of the target whose noun phrase is toks[start:end]: a surface word
    before its head ("an asphalt car park"), or after it in its clause, joined to a surface noun
    ("with asphalt surface", "asphalt-surfaced", "surfaced with gravel"); None otherwise."""
    k = start - 1
    while k >= 0 and k >= start - 3 and not toks[k].punct and toks[k].low not in _ARTICLES:
        k -= 1
    for t in toks[max(k, 0):end]:
        head, _dash, tail = t.low.partition("-")
        if t.low in SURFACE_WORDS or head in SURFACE_WORDS and tail in _SURFACE_NOUNS:
            return SURFACE_WORDS[head]  # "an asphalt car park", "a gravel-surfaced yard"
    after = toks[end:end + _AFTER]
    after = after[:next((i for i, t in enumerate(after) if t.low in _CLAUSE_END), len(after))]
    for i, t in enumerate(after):
        head, _dash, tail = t.low.partition("-")
        if head in SURFACE_WORDS and tail in _SURFACE_NOUNS:
            return SURFACE_WORDS[head]  # "asphalt-surfaced"
        if t.low not in SURFACE_WORDS:
            continue
        near = {x.low for x in after[max(i - 2, 0):i + 2]}
        if near & _SURFACE_NOUNS or _predicated(after, i):
            return SURFACE_WORDS[t.low]
    return None


# Words after which a surface word is said of the subject ("the car park is gravel", ", its
# tarmac")
_COPULAS = {"is", "are", "it's", "its", "was", ","}


def _predicated(after: list[Tok], i: int) -> bool:
    """The surface word at i is predicated of the target, not a modifier of another noun ("the
    gravel path"): after a copula, or set against a surface ruled out ("gravel, not tarmac")."""
    if i and after[i - 1].low in ("not", "no"):
        return False  # the ruled-out one
    rest = [t.low for t in after[i + 1:i + 4] if t.low != ","]
    if rest[:1] == ["not"] and rest[1:2] and rest[1] in SURFACE_WORDS:
        return True
    nxt = after[i + 1].low if i + 1 < len(after) else ""
    return i > 0 and after[i - 1].low in _COPULAS and (nxt == "" or after[i + 1].punct or
                                                     nxt in ("and", "not", "but"))
