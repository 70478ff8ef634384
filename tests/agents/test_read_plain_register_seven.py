"""Reading classes that blind set 17 found misread (issue 11), on invented sentences: in a view
frame "standing at X looking at Y", "its" is Y, what the viewer looks at; a hall named for who
uses it ("the church hall") is a building of its own, and the viewer's "If you're facing X" does
not make the target face X; a clause about the target's way in joined after another clause ("the
yard is at the back and the entrance faces X"), and one naming the road by the target ("few cars
are parked and the road beside it is X")."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of, flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "seen", "stood"), [
    ("If you're standing at the bus shelter looking at the Corn Hall, this is the shop directly "
     "to its left.", ("Corn Hall", "left_of"), "bus shelter"),
    ("If you stand at the fountain looking towards the Museum, this is the house to its right.",
     ("Museum", "right_of"), "fountain"),
])
def test_its_in_a_view_frame_is_what_the_viewer_looks_at(
        text: str, seen: tuple[str, str], stood: str) -> None:
    got = flat_anchors(text)
    assert seen in got, got
    assert (stood, seen[1]) not in got, got


@pytest.mark.parametrize(("text", "hall"), [
    ("This is the cottage joined onto the church hall.", "church hall"),
    ("The bungalow next to the village hall on Mill Lane.", "village hall"),
])
def test_a_hall_named_for_its_users_is_a_building_anchor(text: str, hall: str) -> None:
    got = anchors_of(text)
    assert any(p == hall and c == "building" for p, _r, c in got), got


def test_the_viewers_facing_does_not_make_the_target_face() -> None:
    got = flat_anchors("If you're facing the Grand Hotel from Kent Road, this is the house "
                       "joined onto the parish hall on the right.")
    assert ("parish hall", "attached_to") in got, got
    assert ("Grand Hotel", "facing") not in got and ("Grand Hotel", "near") in got, got


def test_the_target_facing_is_still_read() -> None:
    assert ("Grand Hotel", "facing") in flat_anchors("The house facing the Grand Hotel.")


@pytest.mark.parametrize(("text", "road", "rel"), [
    ("This is an office block. The yard is at the back and the entrance faces Tanner Road.",
     "Tanner Road", "facing"),
    ("It is a small chapel. The graveyard is to the side, and the main door is on Fell Lane.",
     "Fell Lane", "along"),
])
def test_a_joined_entrance_clause_places_the_target(text: str, road: str, rel: str) -> None:
    assert (road, rel) in flat_anchors(text), flat_anchors(text)


def test_the_subjects_own_entrance_is_not_the_targets() -> None:
    got = flat_anchors("This is an office block. The car park is at the back and its entrance "
                       "is on Tanner Road.")
    assert ("Tanner Road", "along") not in got, got


@pytest.mark.parametrize(("text", "road"), [
    ("A parking area at the front of the museum. Few cars are parked and the road beside it is "
     "Tanner Street.", ("Tanner Street", "next_to")),
    ("A car park behind the surgery. There are a few cars and the lane behind it is Fell Lane.",
     ("Fell Lane", "in_front_of")),
])
def test_a_joined_clause_naming_the_road_by_the_target(text: str, road: tuple[str, str]) -> None:
    assert road in flat_anchors(text), flat_anchors(text)



@pytest.mark.parametrize("text", [
    "The white car 2nd from the left in the front row of the pay and display car park on Elm Road.",
    "The blue van in the park and ride car park off Leeds Road.",
])
def test_a_car_park_named_by_how_it_is_used_is_one_place(text: str) -> None:
    got = anchors_of(text)
    assert [r for _p, r, c in got if c != "road"] == ["inside"], got
    assert any(c == "parking" and r == "inside" for _p, r, c in got), got


@pytest.mark.parametrize(("text", "colour"), [
    ("The building that has the green shop front and the flat roof, next to the bank.", "green"),
    ("This is the building with a red store front, next to the bank.", "red"),
    ("A narrow building with a blue shopfront beside the church.", "blue"),
])
def test_a_shop_front_colour_is_the_wall_colour(text: str, colour: str) -> None:
    p = parse_instruction(text)
    assert p.attributes.get("wall_colour") == colour, p.attributes


def test_a_front_door_colour_is_still_no_wall_colour() -> None:
    assert "wall_colour" not in parse_instruction("The house with a green front door.").attributes


@pytest.mark.parametrize(("text", "street"), [
    ("The building on Kirkgate that has a flat roof and a red door.", "Kirkgate"),
    ("The white van parked on Micklegate outside the bakery.", "Micklegate"),
])
def test_a_one_word_gate_street_is_a_road(text: str, street: str) -> None:
    assert (street, "along", "road") in anchors_of(text), anchors_of(text)
    if "flat roof" in text:
        assert parse_instruction(text).attributes.get("roof_shape") == "flat"


@pytest.mark.parametrize(("text", "name"), [
    ("The tower that is farther from the church of St Giles-without-Cripplegate.",
     "St Giles-without-Cripplegate"),
    ("The house next to St Mary Aldgate, with a flat roof.", "St Mary Aldgate"),
])
def test_gate_in_a_longer_name_is_no_street(text: str, name: str) -> None:
    """'-gate' makes a street only as the whole name: a hyphenated or several-word name ending
    in it is a place or a dedication (london-unseen-v2 003 read 'the church of St
    Giles-without-Cripplegate' as a church near a street, and ranked by the church)."""
    found = anchors_of(text)
    assert any(n == name and cls != "road" for n, _rel, cls in found), found
    assert not any(cls == "road" for _n, _rel, cls in found), found


@pytest.mark.parametrize("text", [
    "This is a detached house with a grey roof. There is a small garden at the back with a shed.",
    "A semi-detached house on Moor Lane. There is a long garden in front of it.",
])
def test_a_houses_own_garden_is_context_not_an_anchor(text: str) -> None:
    p = parse_instruction(text)
    assert not any("garden" in a.phrase for a in p.anchors), p.anchors
    assert any("garden" in c for c in p.context), p.context


def test_a_named_or_definite_garden_still_locates() -> None:
    got = flat_anchors("The house next to the gardens on Elm Road.")
    assert ("gardens", "next_to") in got, got
