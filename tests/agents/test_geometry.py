"""Geometric checks on hand-built geometry: exact outcomes."""

from __future__ import annotations

import pytest

from worlds_flow.agents.geometric_requests import geo_tag, parse_geo
from worlds_flow.agents.geometry import check_relation, geometric_verdicts
from worlds_flow.records import Outcome, Request


def _check(sws, a: str, rel: str, *anchors: str, param: float | None = None):
    return check_relation(sws.get(a), [sws.get(x) for x in anchors], rel, param, sws)


def test_adjacent_exact(sws) -> None:
    assert _check(sws, "osm:way/3", "adjacent", "osm:way/1")[0] is Outcome.PASS  # 2 m gap
    assert _check(sws, "osm:way/2", "adjacent", "osm:way/1")[0] is Outcome.FAIL  # 25 m gap
    # a road centreline is measured from its kerb (residential half-width 4 m): the hotel is 8 m
    # from Priory Road's centreline (gap 4 m: just over), the lot 4 m from Mill Lane's (gap 0)
    out, _c, why = _check(sws, "osm:way/1", "next_to", "osm:way/8")
    assert out is Outcome.UNKNOWN and "4.0 m" in why
    assert _check(sws, "osm:way/3", "next_to", "osm:way/9")[0] is Outcome.PASS


def test_inside_and_bearing(sws) -> None:
    assert _check(sws, "osm:way/2", "west_of", "osm:way/1")[0] is Outcome.PASS
    assert _check(sws, "osm:way/2", "east_of", "osm:way/1")[0] is Outcome.FAIL
    assert _check(sws, "osm:way/5", "north_of", "osm:way/1")[0] is Outcome.PASS
    assert _check(sws, "osm:way/6", "southeast_of", "osm:way/1")[0] is Outcome.PASS
    assert _check(sws, "osm:way/1", "inside", "osm:way/3")[0] is Outcome.FAIL


def test_distance_between_across_end(sws) -> None:
    out, _c, why = _check(sws, "osm:way/5", "within", "osm:way/1", param=10.0)
    assert out is Outcome.PASS and "10.0 m" in why  # the gap is exactly 10 m
    assert _check(sws, "osm:way/5", "within", "osm:way/1", param=5.0)[0] is Outcome.FAIL
    # the hotel lies between the church and the lot
    assert _check(sws, "osm:way/1", "between", "osm:way/2", "osm:way/3")[0] is Outcome.PASS
    assert _check(sws, "osm:way/4", "between", "osm:way/2", "osm:way/3")[0] is Outcome.FAIL
    # house B is across Priory Road from the hotel
    assert _check(sws, "osm:way/6", "across_from", "osm:way/1")[0] is Outcome.PASS
    assert _check(sws, "osm:way/3", "across_from", "osm:way/1")[0] is Outcome.FAIL  # adjacent
    # building 12 (x 70..90) is within 30 m of Priory Road segment 8's east end (x = 100)
    assert _check(sws, "osm:way/12", "at_end_of", "osm:way/8")[0] is Outcome.PASS


def test_tag_round_trip_and_verdicts(sws) -> None:
    tag = geo_tag("within", ["osm:way/1"], 12.5)
    assert parse_geo(f"Is it close? {tag}") == ("within", ("osm:way/1",), 12.5)
    assert parse_geo("Is it red?") is None
    with pytest.raises(ValueError):
        geo_tag("behind", ["osm:way/1"])
    req = Request(request_id="r0:q1", reasoner_id="r0", object_id="osm:way/3",
                  question=f"Is the lot next to the hotel? {geo_tag('adjacent', ['osm:way/1'])}",
                  kind="geometric")
    v = geometric_verdicts(req, sws, "p0s1")
    assert v is not None and v.outcome is Outcome.PASS and v.source == "geometric"
    assert v.observation_ref == "p0s1"
    bad = req.model_copy(update={"question": f"? {geo_tag('adjacent', ['osm:way/999'])}"})
    vb = geometric_verdicts(bad, sws)
    assert vb is not None and vb.outcome is Outcome.UNKNOWN and "unknown object id" in vb.rationale
    visual = req.model_copy(update={"kind": "visual"})
    assert geometric_verdicts(visual, sws) is None
