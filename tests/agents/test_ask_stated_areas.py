"""A stated area that tells the candidates apart is asked as a map fact of the object's own (as
storeys are), so its verdict reaches the Judge (munich-unseen-v2 005: "Fountain basin on
Sendlinger-Tor-Platz, about 200 m2." committed the fountain's node in the square, which maps no
area, over the 219 m² basin). Invented maps."""

from __future__ import annotations

from types import MappingProxyType

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import mapped
from worlds_flow.agents.geometric_requests import area_asked, area_tag, parse_geo
from worlds_flow.agents.geometry import area_check, geometric_verdicts
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.records import Outcome, Request
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _square_with_fountains(basin_side: float) -> StructuredWorldState:
    """A named square with a fountain's node in it and a fountain basin (an area) at its edge."""
    objs = [
        mapped("square", box(0, 0, 100, 100), {"highway": "pedestrian", "area": "yes",
                                                "name": "Elm Platz"}),
        mapped("node", Point(50, 50), {"amenity": "fountain"}),
        mapped("basin", box(90, 40, 90 + basin_side, 40 + basin_side),
                {"amenity": "fountain"}),
        WorldObject(id="road", cls="road", subtype="residential",
                    footprint=LineString([(-50, -10), (150, -10)]), also=(),
                    names=MappingProxyType({"name": "Oak Street"}),
                    tags=MappingProxyType({"highway": "residential", "name": "Oak Street"})),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, LocalFrame(48.1, 11.6), source=f"memory:areas{basin_side}",
        content_hash=f"areas{basin_side}"))


def test_an_area_tag_reads_back_its_bounds() -> None:
    assert area_asked(f"Does X cover 140..260 m²? {area_tag('140..260')}") == (140.0, 260.0)
    assert area_asked(f"Q? {area_tag('3000..')}") == (3000.0, None)
    assert parse_geo(f"Q? {area_tag('140..260')}") == ("area", (), None)


def test_the_area_check_tells_a_node_from_an_outline() -> None:
    basin = mapped("b", box(0, 0, 14, 14), {"amenity": "fountain"})  # 196 m²
    node = mapped("n", Point(0, 0), {"amenity": "fountain"})
    assert area_check(basin, (140.0, 260.0))[0] is Outcome.PASS
    assert area_check(node, (140.0, 260.0))[0] is Outcome.UNKNOWN
    assert area_check(basin, (1000.0, None))[0] is Outcome.FAIL


_TEXT = "Fountain basin on Elm Platz, about 200 m2."


def _requests(sws: StructuredWorldState) -> list[Request]:
    """The requests for the grounded candidates, all within the band of the leader (as at
    Sendlinger-Tor-Platz, where the basin met its looser "inside" only in part and the node
    stood 0.1 behind it, no lone leader)."""
    interp, parse = interpret(_TEXT)
    g = ground(interp, parse, sws, seed=0, instruction=_TEXT)
    top = max(c.score for c in g.candidates)
    close = tuple(c.model_copy(update={"score": max(c.score, top - 0.01)}) for c in g.candidates)
    return list(ask(interp, tuple(g.anchors), close, sws, reasoner_id="r0"))


def test_a_stated_area_that_tells_them_apart_is_asked() -> None:
    """Before: only "inside Elm Platz" was asked, which the node passed better than the basin at
    the square's edge."""
    sws = _square_with_fountains(14.0)
    reqs = _requests(sws)
    areas = [r for r in reqs if parse_geo(r.question) and parse_geo(r.question)[0] == "area"]
    assert {r.object_id for r in areas} >= {"basin", "node"}, [r.question for r in reqs]
    verdicts = {r.object_id: geometric_verdicts(r, sws) for r in areas}
    assert verdicts["basin"].outcome is Outcome.PASS, verdicts
    assert verdicts["node"].outcome is Outcome.UNKNOWN, verdicts


def test_an_area_among_outlines_is_not_asked() -> None:
    """Among outlines only, grounding's ranking on their areas stands: no request is spent (an
    area the reading gave the target from an anchor, "between a large garden, well over 3000
    m2, and ...", would otherwise reach the Judge as the target's own: london-unseen-v6 010)."""
    sws = StructuredWorldState(PriorLayer.from_objects([
        mapped("square", box(0, 0, 100, 100), {"highway": "pedestrian", "area": "yes",
                                                "name": "Elm Platz"}),
        mapped("a", box(10, 10, 24, 24), {"amenity": "fountain"}),
        mapped("b", box(60, 60, 64, 64), {"amenity": "fountain"}),
    ], LocalFrame(48.1, 11.6), source="memory:areas-same", content_hash="areas-same"))
    reqs = _requests(sws)
    assert reqs and not any("[geo:area" in r.question for r in reqs), [r.question for r in reqs]
