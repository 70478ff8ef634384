"""A saint's name written one way is found when the map writes it the other, however many names
share the written form: "St. Aldric Vennor" is the church the map names "Saint Aldric Vennor" in
a city of sixty "St Aldric Vennor ..." names. Before: the name search kept its 40 best hits,
all "St ..." names, and the church was never compared. Invented map (issue 11)."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.names import name_match
from worlds_flow.sws.classify import classify_area, classify_line
from worlds_flow.sws.state import StructuredWorldState

CHURCH = "osm:way/900"


def _map() -> StructuredWorldState:
    objs = [tagged(f"osm:way/{k}", LineString([(0, 20 * k), (100, 20 * k)]), classify_line,
                   highway="residential", name=f"St Aldric Vennor {kind} {k}")
            for k, kind in enumerate(["Street", "Lane", "Court", "Row", "Walk"] * 12)]
    objs.append(tagged(CHURCH, box(300, 0, 330, 40), classify_area, building="church",
                       amenity="place_of_worship", religion="christian",
                       name="Saint Aldric Vennor"))
    return world(objs, "vennor01")


def test_a_saint_written_otherwise_among_many_namesakes() -> None:
    hits = name_match(_map(), "St. Aldric Vennor", [0])
    assert [o.id for o, _s in hits] == [CHURCH]


def test_and_the_other_way_round() -> None:
    objs = [tagged(f"osm:way/{k}", LineString([(0, 20 * k), (100, 20 * k)]), classify_line,
                   highway="residential", name=f"Saint Aldric Vennor {k} Street")
            for k in range(60)]
    objs.append(tagged(CHURCH, box(300, 0, 330, 40), classify_area, building="church",
                       amenity="place_of_worship", name="St Aldric Vennor"))
    hits = name_match(world(objs, "vennor02"), "Saint Aldric Vennor", [0])
    assert [o.id for o, _s in hits] == [CHURCH]
