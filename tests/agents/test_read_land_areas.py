""""On" a piece of land the map tags landuse=* ("on the trading estate", "on the farm") is
within it, as "on the green" is (issue 11). Invented sentences."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_on_an_estate_or_a_farm_is_inside_it() -> None:
    assert anchors_of("the white unit on the industrial estate")[0][1] == "inside"
    assert anchors_of("the red barn on the farm near Upton")[0][:2] == ("farm", "inside")


def test_a_beach_is_the_land_area_the_map_tags_natural_beach() -> None:
    """Before: "beach" was no noun of the vocabulary, so "near the beach at X" kept only X
    (monaco-unseen-v3 008) and a named beach read as no class."""
    assert anchors_of("two tennis courts near the beach at Seaview")[0] == (
        "beach", "near", "landuse")
    assert parse_instruction("the kiosk next to Sandy Bay Beach").anchors[0].head_subtype == \
        "beach"
