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


def test_distance_hedges_and_a_relation_in_a_second_sentence() -> None:
    """Distance hedges ("not far from", "a short walk from") read as near, also later on."""
    for text in ("Where is the brown SUV? It should be not far from Hotel Alpha",
                 "Go to the swimming pool a short walk from Hotel Alpha",
                 "I left my green hatchback somewhere close to Hotel Alpha, find it",
                 "The white bus parked within walking distance of Hotel Alpha"):
        it, _ = interpret(text)
        assert [(a.phrase, a.relation) for a in it.anchors] == [("Hotel Alpha", "near")], text


def test_roof_stated_in_its_own_clause() -> None:
    it, _ = interpret("Please locate the building beside Hotel Alpha, the one whose roof is "
                      "grey and gable")
    assert it.attributes["roof_colour"] == "gray" and it.attributes["roof_shape"] == "gable"
    it, _ = interpret("I'm looking for a building next to Casa Othello, Lda.. Its roof is green")
    assert it.attributes["roof_colour"] == "green"
    assert [a.phrase for a in it.anchors] == ["Casa Othello"]


def test_a_later_request_names_the_sought_class_and_the_vehicle_becomes_a_feature() -> None:
    it, _ = interpret("There is a black SUV parked in a parking area near Hotel Alpha; take me "
                      "to that parking area")
    assert it.target_class == "parking" and it.in_prior
    assert it.attributes["contains"] == "black suv"
    assert "black suv" in it.concepts
    assert [(a.phrase, a.relation) for a in it.anchors] == [("Hotel Alpha", "near")]
    it, _ = interpret("There is a house with a pool near Hotel Alpha; find the pool")
    assert it.target_class == "swimming_pool"
    # A definite reference to the first noun keeps it: the car is sought.
    it, _ = interpret("Find the red car in the parking lot next to Hotel Alpha; find the car")
    assert it.target_class == "vehicle"
    it, _ = interpret("The parking not far from Hotel Alpha, the one with the red hatchback")
    assert it.target_class == "parking" and it.attributes["contains"] == "red car"


def test_an_initial_glued_to_a_name_stays_in_the_anchor() -> None:
    it, _ = interpret("The parking area near to C.Hóspedes Miguel Bombarda with an orange suv")
    assert [a.phrase for a in it.anchors] == ["C.Hóspedes Miguel Bombarda"]
    assert it.attributes["contains"] == "orange suv"
