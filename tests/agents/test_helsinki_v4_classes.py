"""Reading and Judge classes of issue 11 (blind helsinki-unseen-v4). Invented sentences and maps."""

from __future__ import annotations

from dataclasses import replace
from types import MappingProxyType

import pytest
from shapely.geometry import Point, box

from tests.agents.conftest import FRAME, obj
from worlds_flow.agents.base import make_agents
from worlds_flow.agents.grounding.facts import NAMED_TARGET_NOTE
from worlds_flow.agents.grounding.kinds import settled_against, subtype_fact
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.records import Candidate, Interpretation, Outcome, ReasonerRecord, Verdict
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


@pytest.mark.parametrize("text", [
    "hi! i'm after the building with 9 storeys that stands right next to Birch Square",
    "I'm after the building with 9 storeys right next to Birch Square",
    "we are after the building with 9 storeys next to Birch Square",
])
def test_what_the_speaker_is_after_is_sought(text: str) -> None:
    """Before: "after" in "I'm after the building" read as a place passed on the way ("after
    X", near it), so the building became an anchor and the sought object had no class (helsinki
    v4 014: no commitment)."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.attributes.get("levels")) == ("building", "9"), interp
    assert [(a.phrase, a.relation) for a in interp.anchors] == [("Birch Square", "next_to")]


def test_after_a_place_on_the_way_is_still_near_it() -> None:
    """Guard: "after" not following the speaker stays a place on the way."""
    interp, _ = interpret("The red car parked just after the bank on Elm Street")
    assert "near" in {a.relation for a in interp.anchors}, interp


def _sculpture_world() -> StructuredWorldState:
    objs = [
        obj("osm:node/1", "poi", "artwork", Point(0, 0), "Sea Maiden", tourism="artwork",
            artwork_type="sculpture"),
        obj("osm:node/2", "poi", None, Point(40, 10), "Paper Company Ltd", office="company"),
        obj("osm:node/3", "poi", "bus_stop", Point(-30, 5), "Market Square",
            highway="bus_stop"),
        obj("osm:way/4", "water", "basin", box(-5, -5, 5, 5), water="basin"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:sculpture-world", content_hash="sculpture01"))


def test_an_artwork_is_what_people_call_a_statue() -> None:
    """The map tags a statue tourism=artwork (artwork_type=sculpture / statue), a monument
    historic=memorial: neither settles against the word; a bus stop still does."""
    world = _sculpture_world()
    statue = world.get("osm:node/1")
    assert subtype_fact(statue, "statue") == 1.0
    assert not settled_against(statue, "statue")
    memorial = obj("osm:node/5", "poi", "memorial", Point(0, 0), "War Memorial",
                   historic="memorial")
    assert not settled_against(memorial, "monument")
    assert not settled_against(obj("osm:node/6", "poi", "artwork", Point(0, 0), "Mural",
                                   tourism="artwork"), "statue")
    assert settled_against(world.get("osm:node/3"), "statue")


def test_the_judge_commits_the_named_statue() -> None:
    """Before: "the Sea Maiden statue" ranked the named artwork first in every reading, the eye
    could not tell a statue (UNKNOWN), and the Judge set the artwork aside as settled against
    "statue", committing a company's office point instead (helsinki v4 001)."""
    interp = Interpretation(target="statue", target_class="poi", target_subtype="statue",
                            in_prior=True)
    cands = (("osm:node/1", 1.0, f"{NAMED_TARGET_NOTE} as the target ('Sea Maiden')"),
             ("osm:node/2", 0.48, ""), ("osm:node/3", 0.27, ""))
    recs = [ReasonerRecord(reasoner_id=f"r{k}", seed=k, interpretation=interp,
                           candidates=tuple(Candidate(object_id=i, score=s, justification=j)
                                            for i, s, j in cands)) for k in range(3)]
    vs = [Verdict(request_id=f"r{k}:q1", object_id="osm:node/1", observation_ref="p0s0",
                  outcome=Outcome.UNKNOWN, confidence=0.2, source="visual") for k in range(3)]
    for extensions_left in (2, 0):
        d = make_agents().judge.decide(instruction="x", records=recs, verdicts=vs,
                                       sws=_sculpture_world(), pass_index=1,
                                       extensions_left=extensions_left)
        assert d.action == "commit" and d.target_id == "osm:node/1", d


