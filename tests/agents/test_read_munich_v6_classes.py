"""Reading classes of issue 11 (blind munich-unseen-v6): a pick of one of the objects a named
place holds by a bare side word ("Go to the north one", "the left one"), and the place that
holds them no named target; a terse label of lower-case names ("kettlewick, ashby"). Invented
sentences, names and maps."""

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


@pytest.mark.parametrize(("text", "first", "place"), [
    ("kettlewick, ashby", "kettlewick", "ashby"),
    ("kettlewick, ashby.", "kettlewick", "ashby"),
    ("Kettlewick, Ashby", "Kettlewick", "Ashby"),
    ("Kettlewick Fountain, Ashby Square", "Kettlewick Fountain", "Ashby Square"),
])
def test_a_terse_label_of_names_names_the_target_then_its_place(text: str, first: str,
                                                                place: str) -> None:
    """Before: "kettlewick, ashby" (no vocabulary word, lower case) read no name at all, and a
    second name after a comma was dropped as a restatement of the first; the first name is
    the target's own, each later one a place it is at."""
    interp, _ = interpret(text)
    assert interp.target_name == first, interp
    assert place in [a.phrase for a in interp.anchors], interp


def test_a_lower_case_sentence_with_vocabulary_words_opens_no_name() -> None:
    """Guard: "hey, could you take me to the tower" is no label of names ("hey" no name)."""
    interp, _ = interpret("hey, could you take me to the tower")
    assert interp.target_name is None and interp.target_class == "building", interp


def test_a_terse_label_of_names_grounds_the_first_name_in_the_place() -> None:
    """Before: "kettlewick, ashby" had no target class and no anchor (unresolved); the object
    the map names Kettlewick, in the square Ashby, is the target."""
    from shapely.geometry import Point, box

    from tests.agents.invented_maps import mapped, world
    from worlds_flow.agents.heuristic_ground import ground

    sws = world([
        mapped("osm:way/1", box(0, 0, 80, 60), {"place": "square", "highway": "pedestrian",
                                                "area": "yes", "name": "Ashby"}),
        mapped("osm:way/2", Point(40, 30).buffer(3), {"amenity": "fountain",
                                                      "name": "Kettlewick"}),
        mapped("osm:way/3", Point(300, 30).buffer(3), {"amenity": "fountain"}),
    ], "ashby0000001")
    text = "kettlewick, ashby"
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:way/2", g.candidates


@pytest.mark.parametrize("text", [
    "hey, could you take me to the Kettlewick? the church just off Ashby Square",
    "Take me to the Kettlewick. The church just off Ashby Square.",
    "Find Kettlewick. The old church just off Ashby Square.",
])
def test_a_named_target_restated_by_a_fragment_takes_its_class(text: str) -> None:
    """Before: a name of no class, then a verbless "the church just off X", left the target
    with no class (or the church with the name dropped); the fragment restates the named
    target: its noun gives the class, the name stays the target's."""
    interp, _ = interpret(text)
    assert interp.target_class == "place_of_worship", interp
    assert interp.target_name == "Kettlewick", interp
    assert [a.phrase for a in interp.anchors] == ["Ashby Square"], interp


def test_a_fragment_about_another_object_by_the_name_is_no_restatement() -> None:
    """Guard: "Kettlewick is on the corner. The narrow building next door." states where the
    name is: the building next door is another object, not Kettlewick."""
    interp, _ = interpret("Kettlewick is on the corner. The narrow building next door.")
    assert interp.target_name != "Kettlewick" or interp.target_class != "building", interp


def test_the_restated_class_picks_among_the_objects_of_that_name() -> None:
    """Before: "Kettlewick" matched both a church (its local name) and a tower part named so;
    with no class the part ranked first. The church the fragment says is the target."""
    from shapely.geometry import box

    from tests.agents.invented_maps import mapped, world
    from worlds_flow.agents.heuristic_ground import ground

    sws = world([
        mapped("osm:way/1", box(0, 0, 80, 60), {"place": "square", "highway": "pedestrian",
                                                "area": "yes", "name": "Ashby Square"}),
        mapped("osm:way/2", box(90, 0, 130, 50), {"amenity": "place_of_worship",
                                                  "building": "church", "name": "St. Ann",
                                                  "loc_name": "Kettlewick"}),
        mapped("osm:way/3", box(90, 50, 98, 58), {"building:part": "tower",
                                                  "name": "Kettlewick"}),
    ], "kettle000001")
    text = "hey, could you take me to the Kettlewick? the church just off Ashby Square"
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:way/2", g.candidates
