"""Reading class of issue 11 (blind london-unseen-v15 002): a lower-case label whose first item
is a name then the class word of what it names, and whose later item says where it is by a
place clause or a relation ("brindle statue, where hollin street meets garrow road"): the clause
leaves the first item a name, as "Brindle statue, where Hollin Street meets Garrow Road" is.
Invented sentences, names and maps."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line, classify_point

_TEXT = "brindle statue, where hollin street meets garrow road"


@pytest.mark.parametrize("text", [
    _TEXT,
    "tamsy obelisk, near garrow road",
])
def test_the_first_item_names_the_target(text: str) -> None:
    """Before: the placing item made the label no terse one, so its first item read no name and
    no class (the whole label was sought)."""
    interp, _ = interpret(text)
    first = text.split(",")[0]
    assert any(a.phrase.startswith(first.split()[0]) for a in interp.anchors), interp
    assert interp.target_class == "poi", interp


def test_the_named_statue_at_the_corner_is_grounded() -> None:
    """Before: the statues at the corner ranked alike (no name read); the statue the map names
    Brindle is the target."""
    sws = world([
        tagged("osm:way/1", LineString([(0, 0), (200, 0)]), classify_line,
               highway="residential",
               name="Hollin Street"),
        tagged("osm:way/2", LineString([(100, -100), (100, 100)]), classify_line,
               highway="primary",
               name="Garrow Road"),
        tagged("osm:node/3", Point(110, 10), classify_point, tourism="artwork",
               artwork_type="statue", name="Brindle"),
        tagged("osm:node/4", Point(90, -12), classify_point, tourism="artwork",
               artwork_type="statue", name="Other Statue"),
        tagged("osm:way/5", box(80, 20, 95, 35), amenity="parking", parking="surface"),
    ], "brindle000002")
    interp, parse = interpret(_TEXT)
    g = ground(interp, parse, sws, seed=0, instruction=_TEXT)
    assert g.candidates and g.candidates[0].object_id == "osm:node/3", g.candidates
