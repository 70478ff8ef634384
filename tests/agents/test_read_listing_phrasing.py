"""Listing phrasing (issue 11, held-out set 7): a place said to lie "to the rear" / "at the
rear" / "to the back" of the target stands behind it (the target in front of that place), and a
capitalised descriptor before a building's use ("Stylish office block ...") is no name. Invented
sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_place_to_the_rear_stands_behind_the_target() -> None:
    anchors = anchors_of("The corner shop on Hill Street. Small car park to the rear.")
    assert any(r == "in_front_of" and c == "parking" for _p, r, c in anchors), anchors
    # (a field: a garden the house has is its own plot, context, as set 7's gold #0 holds it)
    anchors = anchors_of("A detached bungalow near the school. Large field at the rear.")
    assert any(r == "in_front_of" and c == "grass" for _p, r, c in anchors), anchors


def test_a_descriptor_before_a_buildings_use_is_no_name() -> None:
    p = parse_instruction("Stylish office block on Mill Road, opposite the station.")
    assert [a.phrase for a in p.anchors] == ["Mill Road", "station"], p.anchors
    # Guard: a brand before another compound stays a name
    p = parse_instruction("Harrods department store, the green bus outside.")
    assert any(a.named for a in p.anchors), p.anchors
