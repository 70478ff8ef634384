"""Reading classes of issue 11 (blind munich-unseen-v6): a pick of one of the objects a named
place holds by a bare side word ("Go to the north one", "the left one"). Invented sentences
and names."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "side"), [
    ("Elm Church has two towers. Go to the north one.", "north"),
    ("Elm Church has two towers. Take me to the west one.", "west"),
    ("Ash Park has two ponds. Go to the left one.", "left"),
    ("Ash Park has two ponds. Not the left one.", "right"),
])
def test_a_pick_by_a_bare_side_word_reads_the_held_objects(text: str, side: str) -> None:
    """Before: "X has two Ys. Go to the north one." read the named place X as the target (only
    "the northern one" picked one of the Ys); the Ys inside X are sought, the one on that side
    ("not the left one": the other side)."""
    interp, _ = interpret(text)
    assert interp.target_class in ("building", "water"), interp
    assert [(a.phrase, a.relation) for a in interp.anchors][:1] in (
        [("Elm Church", "inside")], [("Ash Park", "inside")]), interp
    assert [(o.n, o.side) for o in interp.ordinals] == [(1, side)], interp


def test_the_right_one_meaning_the_one_meant_is_no_side() -> None:
    """Guard: "it is the right one" says the one is the one meant, not that it lies right."""
    interp, _ = interpret("Go to the red car by Ash Park. Make sure it is the right one.")
    assert all(o.side != "right" for o in interp.ordinals), interp


def test_the_place_holding_the_picked_objects_is_no_named_target() -> None:
    """Before: "The Elm Church has two towers. Go to the north one." opened with the church's
    name, so grounding ranked the church first as the target named (its own name); the towers
    inside it are sought, the north one first."""
    from shapely.geometry import box

    from tests.agents.invented_maps import building, mapped, world
    from worlds_flow.agents.heuristic_ground import ground

    sws = world([
        mapped("osm:way/1", box(0, 0, 60, 40), {"amenity": "place_of_worship",
                                                 "building": "church", "name": "Elm Church"}),
        building("osm:way/2", box(5, 30, 15, 38)),
        building("osm:way/3", box(5, 2, 15, 10)),
        building("osm:way/4", box(100, 0, 130, 30)),
    ], "elmchurch001")
    text = "The Elm Church has two towers. Go to the north one."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:way/2", g.candidates
