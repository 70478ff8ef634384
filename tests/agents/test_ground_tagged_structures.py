""""The tower next to X" reads as a building of no stated kind. A structure the map tags so
(man_made=tower with no building tag) is that tower for certain; a plain building=yes beside it
only may be one. Before, the tower tied with the plain footprints on every fact, and the seed
decided which led."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret


def test_a_tagged_tower_ranks_above_plain_buildings() -> None:
    sws = world([
        building("w:school", box(0, 0, 60, 40), "school", name="Ashby School"),
        mapped("w:tower", box(70, 10, 78, 18), {"man_made": "tower",
                                                "tower:type": "communication"}),
        building("w:b1", box(70, 25, 85, 40)),
        building("w:b2", box(-30, 0, -10, 20)),
        building("w:b3", box(0, 50, 20, 70)),
    ], "tagged-tower")
    text = "the tower next to Ashby School"
    interp, parse = interpret(text)
    leads = {ground(interp, parse, sws, seed=s, instruction=text).candidates[0].object_id
             for s in range(4)}
    assert leads == {"w:tower"}


def test_a_tower_block_is_not_ruled_out_by_a_tagged_tower() -> None:
    """A building people call a tower (a twelve-storey block) stays a candidate on its facts:
    the tagged tower is preferred only where the other facts tie."""
    sws = world([
        building("w:school", box(0, 0, 60, 40), "school", name="Ashby School"),
        mapped("w:tower", box(300, 10, 308, 18), {"man_made": "tower"}),
        building("w:block", box(61, 0, 90, 30), levels=12),
        building("w:low", box(-40, 0, -1, 30), levels=2),
    ], "tower-block")
    text = "the twelve-storey tower next to Ashby School"
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:block", g.candidates
