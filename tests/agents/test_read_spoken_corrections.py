"""Corrections in speech written down with no commas (issue 11, held-out set 31): "the white one
sorry the cream one by X" (a lone "sorry" takes back; the correction ends with its noun and the
sentence goes on), and a colour said again with no noun ("with the green roof no actually more
like blue behind X"): the later value replaces the withdrawn one, which leaves no trace.
Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "colour"), [
    ("the van is the white one sorry the cream one by the gate of Ormsby Timber Yard", "beige"),
    ("its the blue car sorry the black car by the gate of Ormsby Timber Yard", "black"),
])
def test_a_lone_sorry_with_no_commas_corrects_and_the_sentence_goes_on(text: str,
                                                                    colour: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("colour") == colour, i
    assert [a.phrase for a in i.anchors] == ["Ormsby Timber Yard"], i


@pytest.mark.parametrize(("text", "roof"), [
    ("the shed with the green roof no actually more like blue behind Ormsby Timber Yard", "blue"),
    ("the shed with the green roof, sorry, dark red, behind Ormsby Timber Yard", "dark red"),
])
def test_a_colour_said_again_alone_replaces_the_withdrawn_one(text: str, roof: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "building" and i.attributes.get("roof_colour") == roof, i
    assert [a.phrase for a in i.anchors] == ["Ormsby Timber Yard"], i


@pytest.mark.parametrize(("text", "colour"), [
    ("the red van I mean the white van by the gate of Ormsby Timber Yard", "white"),
    ("a green hatchback, I mean a black one, by the gate of Ormsby Timber Yard", "black"),
])
def test_a_lone_i_mean_before_another_value_corrects(text: str, colour: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("colour") == colour, i
    assert [a.phrase for a in i.anchors] == ["Ormsby Timber Yard"], i


def test_i_mean_with_the_same_value_restates() -> None:
    i, _p = interpret("the grey car, I mean the grey one next to the gate of Ormsby Timber Yard")
    assert i.attributes.get("colour") == "gray", i
    assert [a.phrase for a in i.anchors] == ["Ormsby Timber Yard"], i
