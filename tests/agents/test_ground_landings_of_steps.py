"""A landing is the paved flat at the end of a flight of steps, mapped as the pedestrian area it
is (highway=pedestrian, area=yes): "the little cobbled landing at the end of the X steps" is of
that class, its surface sett, near the steps' end (issue 11, helsinki_centre-unseen-v8 015: no
class was read, no candidate). Invented map."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line


def _world():
    return world([
        tagged("w:church", box(0, 100, 60, 150), amenity="place_of_worship",
               religion="christian", building="cathedral", name="Lunds domkyrka"),
        tagged("w:steps", LineString([(30, 60), (30, 98)]), classify_line, highway="steps"),
        tagged("w:landing", box(20, 42, 40, 57), highway="pedestrian", area="yes",
               surface="sett"),  # 300 m2 at the steps' foot
        tagged("w:tarmac", box(200, 42, 220, 57), highway="pedestrian", area="yes",
               surface="asphalt"),  # 300 m2, away from the steps, no sett
    ], "landing01")


TEXT = "The little cobbled landing at the end of the cathedral steps, about 300 m2."


def test_a_landing_is_a_pedestrian_area() -> None:
    """Before: no class (landing no noun)."""
    interp, _parse = interpret(TEXT)
    assert interp.target_class == "plaza"
    assert interp.attributes.get("surface") == "sett"


def test_the_cobbled_landing_at_the_steps_leads() -> None:
    """Before: no candidate."""
    sws = _world()
    interp, parse = interpret(TEXT)
    for seed in range(2):
        g = ground(interp, parse, sws, seed=seed, instruction=TEXT)
        assert g.candidates[0].object_id == "w:landing", g.candidates
        assert all(c.score < g.candidates[0].score for c in g.candidates[1:]), g.candidates
