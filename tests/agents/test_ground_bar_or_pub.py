"""People call a pub a bar and a bar a pub: the words name one kind of place, the map's
amenity=bar / amenity=pub tells a nuance no look from above (or most annotators) makes. Before,
'the bar on X' scored a mapped pub 0.1 on its kind, as if a cafe, so a cafe beside it ranked
level with it or above it and the pub was never asked about first. The kind the word names
still wins where both stand (a tagged bar for 'the bar'). Issue 11 (fixl42a's leftover of the
venue-noun class). Invented map."""

from __future__ import annotations

from shapely.geometry import LineString, Point

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

PUB, CAFE, BAR = "osm:node/3", "osm:node/4", "osm:node/5"


def _map(with_bar: bool) -> StructuredWorldState:
    objs = [
        tagged("osm:way/2", LineString([(0, 0), (400, 0)]), classify_line,
               highway="residential", name="Tallow Row"),
        tagged(PUB, Point(150, 8), classify_point, amenity="pub", name="The Wicket"),
        tagged(CAFE, Point(180, 8), classify_point, amenity="cafe", name="Crumbs"),
    ]
    if with_bar:
        objs.append(tagged(BAR, Point(240, 8), classify_point, amenity="bar", name="Velvet"))
    return world(objs, f"barpub{int(with_bar)}")


def _ranked(text: str, sws: StructuredWorldState) -> list[str]:
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    return [c.object_id for c in g.candidates]


def test_a_pub_is_the_bar_asked_for_not_the_cafe_beside_it() -> None:
    ranked = _ranked("The bar on Tallow Row.", _map(False))
    assert ranked and ranked[0] == PUB, ranked


def test_a_bar_is_the_pub_asked_for() -> None:
    sws = _map(True)
    ranked = _ranked("The pub on Tallow Row.", sws)
    assert ranked[0] == PUB, ranked
    assert CAFE not in ranked or ranked.index(BAR) < ranked.index(CAFE), ranked


def test_the_tagged_kind_still_comes_first() -> None:
    ranked = _ranked("The bar on Tallow Row.", _map(True))
    assert ranked[0] == BAR, ranked
