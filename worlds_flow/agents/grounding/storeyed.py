"""A building anchor known by its storey count ("next to the eighteen-storey block on X", "the
ten-storey tower by Y"): of the buildings around the named anchors, the ones mapped with that many
storeys are the one said, before the nearest buildings of any count, which stand for it when
none is mapped with it."""

from __future__ import annotations

from collections.abc import Sequence

from worlds_flow.agents.heuristic_interpret import ParsedAnchor
from worlds_flow.agents.reading.attributes import levels_in
from worlds_flow.sws.model import WorldObject, building_levels
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import find_objects


def of_the_storeys(sws: StructuredWorldState, a: ParsedAnchor, around: Sequence[WorldObject],
                   turns: list[int], radius: float) -> list[WorldObject]:
    """The buildings around ``around`` (within ``radius``, nearest first) mapped with the storey
    count ``a``'s words state; none when they state none or no building nearby has it."""
    if a.head_class != "building" or a.named:
        return []
    storeys = levels_in(a.phrase.lower().split())
    if storeys is None:
        return []
    out: dict[str, tuple[float, WorldObject]] = {}
    for anchor in around[:12]:
        turns[0] += 1
        for o, s in find_objects(sws, cls="building", tags=["building:levels"], near=anchor.id,
                                 within_m=radius, limit=30):
            d = s.distance_m or 0.0
            if building_levels(o) == storeys and (o.id not in out or d < out[o.id][0]):
                out[o.id] = (d, o)
    return [o for _d, o in sorted(out.values(), key=lambda t: (t[0], t[1].id))]
