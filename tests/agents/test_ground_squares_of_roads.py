"""A square the map names only on the roads that ring it ("In New Square there are two
gardens": London maps New Square as highway ways named so): "inside" it is a distance from those
lines, not a share of an area they do not have (issue 11, blind london-unseen-v6 014)."""

from __future__ import annotations

from types import MappingProxyType

from shapely.geometry import LineString, box

from worlds_flow.agents.geometry import check_relation
from worlds_flow.records import Outcome
from worlds_flow.sws.model import WorldObject


def _obj(oid: str, cls: str, sub: str | None, geom, **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType(names), tags=MappingProxyType({}))


def test_inside_a_square_mapped_as_its_roads() -> None:
    """Before: 0 % of the garden lies inside a line, a FAIL for the garden in the square's
    middle as for one streets away."""
    ring = _obj("w:sq", "road", "residential",
                LineString([(0, 0), (100, 0), (100, 100), (0, 100), (0, 0)]), name="New Square")
    middle = _obj("w:g1", "park", "garden", box(30, 30, 70, 70))
    away = _obj("w:g2", "park", "garden", box(400, 0, 440, 40))
    assert check_relation(middle, [ring], "inside", None, None)[0] is Outcome.PASS
    assert check_relation(away, [ring], "inside", None, None)[0] is Outcome.FAIL
