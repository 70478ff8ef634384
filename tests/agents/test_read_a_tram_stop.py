"""A tram stop ("a tram stop on X", "the streetcar stop by Y"): the map's railway=tram_stop point,
a poi of the SWS, as "bus stop" is the map's highway=bus_stop (issue 11, helsinki_centre-unseen-v8
014: "tram stop" was no noun, so the whole text was the target, of no class, and only roads were
sought). Invented map."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction
from worlds_flow.sws.classify import classify_line, classify_point


def test_a_tram_stop_is_the_maps_tram_stop() -> None:
    """Before: class None, the whole text the target phrase."""
    for text in ("A tram stop on Kivikatu.", "Look for the streetcar stop by the Old Mill."):
        p = parse_instruction(text)
        assert (p.target_class, p.target_subtype) == ("poi", "tram_stop"), text
    assert parse_instruction("A bus stop on Kivikatu.").target_subtype == "bus_stop"


def test_the_tram_stop_nearest_the_museum_said_after_the_place_leads() -> None:
    """Before: the roads by the museum were the candidates, no stop among them."""
    sws = world([
        tagged("w:street", LineString([(0, 0), (200, 0)]), classify_line,
               highway="unclassified", name="Kivikatu"),
        tagged("w:museum", box(40, 10, 90, 60), building="yes", tourism="museum",
               name="Taidetalo"),
        tagged("n:near", Point(70, -3), classify_point, railway="tram_stop", name="Kivikatu"),
        tagged("n:far", Point(120, -3), classify_point, railway="tram_stop", name="Kivikatu"),
        tagged("n:bus", Point(60, 3), classify_point, highway="bus_stop", name="Kivikatu"),
    ], "tramstop01")
    text = "Right by the Taidetalo. It's a tram stop on Kivikatu, the one nearest the museum."
    interp, parse = interpret(text)
    for seed in range(2):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "n:near", g.candidates
