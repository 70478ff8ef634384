"""Heldout35 classes (issue 11): a look-alike or a group ruled out before the one meant.

- "Neither of the blue vans by the gate; it's the green one ...", "None of the ...": the group
  is ruled out as "Not the blue vans ..." is. Read before, "Neither" was taken for a name (an
  anchor) and the ruled-out group's colour for the target's.
- "..., not the small grey-blue one by the road": a ruled-out look-alike described by several
  words still places itself, not the target. Read before, the words ran past the reach back to
  "not", so the road became the target's anchor.
Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret

GROUPS = (
    ("Neither of the blue tractors by the gate; it's the green one parked between the two "
     "sheds at Coldby Farm", "green", "Coldby Farm"),
    ("None of the white vans outside Elm Lodge; it's the red one behind the shop", "red",
     "shop"),
)


@pytest.mark.parametrize(("text", "colour", "anchor"), GROUPS)
def test_a_group_ruled_out_by_neither_or_none_is_no_target(text: str, colour: str,
                                                           anchor: str) -> None:
    interp, _ = interpret(text)
    assert interp.target_class == "vehicle", interp
    assert interp.attributes.get("colour") == colour, interp.attributes
    phrases = [a.phrase for a in interp.anchors]
    assert anchor in phrases, phrases
    assert not any(p in ("Neither", "None", "Elm Lodge") for p in phrases), phrases


LOOKALIKES = (
    ("The pond in Ashgrove Park that looks green, not the small grey-blue one by the road",
     "road"),
    ("The red car outside Tesco, not the little dark blue one behind the bus shelter",
     "bus shelter"),
)


@pytest.mark.parametrize(("text", "ruled_out"), LOOKALIKES)
def test_a_long_described_lookalike_places_only_itself(text: str, ruled_out: str) -> None:
    interp, _ = interpret(text)
    assert all(ruled_out not in a.phrase for a in interp.anchors), interp.anchors
