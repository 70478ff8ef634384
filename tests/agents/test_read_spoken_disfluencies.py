"""Transcribed spoken instructions (issue 11): fillers ("uh", "um"), restarts ("the, the
bakery"), a hedging "like", spoken openers and acknowledgements ("okay so", "Hi, yes,",
"Roger,"), a radio call sign ("Depot, this is Drone four,") and radio talk ("get eyes on X").
None of them is an object of the map. Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction
from worlds_flow.agents.reading.speech import fluent


def test_a_filler_inside_a_name_phrase_is_not_part_of_the_name() -> None:
    anchors = anchors_of("the blue van is parked on um Harbour Lane near the bakery")
    assert ("Harbour Lane", "along", "road") in anchors, anchors


@pytest.mark.parametrize("text", [
    "the red car, it's behind the, the bakery, on, on Mill Lane",
    "the red car, it's, it's behind the, uh, the bakery on Mill Lane",
])
def test_a_restart_keeps_the_phrase_it_restarts(text: str) -> None:
    anchors = anchors_of(text)
    assert [(p, r) for p, r, _c in anchors] == [("bakery", "behind"), ("Mill Lane", "along")], \
        anchors


def test_a_corner_whose_and_is_restarted_keeps_both_roads() -> None:
    p = parse_instruction("the chapel on the corner of Ash Road and, uh, and Birch, near the pub")
    assert p.anchors[0].relation == "at_corner_of" and p.anchors[0].second is not None, p.anchors
    assert p.anchors[0].second.phrase == "Birch", p.anchors


@pytest.mark.parametrize("text", [
    "Hi, yes, so there's a grey van behind the library",
    "Roger, uh, target is a grey van behind the library",
])
def test_spoken_openers_are_no_anchors(text: str) -> None:
    p = parse_instruction(text)
    assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "gray"), p
    assert [(a.phrase, a.relation) for a in p.anchors] == [("library", "behind")], p.anchors


def test_a_radio_call_sign_names_neither_target_nor_anchor() -> None:
    p = parse_instruction("Depot, this is Drone four, we're looking for a, uh, red pickup next "
                          "to the barn")
    assert p.target_class == "vehicle" and p.attributes.get("colour") == "red", p
    assert [a.phrase for a in p.anchors] == ["barn"], p.anchors


def test_a_hedging_like_does_not_cut_the_relation_off() -> None:
    anchors = anchors_of("the pool in the back yard of like the third house on Oak Lane")
    assert [(r, c) for _p, r, c in anchors] == [("behind", "building"), ("along", "road")], \
        anchors


def test_a_comparing_like_stays() -> None:
    assert fluent("a grey car that looks like a Volvo") == "a grey car that looks like a Volvo"


def test_a_name_said_twice_is_no_restart() -> None:
    assert fluent("the pool in Walla Walla") == "the pool in Walla Walla"


def test_radio_eyes_on_asks_for_its_object() -> None:
    p = parse_instruction("we need eyes on the green pickup, it's next to the barn")
    assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "green"), p
    assert [a.phrase for a in p.anchors] == ["barn"], p.anchors


@pytest.mark.parametrize("text", ["Copy shop next to the bank", "Well kept garden near the church"])
def test_a_word_of_the_description_that_could_open_speech_stays(text: str) -> None:
    assert fluent(text) == text


def test_copy_that_is_an_acknowledgement() -> None:
    assert fluent("Copy that, the red van near the pub") == "the red van near the pub"
