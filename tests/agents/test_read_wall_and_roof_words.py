"""Words of a building's surfaces after its head (issue 11): the material of its walls is its
material ("with yellow stone walls"); a colour before a finish and a roof shape is the roof's
("a green tiled gable roof"). Invented sentences."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_the_material_of_its_walls_is_the_buildings() -> None:
    p = parse_instruction("the cottage with a thatched roof and yellow stone walls, by the ford")
    assert (p.attributes.get("material"), p.attributes.get("wall_colour")) == ("stone", "yellow"), \
        p.attributes


def test_a_colour_before_a_finish_and_a_roof_shape_is_the_roofs() -> None:
    p = parse_instruction("the barn behind the farmhouse, it has a green tiled gable roof")
    assert (p.attributes.get("roof_colour"), p.attributes.get("roof_shape")) == (
        "green", "gable"), p.attributes
