"""Generic anchors of a description that names no place (issue 11, vancouver-unseen-v5 017: "the
tennis courts ... on the school grounds just south of the soccer pitch"): with nothing named,
grounding sought the anchors around nothing, placed none of them and guessed among every tennis
court of the map. Now they are the objects of their class by the objects sought, and the
candidate that meets the relations to both (inside a school AND south of a soccer pitch) leads
those that meet one. Invented sentence and map."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import box

from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _pitch(oid: str, geom, sport: str) -> WorldObject:
    return WorldObject(id=oid, cls="pitch", subtype=sport, footprint=geom,
                       tags=MappingProxyType({"leisure": "pitch", "sport": sport}))


def _school(oid: str, geom) -> WorldObject:
    return WorldObject(id=oid, cls="school", subtype="school", footprint=geom,
                       tags=MappingProxyType({"amenity": "school"}))


@pytest.fixture(scope="module")
def playing_fields() -> StructuredWorldState:
    """A school ground with a soccer pitch, a tennis court just south of it and another in the
    ground's north-east corner; far east, a soccer pitch with a tennis court just south of it
    and no school; further off, a lone tennis court."""
    objs = [
        _school("s:ground", box(0, 0, 200, 300)),
        _pitch("p:soccer", box(50, 150, 150, 220), "soccer"),
        _pitch("t:target", box(80, 100, 110, 140), "tennis"),
        _pitch("t:school_only", box(160, 240, 190, 290), "tennis"),
        _pitch("p:soccer_east", box(850, 150, 950, 220), "soccer"),
        _pitch("t:south_only", box(880, 100, 910, 140), "tennis"),
        _pitch("t:alone", box(2000, 2000, 2030, 2040), "tennis"),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(49.2, -123.1), source="memory:fields",
                                    content_hash="fields000001")
    return StructuredWorldState(prior)


TEXT = ("There are a soccer pitch and tennis courts side by side here; I want the tennis courts, "
        "the ones on the school grounds just south of the soccer pitch.")


def test_unnamed_anchors_are_placed_and_both_relations_rank(playing_fields) -> None:
    interp, parse = interpret(TEXT)
    assert (interp.target_class, interp.target_subtype) == ("pitch", "tennis"), interp
    assert not any(a.named for a in parse.anchors), parse.anchors
    for seed in range(3):
        g = ground(interp, parse, playing_fields, seed=seed, instruction=TEXT)
        assert not g.unresolved, g.unresolved
        assert g.anchor_objects["school grounds"][0].id == "s:ground", g.anchor_objects
        pitches = g.anchor_objects["soccer pitch"]
        assert all(o.subtype != "tennis" for o in pitches), pitches  # another kind of pitch
        assert g.candidates[0].object_id == "t:target", g.candidates
        assert g.candidates[0].score > g.candidates[1].score, g.candidates


def test_a_named_anchor_keeps_its_own_search(playing_fields) -> None:
    """With a place named, generic anchors are still sought around it only."""
    text = "The tennis court just south of the soccer pitch, next to Nowhere Lane."
    interp, parse = interpret(text)
    assert any(a.named for a in parse.anchors), parse.anchors
    g = ground(interp, parse, playing_fields, seed=0, instruction=text)
    assert "soccer pitch" not in g.anchor_objects, g.anchor_objects


def test_an_anchor_of_the_class_and_kind_sought_places_nothing() -> None:
    """A park west of "the botanical garden", a park of no kind by a garden on a map that tags
    no park a garden: every park is by some park, so the anchor tells none apart and stays
    unplaced (helsinki-unseen-v3 001 took a park by some park, arbitrary among the map's
    parks). (Before issue 11's vancouver v7 011 both read as parks of no kind.)"""
    parks = [WorldObject(id=oid, cls="park", subtype=None, footprint=geom,
                         tags=MappingProxyType({"leisure": "park"}))
             for oid, geom in (("k:garden", box(0, 0, 100, 100)), ("k:west", box(-60, 20, -10, 80)),
                               ("k:far", box(3000, 0, 3050, 50)))]
    sws = StructuredWorldState(PriorLayer.from_objects(
        parks, LocalFrame(60.2, 24.9), source="memory:parks", content_hash="parks0000001"))
    text = "there's a small park on the west side of the botanical garden. head there please"
    interp, parse = interpret(text)
    assert [(a.head_class, a.head_subtype) for a in parse.anchors] == [
        (interp.target_class, "garden")], (interp, parse.anchors)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert "botanical garden" not in g.anchor_objects, g.anchor_objects
