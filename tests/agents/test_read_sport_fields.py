"""Reading leftovers of the vancouver-unseen-v10 round (issue 11): a bare 'field' is open grass
(a farm's field, a meadow) unless the description says sport: a sport word anywhere ('the field
where the soccer goals are', 'the ball field'), or the field lies inside a park or a named
ground ('the field in X Park', 'the field at Y Fields'), where a field is a pitch (as the golds
read 'the playing fields', 'the football field', 'Morwick Playing Field'). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "the ball field next to Ridgeway School",
    "the field in Harlow Park where the soccer goals are",
    "the big field by the cricket pavilion",
    "the field inside Larkmoor Park, about a hectare",
    "the field in Ketley Park - Ashfield Fields, roughly 2 hectares",
    "the fields at Orrin Fields where the league games are played",
])
def test_a_field_said_with_sport_or_inside_a_park_is_a_pitch(text: str) -> None:
    interp, _p = interpret(text)
    assert interp.target_class == "pitch", interp
    assert interp.target_subtype is None, interp  # (the words name no sport)


@pytest.mark.parametrize("text", [
    "the field behind Pellowtree Farm",
    "A big grass field between Quillon Street and the canal",
    "a grassy field with some football goals at one end",
    "the field next to Larkmoor Park",
    "the muddy field past the barn on Tamar Lane",
])
def test_a_field_with_no_sport_said_stays_grass(text: str) -> None:
    interp, _p = interpret(text)
    assert interp.target_class == "grass", interp
