"""Failure classes of grounding found by the blind london-unseen-v5 set (issue 11), one rule per
test, on invented sentences and an invented map: a street named with no other place is the whole
street (every way of it), not its first few ways."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import building
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _o(oid: str, cls: str, geom, subtype: str | None = None, **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType(dict(names)), tags=MappingProxyType({}))


@pytest.fixture(scope="module")
def lane() -> StructuredWorldState:
    """"Long Lane" mapped as 16 ways of 100 m along y = 0, a four-storey building beside each
    way, and at the far east end the one nine-storey building, 8 m from the street."""
    objs = [
        *[_o(f"osm:way/{100 + k}", "road", LineString([(100 * k, 0), (100 * k + 100, 0)]),
             "primary", name="Long Lane") for k in range(16)],
        *[building(f"osm:way/{200 + k}", box(100 * k + 20, 5, 100 * k + 40, 25), levels=4)
          for k in range(15)],
        building("osm:way/300", box(1560, 8, 1590, 38), levels=9),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(51.5, -0.1), source="memory:lane",
                                    content_hash="lane000001")
    return StructuredWorldState(prior)


# --- a street named with no other place is every way of it -------------------------------------
@pytest.mark.parametrize("seed", range(4))
def test_a_street_named_alone_is_checked_along_all_of_its_ways(lane, seed: int) -> None:
    """The ways of a street kept as its anchor were the first 8 of 16 when the description names
    no other place: the tallest building, by the 16th way, failed "along" (london-unseen-v5/014
    committed a lower building on the street)."""
    text = "The tallest building on Long Lane, nine storeys high."
    interp, parse = interpret(text)
    g = ground(interp, parse, lane, seed=seed, instruction=text)
    street = next(a for a in g.anchors if a.phrase == "Long Lane")
    assert len(street.object_ids) == 16
    top = g.candidates[0]
    assert top.object_id == "osm:way/300"
    assert "along Long Lane: pass" in top.justification
    # and the Examiner is asked along the whole street too
    reqs = ask(interp, tuple(g.anchors),
               tuple(g.candidates), lane, reasoner_id="r0")
    along = [r for r in reqs if r.object_id == "osm:way/300" and "along" in r.question]
    assert along and all("osm:way/115" in r.question for r in along)
