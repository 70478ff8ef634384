"""The places a namesake is chosen by, a named street among them: a name many places carry (the
branches of a bank, "the one nearest the Caixa Geral" along "R. do Bonjardim") is the one by
the other places the description names; when those are streets only, the street is where it
stands ("X along Y Street" places the branch on that street), so every segment of the street
is a place to choose by (`anchors.by_the_other_places` keeps the lead when it lies within the
radius of one)."""

from __future__ import annotations

import random

from worlds_flow.agents.grounding.anchors import other_places, resolve_named
from worlds_flow.agents.grounding.parts import LINE_CLASSES
from worlds_flow.agents.heuristic_interpret import Parse, ParsedAnchor
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


def places_else_streets(sws: StructuredWorldState, a: ParsedAnchor, parse: Parse,
                        turns: list[int]) -> list[WorldObject]:
    """`other_places`; when the other places named are streets only, their segments."""
    places = other_places(sws, a, parse, turns)
    if places:
        return places
    out: list[WorldObject] = []
    for b in parse.anchors:
        if b is a or not b.named or b.phrase == a.phrase:
            continue
        objs = resolve_named(sws, b, random.Random(0), turns, keep=None)  # the seed stays unspent
        out.extend(o for o in objs if o.cls in LINE_CLASSES)
    return out
