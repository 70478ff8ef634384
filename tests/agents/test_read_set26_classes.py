"""Failure classes of the blind held-out set 26 (issue 11): a value taken back mid-sentence ("the
white car ..., no wait, the grey one behind it", "the black roof, no sorry I mean the brown
roof"). Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "key", "value"), [
    ("The red van by the bakery on Pell Street, no sorry, the blue one in front of it",
     "colour", "blue"),
    ("the cottage with the green roof by Dunmore Lane, no wait I mean the red roof", "roof_colour",
     "red"),
    ("a black car outside the Oddbins, actually no the white one sorry", "colour", "white"),
])
def test_a_corrected_value_replaces_the_one_taken_back(text: str, key: str, value: str) -> None:
    """Before: the value taken back was the target's (red van, green roof, black car)."""
    p = parse_instruction(text)
    assert p.attributes.get(key) == value, p.attributes


def test_a_corrected_side_of_a_part_sets_the_relation() -> None:
    """Before: "the back garden of the house, no wait I mean the front garden" placed the garden
    behind the house."""
    anchors = flat_anchors("the back garden of the house on Eske Road, no wait I mean the front "
                           "garden, with the pond")
    assert ("house", "in_front_of") in anchors, anchors


def test_no_correction_without_a_word_that_takes_back() -> None:
    """Guard: "I mean" alone restates, and "no" before a noun is no correction."""
    p = parse_instruction("the pond, the small one I mean, by the church")
    assert p.attributes.get("size") == "small", p.attributes
    p = parse_instruction("a white house with no garage, the big one on Elm Road")
    assert p.attributes.get("colour") == "white", p.attributes


@pytest.mark.parametrize("text", [
    "a blue Fiesta with a black roof outside the Greggs",
    "Red Astra parked by the church on Mill Lane",
    "the car you want is on your left, a green Polo",
])
def test_a_car_model_after_a_colour_is_the_car_sought(text: str) -> None:
    """Before: the model was a named anchor ("Red Astra", "Polo"), "a blue Fiesta" a village
    green, and the colour of an apposed model was lost."""
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p.target
    assert p.attributes.get("colour") in ("blue", "red", "green"), p.attributes
    assert not any(a.phrase.split()[-1] in ("Fiesta", "Astra", "Polo") for a in p.anchors), \
        p.anchors


def test_a_model_word_without_a_colour_stays_a_name() -> None:
    """Guard: "the Polo Ground" is a place, not a car."""
    p = parse_instruction("the car park behind the Polo Ground")
    assert p.target_class == "parking", p.target
    assert any(a.phrase == "Polo Ground" for a in p.anchors), p.anchors


def test_carry_on_is_a_route_verb() -> None:
    """Before: "Carry" opening the sentence was a named anchor, and "on" read as a relation."""
    p = parse_instruction("Carry on down Elm Road and the van is on your left")
    assert p.target_class == "vehicle", p.target
    assert ("Elm Road", "along") in [(a.phrase, a.relation) for a in p.anchors], p.anchors


def _counts(text: str) -> list[tuple[int, str | None]]:
    return [(o.n, o.side) for o in parse_instruction(text).ordinals]


@pytest.mark.parametrize(("text", "count"), [
    ("Blue car on Eske Road, its the third one in from the corner", (3, None)),
    ("Second tree in from the lych gate, a small oak", (2, None)),
    ("Counting from the right its the fifth van along outside the depot", (5, "right")),
    ("Go down Mill Hill and its the red car on your right, not the first one, the third one",
     (3, "right")),
])
def test_a_count_in_words_is_an_ordinal(text: str, count: tuple[int, str | None]) -> None:
    """Before: "Nth one in from", a "counting from the SIDE" said before the count and "not the
    first one, the Nth one" gave no ordinal (or one with no side)."""
    assert count in _counts(text), _counts(text)


def test_the_place_a_count_runs_from_is_an_anchor() -> None:
    """Before: "counting from the chapel end" / "third house along from the church" left the
    chapel and the church out of the anchors."""
    anchors = flat_anchors("The fourth house along Elm Row counting from the chapel end")
    assert ("chapel", "near") in anchors, anchors
    anchors = flat_anchors("the third house along from the church on Elm Road")
    assert ("church", "near") in anchors, anchors
    # Guard: a ruled-out count gives no ordinal of its own
    assert (1, "right") not in _counts("its the red car on your right, not the first one, the "
                                       "third one")


