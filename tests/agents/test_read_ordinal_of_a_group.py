"""An ordinal of a group said after it (issue 11, held-out set 29): "the second of the four
houses on X, counting from the pub end" counts houses (the group's noun after "of the" and
its number, past the words said of the group: "the third of the six parked vans") and runs from
the pub, which is an anchor. Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def _ordinals(text: str) -> list[tuple[int, str | None, str | None]]:
    return [(o.n, o.unit, o.side) for o in parse_instruction(text).ordinals]


def test_an_ordinal_of_the_group_after_it_counts_the_groups_noun() -> None:
    text = "the second of the four houses on Rudd Lane, counting from the pub end"
    assert _ordinals(text) == [(2, "house", None)], _ordinals(text)
    assert ("pub", "near") in flat_anchors(text), flat_anchors(text)
    text = "the third of the six parked vans outside Hobb's Dairy, counting from the left"
    assert _ordinals(text) == [(3, "car", "left")], _ordinals(text)
    # the number without "the" was read before and still is
    assert _ordinals("the first of three spots on the left") == [(1, "spot", "left")]