@pytest.mark.parametrize("text", [
    "There are two underground car park points named Oak Yard on the map. Go to the one south "
    "of Elm Hall.",
    "Find the bus stop marker called Oak Yard, next to the bank.",
])
def test_a_name_after_how_the_map_draws_it_is_the_targets(text: str) -> None:
    """Before: a word for how the map draws the object ("points", "marker") between the class
    noun and "named" hid the name, so the two same-named car parks were never candidates
    (helsinki v4 013: recall miss)."""
    interp, _ = interpret(text)
    assert "Oak Yard" in {a.phrase for a in interp.anchors if a.named}, interp
    assert interp.target_class in ("parking", "road"), interp


def test_a_named_car_park_point_is_a_candidate() -> None:
    """Grounding: both car parks of the name are candidates, and the stated side ranks them."""
    objs = [
        obj("osm:node/10", "parking", "underground", Point(0, -150), "Oak Yard",
            amenity="parking", parking="underground"),
        obj("osm:node/11", "parking", "underground", Point(0, 150), "Oak Yard",
            amenity="parking", parking="underground"),
        obj("osm:way/12", "parking", "surface", box(80, -20, 110, 10), amenity="parking",
            parking="surface"),
        obj("osm:way/13", "building", "university", box(-20, -20, 20, 20), "Elm Hall",
            building="university"),
    ]
    world = StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:oak-yard", content_hash="oakyard01"))
    interp, parse = interpret("There are two underground car park points named Oak Yard on "
                              "the map. Go to the one south of Elm Hall, the university "
                              "building.")
    cands = ground(interp, parse, world, seed=0).candidates
    assert {"osm:node/10", "osm:node/11"} <= {c.object_id for c in cands}, cands
    assert max(cands, key=lambda c: c.score).object_id == "osm:node/10", cands


def _campus_world() -> StructuredWorldState:
    college = obj("osm:way/20", "school", "college", box(100, -60, 200, 30),
                  "Ruotsalainen kirjainten koulu", amenity="college")
    college = replace(college, names=MappingProxyType({
        "name": "Ruotsalainen kirjainten koulu", "name:en": "Swedish school of letters"}))
    objs = [
        college,
        obj("osm:way/21", "park", "park", box(-100, -100, 50, 100), "Elm Park", leisure="park"),
        obj("osm:way/22", "building", "yes", box(120, -40, 170, 0), building="yes"),
        obj("osm:way/23", "building", "yes", box(60, -140, 110, -110), building="yes"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:campus", content_hash="campus01"))


def test_a_campus_reads_as_a_school_and_is_one() -> None:
    """Before: "campus" was no object noun, and read as a plural ("-s")."""
    interp, _ = interpret("the campus east of Elm Park")
    assert (interp.target_class, interp.count) == ("school", 1), interp


def test_a_named_college_called_a_campus_block_is_the_target() -> None:
    """Before: "the Swedish school of social sciences, the whole campus block ... east of
    Kaisaniemi Park" sought a building, and the college the name (name:en) resolves to, a school
    area, was of no class the words said: never a candidate (helsinki v4 009: recall miss)."""
    text = ("ok so the Swedish school of letters, the whole campus block of roughly 9,000 m2 "
            "east of Elm Park, that's where I want to go")
    interp, parse = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("building", "school"), interp
    g = ground(interp, parse, _campus_world(), seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:way/20", g.candidates
    assert g.target_class == "school"
    # The Reasoner's record seeks the named object's class, so the Judge can commit to it
    rec = make_agents().reasoner.plan(text, _campus_world(), reasoner_id="r0", seed=0)
    assert rec.interpretation.target_class == "school", rec.interpretation
    assert rec.candidates[0].object_id == "osm:way/20"
