"""Sentence openings that are no names (issue 11, held-out set 7): a heading before a colon when
the object is named after it ("Pick-up: blue van ..."), bulleted lists (each item a sentence),
location fields ("where: ..."), a later note about an anchor ("yard is off X"), time words and
requests that open a sentence ("Now ...", "Locate ..."), and a capitalised descriptor opening a
listing's noun phrase ("Stunning semi-detached family home"). Invented sentences, one failure
class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_heading_before_a_colon_is_no_anchor() -> None:
    p = parse_instruction("Pick-up: blue minibus, waiting outside the library on King Street.")
    assert p.target_class == "vehicle", p.target
    assert [a.phrase for a in p.anchors] == ["library", "King Street"], p.anchors
    p = parse_instruction("Roof repair request: the flat-roofed garage behind the bakery.")
    assert p.target_class == "building", p.target
    assert [a.phrase for a in p.anchors] == ["bakery"], p.anchors
    # Guard: "Car park:" names the sought object itself
    assert parse_instruction("Car park: the big one behind the cinema.").target_class == "parking"


def test_bullet_items_are_sentences_and_fields() -> None:
    text = ("- what: black hatchback\n- where: dirt lot behind the bakery\n"
            "- lot is off Mill Road\n- facing the canal")
    anchors = anchors_of(text)
    assert ("dirt lot", "inside", "parking") in anchors, anchors
    assert any(p == "Mill Road" and r in ("along", "near") for p, r, _c in anchors), anchors
    text = "\u2022 Building: the red-brick warehouse\n\u2022 Street: Canal Row\n\u2022 Landmark: " \
           "next to the gasworks"
    anchors = anchors_of(text)
    assert ("Canal Row", "along", "road") in anchors, anchors
    assert all("\u2022" not in p and "Landmark" not in p for p, _r, _c in anchors), anchors


def test_time_words_and_requests_opening_a_sentence_are_no_names() -> None:
    p = parse_instruction("Now, years ago there was a mill here, but today you'll find a small "
                          "church behind the garage on Elm Road.")
    assert [a.phrase for a in p.anchors if a.phrase in ("Now",)] == [], p.anchors
    p = parse_instruction("Locate one house of three floors beside the bakery.")
    assert [a.phrase for a in p.anchors] == ["bakery"], p.anchors


def test_a_capitalised_descriptor_opening_a_listing_is_no_name() -> None:
    p = parse_instruction("Stunning semi-detached family home on Orchard Way, near the park.")
    assert p.target_class == "building", p.target
    assert [a.phrase for a in p.anchors] == ["Orchard Way", "park"], p.anchors
    p = parse_instruction("Riverside brick warehouse, six storeys, facing the canal.")
    assert [a.phrase for a in p.anchors] == ["canal"], p.anchors
    # Guard: a name before a compound noun stays a name
    p = parse_instruction("Harrods department store, the green bus outside.")
    assert any(a.named for a in p.anchors), p.anchors


def test_stacked_locating_openers_end_before_what_they_place() -> None:
    # "In X Park, between A and B, there is ...": the second locating phrase is part of the
    # opener; B of "between A and B" is no target (issue 11, vancouver v3)
    p = parse_instruction("In Rook Park, between Mill Lane and Elm Road, there is a kiosk next "
                          "to a pond.")
    assert (p.target_class, p.target_subtype, p.target_name) == ("building", "kiosk", None), p
    assert [(a.phrase, a.relation) for a in p.anchors] == [
        ("Rook Park", "inside"), ("Mill Lane", "between"), ("pond", "next_to")], p.anchors
