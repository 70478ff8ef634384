"""The target's way in and requests whose preposition is the verb's (issue 11, reading set 8):
"The main gate is on X", "you drive into it from X", "check on my car ...". Invented sentences,
one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_the_place_of_the_targets_way_in_locates_it() -> None:
    got = flat_anchors("The depot with the blue roof behind the station. The front entrance is "
                       "on Mill Lane.")
    assert ("Mill Lane", "along") in got, got
    got = flat_anchors("A walled garden beside the hall. Its gate faces Church Street.")
    assert ("Church Street", "facing") in got, got


def test_the_road_one_comes_into_the_target_from_locates_it() -> None:
    got = flat_anchors("A gravel car park behind the pub. You turn into it from Station Road.")
    assert ("Station Road", "near") in got, got
    got = flat_anchors("The small car park behind the mill. We drive into the car park off "
                       "Quarry Lane.")
    assert ("Quarry Lane", "along") in got, got
    # Guard: coming from a road to somewhere else says nothing of the target
    got = flat_anchors("A gravel car park behind the pub. The buses come from Station Road.")
    assert ("Station Road", "near") not in got, got


def test_a_request_whose_preposition_is_the_verbs_seeks_its_object() -> None:
    p = parse_instruction("please check on my blue van outside the Plough, behind a lorry")
    assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "blue"), p
    p = parse_instruction("zoom in on the white car next to the bins")
    assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "white"), p


def test_requests_asked_of_you_or_kept_an_eye_on_seek_their_object() -> None:
    for text in ("can you check on my white van in the car park of the Crown",
                 "keep an eye on my white van outside the Plough"):
        p = parse_instruction(text)
        assert (p.target_class, p.attributes.get("colour")) == ("vehicle", "white"), (text, p)
