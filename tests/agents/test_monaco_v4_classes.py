"""Failure classes of blind monaco-unseen-v4 (issue 11): the map's sport=football for the
"football pitch" (006), the order that separates two full matches once their capped scores read
alike (007, "the western one of the pair"), and French names written in lower case, led by a
class word that is an English word too (012, "place de la liberation", "boulevard de la
republique")."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.conftest import FRAME, obj
from worlds_flow.agents.base import make_agents
from worlds_flow.agents.grounding.kinds import settled_against, subtype_fact
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.records import Outcome, Verdict
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def test_a_pitch_the_map_tags_sport_football_is_the_football_pitch_sought() -> None:
    """Before: sport=football was settled against the reading's soccer, so the Judge dropped the
    named Stade Municipal (7888 m2, every check passed) for a sport=soccer look-alike."""
    pitch = obj("osm:way/40", "pitch", "football", box(0, 0, 60, 100), "Stade Municipal",
                leisure="pitch", sport="football")
    assert interpret("The football pitch called Stade Municipal.")[0].target_subtype == "soccer"
    assert not settled_against(pitch, "soccer")
    assert subtype_fact(pitch, "soccer") == 1.0
    # Guard: another sport is still settled against it
    tennis = obj("osm:way/41", "pitch", "tennis", box(0, 0, 10, 10), leisure="pitch",
                 sport="tennis")
    assert settled_against(tennis, "soccer")


def _pair_world() -> StructuredWorldState:
    # Two unnamed parks of about 4,000 m2 side by side on the boulevard; the western one has the
    # larger id, so an id tie-break picks the eastern one
    objs = [
        obj("osm:way/52", "park", "park", box(-70, 5, 0, 65), leisure="park"),
        obj("osm:way/51", "park", "park", box(6, 5, 72, 65), leisure="park"),
        obj("osm:way/53", "road", "primary", LineString([(-150, 0), (150, 0)]),
            "Boulevard des Moulins", highway="primary"),
        obj("osm:way/54", "building", "yes", box(-40, -60, -10, -30), building="yes"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:pair-world", content_hash="pairworld01"))


def test_equal_evidence_keeps_the_western_one_of_the_pair_first() -> None:
    """Before: both parks are full matches, so their candidate scores cap at 1 and the ordinal's
    bonus is only in the order; the same PASS on each then re-ranked them by id, and every
    retained Reasoner led with the eastern park."""
    sws = _pair_world()
    text = ("On Boulevard des Moulins there are two unnamed parks of about 4,000 m2 each, side "
            "by side. Go to the western one of the pair.")
    agents = make_agents()
    rec = agents.reasoner.plan(text, sws, reasoner_id="r0", seed=0)
    assert rec.leading.object_id == "osm:way/52", rec.candidates
    vs = [Verdict(request_id=f"r0:x{k}", object_id=oid, observation_ref="p0s0",
                  outcome=Outcome.PASS, confidence=0.9, source="geometric")
          for k, oid in enumerate(("osm:way/52", "osm:way/51"))]
    new = agents.reasoner.update(rec, vs, sws)
    assert new.leading.object_id == "osm:way/52", new.candidates


def test_a_lower_case_french_square_and_boulevard_are_names() -> None:
    """Before: "place" and "boulevard" (English words too) led no lower-case name, so the whole
    description read as nothing: no class, no anchor, no candidate, no commitment."""
    interp, _ = interpret("place de la liberation, beausoleil, on boulevard de la republique")
    assert (interp.target_class, interp.target_name) == ("plaza", "place de la liberation")
    assert ("boulevard de la republique", "along", "road") in [
        (a.phrase, a.relation, a.cls) for a in interp.anchors]
    interp, _ = interpret("the cafe on boulevard des moulins")
    assert [(a.phrase, a.cls) for a in interp.anchors] == [("boulevard des moulins", "road")]


def test_the_english_place_and_boulevard_stay_common_words() -> None:
    """Guard: without the French article after it the word leads no name."""
    assert interpret("the place where the road ends")[0].target_name is None
    interp, _ = interpret("go along the boulevard to the park")
    assert interp.target_class == "park" and interp.target_name is None
