"""'the shrine' is also a small place of worship: mappers tag many a wayside shrine as
amenity=place_of_worship (a point, or a footprint of a few square metres; some add
place_of_worship=shrine), not historic=wayside_shrine. Before, the pool for 'shrine' held only
historic=wayside_shrine objects, so such a shrine was no candidate at all, and the church beside
it is no shrine. Issue 11 (a leftover of the london-unseen-v15 / vancouver-unseen-v9 classes).
Invented map."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

CHURCH, LITTLE, TAGGED = "osm:way/3", "osm:way/4", "osm:node/5"


def _map(shrine_tags: bool) -> StructuredWorldState:
    small = (tagged(TAGGED, Point(330, 4), classify_point, amenity="place_of_worship",
                    place_of_worship="shrine", religion="hindu", name="Mandir Kovil")
             if shrine_tags else
             tagged(LITTLE, box(300, 3, 302.5, 5.5), classify_area, amenity="place_of_worship",
                    religion="christian"))
    objs = [
        tagged("osm:way/2", LineString([(0, 0), (400, 0)]), classify_line,
               highway="residential", name="Quarrel Lane"),
        tagged(CHURCH, box(150, 5, 190, 40), classify_area, amenity="place_of_worship",
               religion="christian", building="church", name="St Brann"),
        small,
    ]
    return world(objs, f"shrinepow{int(shrine_tags)}")


def _top(text: str, sws: StructuredWorldState) -> str | None:
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    return g.candidates[0].object_id if g.candidates else None


def test_a_tiny_place_of_worship_is_the_shrine_not_the_church() -> None:
    assert _top("The shrine on Quarrel Lane.", _map(False)) == LITTLE


def test_a_place_of_worship_tagged_a_shrine_is_the_shrine() -> None:
    assert _top("The little shrine on Quarrel Lane.", _map(True)) == TAGGED
