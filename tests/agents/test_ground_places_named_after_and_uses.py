"""Names resolved to the object that carries them (issue 11, vancouver-unseen-v8 019 "Granville
Island, right against the Public Market and across from the Arts Club Theatre. It's a paved
square"). Before, "Granville Island" resolved to one of the buildings whose names start with it
(the brewery), and "the Public Market" said after it was taken for that same brewery, because a
building with any amenity tag counted as a market. Now a name that only leads the names of
several objects, none of the kind the words say (an island), is the place they are named after
and none of them; a word of an umbrella class names its use (amenity=marketplace), and a
building tagged with that use is it. Invented sentences and maps."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.anchors import named_after, said_again
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import ParsedAnchor, interpret
from worlds_flow.sws.state import StructuredWorldState

TEXT = ("Corran Island, right against the Public Market and across from the Lantern Theatre. "
        "It's a paved square, maybe 900 m2.")


@pytest.fixture(scope="module")
def island() -> StructuredWorldState:
    """A market hall, a brewery's restaurant and a hotel all named "Corran Island ...", no island
    object; a 900 m2 pedestrian square against the market, a theatre 10 m east of the square."""
    return world([
        tagged("b:market", box(0, 0, 60, 40), building="yes", amenity="marketplace",
               name="Corran Island Public Market"),
        tagged("b:brewery", box(140, 40, 155, 55), building="yes", amenity="restaurant",
               name="Corran Island Brewing"),
        tagged("b:hotel", box(-120, 0, -80, 40), building="yes", tourism="hotel",
               name="Corran Island Hotel"),
        tagged("p:square", box(60, 0, 90, 30), highway="pedestrian", area="yes"),
        tagged("b:theatre", box(100, 0, 130, 30), building="yes", amenity="theatre",
               name="Lantern Theatre"),
    ], "corran01")


def test_the_market_is_the_building_tagged_so_and_the_island_none_of_its_namesakes(
        island: StructuredWorldState) -> None:
    """Before: 'Corran Island' was one of the three buildings (the seed picked), and 'the Public
    Market' was the brewery or the hotel's nearest amenity whenever the seed picked those."""
    interp, parse = interpret(TEXT)
    assert interp.target_class == "plaza"
    for seed in range(5):
        g = ground(interp, parse, island, seed=seed, instruction=TEXT)
        assert [o.id for o in g.anchor_objects["Public Market"]] == ["b:market"], g.anchor_objects
        assert "Corran Island" not in g.anchor_objects, g.anchor_objects
        assert g.candidates[0].object_id == "p:square", g.candidates


def test_a_name_said_in_full_or_of_its_kind_still_names_the_object(
        island: StructuredWorldState) -> None:
    """Only a name leading several different names, none of the said kind, is a place named
    after; one name, or an object of the said kind among them, is that object."""
    objs = [island.get(i) for i in ("b:market", "b:brewery", "b:hotel")]
    isle = ParsedAnchor(phrase="Corran Island", relation="inside", named=True,
                        head_class="landuse", head_subtype="island")
    assert named_after(isle, objs)
    assert not named_after(isle, objs[:1])
    as_building = ParsedAnchor(phrase="Corran Island", relation="near", named=True,
                               head_class="building")
    assert not named_after(as_building, objs)


def test_a_use_word_said_again_is_no_named_object_of_another_use(
        island: StructuredWorldState) -> None:
    """"Corran Island Brewing ... the public market": a restaurant (amenity=restaurant) is no
    market, though both are amenities; before, the brewery was taken as the market again."""
    brewery = island.get("b:brewery")
    named = ParsedAnchor(phrase="Corran Island Brewing", relation="near", named=True)
    market = ParsedAnchor(phrase="Public Market", relation="next_to", named=False,
                          head_class="amenity", head_subtype="marketplace")
    text = "By Corran Island Brewing, right against the Public Market: a paved square."
    assert said_again(market, [(named, brewery)], text) is None
    hall = island.get("b:market")
    assert said_again(market, [(named, hall)], text) is hall
