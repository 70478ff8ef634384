"""Reading and grounding classes of issue 11 (blind helsinki-unseen-v2). Invented sentences."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import building
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


@pytest.mark.parametrize("text", [
    "The biggest pier on this stretch of shore, roughly 300 m2.",
    "A small jetty east of Birch Beach.",
    "The smaller of the two piers next to Alder Harbour.",
])
def test_a_pier_reads_as_the_map_tags_it(text: str) -> None:
    """Before: "pier" and "jetty" were no object nouns, so the target had no class and nothing
    was sought; the map tags both man_made=pier, a landuse area of the SWS."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("landuse", "pier"), interp


@pytest.mark.parametrize(("text", "cls"), [
    ("Elm Square has a fountain and benches around it. The one I mean is the bench closest to "
     "the fountain.", "amenity"),
    ("In Birch Square there's the old statue of Mary Hale, with trees dotted around it. The one "
     "I'm after is the tree nearest the statue.", "tree"),
    ("There is a big car park behind Ash Hall; the one we are looking for is the small park "
     "south of it.", "park"),
])
def test_the_one_i_mean_is_states_the_target(text: str, cls: str) -> None:
    """Before: only "the target is ..." stated the sought object; "The one I mean is the tree
    ..." after a sentence setting out a square and its statue left the square (or the statue)
    sought, with the tree never a candidate."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp


def test_the_noun_repeating_a_statue_of_someone_is_that_statue() -> None:
    """Before: "the statue" after "the old statue of Mary Hale" was any statue near the other
    anchors, so "the tree nearest the statue" ranked the trees by another statue."""
    interp, _ = interpret("In Birch Square there's the old statue of Mary Hale, with trees "
                          "around it. The one I mean is the tree nearest the statue.")
    sup = interp.superlative
    assert sup is not None and sup.kind == "closest_to" and sup.anchor is not None, interp
    lead = interp.anchors[sup.anchor]
    assert lead.named and lead.phrase == "Mary Hale", interp
    assert not any(a.phrase == "statue" for a in interp.anchors), interp


@pytest.mark.parametrize(("text", "name"), [
    ("There is only one covered market in the old town: Oak Market Hall.", "Oak Market Hall"),
    ("Just one playground in this park: Elm Play Corner, the small one.", "Elm Play Corner"),
    ("Just 1 market hall in this part of town: Birch Hall, the old market hall.", "Birch Hall"),
])
def test_a_name_after_a_colon_names_the_counted_target(text: str, name: str) -> None:
    """Before: the name the colon sets after "only one N ..." was a landmark near the target,
    so the one market hall of the map was never sought by its name."""
    interp, _ = interpret(text)
    assert interp.target_name == name, interp


def _water(oid: str, geom, subtype: str | None = "water") -> WorldObject:
    return WorldObject(id=oid, cls="water", subtype=subtype, footprint=geom,
                       tags=MappingProxyType({"natural": "water"}))


@pytest.fixture(scope="module")
def museum_pools() -> StructuredWorldState:
    """"Elm Museum" with two ornamental pools mapped natural=water: one touching it (300 m²),
    a larger one 5 m off (400 m²); a lake of 20000 m² 40 m off; no swimming pool anywhere."""
    objs = [
        building("osm:way/1", box(0, 0, 60, 40), name="Elm Museum"),
        _water("osm:way/2", box(60, 0, 80, 15)),  # 300 m², touching
        _water("osm:way/3", box(0, -25, 20, -5)),  # 400 m², 5 m south
        _water("osm:way/4", box(100, 0, 300, 100), "lake"),  # a lake, no pool
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(60.17, 24.93), source="memory:pools",
                                    content_hash="pools0000001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("seed", range(3))
def test_a_pool_the_map_holds_as_still_water(museum_pools, seed: int) -> None:
    """Before: with no leisure=swimming_pool near the museum, the pools were sought as unmapped
    (the lawns and buildings around), never the mapped water. (Which of the two is the larger
    one the superlative settles; with one of them only near the 3 m limit of "next to" it does
    not rank them yet: not fixed, see ground19h.md.)"""
    text = "Larger of the two pools next to Elm Museum."
    interp, parse = interpret(text)
    assert interp.target_class == "swimming_pool"
    g = ground(interp, parse, museum_pools, seed=seed, instruction=text)
    assert {c.object_id for c in g.candidates} == {"osm:way/2", "osm:way/3"}, g.candidates


@pytest.mark.parametrize(("text", "cls", "name", "levels"), [
    ("Walking east along Mill Street from the station, the four-storey Corn Exchange is the "
     "building on your left.", "building", "Corn Exchange", "4"),
    ("Heading south down Elm Road from the bridge, the Alder House is the building at the "
     "corner.", "building", "Alder House", None),
])
def test_a_walk_opening_the_sentence_and_a_name_given_a_class_by_its_copula(
        text: str, cls: str, name: str, levels: str | None) -> None:
    """Before: the street walked up ("Walking east along Mill Street from ..., ") was read as
    the target's own name (a road), and "NAME is the building" gave the name no class."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_name) == (cls, name), interp
    assert interp.attributes.get("levels") == levels, interp


@pytest.mark.parametrize(("text", "cls"), [
    ("Coming along Oak Lane from the church, pass the Birch Hall building; the small garden "
     "on the east side of Birch Hall is the target.", "park"),
    ("Past the old mill on Corn Street, the little lawn beside the library is the target.",
     "grass"),
])
def test_the_subject_of_is_the_target_is_sought(text: str, cls: str) -> None:
    """Before: "... is the target" was no statement of the target (only "the target is ..."),
    so the building passed on the way was sought."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp


@pytest.mark.parametrize(("text", "cls"), [
    ("One block north of Elm Hall stands the library.", "amenity"),
    ("Two streets east of the station is a small park.", "park"),
    ("1 street north of Elm Hall, across Mill Road, stands the library building.", "building"),
])
def test_a_count_of_streets_before_a_relation_is_no_object(text: str, cls: str) -> None:
    """Before: "1 street north of X" was read as the street sought (or "one block" as a
    building), not as how far north of X the target stands."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp
    assert [a.relation for a in interp.anchors][:1] in (["north_of"], ["east_of"]), interp


def test_is_the_target_takes_its_own_subject() -> None:
    """The subject of "is the target" is the object right before it with no other verb
    between ("The car is not important, the car park is the target": the car park)."""
    interp, _ = interpret("A grey car park next to the sports hall on Mill Rd. The car is not "
                          "important, the car park is the target.")
    assert interp.target_class == "parking", interp


@pytest.mark.parametrize(("text", "cls"), [
    ("A 14-storey residential block on Quarry Road.", "building"),
    ("This is the taller of the two tower blocks at the west end of Elm roundabout.",
     "building"),
])
def test_a_block_sought_is_no_counted_way(text: str, cls: str) -> None:
    """"A ... block on X" and "the two tower blocks at the west end of X" are the buildings
    sought: only a count (no article) right before a compass relation measures a way."""
    interp, _ = interpret(text)
    assert interp.target_class == cls, interp
