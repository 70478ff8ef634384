"""Classes left over from the blind held-out set 28 (issue 11): street furniture beside a parked
vehicle, a side said in a walker's frame. Invented sentences, one failure class per test."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_shelter_beside_a_vehicle_is_context() -> None:
    """Before: "by the bus shelter" made the shelter a next_to anchor of a parked car (the golds
    read a shelter beside a vehicle as context, as they do its neighbour cars)."""
    p = parse_instruction("the blue hatchback by the bus shelter at the top of Orrin Lane")
    assert all(a.phrase != "bus shelter" for a in p.anchors), p.anchors
    assert "bus shelter" in p.context, p.context
    assert any(a.phrase == "Orrin Lane" for a in p.anchors), p.anchors
    # Guard: a kiosk beside a shelter stands against it as one mapped object against another
    p = parse_instruction("the kiosk next to the bus shelter on Orrin Lane")
    assert any(a.phrase == "bus shelter" and a.relation == "next_to" for a in p.anchors), \
        p.anchors
