"""The part of the mission area the target lies in (issue 11): "two car parks sit side by side up
in the north-west", "the pitch is over in the east". No object is named: the speaker places the
target in a compass part of the area being searched, read as the attribute ``region``
(`records.ATTRIBUTE_KEYS`) and ranked softly by grounding (`grounding.predicates.apply_region`).
"in the north of X" / "in the north corner" place it against X or in a part of X: relations,
not a region."""

from __future__ import annotations

from collections.abc import Collection

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.tokens import Tok

# What may end the region's clause: the region is said last ("... up in the north-west;")
_CLAUSE_END = {".", ";", "!", "?", ","}
_AFTER = 12  # how far after the target's head the region may stand in its clause


def region_of(toks: list[Tok], end: int, starts: Collection[int]) -> str | None:
    """The compass region said of the target whose noun phrase ends at ``end``: "in the
    <direction>" closing a clause of the target's sentence, the clause the target opens, with no
    other object (mentions starting at ``starts``) between them ("a house with a garden in the
    east": the garden's); None when no region is said or the direction is of an object ("in the
    north of the park")."""
    after = toks[end:end + _AFTER]
    after = after[:next((i for i, _t in enumerate(after) if end + i in starts), len(after))]
    after = after[:next((i for i, t in enumerate(after) if t.low in _CLAUSE_END - {","}),
                        len(after))]
    for i in range(len(after) - 2):
        if after[i].low != "in" or after[i + 1].low != "the" or \
                after[i + 2].low not in V.DIRECTIONS:
            continue
        nxt = after[i + 3] if i + 3 < len(after) else None
        if nxt is None or nxt.low in _CLAUSE_END:
            return after[i + 2].low
    return None
