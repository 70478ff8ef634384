"""A piece of paving said with a plain piece noun ("the paved bit round the back of X", "a paved
strip by the lane"): paving makes the open space a square (the map's pedestrian area or plaza),
as "a paved patch" / "a paved court" already did; before, "bit" and "strip" left the target
with no class at all, the whole sentence as its noun, and the lane's roads were committed
(issue 11, blind london-unseen-v16 008). Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import building, tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_line

PIECES = (
    "The paved bit round the back of St Oswin's on Marrow Lane, about 90 m2.",
    "a paved strip beside the Corn Exchange",
    "the little paved piece next to Holt Chapel",
    "The paved bits behind the Guild Hall.",
)


@pytest.mark.parametrize("text", PIECES)
def test_a_paved_piece_is_a_square(text: str) -> None:
    interp, _parse = interpret(text)
    assert interp.target_class == "plaza", interp
    assert len(interp.target.split()) <= 2, interp.target


def test_the_paved_piece_leads_not_the_lane() -> None:
    sws = world([
        building("w:church", box(20, 10, 50, 30), "church", name="St Oswin's",
                 tags={"amenity": "place_of_worship"}),
        tagged("w:lane", LineString([(0, 0), (120, 0)]), classify_line, highway="residential",
               name="Marrow Lane"),
        tagged("w:yard", box(50.5, 10, 60, 20), classify_area, highway="pedestrian",
               area="yes"),
        tagged("w:big", box(70, 40, 110, 80), classify_area, highway="pedestrian", area="yes"),
    ], "pavedbit001")
    text = PIECES[0]
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:yard", g.candidates
