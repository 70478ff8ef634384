"""Blind porto-unseen-v7 008 (issue 11): "between the pharmacy and the X bakery": in a dense
block the pharmacy (a building=yes tagged amenity=pharmacy, 53 m from the bakery) stood past the
nearest 40 objects around the named anchors, so the nearest amenity of any use (a restaurant
beside the bakery) stood for it and the garden between them won. The objects tagged for the use
are sought by their tags within the same reach. Invented sentence and map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import building, tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area

TEXT = "Between the pharmacy and the Bread Co bakery there's a small garden."


@pytest.fixture(scope="module")
def block():
    """The Bread Co bakery at (0-10, 0-10), a pharmacy building 50 m east, a restaurant building
    15 m south of the bakery; a garden halfway to the pharmacy and one between the bakery and
    the restaurant; 60 houses packed round the bakery, all nearer it than the pharmacy."""
    objs = [
        building("osm:way/1", box(0, 0, 10, 10), tags={"shop": "bakery"}, name="Bread Co"),
        building("osm:way/2", box(60, 0, 70, 10), tags={"amenity": "pharmacy"}),
        building("osm:way/3", box(0, -25, 10, -15), tags={"amenity": "restaurant"}),
        tagged("osm:way/4", box(30, 1, 40, 9), classify_area, leisure="garden"),
        tagged("osm:way/5", box(1, -13, 9, -2), classify_area, leisure="garden"),
    ]
    k = 100
    for x in range(-40, 50, 8):
        for y in range(-40, 50, 8):
            if -12 <= x <= 20 and -30 <= y <= 15 or 20 <= x <= 75 and -5 <= y <= 15 or \
                    (x + 3) ** 2 + (y + 3) ** 2 > 45 ** 2:
                continue  # (not on the bakery, the restaurant, the gardens or the way east)
            objs.append(building(f"osm:way/{k}", box(x, y, x + 3, y + 3), "house"))
            k += 1
    assert k - 100 > 40
    return world(objs, "usetags1")


def test_the_use_said_is_found_by_its_tags_past_the_nearest_few(block) -> None:
    """Before: the restaurant stood for the pharmacy and the garden beside it won."""
    interp, parse = interpret(TEXT)
    g = ground(interp, parse, block, seed=0, instruction=TEXT)
    assert g.anchor_objects["pharmacy"][0].id == "osm:way/2", g.anchor_objects
    assert g.candidates[0].object_id == "osm:way/4", g.candidates
