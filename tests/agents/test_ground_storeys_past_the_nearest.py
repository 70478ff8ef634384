"""Blind london-unseen-v10 017 (issue 11): "From Midtown 322 go west, the target is the
9-storey building there": in a dense block the nearest few around the anchor may all stand
closer than the target; the stated storey count finds it within the radius. Invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import building, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret

WEST = ("From Midtown 322 go west, the target is the 9-storey building there with a footprint of "
        "about 150 m2.")


@pytest.fixture(scope="module")
def block():
    """"Midtown 322" with 48 small 2-storey blocks packed around it within 45 m, and a 9-storey
    block of 144 m2 standing 78 m west of it."""
    objs = [building("osm:way/1", box(0, 0, 20, 20), "commercial", name="Midtown 322")]
    k = 10
    for x in range(-45, 65, 14):
        for y in range(-45, 65, 14):
            if -12 < x < 22 and -12 < y < 22:
                continue
            objs.append(building(f"osm:way/{k}", box(x, y, x + 10, y + 10), levels=2))
            k += 1
    objs.append(building("osm:way/900", box(-90, 4, -78, 16), "commercial", levels=9))
    return world(objs, "v10block")


def test_the_stated_storey_count_finds_the_target_past_the_nearest_few(block) -> None:
    """Before: the pool held only the nearest 32 blocks around the anchor, so the 9-storey one
    78 m west was no candidate."""
    interp, parse = interpret(WEST)
    g = ground(interp, parse, block, seed=0, instruction=WEST)
    assert g.candidates[0].object_id == "osm:way/900", g.candidates
