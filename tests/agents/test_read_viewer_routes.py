"""Viewer frames and short routes that blind set 14 found misread (issue 11), as classes on
invented sentences: what one looks or walks down is a street the target stands along; the place
one comes out of is where the count starts, and the street one comes out onto is the target's
street; "to its left" after the target puts it beside what "its" names (the object a view
frame looks at); "outside X" is in front of X; a British street-type word ("Approach") ends a
street name, even after a building noun ("Station")."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of, flat_anchors


@pytest.mark.parametrize(("text", "street"), [
    ("If you stand on the footbridge looking down Tanner Row, this is the tall house on your "
     "left.", "Tanner Row"),
    ("Looking up Kestrel Lane from the crossroads, the target is the shop on the right.",
     "Kestrel Lane"),
    ("When you are facing down Ashby Street, it is the red car on your right.", "Ashby Street"),
])
def test_what_one_looks_down_is_a_street_the_target_stands_along(text: str, street: str) -> None:
    assert (street, "along") in flat_anchors(text), flat_anchors(text)


def test_looking_down_at_a_place_follows_no_street() -> None:
    text = "Looking down at the car park from the tower, it is the white van in the far corner."
    assert all(r != "along" for _p, r in flat_anchors(text)), flat_anchors(text)


@pytest.mark.parametrize(("text", "origin", "street"), [
    ("If you come out of the library onto Fenwick Road, this is the second house on your right.",
     "library", "Fenwick Road"),
    ("When you walk out of the museum onto Dyer Street, the target is the first shop on the left.",
     "museum", "Dyer Street"),
])
def test_the_place_one_comes_out_of_and_the_street_one_comes_onto(
        text: str, origin: str, street: str) -> None:
    got = flat_anchors(text)
    assert (origin, "near") in got and (street, "along") in got, got


@pytest.mark.parametrize(("text", "not_anchor"), [
    ("A small shed made out of timber behind the Swan pub.", "timber"),  # no going
    ("This is the roundabout on Dunmore Road, three streets come out of it.", "streets"),
    # (what comes out of the target is its own arms, no way of the viewer's)
])
def test_out_of_without_the_viewer_going_is_no_place(text: str, not_anchor: str) -> None:
    assert all(not_anchor not in p for p, _r in flat_anchors(text)), flat_anchors(text)


@pytest.mark.parametrize(("text", "anchor", "relation"), [
    ("Looking at the Guildhall from Quarry Street, this is the low building directly to its "
     "right.", "Guildhall", "right_of"),
    ("If you are facing the Wesley Chapel from the car park, this is the small house just to its "
     "left.", "Wesley Chapel", "left_of"),
    ("There is a church on Linden Road. The target is the cottage to its left.",
     "church", "left_of"),
])
def test_to_its_side_after_the_target_places_it_beside_what_its_names(
        text: str, anchor: str, relation: str) -> None:
    assert (anchor, relation) in flat_anchors(text), flat_anchors(text)


def test_a_neighbour_to_its_side_is_still_context() -> None:
    text = "A black car in the car park of the Crown, with a white van to its left"
    got = flat_anchors(text)
    assert all(r != "left_of" for _p, r in got) and ("van" not in " ".join(p for p, _r in got)), \
        got


@pytest.mark.parametrize(("text", "anchor"), [
    ("the blue van parked outside the bakery on fenwick road", "bakery"),
    ("A silver car parked outside the Lamb and Flag.", "Lamb and Flag"),
    ("The red car right outside number 12", "number 12"),
])
def test_outside_a_building_is_in_front_of_it(text: str, anchor: str) -> None:
    assert (anchor, "in_front_of") in flat_anchors(text), flat_anchors(text)


def test_outside_an_open_area_is_near_it() -> None:
    text = "The white van parked just outside the car park of the Co-op"
    assert all(r != "in_front_of" for _p, r in flat_anchors(text)), flat_anchors(text)


@pytest.mark.parametrize(("text", "street"), [
    ("The grey car in the car park behind the Bell on Station Approach", "Station Approach"),
    ("The white house on Church Rise with a blue door", "Church Rise"),
    ("A red car parked on Mill Vale", "Mill Vale"),
])
def test_a_street_type_word_ends_a_street_name(text: str, street: str) -> None:
    got = anchors_of(text)
    assert any(p == street and r == "along" and c == "road" for p, r, c in got), got


@pytest.mark.parametrize("text", [
    "The low-rise flats on Harland Road, next to the bakery",  # inside a compound word
    "A white van on the approach to the Harland Road bridge",  # lower case: an ordinary noun
])
def test_a_street_type_word_used_as_a_common_word_is_no_street(text: str) -> None:
    got = anchors_of(text)
    assert all("rise" not in p.lower() and "approach" not in p.lower() for p, _r, _c in got), got
