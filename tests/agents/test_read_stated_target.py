"""What "target is" names in a run-on sentence (issue 11): "..., target is the bigger one",
"target is the top deck, the red van" (a part of the place named first, then the object set off
by a comma), and the storeys of that place are no attribute of a vehicle. Invented sentences."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_target_is_after_a_comma_names_the_sought_object() -> None:
    p = parse_instruction("there is a fountain in the square, target is the small lawn north of "
                          "it")
    assert p.target_class == "grass", p
    assert ("fountain", "north_of") in [(a.phrase, a.relation) for a in p.anchors], p.anchors


def test_target_is_a_part_then_the_object_seeks_the_object() -> None:
    p = parse_instruction("There is a car park with 4 levels beside the cinema, target is the "
                          "upper deck, the red van parked near the stairs")
    assert (p.target_class, p.attributes) == (
        "vehicle", {"colour": "red", "vehicle_type": "van"}), p
    assert "parking" in [a.head_class for a in p.anchors], p.anchors


def test_object_is_the_target_names_the_sought_object() -> None:
    # the statement the other way round: "<that / the X> is the target" (issue 11, vancouver v3)
    p = parse_instruction("A shed stands behind the church on Mill Lane. That shed is the target.")
    assert p.target_class == "building" and p.target_name is None, p
    p = parse_instruction("There is a pond next to a kiosk in Rook Park. The kiosk is the "
                          "target.")
    assert (p.target_class, p.target_subtype) == ("building", "kiosk"), p
    assert "pond" in [a.phrase for a in p.anchors], p.anchors
    # the one of its kind, not the last object of that noun
    p = parse_instruction("There is a tennis court next to a basketball court. That tennis court "
                          "is the target.")
    assert (p.target_class, p.target_subtype) == ("pitch", "tennis"), p
    assert [(a.phrase, a.relation) for a in p.anchors] == [("basketball court", "next_to")], \
        p.anchors
