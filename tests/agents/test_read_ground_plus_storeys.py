"""Issue 11 (helsinki-unseen-v9 012's class): a storey count written as the ground floor plus
the upper storeys WITH a storey noun ("ground plus four storeys", "G+2 floors") is the storeys
in all (five, three), as "ground plus four" already was; and said with no object noun it
describes a building ("Ground plus four storeys on the corner of A and B"), as "Five storeys on
the corner ..." does. Before, only the bare form was counted: with its noun, "Ground plus"
was read as a name and "ground" as a pitch, the count as four. Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.grounding_views import lead_of
from tests.agents.invented_maps import building, tagged, world
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState


@pytest.mark.parametrize(("text", "levels"), [
    ("Ground plus four storeys on the corner of Elm Street and Oak Road.", 5),
    ("A ground plus two floors house by the gate of Ormsby Timber Yard", 3),
    ("The office block is G+3 storeys, by the gate of Ormsby Timber Yard", 4),
    ("a cottage, ground floor plus one storey, by the gate of Ormsby Timber Yard", 2),
])
def test_ground_plus_storeys_is_the_storeys_in_all(text: str, levels: int) -> None:
    interp, _p = interpret(text)
    assert interp.target_class == "building", interp
    assert str(interp.attributes.get("levels")) == str(levels), interp
    assert not any(a.phrase.lower().startswith(("ground", "g+")) for a in interp.anchors), interp


def _corner() -> StructuredWorldState:
    """Elm Street and Oak Road meet at (0, 0); a five-storey and a four-storey block stand on
    that corner, a sports centre (a pitch) beside them."""
    objs = [
        tagged("osm:way/1", LineString([(-300, 0), (300, 0)]), classify_line,
               highway="residential", name="Elm Street"),
        tagged("osm:way/2", LineString([(0, -300), (0, 300)]), classify_line,
               highway="residential", name="Oak Road"),
        building("osm:way/3", box(5, 5, 35, 35), levels=5),
        building("osm:way/4", box(-35, 5, -5, 35), levels=4),
        tagged("osm:node/5", box(5, -30, 25, -10).centroid, classify_point,
               leisure="sports_centre", name="Elm Sports"),
    ]
    return world(objs, "groundplus01")


def test_the_block_of_that_many_storeys_on_the_corner_is_the_candidate() -> None:
    assert lead_of("Ground plus four storeys on the corner of Elm Street and Oak Road.",
                   _corner()) == "osm:way/3"
