"""A qualifier that turns a class noun into another class (issue 11, blind london-unseen-v10):
"pedestrian" before a way or place noun names the pedestrian area the map draws, and a gym by
its other names ("fitness centre", "health club") is the sports centre the map tags it, which
the map classes as a pitch whose subtype is its sport. Invented sentences and map."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


@pytest.mark.parametrize("noun", ["terrace", "mall", "way", "street", "walk"])
def test_pedestrian_before_a_way_noun_is_a_pedestrian_area(noun: str) -> None:
    """Before (v10 003): "pedestrian terrace" left "terrace" a street word (no class; in a name
    the road of "Saint Giles' Terrace"), though "pedestrian street" read as the plaza."""
    interp, _ = interpret(f"The big pedestrian {noun} by the church.")
    assert (interp.target_class, interp.target_subtype) == ("plaza", "pedestrian"), interp


@pytest.mark.parametrize("words", ["fitness centre", "fitness center", "health club",
                                   "fitness club"])
def test_a_gym_by_its_other_names_is_a_sports_centre(words: str) -> None:
    """Before (v10 009): "fitness centre" read as a bare building (no kind) and "health club"
    as nothing; "gym" and "sports centre" read as a building of kind sports_centre."""
    interp, _ = interpret(f"A {words} near the church.")
    assert (interp.target_class, interp.target_subtype) == ("building", "sports_centre"), interp
    assert interpret("A gym near the church.")[0].target_subtype == "sports_centre"


@pytest.fixture(scope="module")
def kestrel_estate() -> StructuredWorldState:
    """Kestrel Terrace drawn twice, as a service road and as the pedestrian area around it
    (70 x 70 m), the Heron Centre building beside it; the Kestrel gym (leisure=sports_centre,
    sport=fitness, 50 x 56 m) with a block of flats of its size next to it, and the Kestrel
    Health Club (leisure=sports_centre) 300 m south; Osprey Fitness (leisure=fitness_centre)
    with a building beside it."""
    objs = [
        WorldObject(id="r:service", cls="road", subtype="service",
                    footprint=LineString([(0, 35), (70, 35)]),
                    names=MappingProxyType({"name": "Kestrel Terrace"}),
                    tags=MappingProxyType({"highway": "service", "name": "Kestrel Terrace"})),
        mapped("p:terrace", box(0, 0, 70, 70),
               {"highway": "pedestrian", "area": "yes", "name": "Kestrel Terrace"}),
        building("b:heron", box(75, 0, 125, 60), name="Heron Centre"),
        mapped("g:kestrel", box(300, 0, 350, 56),
               {"leisure": "sports_centre", "sport": "fitness", "name": "Kestrel"}),
        building("b:flats", box(355, 0, 405, 56), "apartments", name="Wren House"),
        mapped("g:club", box(300, -320, 320, -300),
               {"leisure": "sports_centre", "name": "Kestrel Health Club"}),
        mapped("g:osprey", box(600, 0, 615, 20), {"leisure": "fitness_centre",
                                                  "name": "Osprey Fitness"}),
        building("b:osprey", box(620, 0, 660, 20)),
    ]
    return world(objs, "kestrel10")


def test_the_named_pedestrian_terrace_is_the_area_not_the_road(kestrel_estate) -> None:
    """Before (v10 003): the target was read as a road named Kestrel Terrace; the service road
    of that name had no area and the Judge committed a footway beside it."""
    text = ("I'm looking for Kestrel Terrace, the big pedestrian terrace right by the Heron "
            "Centre, close to 4,800 m2 in size.")
    interp, parse = interpret(text)
    assert interp.target_class == "plaza", interp
    for seed in range(3):
        g = ground(interp, parse, kestrel_estate, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "p:terrace", g.candidates


def test_the_named_fitness_centre_is_the_sports_centre_not_a_building_by_it(
        kestrel_estate) -> None:
    """Before (v10 009): "the Kestrel fitness centre" was sought as a building near the sports
    centre named Kestrel (the flats beside it were committed): the named object is of the kind
    the words say when its tags say it is for that kind (leisure=sports_centre), though its
    subtype is its sport."""
    text = ("The Kestrel fitness centre, the large one of about 2,800 m2 - not the health club "
            "further south.")
    interp, parse = interpret(text)
    assert [a.phrase for a in interp.anchors] == ["Kestrel fitness centre"], interp.anchors
    for seed in range(3):
        g = ground(interp, parse, kestrel_estate, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "g:kestrel", g.candidates


def test_a_named_gym_mapped_as_a_fitness_centre_is_the_target(kestrel_estate) -> None:
    """Before: "the Osprey Fitness gym" sought a building near the object named Osprey Fitness:
    leisure=fitness_centre is the kind people call a gym, a sports centre (`KIN_KINDS`)."""
    for text in ("The Osprey Fitness gym.", "The Osprey Fitness health club."):
        interp, parse = interpret(text)
        g = ground(interp, parse, kestrel_estate, seed=0, instruction=text)
        assert g.candidates[0].object_id == "g:osprey", (text, g.candidates)
