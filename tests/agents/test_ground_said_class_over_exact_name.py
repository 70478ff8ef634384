"""A name the reading gives a class (by its generic word, "Praça X", "Jardim X", "Rua X", or
its abbreviation, "Pc. X") names the object of that class whose name is the phrase up to a
linking particle ("Praça de X", "Jardim da X", "Rua de X"), not an object of another class named
exactly as written (an information board "Praça X", a bus stop "Rua X" 130 m away). A square the
map draws only as the roads that ring it, named as a square, is of the class square. Blind
porto-unseen-v8 018 (issue 11): the square resolved to a board on a wall 126 m off.
Invented map, objects classified by the loader's own rule."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.names import unlinked
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

SQUARE_CHURCH = "osm:way/10"
BOARD_CHURCH = "osm:way/11"
PARK_MEMORIAL = "osm:node/20"
STREET_CAFE = "osm:node/30"


def _map() -> StructuredWorldState:
    square = "Praça de Vasco Moniz"
    objs = [
        # the square, drawn only as the roads that ring it
        tagged("osm:way/1", LineString([(0, 0), (100, 0)]), classify_line,
               highway="secondary", name=square),
        tagged("osm:way/2", LineString([(100, 0), (100, 60)]), classify_line,
               highway="secondary", name=square),
        tagged("osm:way/3", LineString([(100, 60), (0, 60), (0, 0)]), classify_line,
               highway="secondary", name=square),
        tagged(SQUARE_CHURCH, box(10, 64, 40, 90), classify_area, building="church",
               amenity="place_of_worship", religion="christian"),
        # a board named exactly as written, on a wall 130 m off, by another church
        tagged("osm:node/4", Point(230, 30), classify_point, tourism="information",
               name="Praça Vasco Moniz"),
        tagged(BOARD_CHURCH, box(234, 34, 264, 60), classify_area, building="church",
               amenity="place_of_worship", religion="christian"),
        # a garden and a board named without its particle
        tagged("osm:way/5", box(0, -300, 100, -200), classify_area, leisure="park",
               name="Jardim da Rosa Mota"),
        tagged(PARK_MEMORIAL, Point(50, -250), classify_point, historic="memorial",
               name="Busto Lima"),
        tagged("osm:node/6", Point(260, -250), classify_point, tourism="information",
               name="Jardim Rosa Mota"),
        tagged("osm:node/21", Point(265, -252), classify_point, historic="memorial",
               name="Busto Reis"),
        # a street and a bus stop named without its particle
        tagged("osm:way/7", LineString([(-400, -500), (-400, -300)]), classify_line,
               highway="residential", name="Rua de Sampaio Bruno"),
        tagged(STREET_CAFE, Point(-392, -400), classify_point, amenity="cafe",
               name="Café Aurora"),
        tagged("osm:node/8", Point(-250, -400), classify_point, highway="bus_stop",
               name="Rua Sampaio Bruno"),
        tagged("osm:node/31", Point(-246, -404), classify_point, amenity="cafe",
               name="Café Lua"),
    ]
    return world(objs, "moniz01", origin=(41.15, -8.61))


def _top(text: str) -> str:
    interp, parse = interpret(text)
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    return g.candidates[0].object_id


def test_an_abbreviated_square_is_the_square_not_a_board_named_exactly() -> None:
    assert _top("The church on Pc. Vasco Moniz.") == SQUARE_CHURCH


def test_a_square_by_its_generic_word() -> None:
    assert _top("The church on Praça Vasco Moniz.") == SQUARE_CHURCH


def test_a_garden_by_its_generic_word() -> None:
    assert _top("The memorial in Jardim Rosa Mota.") == PARK_MEMORIAL


def test_a_street_by_its_generic_word() -> None:
    assert _top("The cafe on Rua Sampaio Bruno.") == STREET_CAFE


def test_linking_particles_dropped() -> None:
    assert unlinked("praca de almeida garrett") == "praca almeida garrett"
    assert unlinked("platz der republik") == "platz republik"
    assert unlinked("de") == "de"
