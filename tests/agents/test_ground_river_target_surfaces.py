"""The river as the object sought (issue 11): "the stretch of the river between A Bridge and B
Bridge" on a map that holds the river only as its water surface (water=river, or a
waterway=riverbank area) found no candidate, as the target class took only waterway lines; the
anchor case already takes the surface (`kinds.drawn_as`, test_ground_river_surfaces). Invented
sentences and map."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret


def test_the_river_sought_is_its_surface_too() -> None:
    """Before: no candidate (the only river is its surface); a pond by the bridges is no river."""
    sws = world([
        mapped("r:river", box(0, -60, 800, 0), {"natural": "water", "water": "river",
                                                "name": "River Tarn"}),
        mapped("w:bank", box(800, -60, 1400, 0), {"waterway": "riverbank"}),
        mapped("r:pond", box(300, 60, 340, 100), {"natural": "water", "water": "pond"}),
        mapped("w:east", LineString([(200, 20), (200, -80)]),
               {"highway": "secondary", "bridge": "yes", "name": "Ashgill Bridge"}),
        mapped("w:west", LineString([(500, 20), (500, -80)]),
               {"highway": "secondary", "bridge": "yes", "name": "Marrow Bridge"}),
    ], "fixl37b-river-target")
    text = "the stretch of the river between Ashgill Bridge and Marrow Bridge"
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    ids = [c.object_id for c in g.candidates]
    assert ids[:1] == ["r:river"], g.candidates
    assert "r:pond" not in ids, g.candidates


def test_a_riverbank_area_is_of_the_river_kind() -> None:
    """Before: a waterway=riverbank area between the bridges missed the river's subtype fact
    (0.1), below a candidate that met it."""
    sws = world([
        mapped("w:bank", box(0, -60, 800, 0), {"waterway": "riverbank"}),
        mapped("w:east", LineString([(200, 20), (200, -80)]),
               {"highway": "secondary", "bridge": "yes", "name": "Ashgill Bridge"}),
        mapped("w:west", LineString([(500, 20), (500, -80)]),
               {"highway": "secondary", "bridge": "yes", "name": "Marrow Bridge"}),
    ], "fixl37b-riverbank-target")
    text = "the river between Ashgill Bridge and Marrow Bridge"
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "w:bank", g.candidates
    assert "satisfies all" in g.candidates[0].justification, g.candidates
