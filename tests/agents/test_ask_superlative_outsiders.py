"""No look for a candidate that cannot be a superlative's extreme (issue 11, the SPL the
set-only superlative cost): one outside the set a superlative ranks, trailing its best member by
more than a tie, is asked nothing that needs a look. Asked nothing of the superlative, it got the
look "is it the X?", which tells nothing of which one is the extreme, and a stop of its own
(london-unseen-v11 018 "which church stands closest to the River Thames?": SPL 0.57, the second
church visited). What the map answers of it is still asked: that needs it only seen.
"""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.grounding.facts import FULL_MATCH_NOTE, TIE_BAND
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.records import Anchor, Candidate

_CHURCH = {"amenity": "place_of_worship", "religion": "christian", "building": "church"}


def test_the_church_the_map_puts_farther_gets_no_stop() -> None:
    """Two churches by Elm River: grounding ranks the nearer one "closest of the 2" and the
    other under it by more than a tie. Before: the farther one was asked "is it the church?"
    (a second stop, and an extension to both); now only the nearer one is asked."""
    sws = world([
        mapped("w:river", LineString([(-50, -40), (400, -40)]),
               {"waterway": "river", "name": "Elm River"}),
        mapped("w:near", box(100, 0, 130, 30), _CHURCH),
        mapped("w:far", box(160, 40, 190, 70), _CHURCH),
    ], "read30-churches")
    text = "Of all the churches around here, which one stands closest to the Elm River?"
    interp, parse = interpret(text)
    assert interp.superlative is not None and interp.superlative.kind == "closest_to", interp
    for seed in range(3):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert [c.object_id for c in g.candidates] == ["w:near", "w:far"], g.candidates
        reqs = ask(interp, g.anchors, g.candidates, sws, reasoner_id="r0")
        assert {r.object_id for r in reqs} == {"w:near"}, reqs


def test_an_outsider_within_a_tie_of_the_set_is_still_asked() -> None:
    """Guard: one outside the set that the map facts do not rank under its member (within a tie)
    may still be the target the map misdescribes: it keeps its look."""
    sws = world([
        mapped("w:oak", box(0, 0, 100, 100), {"natural": "water", "water": "lake",
                                               "name": "Oak Lake"}),
        mapped("w:pond", box(200, 40, 222, 62), {"natural": "water", "water": "pond"}),
        mapped("w:other", box(120, 20, 140, 40), {"natural": "water", "water": "pond"}),
    ], "read30-ponds")
    interp, _ = interpret("The pond nearest to Oak Lake.")
    assert interp.superlative is not None, interp
    cands = (Candidate(object_id="w:pond", score=0.8, justification=FULL_MATCH_NOTE),
             Candidate(object_id="w:other", score=0.8 - TIE_BAND / 2, justification="a pond"))
    reqs = ask(interp, (), cands, sws, reasoner_id="r0")
    assert {r.object_id for r in reqs} == {"w:pond", "w:other"}, reqs


def test_an_outsider_keeps_what_the_map_answers_of_it() -> None:
    """The outsider's relation check (behind two members that tie) needs it only seen, from any
    stop, and its verdict reaches the Judge (asked nothing at all, the Judge ranked a detection
    beside the target and extended: porto-unseen-v4 010 SPL 1.0 -> 0.82), so it stays; only the
    look goes."""
    sws = world([
        mapped("w:river", LineString([(-50, -40), (400, -40)]),
               {"waterway": "river", "name": "Elm River"}),
        mapped("w:road", LineString([(-50, 35), (400, 35)]),
               {"highway": "residential", "name": "Ash Street"}),
        mapped("w:near", box(100, 0, 130, 30), _CHURCH),
        mapped("w:next", box(200, 0, 230, 30), _CHURCH),
        mapped("w:far", box(160, 40, 190, 70), _CHURCH),
    ], "read30-churches-street")
    interp, _ = interpret("Of the churches on Ash Street, which one stands closest to the "
                          "Elm River?")
    assert interp.superlative is not None, interp
    anchors = (Anchor(phrase="Ash Street", relation="along", object_ids=("w:road",), named=True),
               Anchor(phrase="Elm River", relation="near", object_ids=("w:river",), named=True))
    cands = (Candidate(object_id="w:near", score=0.9, justification=FULL_MATCH_NOTE),
             Candidate(object_id="w:next", score=0.88, justification=FULL_MATCH_NOTE),
             Candidate(object_id="w:far", score=0.75, justification="along Ash Street: fail"))
    far = [r for r in ask(interp, anchors, cands, sws, reasoner_id="r0")
           if r.object_id == "w:far"]
    assert far and all(r.kind == "geometric" for r in far), far
