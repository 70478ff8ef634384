"""Objects of the invented maps the grounding tests build (no ../shared needed): a building, or
any object, classified from its tags by the loader's own rule, as a real map's would be."""

from __future__ import annotations

from collections.abc import Callable
from types import MappingProxyType

from shapely.geometry.base import BaseGeometry

from worlds_flow.geo import LocalFrame
from worlds_flow.sws.classify import classify_area, names_of
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def building(oid: str, geom: BaseGeometry, use: str = "yes", levels: int | None = None,
             tags: dict[str, str] | None = None, **names: str) -> WorldObject:
    """A building=``use`` footprint, with building:levels when given, other ``tags`` (what it
    houses: amenity=school, tourism=museum) and OSM name keys."""
    tags = {**(tags or {}), "building": use}
    if levels is not None:
        tags["building:levels"] = str(levels)
    classified = classify_area(tags)
    assert classified is not None
    cls, subtype, also = classified
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom, also=also,
                       names=MappingProxyType(dict(names)), tags=MappingProxyType(tags))


def mapped(oid: str, geom: BaseGeometry, tags: dict[str, str]) -> WorldObject:
    """Any object classified from its OSM ``tags`` by the loader's own rule (its name from
    tags["name"])."""
    classified = classify_area(tags)
    assert classified is not None, tags
    cls, subtype, also = classified
    names = {"name": tags["name"]} if "name" in tags else {}
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom, also=also,
                       names=MappingProxyType(names), tags=MappingProxyType(tags))


def tagged(oid: str, geom: BaseGeometry,
           classify: Callable[[dict[str, str]], tuple | None] = classify_area,
           **tags: str) -> WorldObject:
    """Any object (point, line or area by ``classify``) from its OSM ``tags``, its names from every
    name field the loader reads (name:sv, alt_name, ...), as a real map's would be."""
    classified = classify(tags)
    assert classified is not None, tags
    cls, subtype, also = classified
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom, also=also,
                       names=MappingProxyType(names_of(tags)), tags=MappingProxyType(tags))


def world(objs: list[WorldObject], tag: str,
          origin: tuple[float, float] = (51.5, -0.1)) -> StructuredWorldState:
    """An SWS over ``objs`` (local metres) in a frame at ``origin`` (lat, lon), keyed by ``tag``."""
    return StructuredWorldState(PriorLayer.from_objects(objs, LocalFrame(*origin),
                                                        source=f"memory:{tag}", content_hash=tag))
