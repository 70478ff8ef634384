"""A pair said first, the member meant told apart after it (issue 11, held-out set 33): "The red
car and the blue car next to it outside X, I mean the blue one", "A white van and a black taxi by
X, it's the taxi I mean, not the van": the member meant is the target, its colour and kind
its own, the other member context. Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "attrs", "anchor"), [
    ("The red car and the blue car next to it outside Pellow Bakery, I mean the blue one",
     {"colour": "blue"}, "Pellow Bakery"),
    ("A silver van and a green pickup side by side behind the Corran Inn, it's the pickup I "
     "mean, not the van", {"colour": "green", "vehicle_type": "truck"}, "Corran Inn"),
    ("A yellow lorry and a white bus by the chapel on Mossel Road, we want the bus",
     {"colour": "white", "vehicle_type": "bus"}, "chapel"),
])
def test_the_member_meant_is_the_target(text: str, attrs: dict[str, str], anchor: str) -> None:
    """Before: the first member said stayed the target, with its colour and kind."""
    p = parse_instruction(text)
    assert p.target_class == "vehicle", p.target
    for k, v in attrs.items():
        assert p.attributes.get(k) == v, p.attributes
    assert p.anchors and p.anchors[0].phrase == anchor, [a.phrase for a in p.anchors]


def test_the_first_member_meant_stays_the_target() -> None:
    """"..., I mean the red one" of the first member changes nothing."""
    p = parse_instruction("A red van and a blue van outside the chemist, I mean the red one")
    assert p.attributes.get("colour") == "red", p.attributes


def test_a_list_of_places_is_no_pair() -> None:
    """"near a bank and a school, it's the school I mean" of a place list after the target."""
    p = parse_instruction("The grey car near the bank and the white van, I mean the van")
    assert p.target_class == "vehicle", p.target


@pytest.mark.parametrize(("text", "subtype", "anchor", "other"), [
    # the first member meant: its neighbour, placed by "next to it", is no anchor
    ("The wooden barn and the garage next to it behind Pellow Farmhouse, I mean the barn, not "
     "the garage", "barn", "Pellow Farmhouse", "garage"),
    ("The bench and the tree beside it in Trevose Square, I mean the bench", "bench",
     "Trevose Square", "tree"),
    # the second member meant: the first, said before it, is no anchor either
    ("The chapel and the hall next to it on Mossel Road, it's the hall I mean, not the chapel",
     None, "Mossel Road", "chapel"),
])
def test_the_member_not_meant_is_no_anchor(text: str, subtype: str | None, anchor: str,
                                           other: str) -> None:
    """Before: the member not meant, placed beside the one meant, was read as a next_to
    anchor of the target (its kind differs from the target's, so it was no look-alike)."""
    p = parse_instruction(text)
    assert subtype is None or p.target_subtype == subtype, (p.target, p.target_subtype)
    phrases = [a.phrase for a in p.anchors]
    assert anchor in phrases and not any(other in x for x in phrases), phrases