def test_a_bench_by_the_target_is_context() -> None:
    """Before: "next to a bench" made the bench an anchor (every gold set reads a bench as
    context, as it does bins and containers)."""
    p = parse_instruction("The oak at the corner of Elm Road and Mill Lane, next to a bench")
    assert all(a.phrase != "bench" for a in p.anchors), p.anchors
    assert "bench" in p.context, p.context
    # Guard: a bench sought is still the target, with its anchors
    p = parse_instruction("The bench next to the old church in the square")
    assert p.target.endswith("bench") and any(a.phrase == "old church" for a in p.anchors)


@pytest.mark.parametrize(("text", "expected"), [
    # an area's compass end holds the court: inside it, on that side (`compass_ends`)
    ("Tennis court at the northern end of the playing fields behind the school",
     ("playing fields", "inside")),
    ("the house at the southern end of Elm Road", ("Elm Road", "at_end_of")),
])
def test_a_compass_adjective_before_a_part_is_its_direction(
        text: str, expected: tuple[str, str]) -> None:
    """Before: "the northern end of X" lost X (or read it near)."""
    assert expected in flat_anchors(text), flat_anchors(text)


def test_a_bus_depot_is_a_place_not_a_bus() -> None:
    """Before: "the bus depot gates" read a bus (context) and no place."""
    anchors = flat_anchors("White van parked facing the bus depot gates on Elm Road")
    assert ("bus depot", "facing") in anchors, anchors


def test_a_street_set_off_at_the_end_is_the_targets() -> None:
    """Before: "..., Tockwith Street" at the end was read near, not along."""
    anchors = flat_anchors("Black car parked between the Boots and the Oxfam, Elm Street")
    assert ("Elm Street", "along") in anchors, anchors


def test_one_side_and_the_other_is_between() -> None:
    """Before: "with A on one side of it and B on the other" read A and B near."""
    anchors = flat_anchors("Black car with the Boots on one side of it and the Oxfam on the "
                           "other")
    assert ("Boots", "between") in anchors and ("Oxfam", "between") in anchors, anchors


def test_turn_into_a_road_is_a_route_not_the_target() -> None:
    """Before: "Turn into X and take the footpath ..." sought the road X (a name opening the
    description), "into" being no relation."""
    p = parse_instruction("Turn into Eske Close and take the narrow footpath at the far end")
    assert p.target.endswith("footpath"), p.target
    assert ("Eske Close", "along") in [(a.phrase, a.relation) for a in p.anchors], p.anchors
    assert ("car park", "inside") in flat_anchors("the red car that drove into the car park")


@pytest.mark.parametrize("text", [
    "the little footpath at the end of Eske Close, it goes through to the park",
    "the alley off Mill Lane that leads to the park",
])
def test_where_a_way_comes_out_is_next_to_it(text: str) -> None:
    """Before: "it goes through to the park", "that leads to the park" left the park out."""
    assert ("park", "next_to") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize("text", [
    "You'll see two vans outside the Boots on Elm Street, its the white one not the one by the "
    "gate",
    "There are two vans outside the bakery, not the red one, the white one",
])
def test_a_member_ruled_out_is_no_second_pick(text: str) -> None:
    """Before: "not the one by the gate" counted as a second pick, so both vans were sought."""
    p = parse_instruction(text)
    assert (p.count, p.attributes.get("colour")) == (1, "white"), (p.count, p.attributes)


@pytest.mark.parametrize("text", [
    "The red car outside the Boots, Elm Road",
    "The red car outside the post office, Elm Road, the small one",
])
def test_a_street_written_as_an_address_after_a_place_is_kept(text: str) -> None:
    """Before: the street after "the Boots," was dropped (read as the place's alias)."""
    assert ("Elm Road", "along") in flat_anchors(text), flat_anchors(text)


@pytest.mark.parametrize(("text", "n"), [
    ("the third cottage along Elm Row", 3),
    ("the fourth bungalow down Elm Road on the left", 4),
])
def test_a_count_of_any_noun_along_a_way_is_an_ordinal(text: str, n: int) -> None:
    """Before: only the unit words ("house", "car") counted along a way; "cottage" gave none."""
    assert (n, None) in _counts(text), _counts(text)


@pytest.mark.parametrize("text", [
    "Go down Elm Road and turn left onto Mill Lane. The red van is parked on that road.",
    "Come down Elm Road from the church and turn off into Mill Lane. The little car park is on "
    "that street.",
])
def test_the_road_a_way_turns_into_is_the_one_said_again(text: str) -> None:
    """Before: "that road" / "that street" stayed a generic road (and "Come down X" opened no
    way), so the road turned into was lost."""
    assert ("Mill Lane", "along") in flat_anchors(text), flat_anchors(text)
