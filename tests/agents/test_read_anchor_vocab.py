"""Generic anchors outside the old vocabulary (issue 11, read4): places people locate by, read
as the map class that tags them, and "backing onto" / "overlooking" as relations. Invented
sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "cls", "relation"), [
    ("A narrowboat shed on the towpath.", "road", "along"),
    ("The greenhouse next to the allotments.", "landuse", "next_to"),
    ("A white car beside the clubhouse.", "building", "next_to"),
    ("A van next to the corner shop on Dale Street.", "shop", "next_to"),
    ("The red car near the bus stop.", "road", "near"),
    ("A tree beside the war memorial.", "poi", "next_to"),
    ("A warehouse backing onto the railway line.", "railway", "next_to"),
    ("The cottage overlooking the playing fields.", "pitch", "near"),
])
def test_generic_anchor_is_read_with_its_class(text: str, cls: str, relation: str) -> None:
    p = parse_instruction(text)
    got = [(a.head_class, a.relation) for a in p.anchors if not a.named]
    assert (cls, relation) in got, got


def test_a_bus_stop_is_not_a_bus() -> None:
    p = parse_instruction("The red car near the bus stop.")
    assert p.target_class == "vehicle" and "context" not in p.attributes
