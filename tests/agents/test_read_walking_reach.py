"""Reading leftovers of issue 11: a walking time from a place is near it with a reach of the
walk (a minute's walk is about 80 m; the usual near reach, 60 m, is less than a minute), also
with a way word before 'from' ('a couple of minutes' walk down from X'); 'a few doors down from
X' is near X within a few plots' frontage (about 20 m a door). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text, metres", [
    ("a minute's walk from Hotel Alpha there's a statue", 80.0),
    ("the kiosk two minutes' walk from the Quillon Library", 160.0),
    ("a statue, a 5-minute walk from Hotel Alpha", 400.0),
    ("the small pier a couple of minutes' walk down from the Orrin Hotel", 160.0),
    ("the fountain, within a minute's walk of Tamar Station", 80.0),
])
def test_a_walking_time_is_near_with_the_walks_reach(text: str, metres: float) -> None:
    interp, _ = interpret(text)
    near = [a for a in interp.anchors if a.relation == "near"]
    assert len(near) == 1 and "walk" not in near[0].phrase, interp.anchors
    assert near[0].within_m == metres, interp.anchors


def test_a_walk_with_no_time_keeps_the_usual_reach() -> None:
    interp, _ = interpret("the statue a short walk from Hotel Alpha")
    assert [(a.phrase, a.relation, a.within_m) for a in interp.anchors] == [
        ("Hotel Alpha", "near", None)], interp.anchors


@pytest.mark.parametrize("text, metres", [
    ("The bakery on Lindauer Str. a few doors down from the church.", 60.0),
    ("the house a couple of doors down from the Crown Inn", 40.0),
    ("the cafe several doors along from Tamar Station", 100.0),
])
def test_a_few_doors_from_a_place_is_near_with_a_few_plots_reach(text: str,
                                                                 metres: float) -> None:
    interp, _ = interpret(text)
    near = [a for a in interp.anchors if a.relation == "near"]
    assert [a.within_m for a in near] == [metres], interp.anchors
    assert not interp.ordinals, interp.ordinals  # (no count of buildings: "a few" is none)
