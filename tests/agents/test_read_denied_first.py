"""Blind porto-unseen-v7 005 (issue 11): "It isn't the garden on X I want -- it's the little
playground inside it": the denied object is no target; the one meant is, placed against the
denied one by its "it". A look-alike's "one" ("Not the white car, the silver one next to it")
stays as the reader reads it. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret

DENIED = (
    ("It isn't the shed by the gate I want -- it's the greenhouse behind it.", "greenhouse",
     "shed", "behind"),
    ("Not the pond in Alder Park but the small playground next to it.", "small playground",
     "pond", "next_to"),
    ("It's not the chapel on Mill Lane, it's the garden inside it.", "garden", "chapel",
     "inside"),
)


@pytest.mark.parametrize(("text", "target", "denied", "relation"), DENIED)
def test_the_one_meant_is_the_target_set_against_the_denied_one(
        text: str, target: str, denied: str, relation: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target == target, interp
    said = {a.phrase: a.relation for a in interp.anchors}
    assert said.get(denied) == relation, interp.anchors


def test_a_look_alike_denied_keeps_its_reading() -> None:
    interp, _parse = interpret("Not the white car, the silver one next to it, parked on Canal "
                               "Street.")
    assert interp.target_class == "vehicle"
    assert interp.attributes.get("colour") == "silver", interp
