"""A raised walkers' area said as a pedestrian deck, platform or concourse is the pedestrian
area the map draws (highway=pedestrian, area=yes, on a layer above the ground), as "pedestrian
terrace" is. Before (issue 11, monaco-unseen-v8 001): "deck" was no class word, so the target
had no class and the Judge committed the building named as its anchor. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("noun", ["deck", "platform", "concourse"])
def test_a_pedestrian_deck_is_a_pedestrian_area(noun: str) -> None:
    text = f"Looking for the pedestrian {noun} beside the Maison Dorval. It's by Kessler Road."
    reading, _ = interpret(text, seed=0)
    assert (reading.target_class, reading.target_subtype) == ("plaza", "pedestrian"), reading
    assert reading.target_name is None
