"""Issue 11 (vancouver-unseen-v9 015's class): "the lookout overlooking X" is read `facing` (the
golds: heldout7, heldout28 'overlook' = facing), and a thing that faces or overlooks X looks
onto it across some space: the map checks it as near X, never as touching it ("next to", a
few metres), which failed the viewpoint 30 m from the rock for half the Reasoners and left it
tied with viewpoints kilometres off. Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.grounding_views import lead_of
from tests.agents.invented_maps import tagged, world
from worlds_flow.sws.classify import classify_area, classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

LOOKOUT = "osm:node/3"


def _shore() -> StructuredWorldState:
    """"Tern Rock", an islet off "Gull Walk"; a viewpoint 30 m from the rock by the walk, and
    two more by the walk 800 and 1500 m off."""
    objs = [
        tagged("osm:way/1", box(0, -60, 30, -30), classify_area, place="islet",
               name="Tern Rock"),
        tagged("osm:way/2", LineString([(-100, 10), (1700, 10)]), classify_line,
               highway="footway", name="Gull Walk"),
        tagged(LOOKOUT, Point(15, 0), classify_point, tourism="viewpoint", name="Tern Outlook"),
        tagged("osm:node/4", Point(800, 0), classify_point, tourism="viewpoint",
               name="Heron Point"),
        tagged("osm:node/5", Point(1500, 0), classify_point, tourism="viewpoint",
               name="Osprey Point"),
    ]
    return world(objs, "ternrock01", origin=(49.3, -123.15))


@pytest.mark.parametrize("seed", range(5))
def test_the_lookout_overlooking_the_rock_is_the_one_near_it(seed: int) -> None:
    assert lead_of("The lookout overlooking Tern Rock, just off the Gull Walk.", _shore(),
                   seed=seed) == LOOKOUT
