"""A place named first, the target said after it (issue 11, blind vancouver-unseen-v8): a way
opened by the direction it heads in ("Northbound on X, turn left ... into Y Park; the pond
there"). Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_way_opened_by_its_heading_ends_at_the_turn_into_a_place() -> None:
    for text in ("Northbound on Elm Road, turn left just past the bridge into Willow Park; the "
                 "pond there, about 900 m2.",
                 "Eastbound on Elm Road, turn right into Willow Park: the small lawn by the gate."):
        p = parse_instruction(text)
        assert p.target_class in ("water", "grass"), (text, p.target)
        got = flat_anchors(text)
        assert ("Willow Park", "inside") in got, (text, got)
        assert "Elm Road" not in [phrase for phrase, _ in got], (text, got)
        assert not any(phrase.lower().endswith("bound") for phrase, _ in got), (text, got)
    # Guard: a heading with no turn keeps its street ("the lawn along Elm Road")
    got = flat_anchors("Northbound on Elm Road; the small lawn by the gate.")
    assert "Elm Road" in [phrase for phrase, _ in got], got


def test_a_place_said_to_be_with_objects_holds_them() -> None:
    for text, cls in (("Maple Park is small, with four lawns. The biggest of them, about 60 m2.",
                       "grass"),
                      ("Willow Park is quite long with two ponds; find the smaller one.",
                       "water")):
        p = parse_instruction(text)
        assert p.target_class == cls and "Park" not in p.target, (text, p.target)
        got = flat_anchors(text)
        assert any(a == "inside" and "Park" in ph for ph, a in got), (text, got)
    # Guard: "with" said after the named place's neighbour keeps the place the target
    p = parse_instruction("Maple Park is next to the school with two ponds.")
    assert p.target_class == "park", p.target


def test_the_object_there_after_a_named_place_is_sought_at_it() -> None:
    for text, sub in (("Alder Park, along the canal. The children's playground there, about "
                       "250 m2.", "playground"),
                      ("Birch Park, by the bridge. The little pond there, roughly 600 m2.",
                       "pond")):
        p = parse_instruction(text)
        assert p.target_subtype == sub and p.target_name is None, (text, p.target)
        assert any(a.relation == "inside" and a.phrase.endswith(" Park") for a in p.anchors), (
            text, p.anchors)
    # Guard: "the park there" restates a park: the named park stays the target
    p = parse_instruction("Birch Park, by the bridge. The park there is small.")
    assert p.target_class == "park" and p.target_name is not None, p.target


def test_what_it_is_after_a_named_area_is_sought_in_it() -> None:
    for text, cls in (("Cedar Island, next to the ferry pier. It's a small lawn, about 200 m2.",
                       "grass"),
                      ("Oak Industrial Estate, by the canal. It is a car park, about 900 m2.",
                       "parking")):
        p = parse_instruction(text)
        assert p.target_class == cls and p.target_name is None, (text, p.target, p.target_class)
        got = flat_anchors(text)
        assert any(a == "inside" for _, a in got), (text, got)
        assert len(got) >= 2, (text, got)  # the first sentence's place is kept
    # Guard: "It's a small island" restates the island, which stays the target
    p = parse_instruction("Cedar Island, next to the ferry pier. It's a small island.")
    assert p.target_name is not None, p.target
