"""A whole number and a part of a unit ("three and a half hectares", "two and a quarter acres",
"4 and a half ha"): that many units and the part (issue 11). Before, only a bare part ("half a
hectare", "a quarter hectare") or a whole count ("two hectares") was read, so the mixed form
read no size at all. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.measures import area_bounds, read_area


@pytest.mark.parametrize(("text", "sq_m"), [
    ("a meadow of about four and a half hectares beside Tolvan Lane", 45000.0),
    ("a paddock of roughly two and a quarter acres", 2.25 * 4046.86),
    ("the wood, one and a third hectares, north of Crane Farm", 13333.33),
    ("a yard of 3 and a half ha", 35000.0),
    ("a field of five and three quarters hectares", 57500.0),
])
def test_a_whole_and_a_part_is_that_many_units(text: str, sq_m: float) -> None:
    """Before: no area read."""
    rest, bounds = read_area(text)
    assert bounds is not None, text
    lo, hi = area_bounds(bounds)
    assert lo == pytest.approx(0.7 * sq_m, rel=1e-3) and hi == pytest.approx(1.3 * sq_m, rel=1e-3)
    assert " and " not in rest and "hectare" not in rest and "acre" not in rest, rest


def test_the_mixed_size_is_read_with_the_rest() -> None:
    """The size is the target's area and its figure no count; the anchor stays."""
    r, _p = interpret("The meadow of about six and a half hectares beside Tolvan Lane")
    lo, hi = area_bounds(r.attributes["area"])
    assert lo < 65000.0 < hi, r.attributes
    assert r.count == 1 and [a.phrase for a in r.anchors] == ["Tolvan Lane"], r
