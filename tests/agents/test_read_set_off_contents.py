"""A place said first, then what is sought in it set off by a dash or a colon ("the little
square off Elm Row -- the lamp post in it nearest Quill Lane"): the lamp post is sought, inside
the square, the superlative over Quill Lane. london-unseen-v16 017's class (issue 11): the park
was read as the target and its tree committed to never was a candidate. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.set_off_contents import contents_set_off


@pytest.mark.parametrize("text, head, place", [
    ("the little square off Elm Row -- the bench in it nearest Quill Lane", "bench", "square"),
    ("The walled garden behind Tarn House: the tree in it closest to Quill Lane.", "tree",
     "garden"),
    ("the courtyard at 4 Quill Lane \u2014 a bench inside it, nearest Elm Row", "bench",
     "courtyard"),
])
def test_what_is_sought_in_a_place_set_off_before_it(text: str, head: str, place: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target == head or interp.target.endswith(head), interp.target
    inside = [a for a in interp.anchors if a.relation == "inside"]
    assert inside and inside[0].phrase.endswith(place), interp.anchors
    assert interp.superlative is not None and interp.superlative.kind == "closest_to"
    picked = interp.anchors[interp.superlative.anchor]
    assert picked.phrase in ("Quill Lane", "Elm Row"), picked


@pytest.mark.parametrize("text", [
    "the garden beside it -- Praca Tolmar",  # a name set off, no contents
    "the house on Elm Row -- the one with a pond in it",  # "it" is the one's
    "The garden on Elm Row. The pond in it is round.",  # a second sentence describes a part
])
def test_other_dashes_and_sentences_are_left_alone(text: str) -> None:
    assert contents_set_off(text) == text
