"""Object nouns the vocabulary lacked and look-alikes ruled out (issue 11, held-out set 7):
informal and specific nouns of places seen from above ("the chippy", "the vicarage", "a baseball
diamond", "the market place", "a retail unit"), and the anchors of a look-alike the description
rules out ("not the one by the X"). Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_informal_and_specific_place_nouns_are_anchors() -> None:
    anchors = anchors_of("A blue hatchback parked outside the chippy on Mill Road.")
    assert any(p == "chippy" and c == "amenity" for p, _r, c in anchors), anchors
    anchors = anchors_of("The small garden shed behind the vicarage.")
    assert any(p == "vicarage" and c == "building" for p, _r, c in anchors), anchors
    anchors = anchors_of("The boathouse facing the marina, next to the sawmill.")
    classes = {p: c for p, _r, c in anchors}
    assert classes.get("marina") == "landuse" and classes.get("sawmill") == "building", anchors
    anchors = anchors_of("A grey shed north of the goods yard, past the garden centre.")
    classes = {p: c for p, _r, c in anchors}
    assert classes.get("goods yard") == "landuse", anchors
    assert classes.get("garden centre") == "shop", anchors


def test_a_market_place_is_a_square() -> None:
    anchors = anchors_of("The old bank stands on the market place beside the town hall.")
    assert any(p == "market place" and c == "plaza" for p, _r, c in anchors), anchors


def test_specific_target_nouns_give_their_class() -> None:
    p = parse_instruction("Behind the library there are three baseball diamonds; we want the "
                          "one nearest the car park.")
    assert (p.target_class, p.target_subtype) == ("pitch", "baseball"), p.target
    p = parse_instruction("Find the large retail unit next to the bakery on Oak Street.")
    assert (p.target_class, p.target_subtype) == ("building", "retail"), p.target
    p = parse_instruction("the single track running past the quarry, east of the depot")
    assert p.target_class == "railway", p.target


def test_the_anchors_of_a_ruled_out_lookalike_are_no_anchors() -> None:
    text = "The target is the white van behind the pub, not the one by the petrol station."
    phrases = [p for p, _r, _c in anchors_of(text)]
    assert "pub" in phrases and "petrol station" not in phrases, phrases
    text = "We want the church - not the chapel on Elm Road - opposite the school."
    phrases = [p for p, _r, _c in anchors_of(text)]
    assert "school" in phrases and "Elm Road" not in phrases, phrases
    # Guard: a comma ends the look-alike; "the silver one next to it" places the sought one
    text = "Not the hotel, the small house next to the bakery."
    assert "bakery" in [p for p, _r, _c in anchors_of(text)]


def test_a_prayer_room_is_a_place_of_worship() -> None:
    """A room or hall kept for prayer is mapped amenity=place_of_worship (often a point in a
    building of another use); the words read no class at all before (munich-unseen-v9 009,
    "The Bengali prayer room at ...": no candidate of the class)."""
    p = parse_instruction("The Tamil prayer room at Lindenweg 4, a few steps from the library.")
    assert p.target_class == "place_of_worship", p.target
    p = parse_instruction("the small prayer hall behind the bus depot")
    assert p.target_class == "place_of_worship", p.target
    anchors = anchors_of("A bike shelter beside the prayer rooms on Elm Road.")
    assert any(p == "prayer rooms" and c == "place_of_worship" for p, _r, c in anchors), anchors
