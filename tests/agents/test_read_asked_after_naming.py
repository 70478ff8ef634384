"""A named object introduced first ("Harbour Light is a statue in Mill Park"), then a question or
request about another object that "it" places ("-- which bench stands nearest it?", ". Find the
tree closest to it."): the bench or tree is sought, the superlative over the named object, which
the introduction's class noun gives its class; the place it is said to be in stays an anchor.
helsinki-unseen-v10 014's class (issue 11): the named artwork was read as the target and committed
to, its nearest tree never a candidate. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.asked_after_naming import asked_after_naming


@pytest.mark.parametrize("text, target, name, cls", [
    ("Harbour Light is a statue in Mill Park -- which bench stands nearest it?", "bench",
     "Harbour Light", "poi"),
    ("Tuulen laulu is an artwork in Mill Park. Which tree is closest to it?", "tree",
     "Tuulen laulu", "poi"),
    ("The Drum is a sculpture on Quill Lane; find the tree nearest to it.", "tree", "Drum",
     "poi"),
    ("Kestrel House is an office building \u2014 which tree stands nearest it?", "tree",
     "Kestrel House", "building"),
])
def test_what_is_asked_about_the_named_one_is_sought(text: str, target: str, name: str,
                                                     cls: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target == target or interp.target.endswith(target), interp.target
    assert interp.target_name is None, interp.target_name
    assert interp.superlative is not None and interp.superlative.kind == "closest_to"
    picked = interp.anchors[interp.superlative.anchor]
    assert picked.phrase == name and picked.named and picked.cls == cls, picked


def test_the_place_the_named_one_is_in_stays_an_anchor() -> None:
    interp, _parse = interpret("Harbour Light is a statue in Mill Park -- which bench stands "
                               "nearest it?")
    assert any(a.phrase == "Mill Park" and a.relation == "inside" for a in interp.anchors)


@pytest.mark.parametrize("text", [
    "There is a statue in Mill Park -- which bench is closest to it?",  # no name introduced
    "It is a statue in Mill Park -- which bench is closest to it?",
    "Harbour Light is a statue in Mill Park -- which side of it faces the pond?",  # its own part
    "Harbour Light is a statue in Mill Park -- which bench is it?",  # asks what it is
    "Harbour Light is a statue in Mill Park. The bench next to it.",  # no question
    "Harbour Light is a statue in Mill Park, near the bench closest to it.",
])
def test_other_introductions_are_left_alone(text: str) -> None:
    assert asked_after_naming(text) == text
