"""Ask (issue 11, sixth round), on an invented map: a subtype that the map's use tags already
state (a market hall drawn as building=retail + amenity=marketplace) gets no visual question.
Nothing seen from above answers it, and it would take the place of a relation check that tells
the hall from an open-air market area beside it."""

from __future__ import annotations

from types import MappingProxyType

from shapely.geometry import LineString, box

from worlds_flow.agents.geometric_requests import parse_geo
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.classify import classify_area
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _o(oid: str, cls: str, geom, subtype: str | None, tags: dict, name: str) -> WorldObject:
    also: tuple[str, ...] = ()
    if "building" in tags:
        classified = classify_area(tags)
        assert classified is not None
        cls, subtype, also = classified
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom, also=also,
                       names=MappingProxyType({"name": name}), tags=MappingProxyType(tags))


def test_a_use_the_tags_state_is_not_asked_by_eye() -> None:
    objs = [
        _o("osm:way/1", "road", LineString([(0, 0), (300, 0)]), "tertiary",
           {"highway": "tertiary"}, "Cork Street"),
        _o("osm:way/2", "road", LineString([(0, 120), (300, 120)]), "tertiary",
           {"highway": "tertiary"}, "Vine Street"),
        _o("osm:way/3", "road", LineString([(150, 0), (150, 120)]), "service",
           {"highway": "service"}, "Hall Avenue"),
        _o("osm:way/10", "building", box(100, 30, 200, 90), None,
           {"building": "retail", "amenity": "marketplace", "building:levels": "2"},
           "Cork Market"),
        _o("osm:way/11", "amenity", box(60, 20, 240, 100), "marketplace",
           {"amenity": "marketplace"}, "Cork Central Markets"),
    ]
    sws = StructuredWorldState(PriorLayer.from_objects(
        objs, LocalFrame(51.5, -0.1), source="memory:market", content_hash="market0001"))
    text = "The two-storey market hall between Cork Street and Vine Street, with Hall Avenue " \
           "running through it."
    interp, parse = interpret(text)
    assert interp.target_subtype == "marketplace", interp
    g = ground(interp, parse, sws, seed=0, instruction=text)
    reqs = ask(interp.model_copy(update={"anchors": tuple(g.anchors)}), tuple(g.anchors),
               tuple(g.candidates), sws, reasoner_id="r0")
    hall = [r for r in reqs if r.object_id == "osm:way/10"]
    assert hall and all(r.kind == "geometric" for r in hall), [r.question for r in hall]
    kinds = {(parse_geo(r.question) or ("",))[0] for r in hall}
    assert {"levels", "between", "near"} <= kinds, [r.question for r in hall]
