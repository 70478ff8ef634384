"""Issue 11, blind munich-unseen-v2 006 ("Inside the Residenz there's a big courtyard with the
Wittelsbacherbrunnen fountain in it. It's about 2400 m2, so much bigger than the little Küchenhof
courtyard right beside it - that's the one I mean."): two classes. A name two far-apart places
carry is the one by the description's other places; and where a compared look-alike lies ("the
little X courtyard right beside it") is no anchor of the target. Invented sentences and map."""

from __future__ import annotations

from types import MappingProxyType

from shapely.geometry import Point, box

from tests.agents.invented_maps import building
from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _obj(oid: str, cls: str, sub: str | None, geom, **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType(names), tags=MappingProxyType({}))


def _palace_world(tag: str, far_fountain_at: float) -> StructuredWorldState:
    palace = building("w:pal", box(0, 0, 200, 150), use="palace", name="Aldric Palace")
    court = _obj("w:court", "plaza", "pedestrian", box(50, 50, 100, 100))
    other_court = _obj("w:court2", "plaza", "pedestrian", box(120, 50, 150, 80))
    here = _obj("n:here", "water", "fountain", Point(75, 75), name="Elmbrunnen")
    there = _obj("w:there", "water", "fountain",
                 box(far_fountain_at, 0, far_fountain_at + 15, 15), name="Elmbrunnen")
    return StructuredWorldState(PriorLayer.from_objects(
        [palace, court, other_court, here, there], LocalFrame(48.14, 11.58),
        source=f"memory:{tag}", content_hash=tag))


def _fountain_of(sws: StructuredWorldState, text: str) -> list[str]:
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    return [i for a in g.anchors if a.phrase == "Elmbrunnen" for i in a.object_ids]


TEXT = "Inside Aldric Palace there's a big courtyard with the Elmbrunnen fountain in it."


def test_a_name_two_far_apart_places_carry_is_the_one_by_the_other_places() -> None:
    """Before: footprints before points, so the fountain area 700 m off was "Elmbrunnen" and the
    courtyard holding the palace's point fountain failed "near" it."""
    assert _fountain_of(_palace_world("elm700", 900.0), TEXT) == ["n:here"]


def test_the_lead_by_the_other_places_stays() -> None:
    """Guard: a same-named area within reach of the other places still leads (a square and the
    stops named after it)."""
    assert _fountain_of(_palace_world("elm30", 210.0), TEXT) == ["w:there"]


def test_where_a_compared_lookalike_lies_is_no_anchor() -> None:
    """Before: "the little Heron courtyard right beside it" gave the target next_to a bare
    courtyard, which resolves to every courtyard, the target's own too (the Judge then set the
    target apart as an anchor)."""
    text = ("Inside Aldric Palace there's a big courtyard. It's about 2400 m2, so much bigger "
            "than the little Heron courtyard right beside it - that's the one I mean.")
    got = anchors_of(text)
    assert not [a for a in got if a[1] == "next_to"], got
    assert any(a[:2] == ("Aldric Palace", "inside") for a in got), got
