"""A named anchor whose class word fits a point inside an area of the same name ("the Miradouro
X viewpoint": the viewpoint node inside the terrace called Miradouro X) stands for the area, the
place's footprint (issue 11, porto_centre-unseen-v1 007, lost when "viewpoint" became a noun of
the reading in monaco-unseen-v6 014's fix: the church 3 m beside the terrace is 18 m from the
node). Invented map."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_point


def test_the_area_holding_the_named_point_is_the_anchor() -> None:
    """Before: the node was the anchor and the church south of it, 16 m off the node, led."""
    sws = world([
        tagged("w:terrace", box(0, 0, 40, 20), highway="pedestrian", area="yes",
               name="Miradouro do Alto"),
        tagged("n:view", Point(20, 10), classify_point, tourism="viewpoint",
               name="Miradouro do Alto"),
        tagged("w:east", box(42, 0, 62, 20), amenity="place_of_worship", building="church",
               religion="christian"),
        tagged("w:south", box(15, -20, 25, -6), amenity="place_of_worship", building="church",
               religion="christian"),
    ], "altoterrace01")
    text = "The church just beside the Miradouro do Alto viewpoint."
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "w:east", g.candidates
