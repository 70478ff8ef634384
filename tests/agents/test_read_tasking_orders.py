"""Tasking orders of search-and-rescue and inspection flights (issue 11): field labels ("TASK:",
"AREA:", "TARGET:", "LAST SEEN:") name fields, never objects of the map; the TARGET field
states the sought object, AREA says where it lies (inside each place listed, "A to B" between
them), TASK only what to do; closing instructions locate nothing; the trade's short forms
("bldg", "approx", "poss.", "w/", "rbt", "R. Frome", "S of", "3x vans") read as the words they
stand for. Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_the_target_field_states_the_sought_object_and_task_is_no_anchor() -> None:
    text = "TASK: trace missing cyclist's car. TARGET: black saloon, parked near the barn."
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "black"), p
    assert [ph for ph, _r in flat_anchors(text)] == ["barn"], flat_anchors(text)


def test_an_area_field_puts_the_target_inside_each_place_it_lists() -> None:
    text = "TASK: locate. AREA: Clent Hills country park, Nimmings car park. TARGET: red van."
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "red"), p
    anchors = flat_anchors(text)
    assert any(ph.startswith("Nimmings") and r in ("inside", "in_parking_of")
               for ph, r in anchors), anchors  # in the car park that bears the name
    assert any(ph.startswith("Clent Hills") and r == "inside" for ph, r in anchors), anchors


def test_an_area_from_one_place_to_another_is_between_them() -> None:
    text = "TASK: survey. AREA: Castle Park to Queen Square. TARGET: footbridge."
    assert sorted(flat_anchors(text)) == [("Castle Park", "between"),
                                          ("Queen Square", "between")], flat_anchors(text)


def test_an_area_between_two_places_is_inside_the_first_and_between_the_others() -> None:
    text = "TASK: search. AREA: River Stour between Mill Meadow and Bridge Rd. TARGET: weir."
    anchors = flat_anchors(text)
    assert ("River Stour", "inside") in anchors, anchors
    assert ("Mill Meadow", "between") in anchors and ("Bridge Rd", "between") in anchors, anchors


def test_a_grid_label_in_an_area_is_no_place() -> None:
    text = "TASK: search. AREA: Cannock Chase, sector 7. TARGET: orange canoe."
    assert [ph for ph, _r in flat_anchors(text)] == ["Cannock Chase"], flat_anchors(text)


def test_last_seen_says_where_the_target_is() -> None:
    text = "TASK: locate stolen vehicle. TARGET: silver pickup. LAST SEEN: outside the Red Lion."
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "silver"), p
    assert [ph for ph, _r in flat_anchors(text)] == ["Red Lion"], flat_anchors(text)


def test_a_closing_instruction_locates_nothing() -> None:
    text = "TASK: inspect. TARGET: barn next to the pond. Check gutters and both gables."
    assert [ph for ph, _r in flat_anchors(text)] == ["pond"], flat_anchors(text)


def test_a_registration_is_no_object() -> None:
    text = "TASK: locate. TARGET: green van, reg ends 7PX, parked behind the garage."
    assert [ph for ph, _r in flat_anchors(text)] == ["garage"], flat_anchors(text)


def test_the_trades_short_forms_read_as_their_words() -> None:
    p = parse_instruction("TASK: inspect. TARGET: bldg approx 4 storey w/ flat roof, approx 200m "
                          "N of Hilltop rbt.")
    assert (p.target_class, p.attributes.get("levels"), p.attributes.get("roof_shape")) == (
        "building", "4", "flat"), p
    assert [(a.phrase, a.relation) for a in p.anchors] == [("Hilltop Roundabout", "north_of")], \
        p.anchors


def test_a_multiplied_noun_is_a_count() -> None:
    p = parse_instruction("TASK: locate. TARGET: 3x vans, abandoned S of Marsh Lane.")
    assert (p.target_class, p.count) == ("vehicle", 3), p
    assert [(a.phrase, a.relation) for a in p.anchors] == [("Marsh Lane", "south_of")], p.anchors


def test_a_river_written_short_is_a_river() -> None:
    text = "TASK: flood survey. TARGET: footbridge over R. Frome."
    assert flat_anchors(text) == [("River Frome", "on_top_of")], flat_anchors(text)


def test_a_thing_on_a_roof_seeks_the_building_with_that_roof() -> None:
    p = parse_instruction("TASK: roof check. TARGET: blue sheeting on pitched roof, SE corner. "
                          "Bldg approx 2 storey, N of the library.")
    assert (p.target_class, p.attributes.get("roof_shape"), p.attributes.get("levels")) == (
        "building", "gable", "2"), p
    assert "roof_colour" not in p.attributes and "colour" not in p.attributes, p.attributes
    assert [(a.phrase, a.relation) for a in p.anchors] == [("library", "north_of")], p.anchors


def test_the_colours_of_a_counted_group_are_theirs() -> None:
    p = parse_instruction("TASK: locate. TARGET: 2x vans, 1 red 1 white, parked behind the pub.")
    assert (p.count, p.attributes.get("colour")) == (2, "red and white"), p


def test_a_terse_side_and_a_carriageway_locate_the_target() -> None:
    p = parse_instruction("TASK: locate. TARGET: grey car, W side of A449, S-bound carriageway "
                          "M5, under Oldbury interchange.")
    assert [(a.phrase, a.relation) for a in p.anchors] == [
        ("A449", "west_of"), ("M5", "along"), ("Oldbury Interchange", "under")], p.anchors
    assert [a.head_class for a in p.anchors[:2]] == ["road", "road"], p.anchors  # road numbers


def test_an_initial_r_in_a_name_is_no_river() -> None:
    """Guard: "R." between a name's initials stays an initial."""
    assert not any("River" in ph for ph, _r in flat_anchors(
        "the white building by Bakery J. Lamb & R. Dale"))
