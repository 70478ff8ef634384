"""'The X grounds' is X's own land: the site noun says no class of its own (it read as a sports
ground, a pitch, though the seminary is a school), and "Just by the mouth of X, there's a ..."
opens with a place past its "just" (issue 11, porto_centre-unseen-v7 013: no target was read).
Invented map."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction
from worlds_flow.sws.classify import classify_line


def test_just_by_opens_a_place_before_the_object() -> None:
    """Before: no target ("Just by the mouth of X," was no locating opener, so "there's a small
    bench" was never read as the main clause)."""
    p = parse_instruction("Just by the mouth of the Ponte Velha, there's a small bench.")
    assert p.target_subtype == "bench"
    assert [(a.phrase, a.relation) for a in p.anchors] == [("Ponte Velha", "near")]


def test_the_grounds_of_a_name_say_no_class() -> None:
    """Before: head class pitch ("ground")."""
    p = parse_instruction("Inside the Seminário Maior grounds, there's a small football pitch.")
    assert p.target_class == "pitch"
    assert [(a.phrase, a.head_class) for a in p.anchors] == [("Seminário Maior grounds", None)]


def test_the_pitch_in_the_grounds_of_the_longer_named_school_leads() -> None:
    """Before: no target was read ("Just by the mouth of X," was no opener): the school itself
    led; the pitch across the tunnel, outside the school, is as near the tunnel."""
    sws = world([
        tagged("r:school", box(0, 0, 120, 80), amenity="school",
               name="Seminário Maior de Nossa Senhora da Luz"),
        tagged("w:in", box(95, 20, 115, 40), leisure="pitch", sport="soccer"),
        tagged("w:out", box(145, 20, 165, 40), leisure="pitch", sport="soccer"),
        tagged("w:tunnel", LineString([(130, -50), (130, 120)]), classify_line,
               highway="primary", tunnel="yes", name="Túnel da Ponte"),
    ], "seminarygrounds01")
    text = ("Just by the mouth of the Túnel da Ponte, inside the Seminário Maior grounds, "
            "there's a small football pitch.")
    interp, parse = interpret(text)
    for seed in range(2):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert [o.id for o in g.anchor_objects["Seminário Maior grounds"]] == ["r:school"]
        assert g.candidates[0].object_id == "w:in", g.candidates

