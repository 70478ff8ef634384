"""A surface's colour said after the target (issue 11, held-out set 29): as a comma fragment
with the surface's finish or a wall noun ("..., blue felt roof", "..., white siding") and as a
short sentence of its own ("The cottage on X. Red roof."). Invented sentences, one failure
class per test."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_fragment_with_a_finish_or_a_wall_noun_is_the_targets_surface() -> None:
    p = parse_instruction("The bungalow at the top of Farrow Hill, blue felt roof")
    assert p.attributes.get("roof_colour") == "blue", p.attributes
    p = parse_instruction("The cottage by the ford on Mossley Road, white siding, a porch")
    assert p.attributes.get("wall_colour") == "white", p.attributes
    # Guard: a fragment naming another thing gives the target nothing ("front garden")
    p = parse_instruction("The cottage on Mossley Road, front garden")
    assert "wall_colour" not in p.attributes, p.attributes


def test_a_short_sentence_of_a_surface_is_the_targets() -> None:
    p = parse_instruction("the third cottage on Mossley Road, counting from the ford. Red roof")
    assert p.attributes.get("roof_colour") == "red", p.attributes
    p = parse_instruction("The barn beside Tolley Farm. Grey slate roof.")
    assert p.attributes.get("roof_colour") == "gray", p.attributes
    # Guard: a colour of another part is no surface of the target's
    p = parse_instruction("The barn beside Tolley Farm. Green door.")
    assert not {"roof_colour", "wall_colour"} & set(p.attributes), p.attributes
