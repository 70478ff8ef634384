"""A size stated against another place, and a garden the map tags by its use (issue 11,
munich-unseen-v3): "about a quarter the size of X" / "as big as X" measure the target by X, a
yardstick that may lie anywhere, not a place it is near; "the beer garden by X" is the map's
amenity=biergarten, an object of the umbrella class, not a park. Invented sentences and an
invented map."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import box

from worlds_flow.agents.base import make_agents
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.records import Candidate, Interpretation, Outcome, ReasonerRecord, Verdict
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _o(oid: str, cls: str, subtype: str | None, geom, name: str | None = None,
       **tags: str) -> WorldObject:
    names = {"name": name} if name else {}
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType(names), tags=MappingProxyType(dict(tags)))


@pytest.fixture(scope="module")
def palace() -> StructuredWorldState:
    """The Kingsgate Palace (120 x 80 m); against its south side a 500 m² beer garden
    (amenity=biergarten) and a 900 m² courtyard garden; Rowan Square, 2000 m², 600 m east."""
    objs = [
        _o("r:palace", "poi", "attraction", box(0, 0, 120, 80), "Kingsgate Palace",
           tourism="attraction"),
        _o("w:beer", "amenity", "biergarten", box(10, -20, 35, 0), "The Vine",
           amenity="biergarten"),
        _o("w:court", "park", "garden", box(60, -30, 90, 0), leisure="garden"),
        _o("w:square", "plaza", None, box(700, 0, 740, 50), "Rowan Square",
           highway="pedestrian", area="yes"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(48.1, 11.6), source="memory:palace",
                                    content_hash="palace000001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("said", ["about a quarter the size of Rowan Square",
                                  "half the size of the Rowan Square",
                                  "twice the size of Rowan Square", "as big as Rowan Square"])
def test_a_size_stated_against_a_place_is_no_anchor(said: str) -> None:
    interp, _parse = interpret(f"The lawn next to the Kingsgate Palace, {said}.")
    assert [(a.phrase, a.relation) for a in interp.anchors] == [
        ("Kingsgate Palace", "next_to")], interp.anchors


def test_the_size_of_a_place_is_still_read_as_a_place_elsewhere() -> None:
    interp, _parse = interpret("The lawn next to the Kingsgate Palace, near Rowan Square.")
    assert ("Rowan Square", "near") in [(a.phrase, a.relation) for a in interp.anchors]


def test_a_beer_garden_is_read_as_a_garden_of_that_use() -> None:
    interp, _parse = interpret("the beer garden behind the pub on Haddow Street")
    assert (interp.target_class, interp.target_subtype) == ("park", "biergarten"), interp


def test_the_beer_garden_is_the_maps_biergarten_not_a_garden_beside_it(palace) -> None:
    text = ("There's a beer garden tucked against the Kingsgate Palace, about 500 m2 - about a "
            "quarter the size of Rowan Square. Go there please.")
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, palace, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "w:beer", g.candidates
        court = next((c for c in g.candidates if c.object_id == "w:court"), None)
        assert court is None or g.candidates[0].score - court.score > 0.1, g.candidates


def test_the_judge_commits_the_biergarten_the_readings_lead_with(palace) -> None:
    """The readings lead with the amenity=biergarten and a look passed it: the Judge's pool of
    the class sought (park) keeps it, not only the parks behind it."""
    interp = Interpretation(target="garden", target_class="park", target_subtype="biergarten",
                            in_prior=True)
    recs = [ReasonerRecord(reasoner_id=f"r{k}", seed=k, interpretation=interp, candidates=(
        Candidate(object_id="w:beer", score=1.0, justification=""),
        Candidate(object_id="w:court", score=0.4, justification=""))) for k in range(3)]
    vs = [Verdict(request_id="r0:q1", object_id="w:beer", observation_ref="p0s0",
                  outcome=Outcome.PASS, confidence=0.95, source="geometric")]
    d = make_agents().judge.decide(instruction="x", records=recs, verdicts=vs, sws=palace,
                                   pass_index=0, extensions_left=0)
    assert d.action == "commit" and d.target_id == "w:beer", d.ranking
