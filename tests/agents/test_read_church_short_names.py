"""A church said by its short name, without its class word ("First Baptist -- across X from Y",
"Grace Methodist"): a name ending in a denomination stands for a place of worship, and a
capitalised ordinal before a denomination opens that name (congregations are numbered so).
Before, "First Baptist" was read as an ordinal and a vocabulary word, no name, so the target
had no class and grounding kept parking areas. Issue 11 (vancouver-unseen-v9 016). Invented
sentences on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line
from worlds_flow.sws.state import StructuredWorldState

_TEXT = "Second Methodist -- on the far side of Elm Street from the library, at Harrow."


def _town() -> StructuredWorldState:
    """Elm Street (y = 0) crossing Harrow Street (x = 0); Second Methodist Church north of Elm
    Street at Harrow, a library across Elm Street from it, and two other churches and two car
    parks near Harrow."""
    church = {"amenity": "place_of_worship", "religion": "christian", "building": "church"}
    objs = [tagged("w:elm", LineString([(-300, 0), (300, 0)]), classify_line,
                   highway="secondary", name="Elm Street"),
            tagged("w:harrow", LineString([(0, -300), (0, 300)]), classify_line,
                   highway="secondary", name="Harrow Street"),
            tagged("w:second", box(10, 10, 40, 40), **church, denomination="methodist",
                   name="Second Methodist Church"),
            tagged("w:library", box(10, -40, 40, -10), amenity="library", building="yes",
                   name="Harrow Library"),
            tagged("w:other1", box(-200, 150, -170, 180), **church, name="Holy Trinity Church"),
            tagged("w:other2", box(150, -200, 180, -170), **church, name="Saint Jude Church"),
            tagged("w:lot1", box(-40, 10, -10, 40), amenity="parking"),
            tagged("w:lot2", box(-40, -40, -10, -10), amenity="parking")]
    return world(objs, "churchshort01", origin=(49.28, -123.1))


@pytest.mark.parametrize(("text", "name"), [
    ("First Baptist, at Burrard.", "First Baptist"),
    ("Grace Methodist -- behind the school.", "Grace Methodist"),
    (_TEXT, "Second Methodist"),
])
def test_a_short_church_name_is_a_place_of_worship(text: str, name: str) -> None:
    interp = interpret(text)[0]
    assert interp.target_class == "place_of_worship", interp
    assert (name, "near") in flat_anchors(text), flat_anchors(text)


def test_a_lower_case_first_is_still_an_ordinal() -> None:
    assert interpret("the first baptist church on the left")[0].ordinals, \
        interpret("the first baptist church on the left")[0]


def test_the_named_church_leads() -> None:
    interp, parse = interpret(_TEXT)
    town = _town()
    leads = {ground(interp, parse, town, seed=s, instruction=_TEXT).candidates[0].object_id
             for s in range(3)}
    assert leads == {"w:second"}, leads
