"""Interpret: crafted instructions (colour, type, relation, named anchor) and real CityNav text."""

from __future__ import annotations

import json

from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction


def test_vehicle_with_colour_type_and_named_anchor() -> None:
    it, _ = interpret("Find my red SUV in the parking lot next to Hotel Alpha")
    assert it.target_class == "vehicle" and it.target_subtype == "suv"
    assert it.in_prior is False
    assert it.attributes["colour"] == "red" and it.attributes["vehicle_type"] == "suv"
    assert "red suv" in it.concepts
    phrases = {a.phrase: a.relation for a in it.anchors}
    assert phrases.get("Hotel Alpha") == "next_to"


def test_building_with_roof_and_bearing() -> None:
    it, _ = interpret("the large church with a grey gable roof west of Hotel Alpha")
    assert it.target_class == "place_of_worship" and it.in_prior
    assert it.attributes["roof_colour"] == "gray"  # lexicon canonical form
    assert it.attributes["roof_shape"] == "gable"
    assert it.attributes["size"] == "large"
    assert [(a.phrase, a.relation) for a in it.anchors] == [("Hotel Alpha", "west_of")]
    assert "gray roof" in it.concepts and "gable roof" in it.concepts


def test_parking_of_named_building_and_shades() -> None:
    it, _ = interpret("A dark blue car parked in the parking lot of the One Stop building")
    assert it.attributes["colour"] == "dark blue"
    assert [(a.phrase, a.relation) for a in it.anchors] == [("One Stop building", "in_parking_of")]
    assert "parking lot" in it.concepts


def test_between_two_names_and_ambiguous_colour_readings() -> None:
    p = parse_instruction("a blue/gray car between Hotel Alpha and St Mary, behind the church")
    assert p.target_class == "vehicle"
    assert p.colour_options == ("blue", "gray")
    rels = {a.phrase: a.relation for a in p.anchors}
    assert rels["Hotel Alpha"] == "between"
    assert rels["church"] == "behind"
    assert any(r.startswith("behind(") for r in p.readings)
    # The seed picks which colour leads, deterministically.
    assert interpret("a blue/gray car", seed=0)[0].attributes["colour"] == "blue"
    assert interpret("a blue/gray car", seed=1)[0].attributes["colour"] == "gray"


def test_garbage_and_empty_text_never_crash() -> None:
    for text in ("", "   ", "???", "the the of of", "1234", "a" * 2000, "Röd bil vid Domkyrkan"):
        it, p = interpret(text)
        assert it.target
        assert isinstance(p.parsed, bool)


def test_all_citynav_descriptions(shared_data_dir) -> None:
    """Every real description parses without error; report how many yield a target class plus
    at least one anchor or attribute (the bench interpret figure)."""
    items = json.loads((shared_data_dir / "citynav" / "descriptions_dev.json").read_text())
    assert len(items) == 106
    parsed = 0
    for it in items:
        interp, p = interpret(it["description"])
        parsed += p.parsed
        assert interp.target
    print(f"CityNav descriptions parsed: {parsed}/{len(items)}")
    assert parsed >= 0.85 * len(items)
