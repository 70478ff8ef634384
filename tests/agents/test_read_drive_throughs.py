"""A drive-through after a name ("the Costa drive through", "a Burger King drive thru") is the
restaurant, one noun: "through" there is no relation, and the name keeps its shop (issue 11).
"You drive through the gate" stays a route. Invented sentences."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors


def test_a_drive_through_after_a_name_is_one_place() -> None:
    anchors = flat_anchors("a grey car on Elm Road. there is a Burger King drive thru behind it.")
    assert ("Elm Road", "along") in anchors, anchors
    assert [ph for ph, _r in anchors if ph.startswith("Burger")] == ["Burger King drive-through"], \
        anchors
