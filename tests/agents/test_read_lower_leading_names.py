"""Names led by a class word of another language, read where no capital marks them (issue 11,
monaco-unseen-v8 001 and 004). Before: a relation word outside the vocabulary ("beside",
"alongside", "beneath") was taken as the name's word ("the plaza beside the church" sought a
church and named it "plaza beside"); a French square named after a person in lower case
("square odile marchetti") was no name, and a street named after a date ("avenue du 14
juillet") was cut at its number, leaving a bare "avenue". Invented sentences."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("text", "cls", "anchor"), [
    ("the plaza beside the church", "plaza", ("church", "next_to")),
    ("Find the plaza alongside the chapel.", "plaza", ("chapel", "near")),
    ("a piazza beneath the tower", "plaza", ("tower", "under")),
])
def test_a_relation_word_ends_a_lower_case_leading_name(
        text: str, cls: str, anchor: tuple[str, str]) -> None:
    reading, _ = interpret(text, seed=0)
    assert reading.target_class == cls
    assert reading.target_name is None
    assert [(a[0].lower(), a[1]) for a in flat_anchors(text)] == [anchor]


@pytest.mark.parametrize(("text", "name", "street"), [
    ("square odile marchetti on avenue du 14 juillet", "square odile marchetti",
     "avenue du 14 juillet"),
    ("square bernard lacombe, rue du 8 mai", "square bernard lacombe", "rue du 8 mai"),
])
def test_a_lower_case_square_and_a_dated_street_are_names(
        text: str, name: str, street: str) -> None:
    reading, _ = interpret(text, seed=0)
    assert (reading.target_name or "").lower() == name
    assert street in [a[0].lower() for a in flat_anchors(text)]


def test_an_english_square_is_still_no_name() -> None:
    reading, _ = interpret("the square stone fountain near the church", seed=0)
    assert reading.target_name is None
