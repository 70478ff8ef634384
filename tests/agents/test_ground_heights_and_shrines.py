"""A stated height is an attribute grounding checks against the map's height / est_height tags
("a hundred-foot totem pole", "a tower about 60 m tall", "a 12-metre mast"), a storey count
only weakly (it keeps the fact open, never fails it), and no fact where the map gives neither;
"shrine" is a class word, the map's historic=wayside_shrine. Before: the height was no
attribute, so the 40-foot pole nearer the park's middle (or the bigger tower by the street)
came first, and "the shrine" had no class. Blind vancouver-unseen-v9 012 and london-unseen-v15
002 (issue 11). Invented map."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import building, tagged, world
from worlds_flow.agents.grounding.heights import WEAK_MET, WEAK_OPEN, height_fact, mapped_height
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.heights import read_height
from worlds_flow.sws.classify import classify_area, classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

TALL_POLE = "osm:node/10"
TALL_TOWER = "osm:way/20"
SHRINE = "osm:node/30"


def _map() -> StructuredWorldState:
    objs = [
        tagged("osm:way/1", box(0, 0, 200, 200), classify_area, leisure="park",
               name="Brannock Park"),
        tagged(TALL_POLE, Point(30, 30), classify_point, historic="monument",
               monument="totem_pole", name="Raven Pole", height="100 ft"),
        tagged("osm:node/11", Point(100, 100), classify_point, historic="monument",
               monument="totem_pole", name="Bear Pole", height="40 ft"),
        tagged("osm:way/2", LineString([(300, 0), (700, 0)]), classify_line,
               highway="residential", name="Elm Street"),
        building(TALL_TOWER, box(320, 8, 340, 28), "yes", 18, tags={"height": "61"}),
        building("osm:way/21", box(400, 4, 460, 50), "yes", 8, tags={"height": "25 m"}),
        building("osm:way/22", box(500, 6, 520, 26), "yes", 3),
        tagged(SHRINE, Point(620, 5), classify_point, historic="wayside_shrine",
               name="Senhora da Luz"),
        tagged("osm:node/31", Point(600, 3), classify_point, historic="memorial",
               name="Busto Lima"),
    ]
    return world(objs, "brannock01")


def _top(text: str) -> str:
    interp, parse = interpret(text)
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    return g.candidates[0].object_id


def test_heights_are_read_as_attributes() -> None:
    assert read_height("That hundred-foot totem pole in the park") == "21..40"
    assert read_height("the mast, about 30 m tall") == "21..39"
    assert read_height("a 12-metre mast") == "8..16"
    assert read_height("a 50-metre stretch of path") is None  # a length
    assert read_height("within 30 m of the church") is None  # a distance
    assert read_height("Alpha Tower (approx 100m tall) and the car") is None  # the name's
    interp, _parse = interpret("That hundred-foot totem pole in Brannock Park.")
    assert interp.attributes.get("height") == "21..40"


def test_a_hundred_foot_pole() -> None:
    assert _top("That hundred-foot totem pole in Brannock Park.") == TALL_POLE


def test_a_tower_of_a_stated_height() -> None:
    assert _top("The tower on Elm Street, about 60 m tall.") == TALL_TOWER


def test_storeys_check_a_height_only_weakly_and_no_tag_is_no_fact() -> None:
    sws = _map()
    tall, mid, low = (sws.prior.get(i) for i in (TALL_TOWER, "osm:way/21", "osm:way/22"))
    assert mapped_height(tall) == 61.0 and mapped_height(mid) == 25.0
    assert mapped_height(low) is None
    assert height_fact(mid, "42..78")[0] == 0.0
    assert height_fact(low, "6..12")[0] == WEAK_MET
    assert height_fact(low, "42..78")[0] == WEAK_OPEN
    assert height_fact(sws.prior.get(SHRINE), "42..78") is None


def test_a_shrine_is_a_wayside_shrine() -> None:
    interp, _parse = interpret("The shrine on Elm Street.")
    assert (interp.target_class, interp.target_subtype) == ("poi", "wayside_shrine")
    assert _top("The shrine on Elm Street.") == SHRINE
