"""A terse lower-case label whose first item ends in a word outside the vocabulary after an
object noun ("wharf steps arch, on the quay"): English compounds are head-final, so the unknown
last word is the head and the object noun a word of the name ("Wharf Steps Arch" is an arch, not
a flight of steps). The item is the target's name, whose class the map tells; read as the steps
it named, the steps beside the arch were committed. london-unseen-v17 008's class (issue 11).
Invented map and names."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Point

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

ARCH = "osm:node/1"


def _map() -> StructuredWorldState:
    objs = [
        tagged(ARCH, Point(50, 8), classify_point, historic="monument", name="Wharf Steps Arch"),
        tagged("osm:way/2", LineString([(48, 8), (48, 20)]), classify_line, highway="steps",
               name="Wharf Steps"),
        tagged("osm:way/3", LineString([(120, 8), (120, 20)]), classify_line, highway="steps"),
        tagged("osm:way/4", LineString([(0, 0), (300, 0)]), classify_line, highway="primary",
               name="Quayside Parade"),
    ]
    return world(objs, "wharf01")


@pytest.mark.parametrize("text", [
    "wharf steps arch, on quayside parade",
    "wharf steps arch, on the quay at the water's edge",
])
def test_a_terse_item_ending_in_an_unknown_word_is_the_targets_name(text: str) -> None:
    interp, parse = interpret(text)
    assert (interp.target_name or "").lower() == "wharf steps arch", interp
    assert interp.target_class != "road", interp
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    assert g.candidates[0].object_id == ARCH, g.candidates


@pytest.mark.parametrize("text, target", [
    ("grey hatchback, near the wharf steps", "hatchback"),  # no object noun before it
    ("the steps, on quayside parade", "steps"),
])
def test_known_heads_keep_their_class(text: str, target: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target.endswith(target), interp
