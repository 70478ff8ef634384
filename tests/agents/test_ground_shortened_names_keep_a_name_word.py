"""A named phrase the map names nothing after is tried without its last words ("Police Custody
Suite parking" -> "Police Custody Suite"), but never down to its lower-case words alone: "the
old Fischer square" shortened to "old" is no name, and it matched a plaza whose English name is
"Old Mill" 400 m away, which the target then failed to be near. Blind munich-unseen-v9 001
(issue 11: "Karls-Platz, the old Stachus square": the square's popular name, which the map
keeps in no name field, fell to "Old Court"). Invented map."""

from __future__ import annotations

from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.names import name_words_kept
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area


def test_a_shortened_name_never_falls_to_its_lower_case_words() -> None:
    objs = [
        tagged("osm:way/1", box(0, 0, 50, 50), classify_area, highway="pedestrian", area="yes",
               name="Kornmarkt"),
        tagged("osm:way/2", box(400, 0, 430, 30), classify_area, highway="pedestrian",
               area="yes", **{"name:de": "Alte Mühle", "name:en": "Old Mill"}),
        tagged("osm:way/3", box(0, 200, 40, 240), classify_area, highway="pedestrian",
               area="yes", name="Hopfenplatz"),
    ]
    sws = world(objs, "oldsquare01", origin=(48.137, 11.575))
    text = "Kornmarkt, the old Fischer square -- a quarter of a hectare or so."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert not any("osm:way/2" in a.object_ids for a in g.anchors), g.anchors
    assert g.candidates and g.candidates[0].object_id == "osm:way/1", g.candidates


def test_name_words_kept() -> None:
    words = ["old", "Fischer", "square"]
    assert name_words_kept(words, 2) and not name_words_kept(words, 1)
    assert name_words_kept(["Police", "Custody", "Suite", "parking"], 3)
    assert name_words_kept(["kornmarkt", "car", "park"], 1)  # a lower-case text: as before
