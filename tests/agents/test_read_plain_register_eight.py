"""Reading classes that blind set 18 found misread (issue 11), on invented sentences: a
"<goods> bank" (bottle bank, clothes bank) is a recycling container, street furniture as a bin
is, and no bank to locate the target by; a preposition inside a shop's name ("Pets at Home")
with one capitalised common noun after it and no article is part of the name; a clause joined
after one about parked cars that names the road at the target's own side ("... and the road at
the back is X") places the target against that road; an opening "Facing X from Y," is the
viewer's frame (as "If you're facing X from Y" is), so the target stands to X as the main clause
says, not facing it; a tree that a remark places on the target or at one of its own parts
("There are some yew trees at the front", "..., a few trees on it", "big tree in the front
garden") is a feature of its plot, context, while a tree stated as one it has ("the lawn with
a tree in it", "It has six trees in it") and a tree beside it ("It has a tree behind it") stay
anchors."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of, flat_anchors


@pytest.mark.parametrize("text", [
    "Silver car in the front row of the car park of the Red Lion, near the bottle bank",
    "The blue van parked beside the clothes banks at the back of the Tesco car park.",
])
def test_a_goods_bank_is_a_container_not_an_anchor(text: str) -> None:
    got = anchors_of(text)
    assert not any("bank" in p.lower() for p, _r, _c in got), got
    assert not any(c == "amenity" for _p, _r, c in got), got


def test_a_bank_is_still_a_bank() -> None:
    assert ("bank", "next_to") in flat_anchors("The building next to the bank on Mill Street.")


@pytest.mark.parametrize(("text", "name"), [
    ("The grey car that is 2nd from the left in the front row of the parking lot of the Pets at "
     "Home, when viewed aerially with Fenwick Road at the top.", "Pets at Home"),
    ("A white van parked at the back of the Cats in Home on Mill Road.", "Cats in Home"),
])
def test_a_preposition_inside_a_shop_name_keeps_the_name(text: str, name: str) -> None:
    got = [p for p, _r in flat_anchors(text)]
    assert name in got, got
    assert "Home" not in got, got


@pytest.mark.parametrize(("text", "two"), [
    ("The white car in the car park of the Aldi on Kilnsey Road.", ("Aldi", "Kilnsey Road")),
    ("The black car outside the Costa at Kingsway.", ("Costa", "Kingsway")),
])
def test_a_shop_at_a_street_is_still_two_places(text: str, two: tuple[str, str]) -> None:
    got = [p for p, _r in flat_anchors(text)]
    assert all(n in got for n in two), got


@pytest.mark.parametrize(("text", "road", "rels"), [
    ("A car park at the right side of the building named Fern House. Two vans are parked in it "
     "and the road at the back is Tern Street.", "Tern Street", {"in_front_of"}),
    ("The small parking area behind the building named Mill House. A red car is parked in it and "
     "the road at the front is Dale Road.", "Dale Road", {"behind"}),
])
def test_a_joined_clause_naming_the_road_at_a_side_places_the_target(
        text: str, road: str, rels: set[str]) -> None:
    got = dict(flat_anchors(text))
    assert got.get(road) in rels, got


@pytest.mark.parametrize(("text", "pub", "rel"), [
    ("Facing the Red Lion from Mill Street, the shop directly to the right of it with the flat "
     "roof.", "Red Lion", "right_of"),
    ("Facing the Plough from Dale Road, the cottage just behind it.", "Plough", "behind"),
])
def test_facing_x_from_y_is_the_viewers_frame(text: str, pub: str, rel: str) -> None:
    got = flat_anchors(text)
    assert (pub, rel) in got and (pub, "facing") not in got, got


def test_the_targets_own_facing_opener_is_still_read() -> None:
    got = flat_anchors("Facing the village green, the tall white house with a slate roof.")
    assert ("village green", "facing") in got, got


@pytest.mark.parametrize("text", [
    "This is a stone chapel with a slate roof on Kirk Lane. There are some holly trees at the "
    "front.",
    "the bungalow on the corner of elm road and ash road, small tree in the back garden",
    "small grassy area at the end of Mill Lane, a couple of trees on it",
])
def test_a_tree_on_the_targets_own_ground_is_context(text: str) -> None:
    got = anchors_of(text)
    assert not any(c == "tree" for _p, _r, c in got), got


@pytest.mark.parametrize(("text", "anchor"), [
    ("The square lawn with a tree in it next to the library.", ("tree", "contains")),
    ("The small garden on Kirk Lane. It has about six trees in it.", ("six trees", "contains")),
    ("This is a brick house on Kirk Lane. It has a tree behind it.", ("tree", "in_front_of")),
    ("This is an office block on Kirk Lane. There is a car park at the back.",
     ("car park", "in_front_of")),
])
def test_a_described_tree_a_tree_beside_and_a_car_park_at_the_back_stay_anchors(
        text: str, anchor: tuple[str, str]) -> None:
    assert anchor in flat_anchors(text), flat_anchors(text)
