"""Blind helsinki-unseen-v8 001 (issue 11): "freemason's grave in kaisaniemi park", a lower-case
terse label 'NAME in PLACE': the first item names the target (its possessive word is a name's
word, as "Freemason's Grave" is), the place's preposition sets the items apart as a comma does
("malizia statue, place du palais"), and the place's item keeps its whole name ("kaisaniemi
park"). Read before, the text named nothing and a car park in the park was committed. Invented
sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_point

TERSE = (
    ("hawker's cross in tallmark park", "hawker's cross", "tallmark park"),
    ("fischbrunnen at marienplatz", "fischbrunnen", "marienplatz"),
)


@pytest.mark.parametrize(("text", "name", "place"), TERSE)
def test_the_first_item_names_the_target_and_the_next_its_place(text: str, name: str,
                                                                place: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target_name == name, interp
    assert place in {a.phrase for a in interp.anchors}, interp.anchors


def test_the_named_object_leads_not_a_car_park_in_the_place() -> None:
    """Before: nothing was named and the car parks in the park led."""
    sws = world([
        tagged("w:park", box(0, 0, 200, 120), leisure="park", name="Tallmark Park"),
        tagged("w:lot", box(20, 20, 60, 50), amenity="parking", parking="surface"),
        tagged("n:cross", Point(150, 80), classify_point, historic="memorial",
               name="Hawker's Cross"),
        tagged("n:well", Point(100, 60), classify_point, historic="memorial", name="Old Well"),
    ], "terseinplace01")
    text = TERSE[0][0]
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "n:cross", g.candidates


# A class word before the place's preposition ends the target's item as it does before a comma
# ("malizia statue, place du palais"): the statue named Malizia, inside the park
CLASS_WORD_BEFORE_THE_PLACE = (
    ("vellmor statue in tallmark park", "vellmor", "statue", "tallmark park"),
    ("ostrander fountain at grellplatz", "ostrander", "fountain", "grellplatz"),
)


@pytest.mark.parametrize(("text", "name", "noun", "place"), CLASS_WORD_BEFORE_THE_PLACE)
def test_a_class_word_before_the_place_ends_the_targets_name(text: str, name: str, noun: str,
                                                             place: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target_name == name, interp
    assert interp.target == noun, interp
    assert place in {a.phrase for a in interp.anchors}, interp.anchors

