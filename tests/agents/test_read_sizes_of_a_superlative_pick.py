"""A size against a named object said in the sentence that picks the member by a superlative
(issue 11, vancouver-unseen-v8 013 "Three pools at the aquarium are all called Dolphins. Go to
the biggest, a bit over twice the size of the Sea Otters pool."). Before, only a pick written
"the ... one" made a later sentence speak of the member sought, so the share of the Sea Otters
pool was dropped and the largest pool of any name led. Now "the biggest," with no noun of its own
picks the member as well, and its size is read. Invented sentences on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


@pytest.mark.parametrize(("text", "share"), [
    ("Four ponds in the garden are all called Koi. Go to the largest, about twice the size of "
     "the Heron Pond.", "1.4..2.6 x Heron Pond"),
    ("There are three lawns in Alder Park. Fly to the smallest, about half the size of Birch "
     "Square.", "0.35..0.65 x Birch Square"),
])
def test_the_size_said_with_a_superlative_pick_is_the_members(text: str, share: str) -> None:
    """Before: no area_against at all."""
    interp, _parse = interpret(text)
    assert interp.attributes.get("area_against") == share, interp.attributes
    assert interp.superlative is not None


def test_a_superlative_with_its_own_noun_picks_no_member_sentence() -> None:
    """"the biggest fountain" names a noun of its own: no pick of the plural target's member
    (so no size is read from its sentence)."""
    interp, _parse = interpret("Two ponds lie in Elm Park. Walk past the biggest fountain, half "
                               "the size of Birch Pond.")
    assert "area_against" not in interp.attributes, interp.attributes


@pytest.fixture(scope="module")
def zoo() -> StructuredWorldState:
    """Three ponds named Koi (220, 130, 80 m2) in a zoo, the Heron pond (100 m2), and a larger
    pond of another name (500 m2) in the zoo too."""
    return world([
        tagged("z:zoo", box(0, 0, 200, 100), tourism="zoo", name="Elm Zoo"),
        tagged("p:koi220", box(10, 10, 30, 21), natural="water", name="Koi"),
        tagged("p:koi130", box(40, 10, 53, 20), natural="water", name="Koi"),
        tagged("p:koi80", box(60, 10, 70, 18), natural="water", name="Koi"),
        tagged("p:heron", box(80, 10, 90, 20), natural="water", name="Heron Pond"),
        tagged("p:swan", box(100, 40, 125, 60), natural="water", name="Swans"),
    ], "koizoo01")


def test_the_member_about_twice_the_yardstick_leads(zoo: StructuredWorldState) -> None:
    """Before: the 500 m2 pond (the largest of the ponds) led, the share unread."""
    text = ("Three ponds at the zoo are all called Koi. Go to the biggest, about twice the size "
            "of the Heron pond.")
    interp, parse = interpret(text)
    assert interp.attributes.get("area_against") == "1.4..2.6 x Heron pond", interp.attributes
    for seed in range(3):
        g = ground(interp, parse, zoo, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "p:koi220", g.candidates


def test_the_yardstick_pool_held_as_water_is_no_candidate(zoo: StructuredWorldState) -> None:
    """"... twice the size of the Heron Pond pool" where the map holds the pools as still water
    (natural=water, no swimming pool): the yardstick is another object than the one compared
    with it, among the basins sought as well. Before, the Heron Pond was a candidate."""
    text = ("Three pools at the zoo are all called Koi. Go to the biggest, a bit over twice the "
            "size of the Heron Pond pool.")
    interp, parse = interpret(text)
    assert interp.target_class == "swimming_pool"
    assert interp.attributes.get("area_against", "").endswith("x Heron Pond"), interp.attributes
    g = ground(interp, parse, zoo, seed=0, instruction=text)
    ids = [c.object_id for c in g.candidates]
    assert "p:koi220" in ids and "p:heron" not in ids, ids


def test_pools_held_as_water_carry_the_targets_own_name(zoo: StructuredWorldState) -> None:
    """"Three pools ... are all called Koi": the map holds the pools as still water; each
    pool-sized basin named Koi is a pool of that name, the target's own, no anchor the others are
    sought near. Before, the name was an anchor (one Koi pond) and no pond carried the name as
    the target's."""
    text = ("Three pools at the zoo are all called Koi. Go to the biggest, a bit over twice the "
            "size of the Heron Pond pool.")
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, zoo, seed=seed, instruction=text)
        named = [c.object_id for c in g.candidates if "as the target" in c.justification]
        assert sorted(named) == ["p:koi130", "p:koi220", "p:koi80"], g.candidates
        assert g.candidates[0].object_id == "p:koi220", g.candidates
