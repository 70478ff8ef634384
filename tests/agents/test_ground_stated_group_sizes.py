"""A superlative over a group whose size the words state ("the larger of the two pools next to
X"; issue 11, blind helsinki-unseen-v2 010): the group has that many members even when a strict
map check passes fewer (one pool touches X, the other lies 5 m off, a borderline "next to"), so
the superlative ranks both and is asked of both. Invented sentences and map."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import building
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _area(oid: str, cls: str, sub: str, geom) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType({}), tags=MappingProxyType({}))


@pytest.mark.parametrize(("text", "among"), [
    ("Larger of the two pools next to Halde Gallery.", 2),
    ("The smallest of the three parks beside the Halde Gallery.", 3),
    ("Of the four 10-storey buildings, the one closest to the market hall.", 4),
])
def test_the_stated_size_of_the_group_is_read(text: str, among: int) -> None:
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.among == among, interp


def test_no_group_size_without_a_number_said_of_the_group() -> None:
    for text in ("The largest park next to Halde Gallery.",
                 "I want the two closest to the pub, of the five houses."):
        interp, _ = interpret(text)
        assert interp.superlative is not None and interp.superlative.among is None, text


def _gallery_world(tag: str, cls: str, sub: str) -> StructuredWorldState:
    gallery = building("w:gal", box(0, 0, 60, 40), use="public", name="Halde Gallery")
    touching = _area("w:small", cls, sub, box(60, 0, 78, 20))  # 360 m2, 0 m off
    off = _area("w:large", cls, sub, box(5, -26, 26, -5))  # 441 m2, 5 m off
    far = _area("w:far", cls, sub, box(300, 300, 360, 350))
    return StructuredWorldState(PriorLayer.from_objects(
        [gallery, touching, off, far], LocalFrame(60.17, 24.94), source=f"memory:{tag}",
        content_hash=tag))


@pytest.mark.parametrize(("cls", "sub", "noun"), [("water", "water", "pools"),
                                                  ("park", "park", "parks")])
def test_the_larger_of_the_two_is_ranked_over_both(cls: str, sub: str, noun: str) -> None:
    """Before: the one full match (the touching one) was the whole set: nothing was ranked, it
    led, and no superlative was asked of the larger one 5 m off."""
    text = f"Larger of the two {noun} next to Halde Gallery."
    sws = _gallery_world(f"group2{cls}", cls, sub)
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:large", g.candidates
    reqs = ask(interp, tuple(g.anchors), tuple(g.candidates), sws, reasoner_id="r0")
    asked = {q.object_id for q in reqs if "largest_of" in q.question}
    assert asked == {"w:large", "w:small"}, [q.question for q in reqs]


def test_a_group_is_made_up_only_by_those_of_its_own_kind() -> None:
    """"There are four 10-storey buildings in the centre; of those, the one closest to X": two
    of the four lie out of reach; a closer building whose storeys the map leaves open is no
    member (the first version of the rule made the group up with it, and it was "closest";
    helsinki-unseen-v2 014)."""
    hall = building("w:hall", box(0, 0, 40, 30), use="retail", name="Ostro Hall")
    open_levels = building("w:open", box(45, 0, 60, 15))
    tall_near = building("w:t1", box(0, 50, 20, 70), levels=10)
    tall_far = building("w:t2", box(100, 0, 120, 20), levels=10)
    sws = StructuredWorldState(PriorLayer.from_objects(
        [hall, open_levels, tall_near, tall_far], LocalFrame(60.17, 24.94),
        source="memory:four10", content_hash="four10"))
    text = ("There are four 10-storey buildings in the centre; of those, the one closest to "
            "Ostro Hall.")
    interp, parse = interpret(text)
    assert interp.superlative is not None and interp.superlative.among == 4
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:t1", g.candidates


def test_a_group_is_not_made_up_by_one_that_fails_a_placement() -> None:
    """"The larger of the two car parks named X, the one of about 1250 m2 that touches Y": a
    car park 68 m from Y fails "touches", clearly; it is no member (34d1f5c made the group up
    with it: 'largest of the 2', tied at the top with the target; porto-unseen-v1 010 flew to
    both)."""
    hall = building("w:hall", box(0, 0, 40, 30), use="retail", name="Ostro Hall")
    target = _area("w:lot", "parking", "surface", box(40, 0, 75, 35))  # 1225 m2, touching
    away = _area("w:away", "parking", "surface", box(110, 0, 148, 38))  # 1444 m2, 70 m off
    sws = StructuredWorldState(PriorLayer.from_objects(
        [hall, target, away], LocalFrame(41.14, -8.61), source="memory:lots2",
        content_hash="lots2"))
    text = "The larger of the two car parks, the one of about 1250 m2 that touches Ostro Hall."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:lot", g.candidates
    assert not [c for c in g.candidates if c.object_id == "w:away" and "group" in
                c.justification], g.candidates


def test_a_set_of_full_matches_is_ranked_as_it_is() -> None:
    """"Four gardens line Elm Street. The one I mean is the smallest of the four, a bit under
    600 m2, at the Guild Hall end": two gardens meet every fact; the facts pick within the group
    of four, so a smaller garden only borderline near Guild Hall does not join it (a67010e's
    rule made the group of four up with it and it was "the smallest"; london-unseen-v6 018)."""
    elm = WorldObject(id="w:elm", cls="road", subtype="residential",
                      footprint=LineString([(0, 0), (0, 300)]), also=(),
                      names=MappingProxyType({"name": "Elm Street"}),
                      tags=MappingProxyType({"highway": "residential"}))
    hall = building("w:hall", box(-20, 310, 20, 330), use="public", name="Guild Hall")
    a = _area("w:g552", "park", "garden", box(2, 270, 26, 293))  # 552 m2, by both
    b = _area("w:g672", "park", "garden", box(-30, 240, -2, 264))  # 672 m2, by both
    small = _area("w:g324", "park", "garden", box(40, 230, 58, 248))  # 324 m2, 65 m from hall
    sws = StructuredWorldState(PriorLayer.from_objects(
        [elm, hall, a, b, small], LocalFrame(51.5, -0.1), source="memory:four-gardens",
        content_hash="four-gardens"))
    text = ("Four gardens line Elm Street. The one I mean is the smallest of the four, a bit "
            "under 600 m2, at the Guild Hall end.")
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:g552", g.candidates
