"""Questions that name the sought object's class (issue 11, held-out set 7): "Which road are we
looking for? The narrow lane ..." (the answer names the object), "Which of the Xs along Y is the
Z?" (the Xs are the candidate set, Z is sought), and a lane as a road unless it is a part ("the
third lane of the car park"). Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_which_question_is_answered_by_the_next_sentence() -> None:
    p = parse_instruction("Which building do we want? The small white chapel behind the mill.")
    assert (p.target_class, p.attributes.get("size")) == ("place_of_worship", "small"), p.target
    assert [a.phrase for a in p.anchors] == ["mill"], p.anchors
    # Guard: with no answer after it, the question's class stays the target
    assert parse_instruction("Which pond is closest to the school?").target_class == "water"


def test_which_of_a_group_is_the_object_after_the_verb() -> None:
    p = parse_instruction("Which of the shops on Mill Road is the bakery?")
    assert (p.target_class, p.target_subtype) == ("shop", "bakery"), p.target
    assert p.count == 1


def test_a_lane_is_a_road_unless_it_is_a_part() -> None:
    p = parse_instruction("The narrow lane that runs behind the school, past the farm.")
    assert (p.target_class, p.attributes.get("size")) == ("road", "narrow"), p.target
    anchors = anchors_of("The red car in the third lane of the car park.")
    assert all("lane" not in a for a, _r, _c in anchors), anchors
