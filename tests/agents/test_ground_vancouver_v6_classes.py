"""Reading classes of issue 11 found by blind vancouver-unseen-v6. Invented sentences on an
invented map, one rule per test:

- lawn bowls is played on a pitch the map tags sport=bowls ("two lawn bowling pitches", "the
  bowling green"), not on a lawn;
- "NAME: of its four Ys, the one closest to Z": a named park before a colon, then an object of
  another class, is where that object is, not the target;
- "NAME has a Y by Z -- go there": the one object the place has, pointed back at by "go there",
  is sought inside it;
- "coming along X: the little plaza ..., roughly two tennis courts in size": the way walked ends
  at its colon, so the object after it is sought, not the yardstick after a later comma.
"""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import building, mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState

_BOWLS = {"leisure": "pitch", "sport": "bowls"}
_BASEBALL = {"leisure": "pitch", "sport": "baseball"}
_TENNIS = {"leisure": "pitch", "sport": "tennis"}


@pytest.fixture(scope="module")
def parks() -> StructuredWorldState:
    """Elm Park with a lawn and two bowls pitches side by side (1260 and 1400 m2); Oak Park with
    three baseball pitches, the middle one by the Oak Park Community Centre; Birch Park with one
    parking lot, touching the Harbour Museum (another lot outside the park, nearer the museum's
    far side); Ash Park on East 9th Avenue with a 560 m2 plaza and two tennis courts."""
    objs = [
        mapped("w:elm", box(0, 0, 200, 200), {"leisure": "park", "name": "Elm Park"}),
        mapped("w:lawn", box(10, 100, 60, 150), {"landuse": "grass"}),
        mapped("w:bowls-small", box(10, 10, 46, 45), _BOWLS),
        mapped("w:bowls-big", box(50, 10, 90, 45), _BOWLS),
        mapped("w:oak", box(400, 0, 700, 300), {"leisure": "park", "name": "Oak Park"}),
        mapped("w:ball-west", box(410, 100, 470, 160), _BASEBALL),
        mapped("w:ball-mid", box(520, 100, 580, 160), _BASEBALL),
        mapped("w:ball-east", box(630, 100, 690, 160), _BASEBALL),
        building("w:centre", box(530, 170, 570, 200), "yes", tags={"amenity": "community_centre"},
                 name="Oak Park Community Centre"),
        mapped("w:birch", box(0, 400, 200, 600), {"leisure": "park", "name": "Birch Park"}),
        mapped("w:lot-in", box(100, 500, 150, 540), {"amenity": "parking"}),
        building("w:museum", box(150, 500, 190, 540), "yes", tags={"tourism": "museum"},
                 name="Harbour Museum"),
        mapped("w:lot-out", box(210, 500, 240, 540), {"amenity": "parking"}),
        mapped("w:ash", box(400, 400, 600, 600), {"leisure": "park", "name": "Ash Park"}),
        mapped("w:avenue", LineString([(380, 390), (620, 390)]),
               {"highway": "residential", "name": "East 9th Avenue"}),
        mapped("w:plaza", box(450, 410, 478, 430), {"highway": "pedestrian", "area": "yes"}),
        mapped("w:court-a", box(500, 410, 535, 417.5), _TENNIS),
        mapped("w:court-b", box(500, 420, 535, 427.5), _TENNIS),
    ]
    return world(objs, "vancouver-v6-parks")


def _leads(sws: StructuredWorldState, text: str) -> list[str]:
    interp, parse = interpret(text)
    return [ground(interp, parse, sws, seed=s, instruction=text).candidates[0].object_id
            for s in range(3)]


def test_lawn_bowling_pitches_are_bowls_pitches(parks: StructuredWorldState) -> None:
    """Before: "two lawn bowling pitches" read a lawn ("lawn" the head, "bowling pitches"
    lost), so only the park's grass was a candidate (vancouver v6 006)."""
    text = ("Elm Park has two lawn bowling pitches side by side; take me to the smaller one, "
            "roughly 1,260 m2.")
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("pitch", "bowls"), interp
    assert _leads(parks, text) == ["w:bowls-small"] * 3


@pytest.mark.parametrize("text", ["the bowling green in Elm Park",
                                  "a bowls green in Elm Park"])
def test_a_bowling_green_is_a_bowls_pitch(text: str) -> None:
    """Before: "the bowling green" read a village green (grass); the map tags a green for lawn
    bowls leisure=pitch, sport=bowls."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("pitch", "bowls"), interp


def test_a_named_park_before_a_colon_holds_the_target(parks: StructuredWorldState) -> None:
    """Before: "Oak Park: of its three baseball fields, ..." read the park as the named target
    (a colon sets off a description of a name), so no pitch was a candidate (vancouver v6
    007)."""
    text = ("Oak Park: of its three baseball fields, the one closest to the Oak Park Community "
            "Centre.")
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype, interp.target_name) == (
        "pitch", "baseball", None), interp
    assert ("Oak Park", "inside") in [(a.phrase, a.relation) for a in interp.anchors]
    assert _leads(parks, text) == ["w:ball-mid"] * 3


@pytest.mark.parametrize("text", [
    "Davie Village Community Garden: a small garden along Burrard Street.",
    "Elm Park: a big green park by the sea.",
])
def test_an_apposition_after_the_colon_still_describes_the_name(text: str) -> None:
    """Guard: "X: a small garden" (an indefinite noun right after the colon, or the name's own
    head noun) describes the named object, which stays the target."""
    interp, _ = interpret(text)
    assert interp.target_name == text.split(":")[0], interp


def test_go_there_points_at_what_the_park_has(parks: StructuredWorldState) -> None:
    """Before: "Birch Park has a parking lot by the Harbour Museum -- go there." read the park
    as the target (only "that lot" pointed back at the one object a place has), so no lot was a
    candidate (vancouver v6 011)."""
    text = "Birch Park has a parking lot by the Harbour Museum -- go there."
    interp, _ = interpret(text)
    assert interp.target_class == "parking", interp
    assert ("Birch Park", "inside") in [(a.phrase, a.relation) for a in interp.anchors]
    assert _leads(parks, text) == ["w:lot-in"] * 3


def test_there_is_points_at_nothing() -> None:
    """Guard: "there is" after what the place has introduces another object, no pointer back."""
    interp, _ = interpret("Birch Park has a parking lot. There is a museum by the gate.")
    assert interp.target_class != "parking", interp


def test_a_way_walked_ends_at_its_colon(parks: StructuredWorldState) -> None:
    """Before: "coming along X:" ran on to the first comma, past "the little plaza in Ash Park
    on that side", so the yardstick "two tennis courts" was sought (vancouver v6 012)."""
    text = ("coming along East 9th Avenue: the little plaza in Ash Park on that side, roughly "
            "two tennis courts in size, around 560 m2")
    interp, _ = interpret(text)
    assert interp.target_class == "plaza", interp
    assert _leads(parks, text) == ["w:plaza"] * 3
