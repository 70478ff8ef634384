"""A group that shares one name, the member picked by the place it stands at (issue 11,
monaco-unseen-v6 014 "Up in the hills two viewpoints share the name Table d'orientation; go to
the one at the Fort de la Revere."). Before, "viewpoint" was no noun of the reading, "share the
name X" said no name (only "are all called X" did), and a place said first ("Up in the hills")
glued onto the count after it ("hills two viewpoints"): no target was read. Invented sentences
on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_point
from worlds_flow.sws.state import StructuredWorldState


@pytest.mark.parametrize("text", [
    "Two viewpoints share the name Belle Vue; fly to the one at the Old Mill.",
    "Up on the ridge two viewpoints share the name Belle Vue; fly to the one at the Old Mill.",
    "Down in the valley, three viewpoints share the same name, Belle Vue. Go to the one at the "
    "Old Mill.",
    "Two viewpoints bear the name Belle Vue; go to the one at the Old Mill.",
])
def test_the_shared_name_is_the_targets(text: str) -> None:
    interp, _parse = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("poi", "viewpoint"), interp
    assert interp.target_name == "Belle Vue", interp


@pytest.mark.parametrize("text", ["A row of three houses on Elm Street.",
                                  "The last two houses on Elm Street."])
def test_a_count_after_a_word_of_ours_counts_the_same_phrase(text: str) -> None:
    """"a row of three houses", "the last two houses": the count after a word of the
    vocabulary stays in its phrase."""
    interp, _parse = interpret(text)
    assert interp.target_class == "building", interp


@pytest.fixture(scope="module")
def ridge() -> StructuredWorldState:
    """Two viewpoints named Belle Vue 2 km apart, one beside the Old Mill, and another
    viewpoint of another name beside the mill too."""
    return world([
        tagged("w:mill", box(0, 0, 30, 20), historic="ruins", name="Old Mill"),
        tagged("n:vue_mill", Point(40, 10), classify_point, tourism="viewpoint", name="Belle Vue"),
        tagged("n:vue_far", Point(2000, 300), classify_point, tourism="viewpoint",
               name="Belle Vue"),
        tagged("n:other", Point(35, 40), classify_point, tourism="viewpoint", name="Panorama"),
    ], "bellevue01")


def test_the_member_at_the_anchor_leads(ridge: StructuredWorldState) -> None:
    text = ("Up on the ridge two viewpoints share the name Belle Vue; fly to the one at the Old "
            "Mill.")
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, ridge, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "n:vue_mill", g.candidates
        assert "n:other" not in [c.object_id for c in g.candidates[:1]]
