"""Parts of anchors and sentences about them (issue 11, held-out set 7): a house's back or front
garden or yard is the way to the house ("in the back garden of my house": behind it), a rooftop
is a part ("a rooftop terrace" is no street), and a later sentence whose subject is a class noun
of a name said before states that name's relations ("... at the Hilton. The hotel faces X.").
Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of


def test_a_back_or_front_garden_of_a_house_places_against_the_house() -> None:
    anchors = anchors_of("the shed stands in the back garden of our house, near the river")
    assert ("house", "behind", "building") in anchors, anchors
    anchors = anchors_of("the shed in the front yard of the white house")
    assert anchors == [("white house", "in_front_of", "building")], anchors


def test_a_rooftop_is_a_part_and_no_street() -> None:
    anchors = anchors_of("A tall block of flats with a gym and a rooftop terrace, facing the park.")
    assert anchors == [("park", "facing", "park")], anchors
    anchors = anchors_of("The pool on the rooftop of the Grand.")
    assert anchors == [("Grand", "on_top_of", None)], anchors


def test_a_class_noun_of_a_name_said_before_states_its_relations() -> None:
    anchors = anchors_of("The blue van at the Hilton, by the entrance. The hotel faces Dock Road.")
    assert ("Dock Road", "facing", "road") in anchors, anchors
    # Guard: a road or a vehicle as the subject is no class noun of the name
    anchors = anchors_of("The blue van at the Hilton. The road runs past the station.")
    assert all(p != "station" for p, _r, _c in anchors), anchors


def test_the_main_entrance_of_a_place_is_that_place() -> None:
    """Issue 11: "main" before the part does not cut it off its owner."""
    assert [ph for ph, _r, _c in anchors_of("the blue van parked outside the main entrance of "
                                             "the library")] == ["library"]
