"""What grounding makes of a text on an invented map, in the few shapes the grounding tests
compare, so each test file states its map and its expectation, not the plumbing."""

from __future__ import annotations

from types import MappingProxyType

from shapely.geometry.base import BaseGeometry

from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


def lead_of(text: str, sws: StructuredWorldState, seed: int = 0) -> str:
    """The id of the candidate grounding ranks first for ``text`` (there must be one)."""
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=seed, instruction=text)
    assert g.candidates, g
    return g.candidates[0].object_id


def area_object(oid: str, geom: BaseGeometry, **tags: str) -> WorldObject:
    """An invented map's area classified by the loader's own rule (`classify_area`), so a test
    states the OSM tags, not the class they map to."""
    classified = classify_area(tags)
    assert classified is not None, tags
    cls, subtype, also = classified
    names = {"name": tags["name"]} if "name" in tags else {}
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom, also=also,
                       names=MappingProxyType(names), tags=MappingProxyType(tags))
