"""Grounding classes of issue 11 (blind porto-unseen-v2), on an invented map."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import building
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _obj(oid: str, geom, cls: str, sub: str | None, tags: dict[str, str],
         name: str | None = None) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType({"name": name} if name else {}),
                       tags=MappingProxyType(tags))


def _tree(oid: str, x: float, y: float) -> WorldObject:
    return _obj(oid, Point(x, y), "tree", None, {"natural": "tree"})


@pytest.fixture(scope="module")
def terrace() -> StructuredWorldState:
    """A paved terrace "Bastião Alto" (a plaza the words give no class) with two trees on it,
    and the church "Santa Halde" just east of it with a street tree nearer to it outside the
    terrace."""
    objs = [
        _obj("osm:way/1", box(0, 0, 60, 40), "plaza", "pedestrian",
             {"highway": "pedestrian", "area": "yes"}, "Bastião Alto"),
        building("osm:way/2", box(80, 0, 110, 40), "church",
                 tags={"amenity": "place_of_worship"}, name="Santa Halde"),
        _tree("osm:node/10", 50, 20),  # on the terrace, 30 m from the church
        _tree("osm:node/11", 10, 20),  # on the terrace, 70 m off
        _tree("osm:node/12", 72, 45),  # beside the street, 8.6 m from the church
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(41.14, -8.61), source="memory:terrace",
                                    content_hash="terrace001")
    return StructuredWorldState(prior)


def test_a_tree_on_a_place_the_words_give_no_class_stands_inside_it(terrace) -> None:
    """Before: "on" a name of no known class was read as near (60 m), so the tree nearest the
    church of all those near the terrace won, one standing in the street off it."""
    text = "Tree on the Bastião Alto nearest the Santa Halde."
    interp, parse = interpret(text)
    assert [(a.phrase, a.relation) for a in interp.anchors][0] == ("Bastião Alto", "inside")
    g = ground(interp, parse, terrace, seed=0, instruction=text)
    assert g.candidates[0].object_id == "osm:node/10", g.candidates
