"""Failure classes the london missions v4 exposed (issue 11), one rule per test, on invented
sentences and an invented map: the pick of a named place's contents may follow in the same
sentence ("X has several lawns inside it; find the biggest of them"); an institution named for
whom it serves is one name ("the Elm School for Girls"); "its side" after a pick points back to
the place named before it, not to a street named after it; "large" holds for a garden that is
large among its kind around, though one outsized garden is twice its size; behind a full-match
leader, a look-alike asked only what the map answers gets no stop."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import building
from worlds_flow.agents.grounding.facts import FACT_OK, FULL_MATCH_NOTE
from worlds_flow.agents.grounding.object_facts import size_fact
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.records import Candidate
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _anchors(text: str) -> list[tuple[str, str]]:
    _it, parse = interpret(text)
    return [(a.phrase, a.relation) for a in parse.anchors]


def test_the_pick_of_a_named_places_contents_in_the_same_sentence() -> None:
    it, parse = interpret("Rook Green has several lawns inside it; find the biggest of them.")
    assert (it.target_class, it.count) == ("grass", 1)
    assert it.superlative is not None and it.superlative.kind == "largest"
    # "inside it" is the green again: the lawns are no anchor of their own
    assert [(a.phrase, a.relation) for a in parse.anchors] == [("Rook Green", "inside")]


@pytest.mark.parametrize(("text", "name"), [
    ("The pond on the south side of the Elm School for Girls, near St Anne's Church.",
     "Elm School for Girls"),
    ("The car park behind the Royal Hospital for Sick Children.",
     "Royal Hospital for Sick Children"),
])
def test_an_institution_named_for_whom_it_serves_is_one_name(text: str, name: str) -> None:
    assert name in [p for p, _r in _anchors(text)]


def test_for_after_a_name_that_serves_no_one_still_ends_it() -> None:
    """"the car park for Elm Hall": a hall is named for no one, "for" opens a relation."""
    it, parse = interpret("The bench by Elm Hall for Mill Lane.")
    assert "Elm Hall" in [a.phrase for a in parse.anchors]


def test_its_side_after_a_pick_is_the_side_of_the_place_named_before() -> None:
    anchors = _anchors("Of the gardens around St Anne's Church, find the one at its north-east "
                       "side, on Mill Lane.")
    assert ("St Anne's Church", "northeast_of") in anchors
    assert ("Mill Lane", "along") in anchors
    assert not [r for p, r in anchors if p == "Mill Lane" and r.endswith("_of")]


def _o(oid: str, cls: str, geom, subtype: str | None = None, **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType(dict(names)), tags=MappingProxyType({}))


@pytest.fixture(scope="module")
def gardens() -> StructuredWorldState:
    """A 3300 m² garden between "Mill Hall" and the "Corn Museum"; an outsized 7000 m² garden
    100 m off; small gardens around."""
    objs = [
        building("osm:way/1", box(0, 0, 40, 40), name="Mill Hall"),
        building("osm:way/2", box(100, 0, 160, 40), tags={"tourism": "museum"},
                 name="Corn Museum"),
        _o("osm:way/10", "park", box(40, 0, 100, 55), "garden"),  # 3300 m², touches both
        _o("osm:way/11", "park", box(0, 140, 100, 210), "garden"),  # 7000 m²
        _o("osm:way/12", "park", box(-60, 0, -40, 20), "garden"),
        _o("osm:way/13", "park", box(180, 0, 200, 25), "garden"),
        _o("osm:way/14", "park", box(0, 60, 30, 80), "garden"),
        _o("osm:way/15", "park", box(120, 60, 145, 80), "garden"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(51.5, -0.1), source="memory:gardens",
                                    content_hash="gardens00001")
    return StructuredWorldState(prior)


def test_large_holds_for_a_garden_large_among_its_kind(gardens) -> None:
    pool = [gardens.get(f"osm:way/{i}") for i in range(10, 16)]
    assert size_fact(gardens.get("osm:way/10"), pool, "large") >= FACT_OK
    assert size_fact(gardens.get("osm:way/12"), pool, "large") < FACT_OK
    assert size_fact(gardens.get("osm:way/12"), pool, "small") >= FACT_OK


@pytest.mark.parametrize("seed", range(3))
def test_a_large_garden_touching_both_places_is_a_full_match(gardens, seed: int) -> None:
    text = "A large garden next to Mill Hall; it also touches the Corn Museum."
    interp, parse = interpret(text)
    g = ground(interp, parse, gardens, seed=seed, instruction=text)
    lead = g.candidates[0]
    assert lead.object_id == "osm:way/10"
    assert FULL_MATCH_NOTE in lead.justification


@pytest.fixture(scope="module")
def street() -> StructuredWorldState:
    """"Mill Street" with six buildings along it: one of 12 storeys, the others of 3 to 5 or of
    no mapped count."""
    objs: list[WorldObject] = [
        _o("osm:way/1", "road", LineString([(0, 0), (600, 0)]), "residential",
           name="Mill Street"),
        building("osm:way/10", box(250, 5, 290, 40), "commercial", levels=12),
    ]
    for k, lv in enumerate((3, 4, 5, None, 4)):
        x = 20 + 45 * k if k < 3 else 330 + 45 * (k - 3)
        objs.append(building(f"osm:way/{11 + k}", box(x, 5, x + 35, 40), levels=lv))
    prior = PriorLayer.from_objects(objs, LocalFrame(51.5, -0.1), source="memory:street",
                                    content_hash="street000001")
    return StructuredWorldState(prior)


def _asked(text: str, sws: StructuredWorldState, seed: int = 0) -> tuple[str, set[str]]:
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=seed, instruction=text)
    interp = interp.model_copy(update={"anchors": tuple(g.anchors)})
    reqs = ask(interp, tuple(g.anchors), tuple(g.candidates), sws, reasoner_id="r0")
    return g.candidates[0].object_id, {r.object_id for r in reqs}


@pytest.mark.parametrize("seed", range(3))
def test_look_alikes_asked_only_what_the_map_answers_get_no_stop(street, seed: int) -> None:
    lead, asked = _asked("Which building on Mill Street is the tallest one? Fly to it.", street,
                         seed)
    assert lead == "osm:way/10"
    assert asked == {"osm:way/10"}


def test_look_alikes_with_a_question_the_eye_answers_are_still_asked(street) -> None:
    lead, asked = _asked("The tallest building on Mill Street, the one with a red roof.", street)
    assert lead == "osm:way/10"
    assert len(asked) > 1




def test_behind_a_tie_the_look_alikes_are_still_asked(street) -> None:
    """Two leaders tie: the Judge, which sees no grounding score, tells them from the rest by
    the map's answers about the rest, so the rest stay asked; behind a lone leader they go."""
    text = "The building on Mill Street."
    interp, parse = interpret(text)
    g = ground(interp, parse, street, seed=0, instruction=text)
    interp = interp.model_copy(update={"anchors": tuple(g.anchors)})
    full = f"along Mill Street: pass; satisfies all 1 {FULL_MATCH_NOTE}"

    def cand(oid: str, score: float) -> Candidate:
        return Candidate(object_id=oid, score=score, justification=full)

    tied = (cand("osm:way/10", 0.95), cand("osm:way/11", 0.94), cand("osm:way/12", 0.8))
    asked = {r.object_id for r in ask(interp, tuple(g.anchors), tied, street, reasoner_id="r0")}
    assert asked == {"osm:way/10", "osm:way/11", "osm:way/12"}
    lone = (cand("osm:way/10", 0.95), cand("osm:way/12", 0.8))
    asked = {r.object_id for r in ask(interp, tuple(g.anchors), lone, street, reasoner_id="r0")}
    assert asked == {"osm:way/10"}
