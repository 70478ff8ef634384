"""Reading and grounding classes of issue 11 (blind helsinki-unseen-v5): a target named with its
class word whose bare name is other things' exact name; a size stated both in figures and against
a named object, the yardstick never a candidate. Invented sentences on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import Point, box

from tests.agents.grounding_views import leads_of
from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """The park 'Elmwood Park' (40,000 m²) holding three playgrounds: 'Elmwood Play' (400 m²),
    an unnamed one of 441 m² and an unnamed one of 1,000 m²; the district node and the metro
    station 'Elmwood' 300 m off; the squares 'Old Square' (3,000 m²) and an unnamed 3,364 m² one
    (both inside the stated band of "about 3,400 m2")."""
    objs = [
        mapped("w:park", box(0, 0, 200, 200), {"leisure": "park", "name": "Elmwood Park"}),
        mapped("w:play-named", box(20, 20, 40, 40),
               {"leisure": "playground", "name": "Elmwood Play"}),
        mapped("w:play-441", box(100, 20, 121, 41), {"leisure": "playground"}),
        mapped("w:play-1000", box(20, 120, 45, 160), {"leisure": "playground"}),
        mapped("n:district", Point(300, 300), {"place": "suburb", "name": "Elmwood"}),
        mapped("n:station", Point(320, 300), {"railway": "station", "station": "subway",
                                              "name": "Elmwood"}),
        mapped("w:old-square", box(600, 0, 660, 50), {"highway": "pedestrian", "area": "yes",
                                                      "place": "square", "name": "Old Square"}),
        mapped("w:square", box(700, 0, 758, 58), {"highway": "pedestrian", "area": "yes"}),
    ]
    return world(objs, "helsinki-v5-classes", origin=(60.17, 24.94))


@pytest.mark.parametrize("text", [
    "Fly to Elmwood park.",
    "Elmwood park. Fly there.",
])
def test_a_place_named_with_its_class_word_is_the_target(town, text: str) -> None:
    """Before: the reading keeps the name "Elmwood" without its class word, which is exactly the
    name of the district and the station, so the park itself was not the named target; every
    playground in it passed "near Elmwood park" and outranked the park (helsinki v5 000)."""
    assert leads_of(text, town) == ["w:park"] * 3


def test_figures_and_a_yardstick_are_both_read() -> None:
    """Before: with the area in figures, "a bit bigger than Old Square" was dropped."""
    interp, _ = interpret("a pedestrian square of about 3,400 m2, a bit bigger than Old Square")
    assert interp.attributes.get("area") == "2380..4420", interp.attributes
    assert interp.attributes.get("area_against") == "1..1.3 x Old Square", interp.attributes


def test_a_yardstick_in_the_sentence_of_the_pick_is_read() -> None:
    """"There are a few Ys in X. Fly to the unnamed one, a little bigger than Z": the pick's
    sentence speaks of the member sought (before: only the target's own sentence was read)."""
    interp, _ = interpret("There are a few playgrounds inside Elmwood Park. Fly to the unnamed "
                          "one of roughly 450 m2, a little bigger than Elmwood Play.")
    assert interp.attributes.get("area_against") == "1..1.3 x Elmwood Play", interp.attributes


@pytest.mark.parametrize(("text", "want", "yardstick"), [
    ("a pedestrian square of about 3,400 m2, a bit bigger than Old Square, go to it",
     "w:square", "w:old-square"),
    ("There are a few playgrounds inside Elmwood Park. Fly to the unnamed one of roughly "
     "450 m2, a little bigger than Elmwood Play.", "w:play-441", "w:play-named"),
])
def test_the_yardstick_of_a_size_in_figures_is_no_candidate(town, text: str, want: str,
                                                             yardstick: str) -> None:
    """Before: the figures' band held the yardstick too (3,000 m² in 2,380..4,420; 400 m² in
    315..585) and it tied with the target, the Judge committing to it (helsinki v5 010, 013)."""
    interp, parse = interpret(text)
    for seed in range(3):
        g = ground(interp, parse, town, seed=seed, instruction=text)
        assert g.candidates[0].object_id == want, g.candidates
        assert yardstick not in [c.object_id for c in g.candidates]
