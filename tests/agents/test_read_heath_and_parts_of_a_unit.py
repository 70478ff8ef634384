"""Heath and parts of a unit in words (issue 11, helsinki_centre-unseen-v8 017: "three patches of
heath ... the largest one, roughly three quarters of a hectare" read no class, for "heath" was no
noun, and "a hectare" alone, 10000 m2, for "three quarters of a hectare"): heath is the map's
natural=heath, a landuse area of the SWS; "three quarters of a hectare" is 7500 m2, "half an acre"
or "a third of a hectare" that part of the unit. Invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction
from worlds_flow.agents.reading.measures import area_bounds, read_area


@pytest.mark.parametrize(("text", "sq_m"), [
    ("a meadow of roughly three quarters of a hectare", 7500.0),
    ("a lawn of about a quarter of a hectare", 2500.0),
    ("a yard of about two thirds of an acre", 2 / 3 * 4046.86),
    ("a garden of about a third of a hectare", 10000 / 3),
    ("a field of about half a hectare", 5000.0),
])
def test_a_part_of_a_unit_is_that_part_of_its_area(text: str, sq_m: float) -> None:
    """Before: "three quarters of a hectare" read as "a hectare" (7000..13000)."""
    rest, bounds = read_area(text)
    assert bounds is not None
    lo, hi = area_bounds(bounds)
    assert lo == pytest.approx(0.7 * sq_m, rel=1e-3) and hi == pytest.approx(1.3 * sq_m, rel=1e-3)
    assert "quarter" not in rest and "third" not in rest and "of a" not in rest, rest


def test_heath_is_the_maps_heath() -> None:
    """Before: class None, the whole text the target phrase."""
    for text in ("A patch of heath.", "The heathland by the Old Mill."):
        p = parse_instruction(text)
        assert (p.target_class, p.target_subtype) == ("landuse", "heath"), text


def test_the_largest_heath_of_three_quarters_of_a_hectare_leads() -> None:
    """Before: no candidate at all (no class and no anchor)."""
    sws = world([
        tagged("w:big", box(0, 0, 100, 76), natural="heath"),  # 7600 m2
        tagged("w:mid", box(200, 0, 272, 73), natural="heath"),  # 5256 m2
        tagged("w:small", box(0, 200, 60, 262), natural="heath"),  # 3720 m2
        tagged("w:lawn", box(300, 300, 400, 390), landuse="grass"),  # 9000 m2
    ], "heath01")
    text = ("There are three patches of heath in this part of town. I want the largest one, "
            "roughly three quarters of a hectare.")
    interp, parse = interpret(text)
    assert interp.attributes.get("area") == "5250..9750", interp.attributes
    for seed in range(2):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert g.candidates[0].object_id == "w:big", g.candidates


def test_a_word_of_a_multi_word_noun_is_no_slip_of_heath() -> None:
    """"health" is a word of "health club" / "health centre", so no slip of "heath"."""
    assert parse_instruction("A health club near the church.").target_subtype == "sports_centre"
    assert parse_instruction("The health centre by the park.").target_subtype == "doctors"


@pytest.mark.parametrize(("text", "sq_m"), [
    ("A quarter of a hectare, the lawn by the chapel.", 2500.0),
    ("Half a hectare, the paddock behind Tolley Farm.", 5000.0),
    ("The yard by the mill. Three quarters of an acre, walled.", 0.75 * 4046.86),
])
def test_a_measure_opening_a_sentence_is_no_name(text: str, sq_m: float) -> None:
    """Before: its capital, the sentence's, read it as a name ("Ten Acre Wood") and no area."""
    _rest, bounds = read_area(text)
    assert bounds is not None, text
    lo, hi = area_bounds(bounds)
    assert lo == pytest.approx(0.7 * sq_m, rel=1e-3) and hi == pytest.approx(1.3 * sq_m, rel=1e-3)


@pytest.mark.parametrize("text", ["The barn by Ten Acre Wood.", "Two Acre Field, by the mill.",
                                  "The copse at Half Hectare Farm."])
def test_a_measure_capitalised_as_a_name_is_still_a_name(text: str) -> None:
    assert read_area(text) == (text, None)
