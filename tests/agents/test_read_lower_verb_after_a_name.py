"""A lower-case verb of going after a name ("From the gate of Ashgrove Park walk straight on",
"From Tolvan Square drive north") is the instruction's verb, not a word of the name: a road
head in lower case goes on a name ("Holford drive") only where no word of the way gone follows
it (issue 11). Before, "Ashgrove Park walk" was read as one street-like name. Invented
sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "name"), [
    ("From the gate of Ashgrove Park walk straight on past the fountain to the big tree",
     "Ashgrove Park"),
    ("From Tolvan Square walk along the canal to the red car", "Tolvan Square"),
    ("From Pellow Green drive north and find the white van", "Pellow Green"),
])
def test_a_verb_of_going_after_a_name_ends_it(text: str, name: str) -> None:
    phrases = [a.phrase for a in parse_instruction(text).anchors]
    assert name in phrases, phrases


@pytest.mark.parametrize("text", [
    "The red car parked on Penrose drive",
    "A black car by the kerb. There is Penrose drive to the left.",
    "The white van on Penrose drive on the right",
])
def test_a_lower_case_road_head_still_goes_on_a_name(text: str) -> None:
    """"the car on Penrose drive", "There is Penrose drive to the left": a street written in
    lower case stays one name."""
    phrases = [a.phrase for a in parse_instruction(text).anchors]
    assert "Penrose drive" in phrases, phrases
