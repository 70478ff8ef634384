"""A compass relation beside the target's own map facts (issue 11, munich-unseen-v3 008 "the
greek orthodox church north of the Frauenkirche", SPL 0.974 -> 0.697 once the Frauenkirche
resolved): the relation faded with the 310 m to the anchor to ~0.01 for every church on that
side, so the one that meets every stated fact (denomination=greek_orthodox, north of it) scored
0.48 beside 0.35 for churches that meet none, was no full match, and the tour flew all four to
tell apart what the map already tells apart. Of the candidates confirming every other stated
fact, the nearest on that side meets the relation as the geometry checks it; it then ranks
clearly above the rest and is the one asked about. A place of another religion is settled
against a stated denomination, not left open."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.facts import ALL_FACTS_BONUS, FULL_MATCH_NOTE
from worlds_flow.agents.grounding.kinds import faith_fact
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_point
from worlds_flow.sws.model import WorldObject


def _church(oid: str, x: float, y: float, **tags: str) -> WorldObject:
    return tagged(oid, box(x, y, x + 30, y + 15), amenity="place_of_worship",
                  religion="christian", building="church", **tags)


def _old_town() -> list[WorldObject]:
    """The anchor church 'Marienkirche' at the origin; 300 m north of it the greek orthodox
    church; nearer, 40 degrees off north, a church with no denomination mapped; a muslim prayer
    room 330 m north; catholic churches on the other sides."""
    prayer = tagged("n:prayer", Point(20, 350), classify_point, amenity="place_of_worship",
                    religion="muslim", name="Gebetsraum")
    return [_church("w:marien", 0, 0, denomination="roman_catholic", name="Marienkirche"),
            _church("w:greek", 60, 310, denomination="greek_orthodox", name="Salvator"),
            _church("w:open", -150, 210, name="Dreifaltigkeit"),
            prayer,
            _church("w:south", 40, -260, denomination="roman_catholic", name="St Jakob"),
            _church("w:west", -280, 0, denomination="roman_catholic", name="St Peter"),
            _church("w:east", 250, -120, denomination="catholic", name="St Anna")]


TEXT = "the greek orthodox church north of the Marienkirche"


def test_the_church_meeting_every_fact_ranks_clearly_above_and_alone_is_asked() -> None:
    """Before: 0.48 beside 0.35 (no full match), four churches asked about."""
    sws = world(_old_town(), "sides001", origin=(48.14, 11.57))
    interp, parse = interpret(TEXT)
    assert (interp.target_class, interp.target_subtype) == ("place_of_worship", "greek_orthodox")
    g = ground(interp, parse, sws, seed=0, instruction=TEXT)
    scores = {c.object_id: c.score for c in g.candidates}
    lead = g.candidates[0]
    assert lead.object_id == "w:greek", g.candidates
    assert FULL_MATCH_NOTE in lead.justification, lead
    assert all(lead.score - s >= ALL_FACTS_BONUS for i, s in scores.items() if i != "w:greek"), \
        scores
    reqs = ask(interp, g.anchors, g.candidates, sws, reasoner_id="r0")
    assert {r.object_id for r in reqs} == {"w:greek"}, reqs


def test_a_nearer_one_that_meets_the_side_alone_is_no_full_match() -> None:
    """Guard: the nearest on the side is lifted only when it confirms a fact of its own; a
    church of no stated kind ("the church north of X") keeps the faded value, and the nearer one
    still ranks first."""
    sws = world(_old_town(), "sides002", origin=(48.14, 11.57))
    text = "the church north of the Marienkirche"
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert not any(FULL_MATCH_NOTE in c.justification for c in g.candidates), g.candidates


def test_a_place_of_another_religion_is_settled_against_a_denomination() -> None:
    prayer = tagged("n:p", Point(0, 0), classify_point, amenity="place_of_worship",
                    religion="muslim", name="Gebetsraum")
    unsaid = tagged("n:c", Point(0, 0), classify_point, amenity="place_of_worship",
                    religion="christian", name="Kapelle")
    assert faith_fact(prayer, "greek_orthodox") < faith_fact(unsaid, "greek_orthodox") == 0.5
