"""A named target whose map object is of another class than its noun reads (issue 11, blind
helsinki-unseen-v6 001: "NAME art museum" for a tourism=museum point the map names NAME), and a
generic anchor of a structure the map tags man_made=<noun> whatever its class (v6 004: a clock
tower drawn as a building part, so a landuse object of the SWS), with the words that qualify a
noun kept in its phrase ("the bus station clock tower"). Invented sentences and maps."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


def _grounded(text: str, sws: StructuredWorldState, seed: int = 0):
    interp, parse = interpret(text)
    return ground(interp, parse, sws, seed=seed, instruction=text)


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """The museum "Orrin Vale" mapped as a tourism=museum point beside a large public building
    that holds it and two small ones; "Quill Square" with two lawns: one beside a plain building
    on the square's corner, the other beside a clock tower drawn as a building part
    (man_made=tower, tower:type=clock, building:part=yes: no building of the SWS) 40 m off the
    square; a communication tower (man_made=tower) nearer the square's other side; a house
    (building=house) and a plain building by a third lawn."""
    return world([
        mapped("n:museum", Point(10, 10), {"tourism": "museum", "name": "Orrin Vale"}),
        building("w:hall", box(0, 0, 40, 30), use="public", name="Vale Hall"),
        building("w:b1", box(45, 0, 60, 12)), building("w:b2", box(-20, 0, -5, 12)),
        mapped("w:sq", box(500, 0, 560, 60), {"place": "square", "name": "Quill Square"}),
        building("w:corner", box(565, 0, 580, 15)),
        mapped("w:lawn1", box(565, 20, 590, 40), {"landuse": "grass"}),
        mapped("w:clock", box(600, 70, 608, 78), {"man_made": "tower", "tower:type": "clock",
                                                 "building:part": "yes", "name": "Kellotorn"}),
        mapped("w:lawn2", box(585, 80, 598, 95), {"landuse": "grass"}),
        mapped("w:mast", box(470, 20, 476, 26), {"man_made": "tower",
                                                 "tower:type": "communication"}),
        building("w:house", box(900, 0, 915, 12), use="house"),
        building("w:plain", box(880, 0, 895, 12)),
        mapped("w:lawn3", box(880, 15, 900, 30), {"landuse": "grass"}),
        mapped("w:sq2", box(850, -60, 880, -30), {"place": "square", "name": "Wren Square"}),
    ], "ground33")


@pytest.mark.parametrize("text", ["orrin vale art museum", "the Orrin Vale art museum",
                                  "orrin vale museum"])
def test_a_museum_point_named_before_a_qualified_noun_is_the_target(
        town: StructuredWorldState, text: str) -> None:
    """Before: "art" stood between the map's name and the noun, so the point (a poi) was no
    candidate of the building class the words read, and the hall that holds it led."""
    for seed in range(3):
        g = _grounded(text, town, seed)
        assert g.candidates and g.candidates[0].object_id == "n:museum", g.candidates
    assert interpret(text)[0].target_class == "poi" or \
        (g.target_class, g.target_subtype) == ("poi", "museum"), g


def test_an_object_noun_between_name_and_noun_is_another_thing() -> None:
    """"orrin vale hall museum": a noun between says the name is of something else (the
    hall), so the museum point is not named by it."""
    from worlds_flow.agents.grounding.named_kinds import named_before_its_noun

    museum = mapped("n:m", Point(0, 0), {"tourism": "museum", "name": "Orrin Vale"})

    def named(words: str) -> bool:
        return named_before_its_noun("orrin vale", words.split(), museum)

    assert named("orrin vale art museum")
    assert not named("orrin vale hall museum")
    assert not named("orrin vale art gallery")  # (a gallery is no museum)


@pytest.mark.parametrize("text", [
    "the lawn between Quill Square and the bus station clock tower",
    "the lawn next to the bus station clock tower",
    "the lawn next to the clock tower, near Quill Square"])
def test_words_that_qualify_a_noun_stay_in_its_phrase(text: str) -> None:
    """Before: the phrase stopped at "bus station" ("clock", outside the vocabulary, ended the
    run of nouns), so the anchor was a station building and the tower was lost."""
    interp, _ = interpret(text)
    phrases = [x.phrase for a in interp.anchors for x in (a, a.second) if x is not None]
    assert any(p.endswith("clock tower") for p in phrases), interp.anchors
    assert "bus station" not in phrases, interp.anchors
    tower = next(x for a in interp.anchors for x in (a, a.second)
                 if x is not None and x.phrase.endswith("tower"))
    assert tower.subtype is None, tower  # the station owns the tower: no use of a building


def test_the_lawn_between_the_square_and_the_clock_tower(town: StructuredWorldState) -> None:
    """Before: the tower, a building part, was none of the buildings the word reads, so the
    plain building on the square's corner stood for it and the lawn beside that one led."""
    for seed in range(3):
        g = _grounded("the lawn between Quill Square and the bus station clock tower", town,
                      seed)
        assert g.anchors[0].second is not None and \
            g.anchors[0].second.object_ids == ("w:clock",), g.anchors
        assert g.candidates[0].object_id == "w:lawn2", g.candidates


def test_a_tower_anchor_is_the_maps_tower_of_any_class_its_type_first(
        town: StructuredWorldState) -> None:
    """Before: "the clock tower" resolved to the nearest buildings (the corner one); the
    communication tower is nearer the square, but the clock tower is the one said."""
    g = _grounded("the lawn next to the clock tower, near Quill Square", town)
    tower = next(a for a in g.anchors if a.phrase.endswith("tower"))
    assert tower.object_ids[0] == "w:clock", g.anchors
    assert g.candidates[0].object_id == "w:lawn2", g.candidates
    g = _grounded("the lawn next to the tower, near Quill Square", town)
    tower = next(a for a in g.anchors if a.phrase.endswith("tower"))
    assert set(tower.object_ids) <= {"w:clock", "w:mast"}, g.anchors


def test_a_word_the_map_never_tags_man_made_stays_its_class(town: StructuredWorldState) -> None:
    """"the house": no man_made=house anywhere, so any building near Wren Square is one (the
    plain one too), not only those tagged building=house."""
    g = _grounded("the lawn next to the house near Wren Square", town)
    house = next(a for a in g.anchors if a.phrase == "house")
    assert "w:plain" in house.object_ids, g.anchors
