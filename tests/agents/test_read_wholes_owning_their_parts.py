"""A whole said as the owner of the target ("the biggest pond of Fernhill Park", "the Abbey's
three ponds"). A pick whose "of" names a whole runs over the whole's parts, so the target lies
inside it: read as a place the target is only near (blind munich-unseen-v8 009; issue 11), a
look-alike just outside the whole won the pick. A possessive owner is matched by its owner's
name: "the Abbey's" was matched, by its 's, to a street named after the whole (011), so the
ponds of the whole farther from that street failed "near" and the pick ran over the rest.
Invented sentences and an invented map, objects classified by the loader's own rule."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import mapped
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _relations(text: str) -> dict[str, str]:
    interp, _parse = interpret(text)
    return {a.phrase: a.relation for a in interp.anchors}


def test_the_picked_part_of_a_named_whole_lies_inside_it() -> None:
    assert _relations("The biggest pond of Fernhill Park, a good acre.") == {
        "Fernhill Park": "inside"}
    assert _relations("The tallest tower of the Old Mint.") == {"Old Mint": "inside"}


def test_an_unpicked_of_phrase_and_a_named_dedication_stay_as_they_were() -> None:
    # no pick among the whole's parts: "of" may be a dedication or a likeness, not a whole
    assert _relations("The statue of Queen Anne near the Guildhall.").get("Queen Anne") != "inside"


def _map() -> StructuredWorldState:
    objs = [
        mapped("osm:way/1", box(0, 0, 200, 150), dict(leisure="park", name="Abbey")),
        mapped("osm:way/2", box(-40, 160, 260, 168), dict(highway="residential", area="yes",
                                                          name="Abbeystrasse")),
        # three ponds inside the park round the bandstand (way/11 the largest), one just
        # outside it, bigger still
        mapped("osm:way/10", box(60, 60, 67, 67), dict(natural="water", water="pond")),
        mapped("osm:way/11", box(120, 60, 128, 68), dict(natural="water", water="pond")),
        mapped("osm:way/12", box(90, 100, 97, 107), dict(natural="water", water="pond")),
        mapped("osm:way/13", box(205, 60, 215, 70), dict(natural="water", water="pond")),
        mapped("osm:way/20", box(88, 70, 98, 80), dict(leisure="bandstand", name="Bandstand")),
        mapped("osm:way/21", box(170, 40, 180, 50), dict(amenity="cafe", name="Rose Cafe")),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, LocalFrame(48.1, 11.6), source="memory:abbey", content_hash="abbey00001"))


def test_the_pick_runs_over_the_owners_parts() -> None:
    sws = _map()
    text = "The largest pond of the Abbey, near its bandstand."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:way/11", g.candidates


def test_a_possessive_owner_resolves_to_the_whole_named_so() -> None:
    sws = _map()
    text = ("The Abbey's three little ponds sit round the Bandstand -- take the one farthest from "
            "the Rose Cafe.")
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    owner = next(a for a in g.anchors if a.phrase == "Abbey's")
    assert list(owner.object_ids) == ["osm:way/1"], g.anchors  # before: the Abbeystrasse
    assert g.candidates[0].object_id == "osm:way/10", g.candidates
