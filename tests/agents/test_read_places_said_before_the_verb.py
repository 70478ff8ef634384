"""A place said before the verb (issue 11, blind london-unseen-v15 014), on invented sentences:
"Between A and B is a little garden, about 15 by 12 metres": the locating opener ends at its own
verb, so the sought object is the noun after "is a", though a comma follows it with what is said
of that object; an adverb of place that opens the sentence ("Somewhere between ...") is no name.
"""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "Between Quillon Street and the Marrowby Walk is a little garden, about 180 m2.",
    "Near Quillon Street is a little garden, roughly 180 square metres.",
    "Somewhere between Quillon Street and Marrowby Walk is a little garden, about 180 m2 "
    "-- I think.",
])
def test_place_first_then_verb_then_the_sought_object(text: str) -> None:
    it, _parse = interpret(text)
    assert (it.target_class, it.target_subtype) == ("park", "garden")
    assert it.attributes.get("area") == "126..234"
    assert "Quillon Street" in [a.phrase for a in it.anchors]


def test_an_opening_adverb_of_place_is_no_name() -> None:
    it, _parse = interpret("Somewhere near Quillon Street is a little garden.")
    assert it.target_class == "park"
    assert it.target_name is None
    assert [a.phrase for a in it.anchors] == ["Quillon Street"]
