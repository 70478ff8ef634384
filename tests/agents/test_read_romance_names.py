"""Names of southern Europe (issue 11, blind porto-unseen-v3): a class word that leads the name
("Jardim de ...", "Iglesia de ...", "Piazza della ..."), written in lower case too, a date
inside it ("Campo 24 de Agosto"), a name set right after the target's noun, a direction taken
from a place said first; and the named object whose kind is the one sought under another class
(leisure=sports_centre mapped as a pitch)."""

from __future__ import annotations

from types import MappingProxyType

from shapely.geometry import box

from tests.agents.invented_maps import building
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _anchors(text: str) -> list[tuple[str, str, str | None]]:
    return [(a.phrase, a.relation, a.cls) for a in interpret(text)[0].anchors]


def test_a_lower_case_name_led_by_its_class_word_is_the_target() -> None:
    """Before: "giardino di boboli" (no capital) was no name: no class, no anchor, an aborted
    mission with no candidate."""
    interp, _ = interpret("giardino di boboli")
    assert (interp.target_class, interp.target_name) == ("park", "giardino di boboli")
    interp, _ = interpret("piazza della signoria")
    assert (interp.target_class, interp.target_name) == ("plaza", "piazza della signoria")


def test_a_lower_case_street_led_by_its_class_word_is_an_anchor() -> None:
    assert _anchors("the cafe on calle de alcalá near the bank")[0] == (
        "calle de alcalá", "along", "road")


def test_the_leading_class_word_gives_a_name_its_class() -> None:
    """Before: "Iglesia de San Nicolás" had no class (its last word is no head word)."""
    interp, _ = interpret("The Iglesia de San Nicolás")
    assert interp.target_class == "place_of_worship"
    assert _anchors("The bench by the Chiesa di San Marco.")[0][2] == "place_of_worship"


def test_a_car_park_named_parque_stays_a_car_park() -> None:
    """"Parque" also leads car parks' names: it gives no class of its own."""
    text = "Find the multi-storey car park named Parque Estacionamento Pte. Luiz I."
    assert _anchors(text)[0][2] == "parking"


def test_a_date_inside_a_name_keeps_it_whole() -> None:
    """Before: "Rue du 4 Septembre" broke at the number into "Rue du" and nothing."""
    assert _anchors("The cafe next to Rue du 4 Septembre.")[0][0] == "Rue du 4 Septembre"
    interp, _ = interpret("There is a garden, the Jardín del 2 de Mayo, just east of the "
                          "station. Fly to the garden.")
    assert interp.target_name == "Jardín del 2 de Mayo"
    assert _anchors("the park by Avenida 5 de Outubro")[0][0] == "Avenida 5 de Outubro"


def test_a_name_right_after_the_target_noun_is_its_own() -> None:
    """Before: "Go to the square, Plaza de Oriente." took the square as one near the Plaza de
    Oriente: the square itself was never a candidate."""
    assert interpret("Go to the square, Plaza de Oriente.")[0].target_name == "Plaza de Oriente"
    text = "near the bus station there is a sports centre, Club Deportivo Alameda. go there"
    assert interpret(text)[0].target_name == "Club Deportivo Alameda"


def test_a_name_of_no_class_after_a_definite_target_says_where_it_is() -> None:
    assert interpret("Tallest building, Canary Wharf.")[0].target_name is None


def test_a_direction_from_a_place_said_first_locates_the_target() -> None:
    """Before: "Coming from X, go south: the nearest car park" read the car park as near X."""
    text = "Coming from the Giardino di Boboli, go south: the nearest car park on that side."
    assert _anchors(text) == [("Giardino di Boboli", "south_of", "park")]
    assert _anchors("Go west from the Rose Garden to the nearest car park.")[0][:2] == (
        "Rose Garden", "west_of")
    # a way with no direction after the comma says nothing of where the target lies
    text = "From the Oberanger, go onto Sankt-Jakobs-Platz. On the square there is a playground."
    assert "Oberanger" not in [a for a, _r, _c in _anchors(text)]


def test_the_named_object_of_the_kind_sought_is_the_target_under_another_class() -> None:
    """Before: "a sports centre, Club X" read as a building, so the pitch the map tags
    leisure=sports_centre, named Club X, was no candidate: its two buildings were."""
    club = WorldObject(id="osm:way/1", cls="pitch", subtype="sports_centre",
                       footprint=box(0, 0, 60, 40), also=(),
                       names=MappingProxyType({"name": "Club Deportivo Alameda"}),
                       tags=MappingProxyType({"leisure": "sports_centre",
                                              "name": "Club Deportivo Alameda"}))
    objs = [club,
            building("osm:way/2", box(5, 5, 25, 35), tags={"leisure": "sports_centre"}),
            building("osm:way/3", box(35, 5, 55, 35), tags={"leisure": "sports_centre"})]
    prior = PriorLayer.from_objects(objs, LocalFrame(41.14, -8.61), source="memory:club",
                                    content_hash="club001")
    text = "There is a sports centre, Club Deportivo Alameda. go there"
    interp, parse = interpret(text)
    g = ground(interp, parse, StructuredWorldState(prior), seed=0, instruction=text)
    assert g.candidates[0].object_id == "osm:way/1", g.candidates


def test_another_languages_church_word_after_a_possessive_is_the_targets_class() -> None:
    """"X's igreja matriz": a half-translated name ("Igreja Matriz de X"), its class word right
    after the possessive and an adjective after that, as the language writes it. Before, the
    name had no class (its first and last words are no head words), so the target was read as
    the whole sentence, the name a named anchor, and a place node named X won over the church
    (blind porto-unseen-v9 007). Invented sentences and map."""
    from shapely.geometry import LineString, Point

    from tests.agents.invented_maps import tagged, world
    from worlds_flow.sws.classify import classify_line, classify_point

    text = "São Tiago's igreja matriz, I think, on Rua das Flores out in Vila Nova."
    interp, _ = interpret(text)
    assert interp.target_class == "place_of_worship", interp
    assert interp.target_name is not None and "Tiago" in interp.target_name, interp
    assert interp.target != text
    assert interpret("Santa Clara's capela by the river.")[0].target_class == "place_of_worship"
    sws = world([
        tagged("osm:way/1", box(0, 10, 30, 40), amenity="place_of_worship", building="church",
               religion="christian", name="Igreja Matriz de São Tiago"),
        tagged("osm:way/2", LineString([(-50, 0), (200, 0)]), classify_line, highway="residential",
               name="Rua das Flores"),
        tagged("osm:node/3", Point(60, 30), classify_point, place="neighbourhood",
               name="São Tiago"),
        tagged("osm:node/4", Point(100, 100), classify_point, place="suburb", name="Vila Nova"),
        tagged("osm:way/5", box(40, 10, 70, 40), building="yes", name="Casa São Tiago"),
    ], "igreja1", origin=(41.13, -8.61))
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:way/1", g.candidates


def test_a_named_place_then_what_it_has_in_it_is_the_target() -> None:
    """Before: "X, the one with the pond in it" read the pond as sought and X as its place (as
    "X, the statue in the middle of it" is): a place said to have the thing is the target."""
    for text in ("Elm Park, the one with the pond in it", "Elm Park, which has a pond in it"):
        interp, _ = interpret(text)
        assert (interp.target_class, interp.target_name) == ("park", "Elm Park"), text
        assert ("pond", "contains") in [(a.phrase, a.relation) for a in interp.anchors], text
    interp, _ = interpret("Elm Square, the statue in the middle of it")
    assert interp.target_class == "poi"
