"""A label written wholly in lower case ("wexley park, between harrow and dunmore") opens with
the name of what it seeks and places it between two streets said without their class words:
before, no capital marked "wexley park" as a name nor "harrow", "dunmore" as places, so the
reading sought any park and grounding kept the wrong ones. Issue 11 (vancouver-unseen-v9 000).
Invented sentences on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line
from worlds_flow.sws.state import StructuredWorldState

_TEXT = "wexley park, between harrow and dunmore"


def _town() -> StructuredWorldState:
    """Harrow Street (y = 0) and Dunmore Street (y = 120) with Wexley Park between them, and
    three other parks of the same size away from both."""
    objs = [tagged("w:harrow", LineString([(-200, 0), (200, 0)]), classify_line,
                   highway="secondary", name="Harrow Street"),
            tagged("w:dunmore", LineString([(-200, 120), (200, 120)]), classify_line,
                   highway="residential", name="Dunmore Street"),
            tagged("w:wexley", box(-40, 20, 40, 100), leisure="park", name="Wexley Park"),
            tagged("w:p1", box(400, 400, 480, 480), leisure="park", name="Albury Park"),
            tagged("w:p2", box(-600, 300, -520, 380), leisure="park", name="Copley Park"),
            tagged("w:p3", box(300, -500, 380, -420), leisure="park", name="Fenwick Park")]
    return world(objs, "lowerlabel01", origin=(49.28, -123.1))


@pytest.mark.parametrize(("text", "expected"), [
    (_TEXT, [("harrow", "between"), ("dunmore", "between"), ("wexley park", "near")]),
    ("the bench between ashby and corran, by the pond",
     [("ashby", "between"), ("corran", "between"), ("pond", "near")]),
])
def test_a_lower_case_label_names_its_target_and_bare_streets(
        text: str, expected: list[tuple[str, str]]) -> None:
    assert flat_anchors(text) == expected, flat_anchors(text)


def test_capitalised_words_still_decide_in_a_capitalised_text() -> None:
    # capitals used: lower-case words after "between" are no names
    assert flat_anchors("The bench between ashby and corran near Elm Road") == [
        ("Elm Road", "near")], flat_anchors("The bench between ashby and corran near Elm Road")


def test_the_named_park_leads() -> None:
    interp, parse = interpret(_TEXT)
    town = _town()
    leads = {ground(interp, parse, town, seed=s, instruction=_TEXT).candidates[0].object_id
             for s in range(3)}
    assert leads == {"w:wexley"}, leads
