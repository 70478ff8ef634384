"""A place's name heading a description before a colon (issue 11: "Elm Green: the car ..."):
two or more capitalised words, one of them no word of the reading's vocabulary, are a name,
not a form field's label ("Subject Vehicle:", "Target street:"), and the object described after
the colon is at that place, as after "In X, ..." (a park before a colon already was).
Invented sentences."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "name", "relation", "cls"), [
    ("Tolly Green: the car parked by the gate", "Tolly Green", "near", "vehicle"),
    ("Harlow Street: the red car outside number 12", "Harlow Street", "along", "vehicle"),
    ("Brindle Street: the bench near the bus stop", "Brindle Street", "along", "amenity"),
    ("Mossop Yard: the blue van next to the skip", "Mossop Yard", "near", "vehicle"),
])
def test_a_name_before_a_colon_is_where_the_object_is(text: str, name: str, relation: str,
                                                      cls: str) -> None:
    """Before: the heading read as a form label ("Street:", "Drop-off:"), so the place was
    lost and only the object after the colon was read."""
    p = parse_instruction(text)
    assert p.target_class == cls, p
    assert (name, relation) in flat_anchors(text), flat_anchors(text)
    assert p.target_name is None, p


@pytest.mark.parametrize("text", ["Subject Vehicle: the grey van parked on Oak Road",
                                  "Target street: Oak Road, the grey van by the post office",
                                  "Drop-off Point: the grey van on Oak Road",
                                  "Car Park: the multi-storey one by Oak Road"])
def test_a_label_of_known_words_stays_a_label(text: str) -> None:
    """A heading of the vocabulary's own words names a field, no place (as before)."""
    phrases = [ph for ph, _r in flat_anchors(text)]
    head = text.split(":")[0]
    assert head not in phrases and not any(ph.startswith(head.split()[0]) for ph in phrases), \
        phrases


@pytest.mark.parametrize(("text", "name", "places"), [
    ("In Morvan, near the Stade Louvel: Jardin des Cerisiers, the cherry garden",
     "Jardin des Cerisiers", ["Morvan", "Stade Louvel"]),
    ("In Tolly, by the town hall: Kessler Gardens, the rose garden", "Kessler Gardens",
     ["Tolly", "town hall"]),
])
def test_a_name_after_a_heading_of_places_is_the_targets_own(
        text: str, name: str, places: list[str]) -> None:
    """Before (issue 11, monaco-unseen-v8 003): a heading of two places joined by a comma ("In
    X, near Y:") ended at the comma after the name, so the apposition after the name was
    sought and the name became one more anchor."""
    p = parse_instruction(text)
    assert p.target_name == name, p
    assert p.target_class == "park", p
    assert [a for a, _r in flat_anchors(text) if a != name] == places, flat_anchors(text)
