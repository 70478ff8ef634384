"""Reading classes of issue 11 (fourth round), on invented sentences: the head of a noun compound
says what is sought ("the street market" is a market; a plural head keeps the compound: "two
football pitches"; a police station is no train station), and a size compared with "that of"
something makes no anchor of it; the place a target belongs to ("the pitches of the school")
is an anchor it is near."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


# --- what the words name: a market, a plural compound ---------------------------------------
@pytest.mark.parametrize(("text", "cls", "sub"), [
    ("The street market along Cork Lane, north of the bank.", "amenity", "marketplace"),
    ("A covered market beside the station.", "amenity", "marketplace"),
    ("The smaller of the two football pitches beside the school.", "pitch", "soccer"),
    ("One of the tennis courts behind the church.", "pitch", "tennis"),
    # a station that is no railway's is the amenity the map tags
    ("The four-storey police station on Elm Hill.", "amenity", "police"),
    ("The fire station next to the school.", "amenity", "fire_station"),
    ("The railway station beside the river.", "building", "train_station"),
])
def test_the_head_noun_says_what_is_sought(text: str, cls: str, sub: str) -> None:
    """"street" only modifies "market"; a plural compound head ("football pitches") is the
    compound still."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == (cls, sub), interp



@pytest.mark.parametrize(("text", "places"), [
    ("A tall block near the bridge, with a footprint close to that of a tennis court.",
     {"bridge"}),
    ("The hall by the church, its height similar to that of the tower.", {"church"}),
    # without a measure, "that of X" is X's thing, near X: still a place
    ("The shed next to that of the school.", {"school"}),
])
def test_a_size_compared_with_that_of_something_is_no_anchor(text: str, places: set) -> None:
    """"a footprint close to that of a tennis court": "that" is the target's own footprint; the
    court is what it measures against, not a place the target is near."""
    interp, _ = interpret(text)
    assert {a.phrase for a in interp.anchors} == places, interp.anchors


@pytest.mark.parametrize(("text", "owner", "rel"), [
    ("The smaller of the two tennis courts of the college, beside Elm Road.", "college", "near"),
    ("The garden of the chapel on Mill Lane.", "chapel", "near"),
    ("The car park of the supermarket.", "supermarket", "in_parking_of"),
])
def test_the_place_a_target_belongs_to_is_an_anchor(text: str, owner: str, rel: str) -> None:
    """"the courts of the college": on its grounds, which they may lie in, overlap or border, so
    the college is an anchor the target is near (a car park is the owner's parking)."""
    interp, _ = interpret(text)
    assert {a.phrase: a.relation for a in interp.anchors}.get(owner) == rel, interp.anchors
