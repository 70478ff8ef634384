"""A named point inside a building, and a named object sought after the way there (issue 11,
london-unseen-v11 003/013/004). Invented sentences and maps."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.conftest import FRAME, obj
from worlds_flow.agents.base import make_agents
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _library_world() -> StructuredWorldState:
    """The Elm Library is a library point inside an unnamed arts-centre building, beside a
    restaurant point in the same building; a pub building stands beside it; the Oak Library
    point lies 150 m south."""
    objs = [
        obj("osm:way/30", "amenity", "arts_centre", box(0, 0, 60, 40), also=("building",),
            building="yes", amenity="arts_centre"),
        obj("osm:node/31", "amenity", "library", Point(12, 30), "Elm Library",
            amenity="library"),
        obj("osm:node/32", "amenity", "restaurant", Point(45, 10), "Joe's",
            amenity="restaurant"),
        obj("osm:way/33", "building", "yes", box(0, -170, 40, -130), "Oak House", building="yes"),
        obj("osm:node/34", "amenity", "library", Point(20, -150), "Oak Library",
            amenity="library"),
        obj("osm:way/35", "amenity", "pub", box(80, 0, 120, 40), "The Old Bell",
            also=("building",), building="yes", amenity="pub"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:libraries", content_hash="library01"))


def _commit(text: str, sws: StructuredWorldState) -> str | None:
    agents = make_agents()
    recs = [agents.reasoner.plan(text, sws, reasoner_id=f"r{k}", seed=k) for k in range(3)]
    d = agents.judge.decide(instruction=text, records=recs, verdicts=[], sws=sws, pass_index=0,
                            extensions_left=0)
    return d.target_id


def test_a_named_library_point_in_a_building_is_committed() -> None:
    """Before: "Elm Library please" read the class from the name's head (a building), and the
    Judge then committed only a building: the unnamed one around the library point, 20-30 m from
    it (london-unseen-v11 003: committed the Barbican's building, 29 m off)."""
    text = "Elm Library please"
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_name) == ("building", "Elm Library"), interp
    sws = _library_world()
    rec = make_agents().reasoner.plan(text, sws, reasoner_id="r0", seed=0)
    assert (rec.interpretation.target_class, rec.interpretation.target_subtype) == (
        "amenity", "library"), rec.interpretation
    assert _commit(text, sws) == "osm:node/31"


def test_a_named_library_north_of_another_is_committed_not_its_neighbours() -> None:
    """Before: "Elm Library, it's north of Oak Library." committed a building north of the Oak
    Library, not the library point (london-unseen-v11 013: committed a pub building 180 m off;
    with the point's class but not its kind, a restaurant point there outscored it)."""
    assert _commit("Elm Library, it's north of Oak Library.", _library_world()) == "osm:node/31"


def test_a_named_building_the_words_call_a_building_stays_a_building() -> None:
    """Guard: "the building named X" says the class itself: it is no name's head."""
    text = "the building named Elm Library"
    sws = _library_world()
    rec = make_agents().reasoner.plan(text, sws, reasoner_id="r0", seed=0)
    assert rec.interpretation.target_class == "building", rec.interpretation


def test_a_named_object_found_after_the_way_there_is_sought() -> None:
    """Before: "Head down to the river and find Blackfriars Millennium Pier" sought the river
    (the way there), the pier only an anchor (london-unseen-v11 004: recall miss)."""
    interp, _ = interpret("Head down to the river and find Elm Pier, roughly 560 m2.")
    assert (interp.target_class, interp.target_subtype, interp.target_name) == (
        "landuse", "pier", "Elm Pier"), interp
    assert ("river", "near") in {(a.phrase, a.relation) for a in interp.anchors}, interp


def test_a_generic_object_found_after_the_way_there_is_still_sought() -> None:
    """Guard: the same order with a class noun ("find the fountain") already sought it."""
    interp, _ = interpret("Go to the park and find the fountain.")
    assert (interp.target_class, interp.target_subtype) == ("water", "fountain"), interp
    assert [(a.phrase, a.relation) for a in interp.anchors] == [("park", "near")], interp
