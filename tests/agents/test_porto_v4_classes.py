"""Failure classes of blind porto-unseen-v4 (issue 11), on invented maps: a street an opening
"Follow X" keeps to is the way there, not the target named first, and the bare name set off
after the target's places is the target's own (003); a stated area is met only within its
bounds, so the garden 34 % under "roughly 1,100 m2" does not out-rank the one of that size by
its closer compass fact (006)."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.conftest import FRAME, obj
from worlds_flow.agents.base import make_agents
from worlds_flow.agents.grounding.facts import FACT_OK
from worlds_flow.agents.grounding.object_facts import area_fact
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


@pytest.mark.parametrize("text", [
    "Follow Rua Alta; the multi-storey car park along the street, Parque Alto, is where I want "
    "to go.",
    "Follow Rua Alta to the car park.",
    "Follow Elm Street; the car park is where I want to go.",
])
def test_a_street_followed_first_is_the_way_not_the_target(text: str) -> None:
    """Before: the street the opening "Follow" keeps to was read as the target named first
    (target "alta", a road; the Judge then committed the street)."""
    interp, _parse = interpret(text)
    assert interp.target_class == "parking", interp
    street = next(a for a in interp.anchors if a.cls == "road")
    assert street.relation == "near" and street.named  # what a route follows is near it


def test_a_bare_name_set_off_after_the_targets_places_is_its_own() -> None:
    """Before: ", Parque Alto," after "along the street" was only an anchor near the car park;
    the name after a locating phrase needed "the"."""
    text = "The multi-storey car park along Rua Alta, Parque Alto, is where I want to go."
    assert interpret(text)[0].target_name == "Parque Alto"
    # Guard: a name of another class set off there names that place ("the street, Rua X,")
    other = "The car park along the street, Rua Baixa, is where I want to go."
    assert interpret(other)[0].target_name is None


def _street_world() -> StructuredWorldState:
    objs = [
        obj("osm:way/1", "road", "secondary", LineString([(0, 0), (300, 0)]), "Rua Alta",
            highway="secondary"),
        obj("osm:way/2", "parking", "surface", box(20, 5, 60, 35), amenity="parking",
            parking="surface"),
        obj("osm:way/3", "parking", "multi-storey", box(120, 8, 150, 40), "Parque Alto",
            amenity="parking", parking="multi-storey"),
        obj("osm:way/4", "parking", "surface", box(200, 5, 240, 30), amenity="parking",
            parking="surface"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(objs, FRAME, source="memory:porto-v4a",
                                                        content_hash="portov4a01"))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_named_car_park_along_the_street_followed_leads(seed: int) -> None:
    text = "Follow Rua Alta; the multi-storey car park along the street, Parque Alto, is where I " \
        "want to go."
    interp, parse = interpret(text)
    g = ground(interp, parse, _street_world(), seed=seed, instruction=text)
    assert g.candidates[0].object_id == "osm:way/3", g.candidates


def test_an_area_just_outside_its_bounds_is_not_met() -> None:
    """Before: 726 m2 against "roughly 1,100" (770..1430) scored 0.91, a met fact."""
    garden = obj("osm:way/9", "park", "garden", box(0, 0, 26, 28), leisure="garden")
    assert area_fact(garden, "770..1430")[0] < FACT_OK
    inside = obj("osm:way/8", "park", "garden", box(0, 0, 33, 33.3), leisure="garden")
    assert area_fact(inside, "770..1430")[0] >= 1.0


def _gardens_world() -> StructuredWorldState:
    # The home (40 x 40 m); a 728 m2 garden against its north side; a 1100 m2 garden 24 m off
    # to the north-north-east (30 degrees off north, not straight behind the home)
    objs = [
        obj("osm:way/20", "building", "yes", box(0, 0, 40, 40), "Lar do Monte", building="yes"),
        obj("osm:way/21", "park", "garden", box(0, 40, 26, 68), leisure="garden"),
        obj("osm:way/22", "park", "garden", box(38.5, 64, 71.5, 97.3), leisure="garden"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(objs, FRAME, source="memory:porto-v4b",
                                                        content_hash="portov4b01"))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_garden_of_the_stated_area_leads_the_one_outside_it(seed: int) -> None:
    """Before: the 728 m2 garden met both facts (north side 0.95, area 0.91) and took the bonus;
    the one of the stated size, 30 degrees off north (0.68), led by none."""
    text = "small garden just north of the Lar do Monte, roughly 1,100 m2"
    interp, parse = interpret(text)
    assert interp.attributes.get("area") == "770..1430"
    g = ground(interp, parse, _gardens_world(), seed=seed, instruction=text)
    assert g.candidates[0].object_id == "osm:way/22", g.candidates



def test_candidates_split_on_the_stated_area_are_asked_it() -> None:
    """Before: the area was asked only beside a point or a line, so after the tour the compass
    verdicts alone re-ranked the two gardens (the one against the home's north side passes
    more surely) and the Judge committed the one outside the stated area."""
    text = "small garden just north of the Lar do Monte, roughly 1,100 m2"
    rec = make_agents().reasoner.plan(text, _gardens_world(), reasoner_id="r0", seed=0)
    asked = {r.object_id for r in rec.requests if "geo:area=770..1430" in r.question}
    assert asked >= {"osm:way/21", "osm:way/22"}, [r.question for r in rec.requests]

def _four_gardens_world() -> StructuredWorldState:
    # Three gardens line Elm Street (561, 750 and 1080 m2); a 513 m2 one stands 76 m off it
    objs = [
        obj("osm:way/30", "road", "residential", LineString([(0, 0), (200, 0)]), "Elm Street",
            highway="residential"),
        obj("osm:way/31", "park", "garden", box(0, 2, 20, 30.05), leisure="garden"),
        obj("osm:way/32", "park", "garden", box(40, 2, 65, 32), leisure="garden"),
        obj("osm:way/33", "park", "garden", box(80, 2, 110, 38), leisure="garden"),
        obj("osm:way/34", "park", "garden", box(130, 76, 149, 103), leisure="garden"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(objs, FRAME, source="memory:porto-v4c",
                                                        content_hash="portov4c01"))


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_size_superlative_beside_a_stated_area_ranks_the_full_matches(seed: int) -> None:
    """Before: the one garden meeting the street and "a bit under 600 m2" was made up to a group
    of four with the 513 m2 one only borderline near the street, which then was "the smallest"."""
    text = "Four gardens line Elm Street. The one I mean is the smallest of the four, a bit " \
        "under 600 m2."
    interp, parse = interpret(text)
    assert interp.superlative is not None and interp.superlative.among == 4
    g = ground(interp, parse, _four_gardens_world(), seed=seed, instruction=text)
    assert g.candidates[0].object_id == "osm:way/31", g.candidates
