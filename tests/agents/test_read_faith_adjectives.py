"""An adjective of a faith before a generic noun ("The Hindu temple a few steps from X", "the
Sikh temple") says whose the place is, as a denomination does ("the Baptist chapel"): no name
of its own. Before, the capitalised "Hindu" opened a name "Hindu temple", which grounding
matched to a temple elsewhere whose name holds those words and led with it, whatever the
anchors said. Issue 11 (vancouver-unseen-v9 010). Invented sentences on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.state import StructuredWorldState

_TEXT = "The Hindu temple a few steps from the Harrow Library."


def _town() -> StructuredWorldState:
    """Harrow Library, a Hindu temple 10 m from it (its name says no faith), and Westgate Hindu
    Temple 700 m away."""
    temple = {"amenity": "place_of_worship", "religion": "hindu", "building": "yes"}
    objs = [tagged("w:library", box(0, 0, 30, 30), amenity="library", building="yes",
                   name="Harrow Library"),
            tagged("w:mandir", box(40, 0, 60, 20), **temple, name="Shri Ganesh Mandir"),
            tagged("w:westgate", box(700, 0, 720, 20), **temple, name="Westgate Hindu Temple")]
    return world(objs, "faithadj01", origin=(49.28, -123.1))


@pytest.mark.parametrize(("text", "subtype"), [
    (_TEXT, "hindu"),
    ("The Sikh temple on Elm Road.", "sikh"),
    ("the Buddhist temple behind the school", "buddhist"),
])
def test_a_faith_adjective_says_whose_place_it_is(text: str, subtype: str) -> None:
    interp = interpret(text)[0]
    assert (interp.target_class, interp.target_subtype, interp.target_name) == (
        "place_of_worship", subtype, None), interp
    assert all(not p.lower().startswith(("hindu", "sikh", "buddhist"))
               for p, _r in flat_anchors(text)), flat_anchors(text)


def test_a_faith_word_inside_a_name_is_still_the_names() -> None:
    interp = interpret("Westgate Hindu Temple, by the library.")[0]
    assert interp.target_name is not None and "hindu" in interp.target_name.lower(), interp


def test_the_temple_by_the_library_leads() -> None:
    interp, parse = interpret(_TEXT)
    town = _town()
    leads = {ground(interp, parse, town, seed=s, instruction=_TEXT).candidates[0].object_id
             for s in range(3)}
    assert leads == {"w:mandir"}, leads
