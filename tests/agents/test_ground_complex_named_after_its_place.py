"""A building named after the place it stands at that holds another building (issue 11,
vancouver-unseen-v9 018): "Fourteen storeys on Canada Place: the block with the hotel in it"
seeks the tower within the complex the map names Canada Place, as the street is; taken as the
target named at its place, the complex (no storeys mapped) led the tower mapped with fourteen.
A building so named that holds none stays the target named so. Invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.grounding_views import lead_of as _lead
from tests.agents.invented_maps import building, mapped, world
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def quay() -> StructuredWorldState:
    """"Quarry Place", a street, with the complex of that name beside it (no storeys mapped)
    holding a nine-storey tower that holds the hotel "Harbour Star"; an unnamed building
    further along. "Tanner Row", a street, with one building of that name beside it and an
    unnamed one."""
    return world([
        mapped("w:qp", LineString([(0, 0), (300, 0)]), {"highway": "tertiary",
                                                        "name": "Quarry Place"}),
        mapped("w:cx", box(0, 5, 120, 70), {"building": "yes", "name": "Quarry Place"}),
        building("w:tower", box(60, 8, 100, 40), levels=9),
        mapped("n:hotel", Point(80, 25), {"tourism": "hotel", "name": "Harbour Star"}),
        building("w:other", box(150, 5, 190, 40)),
        mapped("w:tr", LineString([(0, 500), (300, 500)]), {"highway": "residential",
                                                           "name": "Tanner Row"}),
        mapped("w:trb", box(20, 505, 60, 540), {"building": "yes", "name": "Tanner Row"}),
        building("w:tro", box(100, 505, 140, 540)),
    ], "complex-named-after-its-place")


def test_the_tower_within_the_complex_named_after_the_street(quay: StructuredWorldState) -> None:
    for seed in range(3):
        assert _lead("Nine storeys on Quarry Place: the block with the Harbour Star hotel in it.",
                     quay, seed) == "w:tower"


def test_a_building_named_after_its_street_holding_none_is_the_target(
        quay: StructuredWorldState) -> None:
    for seed in range(3):
        assert _lead("the building on Tanner Row", quay, seed) == "w:trb"
