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


# --- a stated area ranks the candidates by their mapped area -----------------------------------
@pytest.fixture(scope="module")
def works() -> StructuredWorldState:
    """"Mill Road" (y = 0) with three industrial plots along it (300, 700 and 2000 m²), and "Elm
    Fields", a park west of "Elm Hall", beside two small grass patches by the hall."""
    ind = {"landuse": "industrial"}
    objs = [
        _o("osm:way/1", "road", LineString([(0, 0), (400, 0)]), "residential", name="Mill Road"),
        WorldObject(id="osm:way/2", cls="landuse", subtype="industrial",
                    footprint=box(20, 5, 40, 20), tags=MappingProxyType(ind)),
        WorldObject(id="osm:way/3", cls="landuse", subtype="industrial",
                    footprint=box(100, 5, 135, 25), tags=MappingProxyType(ind)),
        WorldObject(id="osm:way/4", cls="landuse", subtype="industrial",
                    footprint=box(200, 5, 250, 45), tags=MappingProxyType(ind)),
        building("osm:way/10", box(1000, 1000, 1040, 1030), name="Elm Hall"),
        _o("osm:way/11", "park", box(850, 960, 960, 1070), "park", name="Elm Fields"),
        _o("osm:way/12", "grass", box(1045, 1000, 1060, 1010), "grass"),
        _o("osm:way/13", "grass", box(1000, 1035, 1020, 1045), "grass"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(51.5, -0.1), source="memory:works",
                                    content_hash="works00001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("seed", range(4))
def test_a_stated_area_ranks_the_plot_of_that_size_first(works, seed: int) -> None:
    """london-unseen-v5/008: "a small industrial plot of about 700 square metres" was read as a
    plaza ("700 square"); the plot of the stated size satisfies every fact and leads."""
    text = "The industrial plot on Mill Road, of about 700 square metres."
    interp, parse = interpret(text)
    g = ground(interp, parse, works, seed=seed, instruction=text)
    top = g.candidates[0]
    assert top.object_id == "osm:way/3"
    assert "satisfies all" in top.justification
    assert all(c.score < top.score - 0.2 for c in g.candidates[1:])


@pytest.mark.parametrize("seed", range(4))
def test_a_name_called_by_a_kin_class_word_is_the_target(works, seed: int) -> None:
    """london-unseen-v5/000: "Gray's Inn Fields, the big lawn ..." (a park called a lawn) kept the
    name as an anchor of a lawn elsewhere and committed a grass patch 1 km away."""
    text = "Elm Fields, the big lawn of more than a hectare on the west side of Elm Hall."
    interp, parse = interpret(text)
    g = ground(interp, parse, works, seed=seed, instruction=text)
    assert g.candidates[0].object_id == "osm:way/11"
    assert g.target_class == "park"


@pytest.mark.parametrize("seed", range(2))
def test_a_name_that_holds_the_target_stays_its_anchor(works, seed: int) -> None:
    """Not in apposition: "Postman's Park has several lawns inside it" (london-unseen-v4/011)
    seeks a lawn inside the park, not the park."""
    text = "Elm Fields has several lawns inside it; find the biggest of them."
    interp, parse = interpret(text)
    g = ground(interp, parse, works, seed=seed, instruction=text)
    assert g.candidates and g.candidates[0].object_id != "osm:way/11"
    assert g.target_class != "park"
