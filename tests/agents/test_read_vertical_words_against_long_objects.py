""""Below" / "above" a long or raised object (a road along a slope, a terrace, a cliff, a bare
place name) is near it, on a downhill side the flat map cannot tell, not a compass side of it
(issue 11, monaco-unseen-v6 012 "Two beaches lie just below the Basse Corniche": the beach 25 m
below the road, 52 deg off south of the road's middle, was 'unknown' and a beach 5 km off led).
A frame that makes the map's down south ("below X on the map") and an object the words give a
class that stands at one spot (a building) keep the compass side. Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line
from worlds_flow.sws.state import StructuredWorldState


def _relations(text: str) -> dict[str, str | None]:
    interp, _parse = interpret(text)
    return {a.phrase: a.relation for a in interp.anchors}


@pytest.mark.parametrize(("text", "phrase"), [
    ("Two beaches lie just below the Costa Bassa.", "Costa Bassa"),
    ("The car park below the Coast Road.", "Coast Road"),
    ("The garden on the slope above Oakvale.", "Oakvale"),
    ("The bench just above the River Lune.", "River Lune"),
    ("The lawn below Signal Rock.", "Signal Rock"),
    ("The playground just above the railway line.", "railway line"),
])
def test_below_or_above_a_long_or_raised_object_is_near_it(text: str, phrase: str) -> None:
    """Before: south_of / north_of the object."""
    assert _relations(text).get(phrase) == "near", _relations(text)


@pytest.mark.parametrize(("text", "phrase", "side"), [
    ("The car park below the Coast Road on the map.", "Coast Road", "south_of"),
    ("Seen from above, the car is just above the Coast Road.", "Coast Road", "north_of"),
    ("The car parked below the Gonville Hotel building.", "Gonville Hotel building", "south_of"),
])
def test_a_map_frame_or_a_building_keeps_the_compass_side(text: str, phrase: str,
                                                           side: str) -> None:
    assert _relations(text).get(phrase) == side, _relations(text)


def test_under_a_bridge_is_still_under_it() -> None:
    assert _relations("The boat moored under the Mill Bridge.").get("Mill Bridge") == "under"


@pytest.fixture(scope="module")
def coast() -> StructuredWorldState:
    """'Costa Bassa', a road 2 km long down a slope to the south-east; a small beach (900 m²)
    15 m below its west end and a larger one (4000 m²) 15 m below its east end; a third beach
    (9000 m²) 450 m due south of the road's middle."""
    objs = [tagged("w:road", LineString([(0, 0), (1600, -1200)]), classify_line,
                   highway="secondary", name="Costa Bassa"),
            tagged("w:small", box(60, -135, 90, -105), natural="beach"),
            tagged("w:large", box(1500, -1280, 1580, -1230), natural="beach"),
            tagged("w:south", box(750, -1100, 850, -1010), natural="beach")]
    return world(objs, "vertical01", origin=(43.7, 7.4))


def test_the_smaller_of_the_two_beaches_below_the_road_leads(coast: StructuredWorldState) -> None:
    """Before: "below" was south of the road's middle, so the beach due south 450 m off led and
    the two beaches along the road were 'unknown'."""
    text = ("Two beaches lie just below the Costa Bassa. The smaller of the two, not even a "
            "third the size of the other.")
    interp, parse = interpret(text)
    leads = {ground(interp, parse, coast, seed=s, instruction=text).candidates[0].object_id
             for s in range(3)}
    assert leads == {"w:small"}, leads
