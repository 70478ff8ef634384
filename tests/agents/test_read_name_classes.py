"""Reading classes found by a blind held-out set (issue 11, read4): the class of a name is its
last word's ("... Football Ground", "... Lane Pool"), a negated look-alike is never the target,
"&" and dedications keep a name whole, abbreviated street heads ("St.", "Pl.") before "and" or a
relation. Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "cls"), [
    ("The Ashby Cricket Ground, between the library and the river.", "pitch"),
    ("Hartwell Recreation Ground is behind the school.", "pitch"),
    ("The Merton Football Ground next to Hill Road.", "pitch"),
])
def test_a_leading_name_takes_its_class_from_its_last_word(text: str, cls: str) -> None:
    assert parse_instruction(text).target_class == cls


def test_a_name_ending_in_an_object_noun_is_that_object() -> None:
    p = parse_instruction("Of the tall towers, find the one nearest to the Kiln Lane Pool.")
    pool = next(a for a in p.anchors if "Pool" in a.phrase)
    assert pool.head_class == "swimming_pool"
    assert p.superlative is not None and p.superlative[0] == "closest_to"


@pytest.mark.parametrize(("text", "cls"), [
    ("Not the school itself, the car park next to it.", "parking"),
    ("Not the chapel but the small garden beside it.", "park"),
    ("It is not a house, it is a garage behind the pub.", "building"),
])
def test_a_negated_first_noun_is_not_the_target(text: str, cls: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == cls
    assert p.target is not None and "school" not in p.target and "house" not in p.target


def test_the_negated_look_alike_still_locates() -> None:
    p = parse_instruction("Not the school itself, the car park next to it.")
    assert [(a.head_class, a.relation) for a in p.anchors] == [("school", "next_to")]


@pytest.mark.parametrize(("text", "name"), [
    ("A car parked outside the Swan & Anchor pub.", "Swan & Anchor"),
    ("The garden beside the church of St. Luke and St. Bride.", "St. Luke and St. Bride"),
])
def test_names_with_and_stay_whole(text: str, name: str) -> None:
    phrases = [a.phrase for a in parse_instruction(text).anchors]
    assert any(name in ph for ph in phrases), phrases


@pytest.mark.parametrize("text", [
    "A car at the corner of Elm Road and Mill Lane.",
    "A house between Tesco and Boots.",
])
def test_two_names_at_and_stay_two(text: str) -> None:
    p = parse_instruction(text)
    names = [a.phrase for a in p.anchors] + [a.second.phrase for a in p.anchors if a.second]
    assert len(names) == 2 and not any(" and " in n for n in names), names


def test_abbreviated_street_before_and_is_a_road_and_keeps_the_second() -> None:
    p = parse_instruction("A van at the corner of Fulton St. and Argyle Terrace.")
    a = p.anchors[0]
    assert a.head_class == "road" and a.relation == "at_corner_of"
    assert a.second is not None and a.second.phrase == "Argyle Terrace"


def test_abbreviated_place_is_a_street() -> None:
    p = parse_instruction("A shop on Corn Market Pl. near the bank.")
    street = next(a for a in p.anchors if "Pl" in a.phrase)
    assert street.head_class == "road" and street.relation == "along"


@pytest.mark.parametrize(("text", "cls"), [
    ("Tennis courts. Pick the one nearest to the Oak Road car park.", "pitch"),
    ("Swimming pool next to the school.", "swimming_pool"),
])
def test_a_capitalised_generic_compound_opening_a_sentence_is_no_name(text: str,
                                                                      cls: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == cls
    named = [a.phrase for a in p.anchors if a.named]
    assert all(ph.endswith("Road") for ph in named), named


def test_a_sentence_first_street_name_stays_a_name() -> None:
    p = parse_instruction("Church Lane, a red car parked near the school.")
    assert any(a.phrase == "Church Lane" for a in p.anchors)


@pytest.mark.parametrize("text", [
    "Tennis courts. There are four of them; pick the one nearest to Oak Road.",
    "Three sheds near Mill Road; I mean the one closest to the pub.",
])
def test_a_picking_clause_after_a_semicolon_reads_the_superlative(text: str) -> None:
    p = parse_instruction(text)
    assert p.superlative is not None and p.superlative[0] == "closest_to"
    assert p.count == 1
