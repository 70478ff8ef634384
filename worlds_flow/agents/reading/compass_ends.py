"""The end of a way named by its compass side ("at the east end of the cathedral steps", "the
northern end of X Lane"): the target is at an end of X (`at_end_of`) and at the one that lies
that way, which the end alone leaves open (a stair or a street has two). The side refines the
end as a second relation to the same anchor (`Found.refine`), the way "on its east side" does;
the golds read such a phrase as the side, the end accepted. An area ("the north end of X
Common", "the southern end of the car park") has no end the way a way has: a thing that stands in
such a place (a vehicle, a tree, a pond, a lawn) is inside it, on that side (the golds read inside
or the side there, heldout14 #10, 26 #14, 34 #26); a building at a park's end most often stands
beyond its edge ("the theatre at the west end of the park"), so its end stays."""

from __future__ import annotations

from typing import TYPE_CHECKING

from worlds_flow.agents.reading.part_nouns import side_at
from worlds_flow.agents.reading.sentence import Found

if TYPE_CHECKING:
    from worlds_flow.agents.reading.generics import Mention
    from worlds_flow.agents.reading.sentence import SentenceParse

_ENDS = ("end", "ends", "tip")
# The classes of a place the target stands in, not at an end of, and of the targets that stand
# within such a place
_AREAS = {"park", "grass", "pitch", "parking", "forest", "plaza", "landuse"}
_WITHIN_AREAS = {"vehicle", "tree", "forest", "grass", "water", "pitch", "park", "parking"}


def end_side(sp: SentenceParse, m: Mention) -> str | None:
    """The compass side of "<side> end of [the] ``m``" right before the mention, or None."""
    low = [t.low for t in sp.toks]
    k = m.start - (1 if m.start and low[m.start - 1] in ("the", "a", "an") else 0)
    if k < 3 or low[k - 1] != "of" or low[k - 2] not in _ENDS:
        return None
    two = side_at(low, k - 4) if k >= 4 else None
    if two is not None and two[1] == 2:
        return two[0]
    one = side_at(low, k - 3)
    return one[0] if one is not None and one[1] == 1 else None


def compass_ends(sentences: list[SentenceParse], anchors: list[Found],
                 target: Mention | None) -> list[Found]:
    """For each end of a way said by its side: the side as a refinement of that end; the end
    of an area said by its side, of a ``target`` that stands within one, is made ``inside`` it
    (in place), the side refining that."""
    out: list[Found] = []
    for f in anchors:
        if f.relation != "at_end_of" or f.refine or f.second is not None:
            continue
        sp = next((sp for sp in sentences if any(x is f.mention for x in sp.mentions)), None)
        side = end_side(sp, f.mention) if sp is not None else None
        if side is None:
            continue
        if f.mention.cls in _AREAS and target is not None and target.cls in _WITHIN_AREAS:
            f.relation = "inside"
        if not any(g.mention is f.mention and g.relation == f"{side}_of" for g in anchors):
            out.append(Found(f.mention, f"{side}_of", refine=True))
    return out
