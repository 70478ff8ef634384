"""A part of a unit written straight before the unit ("a quarter hectare", "a third acre", "half
hectare"), and a lawn named by the park it is ("two park lawns"). Blind munich-unseen-v8 010
(issue 11): "two park lawns of about a quarter hectare each" read no size at all (only "a
quarter of a hectare" was a part of one), and "park lawns" sought the map's landuse=grass, so
the two quarter-hectare leisure=park pieces by the memorial were never candidates and the
smallest grass patch near it was picked. A lawn the words call a park's ("the park lawn") is
the park's own green, which maps draw as the park (leisure=park) pieces. Invented sentences and
an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.measures import area_bounds, read_area


@pytest.mark.parametrize(("text", "sq_m"), [
    ("a lawn of about a quarter hectare", 2500.0),
    ("two lawns of roughly a quarter hectare each", 2500.0),
    ("a yard of roughly a third acre", 4046.86 / 3),
    ("a garden of about three quarters hectare", 7500.0),
])
def test_a_part_written_before_the_unit_is_that_part_of_it(text: str, sq_m: float) -> None:
    """Before: no area read."""
    rest, bounds = read_area(text)
    assert bounds is not None, text
    lo, hi = area_bounds(bounds)
    assert lo == pytest.approx(0.7 * sq_m, rel=1e-3) and hi == pytest.approx(1.3 * sq_m, rel=1e-3)
    assert "quarter" not in rest and "third" not in rest, rest


def test_a_part_after_a_whole_count_is_no_part_alone() -> None:
    """"three and a half hectares" is not half a hectare."""
    _rest, bounds = read_area("a park of roughly three and a half hectares")
    assert bounds is None or area_bounds(bounds)[0] > 10000.0, bounds


def test_a_park_lawn_is_the_park() -> None:
    """Before: landuse=grass sought."""
    for text in ("The park lawn by the Old Cross.", "Two park lawns beside the Guildhall."):
        interp, _parse = interpret(text)
        assert interp.target_class == "park", (text, interp.target_class)


def test_the_smaller_of_two_quarter_hectare_park_lawns_by_a_memorial() -> None:
    objs = [
        tagged("osm:way/1", box(100, 100, 106, 106), historic="memorial", name="Old Cross"),
        tagged("osm:way/10", box(60, 130, 110, 181), leisure="park"),  # 2550 m2, north
        tagged("osm:way/11", box(60, 50, 110, 100), leisure="park"),  # 2500 m2, south: sought
        tagged("osm:way/12", box(120, 90, 130, 100), landuse="grass"),  # 100 m2 lawn by it
        tagged("osm:way/13", box(120, 110, 136, 126), landuse="grass"),  # 256 m2
    ]
    sws = world(objs, "parklawns01", origin=(48.1, 11.6))
    text = ("Near the Old Cross there are two park lawns of about a quarter hectare each. The "
            "smaller of the two, due south of the other.")
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:way/11", g.candidates
