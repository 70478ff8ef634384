"""Reading classes of issue 11 found by blind vancouver-unseen-v7. Invented sentences on an
invented map, one rule per test:

- "X has a Y and a Z, go to the Z": a later request for another kind than the named place said
  first (a playground in a park) seeks that kind, inside the place that has it;
- "a bike park" is a pitch for cycling, and a multi-valued sport tag
  (sport=bmx;mountain_biking;cycling) holds each of its sports;
- "Ukrainian Orthodox church": a capitalised nation and denomination before a lower-case noun
  are the place's faith (denomination=ukrainian_orthodox), not its name.
"""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def parks() -> StructuredWorldState:
    """Elm Park on Jackson Avenue with a baseball pitch and a playground; Oak Park with a lawn and
    a 2,000 m2 dirt track tagged sport=bmx;mountain_biking;cycling, beside a tennis court."""
    objs = [
        mapped("w:elm", box(0, 0, 200, 200), {"leisure": "park", "name": "Elm Park"}),
        mapped("w:avenue", LineString([(-20, -10), (220, -10)]),
               {"highway": "residential", "name": "Jackson Avenue"}),
        mapped("w:ball", box(10, 10, 90, 90), {"leisure": "pitch", "sport": "baseball"}),
        mapped("w:play", box(120, 120, 145, 145), {"leisure": "playground"}),
        mapped("w:oak", box(400, 0, 700, 300), {"leisure": "park", "name": "Oak Park"}),
        mapped("w:lawn", box(410, 200, 500, 290), {"landuse": "grass"}),
        mapped("w:bikes", box(550, 50, 600, 90),
               {"leisure": "pitch", "sport": "bmx;mountain_biking;cycling", "surface": "dirt"}),
        mapped("w:tennis", box(610, 50, 645, 67), {"leisure": "pitch", "sport": "tennis"}),
    ]
    return world(objs, "vancouver-v7-parks")


def _leads(sws: StructuredWorldState, text: str) -> list[str]:
    interp, parse = interpret(text)
    return [ground(interp, parse, sws, seed=s, instruction=text).candidates[0].object_id
            for s in range(3)]


def test_the_last_named_thing_is_sought(parks: StructuredWorldState) -> None:
    """Before: the named park stayed the target (the later "go to the playground" was taken
    only for another class than the park's, and a playground is a park=playground), so the
    park itself was committed (vancouver v7 014)."""
    text = ("coming in off Jackson Avenue: Elm Park has one baseball field and one playground, "
            "go to the playground")
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype, interp.target_name) == (
        "park", "playground", None), interp
    assert ("Elm Park", "inside") in [(a.phrase, a.relation) for a in interp.anchors]
    assert _leads(parks, text) == ["w:play"] * 3


def test_the_park_sought_by_its_own_kind_stays_the_target() -> None:
    """Guard: "Elm Park ... go to the park" asks for the named park itself."""
    interp, _ = interpret("Elm Park has one playground, go to the park")
    assert interp.target_name == "Elm Park", interp


def test_a_bike_park_is_a_cycling_pitch(parks: StructuredWorldState) -> None:
    """Before: "a bike park" read a park (its head), so the anchor park itself was committed;
    and sport=bmx;mountain_biking;cycling matched no single sport (vancouver v7 007)."""
    text = ("There is a bike park inside Oak Park, a dirt track for bmx and mountain biking. "
            "Go there.")
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("pitch", "cycling"), interp
    assert _leads(parks, text) == ["w:bikes"] * 3


@pytest.mark.parametrize(("text", "faith"), [
    ("Ukrainian Orthodox church right next to the Elm Centre, a bit over 400 m2",
     "ukrainian_orthodox"),
    ("The small Old Catholic church on Elm Street.", "old_catholic"),
    ("the Greek Orthodox church next to the school", "greek_orthodox"),
])
def test_a_capitalised_denomination_is_the_faith(text: str, faith: str) -> None:
    """Before: "Ukrainian Orthodox church" read the name "Ukrainian Orthodox" (two capitalised
    words), so the Catholic church whose name holds "Ukrainian" was committed (vancouver v7
    008); lower-case "greek orthodox church" was already the faith."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype, interp.target_name) == (
        "place_of_worship", faith, None), interp


def test_a_denomination_before_a_capitalised_head_is_a_name() -> None:
    """Guard: "the Greek Orthodox Cathedral" capitalises its head: a name."""
    interp, _ = interpret("the Greek Orthodox Cathedral next to the school")
    assert interp.target_name == "Greek Orthodox Cathedral", interp
