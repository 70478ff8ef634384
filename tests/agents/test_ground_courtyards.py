"""A courtyard the map tags man_made=courtyard (the SWS class landuse) is what the words "the
courtyard" seek, as a courtyard drawn as a pedestrian area is: blind munich-unseen-v2 006
(issue 11) sought plazas only, so the courtyard of the stated size inside the palace was never
a candidate. Invented map, objects classified by the loader's own rule."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import mapped
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def test_a_mapped_courtyard_is_a_courtyard_the_words_seek() -> None:
    objs = [
        mapped("osm:relation/1", box(0, 0, 200, 150), dict(tourism="attraction", historic="castle",
                                                           name="Old Palace")),
        mapped("osm:way/10", box(40, 40, 88, 90), dict(man_made="courtyard")),  # 2400 m2, inside
        mapped("osm:way/11", box(100, 40, 118, 57), dict(man_made="courtyard")),  # 306 m2, inside
        mapped("osm:way/12", box(220, 0, 270, 50), dict(highway="pedestrian",
                                                        area="yes")),  # outside
    ]
    sws = StructuredWorldState(PriorLayer.from_objects(
        objs, LocalFrame(48.1, 11.6), source="memory:palace", content_hash="palace0001"))
    text = "Inside the Old Palace there's a big courtyard of about 2400 m2."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:way/10", g.candidates
