"""What is said to stand ON the target, where the target is an open area (issue 11,
porto-unseen-v8 000 "the square with the X statue on it"): on a square, a park or a lawn is in
it, so the target contains it, as "with the X statue in it" already read. The weak "on" was
read by the class of the thing placed (a statue: only near), and every square within 60 m of
the statue passed alike.
"""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors


def test_a_statue_on_the_square_sought_is_in_it() -> None:
    got = flat_anchors("the square with the statue on it")
    assert got == [("statue", "contains")], got


def test_a_fountain_on_the_lawn_sought_is_in_it() -> None:
    got = flat_anchors("Find the lawn with a small fountain on it.")
    assert ("fountain", "contains") in got or ("small fountain", "contains") in got, got


def test_in_it_unchanged_and_a_building_keeps_near() -> None:
    """Guards: "in it" reads as before; on a building a thing is not inside it."""
    assert flat_anchors("the square with the statue in it") == [("statue", "contains")]
    got = flat_anchors("the house with the satellite dish on it")
    assert all(rel != "contains" for _p, rel in got), got
