"""A stated area ("about 700 square metres", "more than a hectare", "under 1,000 m2") is a
measure of the target (issue 11, found by the blind london-unseen-v5 set): read as bounds on its
map area, its number is no count and its "square" no plaza the target stands on. And nouns of a
plot of land by its use ("an industrial plot", "the electricity substation") and of a paved
walk are read as the map tags them. Invented sentences."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction
from worlds_flow.agents.reading.measures import area_bounds, read_area


@pytest.mark.parametrize(("text", "lo", "hi"), [
    ("the yard of about 700 square metres", 490.0, 910.0),
    ("a garden over 1,000 m2 by the river", 1000.0, None),
    ("the green of more than a hectare", 10000.0, None),
    ("a courtyard, less than 400 sq m, behind the hall", None, 400.0),
    ("the field of two hectares", 14000.0, 26000.0),
    ("a lawn of half an acre", 1416.401, 2630.459),
])
def test_a_stated_area_is_read_as_bounds_in_square_metres(text: str, lo, hi) -> None:
    rest, bounds = read_area(text)
    assert bounds is not None
    got_lo, got_hi = area_bounds(bounds)
    assert got_lo == pytest.approx(lo) if lo is not None else got_lo is None
    assert got_hi == pytest.approx(hi) if hi is not None else got_hi is None
    assert not any(w in rest for w in ("square", "hectare", "m2", "sq m", "acre"))


def test_a_name_with_a_measure_word_is_no_measure() -> None:
    assert read_area("the pond in Ten Acre Wood")[1] is None


def test_the_number_of_an_area_is_no_count_and_its_square_no_plaza() -> None:
    """"about 700 square metres" read as the target "700 square" (a plaza, count 700), and "over
    1000 square metres" as an anchor the walk stood on top of."""
    it, p = interpret("The garden, a small plot of about 700 square metres, next to the church.")
    assert it.target_class == "park" and p.count == 1
    assert it.attributes["area"] == "490..910"
    walk = "The paved pedestrian walk, over 1000 square metres, between the church and the pub."
    assert all(cls != "plaza" or "square" not in ph for ph, _r, cls in anchors_of(walk))
    assert interpret(walk)[0].attributes["area"] == "1000.."


def test_a_vehicle_has_no_stated_area() -> None:
    assert "area" not in interpret("the red car on a lot of about 500 m2")[0].attributes


@pytest.mark.parametrize(("text", "cls", "sub"), [
    ("The electricity substation on Mill Road.", "landuse", "substation"),
    ("A small industrial plot at the end of Mill Road.", "landuse", "industrial"),
    ("The broad paved pedestrian walk by the river.", "plaza", "pedestrian"),
])
def test_land_by_its_use_and_a_paved_walk_are_read_as_the_map_tags_them(text: str, cls: str,
                                                                        sub: str) -> None:
    p = parse_instruction(text)
    assert (p.target_class, p.target_subtype) == (cls, sub)
