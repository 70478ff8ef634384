"""A describing word before a name and a class noun ("the bronze Tarvo statue", "the famous
Tarvo statue", "the old Dunmore Chapel") describes the object, it is no lower-case first word of
its name: the name is "Tarvo", as in "the Tarvo statue". Before, any lower-case word outside
the vocabulary was taken into the name on its left ("bronze Tarvo"), which the map names no
object. A lower-case name word stays ("the house on gonville Place Road"). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("word", ["bronze", "famous", "old", "new", "marble", "well-known",
                                  "historic"])
def test_a_describing_word_is_no_part_of_the_name(word: str) -> None:
    i, _ = interpret(f"the {word} Tarvo statue by the station")
    assert i.target_subtype == "statue" and i.target_name == "Tarvo", i


def test_an_anchor_keeps_its_name_without_the_describing_word() -> None:
    i, _ = interpret("the bench outside the old Dunmore Chapel")
    assert "Dunmore Chapel" in [a.phrase for a in i.anchors], i.anchors


def test_a_lower_case_name_word_stays_in_the_name() -> None:
    i, _ = interpret("the house on gonville Place Road")
    assert "gonville Place Road" in [a.phrase for a in i.anchors], i.anchors
