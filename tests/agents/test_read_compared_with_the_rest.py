"""Heldout35 classes (issue 11): a comparison that picks the target from its group.

- Against the rest said as "anything else" / "any other" ("taller than anything else on X",
  "longer than any other van in the yard"): the group's extreme, as "taller than all the others"
  is. Read before, "anything else" was no rest of a group, so no superlative was read.
- Against a neighbour vehicle of a kind the vocabulary lacked ("bigger than the scooter parked
  next to it", a tractor, a moped): the pair's extreme, as "bigger than the van beside it" is.
  Read before, the scooter was no vehicle, so nothing was compared.
Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret

AGAINST_THE_REST = (
    ("Three storeys and taller than anything else on Mill Street: the office block opposite "
     "Tarn Hall", "tallest"),
    ("The grey van behind Tarn Hall, longer than any other van in the yard", "longest"),
    ("The cottage on Lark Lane, smaller than everything else along it", "smallest"),
)


@pytest.mark.parametrize(("text", "kind"), AGAINST_THE_REST)
def test_a_comparison_with_anything_else_is_the_groups_extreme(text: str, kind: str) -> None:
    interp, _ = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == kind, interp


NEIGHBOURS = (
    ("A red motorbike, bigger than the scooter parked next to it, outside Dunmore Library",
     "largest"),
    ("The blue tractor, smaller than the tractor beside it, in the yard of Coldby Farm",
     "smallest"),
    ("A silver moped parked behind Ashby Hall, smaller than the scooter next to it",
     "smallest"),
)


@pytest.mark.parametrize(("text", "kind"), NEIGHBOURS)
def test_a_vehicle_compared_with_its_neighbour_is_the_pairs_extreme(text: str,
                                                                    kind: str) -> None:
    interp, _ = interpret(text)
    assert interp.target_class == "vehicle", interp
    assert interp.superlative is not None and interp.superlative.kind == kind, interp
    assert all(a.cls != "vehicle" for a in interp.anchors), interp.anchors
