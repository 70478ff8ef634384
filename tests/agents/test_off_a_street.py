"""A thing "off X" (a street) is reached from X, not on its kerb (issue 11, blind
porto-unseen-v7/010: "One of the three Teixo yews off Rua de Cedofeita": the golds read "off" as
along X, but the yew sought stands 31 m back from the street, so along's 15 m failed it at the
Examiner and a kerbside street tree won). The anchor keeps along, with a plot's depth of reach
(`reach.OFF_REACH_M`) that the grounding's fact and the Examiner's check both use. Invented map."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.geometric_requests import parse_geo
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.reach import OFF_REACH_M
from worlds_flow.records import Outcome
from worlds_flow.sws.classify import classify_line


def _lane() -> list:
    return [
        tagged("w:lane", LineString([(0, 0), (300, 0)]), classify_line, highway="residential",
               name="Quillan Lane"),
        tagged("w:back", box(100, 28, 114, 40), building="house"),  # 28 m back from the lane
        tagged("w:far", box(200, 150, 214, 162), building="house"),  # 150 m from it
    ]


def test_off_a_street_is_along_it_with_a_plots_reach() -> None:
    """Before: "off X" read along X with no reach (15 m at the check)."""
    for text in ("The small house off Quillan Lane.", "The small house off of Quillan Lane."):
        interp, _parse = interpret(text)
        lane = next(a for a in interp.anchors if a.phrase == "Quillan Lane")
        assert (lane.relation, lane.within_m) == ("along", OFF_REACH_M), interp.anchors
    interp, _parse = interpret("The small house along Quillan Lane.")
    lane = next(a for a in interp.anchors if a.phrase == "Quillan Lane")
    assert (lane.relation, lane.within_m) == ("along", None), interp.anchors


def test_the_house_back_from_the_street_passes_the_examiners_check() -> None:
    """Before: the house 28 m back failed along Quillan Lane (> 15 m) in the fact and the
    request alike; the house 150 m away fails either way."""
    sws = world(_lane(), "offlane00001")
    text = "The small house off Quillan Lane."
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates[0].object_id == "w:back", g.candidates
    assert "along Quillan Lane: pass" in g.candidates[0].justification, g.candidates[0]
    reqs = ask(interp, tuple(g.anchors), tuple(g.candidates), sws, reasoner_id="r0")
    verdicts = {}
    for r in reqs:
        tag = parse_geo(r.question)
        if tag is not None and tag[0] == "along":
            rel, ids, param = tag
            verdicts[r.object_id] = check_relation(sws.get(r.object_id),
                                                   [sws.get(i) for i in ids], rel, param, sws)[0]
    assert verdicts.get("w:back") is Outcome.PASS, reqs
    assert verdicts.get("w:far", Outcome.FAIL) is Outcome.FAIL, reqs
