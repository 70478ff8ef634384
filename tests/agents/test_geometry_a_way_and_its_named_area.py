"""A place the map draws twice under one name: a street's centreline and the pedestrian area
around it ("Elm Terrace" as a highway=service way and a highway=pedestrian area). Grounding's
facts hold a one-place relation to such an anchor when it holds for either piece; the
Examiner's check (the request carries both ids, the line first) measured only the line, so the
tree standing in the paved area 20 m off the centreline FAILED "along Elm Terrace" in flight and
fell behind perception's unverified detections (issue 11, blind london-unseen-v16 006). Invented
map."""

from __future__ import annotations

from shapely.geometry import LineString, Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.geometric_requests import geo_tag
from worlds_flow.agents.geometry import check_relation, geometric_verdicts
from worlds_flow.records import Outcome, Request
from worlds_flow.sws.classify import classify_area, classify_line, classify_point


def _objects() -> list:
    return [
        tagged("w:line", LineString([(0, 0), (120, 0)]), classify_line, highway="service",
               name="Elm Terrace"),
        tagged("w:area", box(0, 0, 120, 40), classify_area, highway="pedestrian", area="yes",
               name="Elm Terrace"),
        tagged("n:in", Point(60, 30), classify_point, natural="tree"),
        tagged("n:away", Point(60, 140), classify_point, natural="tree"),
    ]


def test_a_relation_to_a_way_and_its_area_holds_at_either() -> None:
    sws = world(_objects(), "wayarea001")
    line, area = sws.get("w:line"), sws.get("w:area")
    tree, away = sws.get("n:in"), sws.get("n:away")
    for anchors in ([line, area], [area, line]):
        assert check_relation(tree, anchors, "along", None, sws)[0] is Outcome.PASS, anchors
        assert check_relation(away, anchors, "along", None, sws)[0] is Outcome.FAIL, anchors


def test_the_examiners_verdict_agrees_with_the_fact_grounding_held() -> None:
    """Before: FAIL (30 m from the line > 15 m) for the tree inside the named area."""
    sws = world(_objects(), "wayarea002")
    q = Request(request_id="r0:q1", reasoner_id="r0", object_id="n:in", kind="geometric",
                question=f"Is the tree along Elm Terrace? {geo_tag('along', ('w:line', 'w:area'))}")
    v = geometric_verdicts(q, sws)
    assert v is not None and v.outcome is Outcome.PASS, v
