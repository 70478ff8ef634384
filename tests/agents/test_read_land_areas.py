""""On" a piece of land the map tags landuse=* ("on the trading estate", "on the farm") is
within it, as "on the green" is (issue 11). Invented sentences."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of


def test_on_an_estate_or_a_farm_is_inside_it() -> None:
    assert anchors_of("the white unit on the industrial estate")[0][1] == "inside"
    assert anchors_of("the red barn on the farm near Upton")[0][:2] == ("farm", "inside")
