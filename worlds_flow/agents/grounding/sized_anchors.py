"""An anchor known by its class and said by its size with a definite article ("beside the large
tennis court", "behind the small car park"): of the objects of that class found around the
named places, the size picks the one meant, the largest (smallest), not every one nearby. Left
as every one nearby, a look-alike of the target among them was its own anchor (no fact either
way) and led. An indefinite one ("on the edge of a little park") or a group ("two small
pools", "the four little ponds") is only described by its size: nothing is picked."""

from __future__ import annotations

import re
from collections.abc import Sequence

from worlds_flow.agents.heuristic_interpret import ParsedAnchor
from worlds_flow.agents.reading import vocab as V
from worlds_flow.sws.model import WorldObject

# The size words that say a footprint's size ("wide", "long", "tall" say no area)
_AREA_SIZES = {"large", "small"}
_NOT_AREA = {"wide", "short", "long", "narrow", "thin", "tall", "high"}
# How much larger (smaller) than the rest the largest (smallest) must be to be the one said
_APART = 1.5


def size_said(a: ParsedAnchor) -> str | None:
    """"largest" / "smallest": the size the anchor's own words give it ("large tennis court",
    "the bigger car park", "the tiniest pond"), else None."""
    for w in a.phrase.lower().split()[:3]:
        if w in V.SIZE_WORDS and w not in _NOT_AREA and V.SIZE_WORDS[w] in _AREA_SIZES:
            return "largest" if V.SIZE_WORDS[w] == "large" else "smallest"
        if V.COMPARATIVE_WORDS.get(w) in ("largest", "smallest"):
            return V.COMPARATIVE_WORDS[w]
        if V.SUPERLATIVE_WORDS.get(w) in ("largest", "smallest"):
            return V.SUPERLATIVE_WORDS[w]
    return None


def _picked_by_its_size(phrase: str, instruction: str) -> bool:
    """One object said with "the" / "this" / "that" before the phrase ("the big tennis court",
    "the park's big parking lot"): a size that sets it against the others there."""
    words = phrase.lower().split()
    if any(w in V.NUMBER_WORDS for w in words) or words[-1].endswith("s") and \
            not words[-1].endswith("ss") and len(words[-1]) > 3:
        return False  # a group ("two small pools", "the little ponds")
    return re.search(rf"\b(?:the|this|that) {re.escape(phrase.lower())}\b",
                     instruction.lower()) is not None


def of_the_size_said(a: ParsedAnchor, objs: Sequence[WorldObject],
                     instruction: str) -> list[WorldObject]:
    """``objs`` (the anchor's objects, nearest first) less those the size said sets aside: the
    largest (smallest) and any about as large (small), when it stands clearly apart from the
    rest; all of them when no size is said or it only describes (`_picked_by_its_size`), any
    has no area, or none stands apart."""
    size = size_said(a)
    if size is None or len(objs) < 2 or any(o.area <= 0.0 for o in objs) or \
            not _picked_by_its_size(a.phrase, instruction):
        return list(objs)
    if size == "largest":
        top = max(o.area for o in objs)
        kept = [o for o in objs if o.area * _APART >= top]
    else:
        least = min(o.area for o in objs)
        kept = [o for o in objs if o.area <= least * _APART]
    return kept if len(kept) < len(objs) else list(objs)
