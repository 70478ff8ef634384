"""A size stated against a named object (`reading.yardsticks`: ``area_against``, "a bit larger
than Max-Joseph-Platz"): the object is found by its name, of whatever class, and its mapped
area makes the share stated the target's area in square metres, the ``area`` every stated-area
rule already applies (`facts.area_fact`). The yardstick may lie anywhere; it places nothing.
A share of an anchor known by its class ("beside the big tennis court, about a third of its
size") is that anchor's area, once the anchor is found (`area_by_anchor`)."""

from __future__ import annotations

from collections.abc import Sequence

from worlds_flow.agents.grounding.anchors import named_ties
from worlds_flow.agents.grounding.kinds import of_kind
from worlds_flow.agents.heuristic_interpret import ParsedAnchor
from worlds_flow.agents.reading.measures import area_bounds
from worlds_flow.records import Interpretation
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


def _end(share: float | None, area: float) -> str:
    return "" if share is None else f"{share * area:.0f}"


def area_by_yardstick(sws: StructuredWorldState, interp: Interpretation,
                      turns: list[int]) -> tuple[str | None, frozenset[str]]:
    """The target's area bounds (``"LO..HI"`` m²) from a size stated against a named object,
    or None: no such size, an area stated in figures (the figures decide), or no object of
    that name with an outline. Of the objects the name fits about equally well, the largest
    outline is the place (a square over the street of its name). Also the ids of the objects
    so named: the yardstick is another object than the one compared with it ("no larger than
    Elm Square" is not Elm Square, nor is "about 7,300 m2, a bit bigger than Elm Square"), so
    none of them is a candidate."""
    said = interp.attributes.get("area_against")
    if not said:
        return None, frozenset()
    share, _x, name = said.partition(" x ")
    if _unnamed_anchor(interp, name):
        return None, frozenset()  # "about a third of its size": the anchor's (`area_by_anchor`)
    one = name.startswith("the ") and name.endswith(" one")  # "the Hastings Park one"
    tied, _hits = named_ties(sws, ParsedAnchor(phrase=name[4:-4] if one else name,
                                               relation="near", named=True), turns)
    if one:
        tied = held_of_kind(sws, tied, interp)
    ids = frozenset(o.id for o in tied)
    area = max((o.area for o in tied), default=0.0)
    if area <= 0.0 or interp.attributes.get("area"):
        return None, ids
    lo, hi = area_bounds(share)
    return f"{_end(lo, area)}..{_end(hi, area)}", ids


def held_of_kind(sws: StructuredWorldState, places: Sequence[WorldObject],
                 interp: Interpretation) -> list[WorldObject]:
    """The things of the kind sought that the places so named hold (the prior's containment):
    "the Hastings Park one" is the skate park in Hastings Park, not the park."""
    kind = interp.target_class
    if kind is None:
        return []
    return [x for p in places if sws.prior.index_of(p.id) is not None
            for i in sws.prior.related(p.id, "contains")
            if i != p.id and of_kind(x := sws.get(i), kind, interp.target_subtype)]


def _unnamed_anchor(interp: Interpretation, phrase: str) -> bool:
    """The yardstick is an anchor the reading found by its class, not by a name."""
    return any(a.phrase == phrase and not a.named for a in interp.anchors)


def area_by_anchor(interp: Interpretation,
                   anchor_objects: dict[str, list[WorldObject]]) -> str | None:
    """The target's area bounds (``"LO..HI"`` m²) from a share of an anchor known by its class
    ("the pitch beside the big tennis court, about a third of its size"), the largest outline
    among the objects found for it; None when none is said, an area is stated in figures, or
    the anchor has no outline."""
    said = interp.attributes.get("area_against")
    if not said or interp.attributes.get("area"):
        return None
    share, _x, name = said.partition(" x ")
    if not _unnamed_anchor(interp, name):
        return None
    area = max((o.area for o in anchor_objects.get(name, ())), default=0.0)
    if area <= 0.0:
        return None
    lo, hi = area_bounds(share)
    return f"{_end(lo, area)}..{_end(hi, area)}"
