"""Reading classes of issue 11 (heldout30 #22, a lower-case second-person walk that lost its
sought object's size). Invented sentences, one rule per test:

- "in the main gate of X": a way in lies on its place's edge, so X is the relation's object (as
  with "the entrance of X"), never the sought object;
- "past the tennis courts and the playground": each place joined by "and" to a relation's object
  is an object of it too, never the sought object.
"""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize("text", [
    "you go in the main gate of the park and its the big open lawn on your left",
    "You come in by the side gate of the cemetery and it's the small green shed on your right.",
    "you walk in the back gates of the school and its the little grey hut behind the hall",
])
def test_the_place_of_a_gate_is_the_relations_object(text: str) -> None:
    p = parse_instruction(text)
    assert p.target_class in ("grass", "building"), (p.target, p.target_class)
    assert p.target not in ("park", "cemetery", "school")
    assert p.attributes.get("size") in ("large", "small")


@pytest.mark.parametrize(("text", "passed"), [
    ("you walk round past the bowling green and the pond and its the big lawn on your left",
     "pond"),
    ("Follow the lane past the church and the school and it's the small red barn on the right.",
     "school"),
])
def test_places_joined_to_a_passed_place_are_passed_too(text: str, passed: str) -> None:
    p = parse_instruction(text)
    assert p.target_class in ("grass", "building"), (p.target, p.target_class)
    assert passed not in p.target
    assert p.attributes.get("size") in ("large", "small")
