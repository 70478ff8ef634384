"""Failure classes of the blind held-out set 28 (issue 11): British everyday nouns of the places
people locate by (the bookies, a bandstand, a zebra crossing, a lay-by, a cul-de-sac, a ginnel or
snicket). Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "phrase", "cls"), [
    ("The blue car outside the bookies on Hallam Road", "bookies", "shop"),
    ("Bench just south of the bandstand in Netherby Gardens", "bandstand", "building"),
    ("Grey van waiting at the zebra crossing by Aldwick Library", "zebra crossing", "road"),
    ("A white lorry parked in the layby on Fenwick Lane", "layby", "parking"),
    ("The bungalow at the end of the cul-de-sac behind Oakhurst School", "cul-de-sac", "road"),
    ("The shed at the end of the snicket behind the Crown pub", "snicket", "road"),
    ("Red car at the top of the ginnel next to Scar Top Chapel", "ginnel", "road"),
])
def test_british_place_nouns_are_anchors(text: str, phrase: str, cls: str) -> None:
    """Before: the noun was no object noun, so the place it names was no anchor."""
    p = parse_instruction(text)
    hit = [a for a in p.anchors if a.phrase == phrase]
    assert hit, p.anchors
    assert hit[0].head_class == cls, hit


@pytest.mark.parametrize(("text", "cls", "anchors"), [
    ("Articulated lorry parked on Fenwick Lane next to the Crown", "vehicle",
     ["Fenwick Lane", "Crown"]),
    ("Detached house at the end of Morley Close", "building", ["Morley Close"]),
    ("Semi on Morley Close with a blue door", "building", ["Morley Close"]),
    ("Abandoned van behind the Crown on Fenwick Lane", "vehicle", ["Crown", "Fenwick Lane"]),
])
def test_a_participle_opening_a_sentence_is_no_name(text: str, cls: str,
                                                    anchors: list[str]) -> None:
    """Before: the capitalised first word ("Articulated", "Semi-detached") was read as a name:
    an extra anchor and the target's own name."""
    p = parse_instruction(text)
    assert p.target_class == cls, p.target
    assert p.target_name is None, p.target_name
    assert [a.phrase for a in p.anchors] == anchors, p.anchors


@pytest.mark.parametrize(("text", "anchor"), [
    ("The red van outside the cottages that overlook Bramley Green", "Bramley Green"),
    ("Tall office block overlooking Fenwick Park", "Fenwick Park"),
    ("The house that overlooks the pond on Morley Close", "pond"),
])
def test_overlooking_a_place_is_facing_it(text: str, anchor: str) -> None:
    """Before: "overlook" was no relation word (it was glued to the name after it) and
    "overlooking" / "overlooks" read as plain `near`."""
    assert (anchor, "facing") in flat_anchors(text)


@pytest.mark.parametrize(("text", "attr", "value"), [
    ("the shops are like basically the small block behind Aldwick Library", "size", "small"),
    ("the car is literally the red one outside the Crown", "colour", "red"),
    ("the van is basically white with a blue stripe, outside the Crown", "colour", "white"),
])
def test_a_spoken_manner_adverb_is_no_word_of_the_description(text: str, attr: str,
                                                              value: str) -> None:
    """Before: the adverb (and a "like" before it) between the copula and what it predicates
    hid the predicate."""
    p = parse_instruction(text)
    assert p.attributes.get(attr) == value, p.attributes


@pytest.mark.parametrize(("text", "attr", "value"), [
    ("Row of garages behind the Crown on Fenwick Lane, they have flat roofs", "roof_shape",
     "flat"),
    ("Two sheds behind the Crown, theyve got red roofs", "roof_colour", "red"),
    ("The pair of cottages on Morley Close, they've got green roofs", "roof_colour", "green"),
])
def test_they_have_of_a_group_target_states_its_features(text: str, attr: str,
                                                         value: str) -> None:
    """Before: only "has" / "with" gave the target features, so a group's "they have ..." (and
    "theyve got" written without the apostrophe) was lost."""
    p = parse_instruction(text)
    assert p.attributes.get(attr) == value, p.attributes


@pytest.mark.parametrize(("text", "anchor"), [
    ("The red car on the Oakfield estate by the shops", "Oakfield estate"),
    ("Bungalow on the Kirkby Moor Estate next to the Crown", "Kirkby Moor Estate"),
])
def test_on_a_named_estate_is_inside_it(text: str, anchor: str) -> None:
    """Before: "estate" was no name head, so the named estate had no class and "on" it read as
    plain `near`."""
    assert (anchor, "inside") in flat_anchors(text)


@pytest.mark.parametrize(("text", "anchors"), [
    ("Red car behind the Crown, end of the cul-de-sac off Morley Lane",
     [("Crown", "behind"), ("cul-de-sac", "at_end_of"), ("Morley Lane", "next_to")]),
    ("Detached house, end of Mossop Close", [("Mossop Close", "at_end_of")]),
    ("The white van at the end of the cul-de-sac off Fenwick Road",
     [("cul-de-sac", "at_end_of"), ("Fenwick Road", "next_to")]),
])
def test_a_fragment_at_the_end_of_a_way_off_another(text: str,
                                                    anchors: list[tuple[str, str]]) -> None:
    """Before: ", end of X" (no "at") was no relation, and a way "off" a street put the target
    along that street, not at the end of the way that leaves it."""
    assert flat_anchors(text) == anchors


@pytest.mark.parametrize(("text", "anchor"), [
    ("Of the two sheds behind the Crown its the one nearest Fenwick Lane", "Fenwick Lane"),
    ("The bench closest Morley Close in Netherby Park", "Morley Close"),
])
def test_a_bare_superlative_before_a_name(text: str, anchor: str) -> None:
    """Before: "nearest" / "closest" without "to" took its object only after an article (the
    check for a name after it could never hold), so the pick was lost."""
    p = parse_instruction(text)
    assert p.superlative is not None and p.superlative[0] == "closest_to", p.superlative
    assert p.anchors[p.superlative[1]].phrase == anchor, (p.superlative, p.anchors)


def test_a_row_fragment_picks_the_row_not_the_target() -> None:
    """The bare superlative of a row said as a fragment ("..., row nearest X") picks the row the
    car stands in, as "in the row nearest X" does: no superlative of the target."""
    for text in ("Red car in the Lidl car park, row nearest the road",
                 "White van in the Lidl car park, row nearest Fenwick Road"):
        p = parse_instruction(text)
        assert p.superlative is None, (text, p.superlative)


@pytest.mark.parametrize(("text", "anchor"), [
    ("The bench about 5 metres from the pond in Netherby Park", ("pond", "near")),
    ("The white van roughly 20 ft from the clubhouse", ("clubhouse", "near")),
    ("Red van 30 m up from the chemist on Fenwick Road", ("chemist", "near")),
    ("Grey car parked on the same side of Morley Lane as the Crown", ("Morley Lane", "along")),
])
def test_a_distance_from_a_place_and_the_same_side_of_a_street(
        text: str, anchor: tuple[str, str]) -> None:
    """Before: the distance was cut and "from" a generic place left no anchor (a route's start),
    and "on the same side of X" was no relation (X read near)."""
    assert anchor in flat_anchors(text)


@pytest.mark.parametrize(("text", "surface"), [
    ("the car park behind the Crown is gravel", "gravel"),
    ("a car park next to the village hall, its tarmac not gravel", "asphalt"),
    ("theres a car park by the bowling green gravel i think not tarmac", "gravel"),
])
def test_a_surface_said_of_the_target_after_its_noun(text: str, surface: str) -> None:
    """Before: a surface word after the head counted only beside "surface"/"surfaced", so a
    predicated one ("is gravel", "gravel, not tarmac") was lost."""
    assert parse_instruction(text).attributes.get("surface") == surface


def test_a_surface_of_another_noun_or_ruled_out_is_not_the_targets() -> None:
    for text in ("a car park next to the gravel path", "the car park by the church is not gravel"):
        assert "surface" not in parse_instruction(text).attributes, text


@pytest.mark.parametrize(("text", "colour"), [
    ("The lorry on Fenwick Road by the Crown, red cab and a grey trailer", "red and gray"),
    ("The truck in the yard of Mossop Timber, green cab with a white container",
     "green and white"),
])
def test_two_coloured_parts_of_a_vehicle_are_its_colours(text: str, colour: str) -> None:
    """Before: "red cab" was read as a second vehicle (a cab is a taxi too), so the target's
    colours were lost; now two coloured body parts listed together are its colours in order."""
    assert parse_instruction(text).attributes.get("colour") == colour


def test_a_coloured_cab_alone_is_still_another_vehicle() -> None:
    p = parse_instruction("The lorry behind a blue cab on Fenwick Road")
    assert "colour" not in p.attributes, p.attributes


@pytest.mark.parametrize(("text", "cls", "anchor"), [
    ("there is a big church on the left the van is parked behind it", "vehicle", "big church"),
    ("There's a row of garages on Mossop Lane. The van is right in front of the last garage.",
     "vehicle", "last garage"),
    ("theres a pub on the corner the tree is next to the pub", "tree", "pub"),
])
def test_an_object_placed_against_the_one_introduced_is_sought(text: str, cls: str,
                                                              anchor: str) -> None:
    """Before: the object introduced by "there is" stayed the target, and the one a later clause
    places against it ("the van is parked behind it") was lost or read as context."""
    p = parse_instruction(text)
    assert p.target_class == cls, p.target
    assert anchor in [a.phrase for a in p.anchors], p.anchors


@pytest.mark.parametrize(("text", "attr", "value"), [
    ("the van outside the second house along its white with a red stripe", "colour", "white"),
    ("car parked by the chippy its quite small", "size", "small"),
    ("the car outside the bakery its dark blue", "colour", "dark blue"),
])
def test_its_opening_a_run_on_clause_is_it_is(text: str, attr: str, value: str) -> None:
    """Before: "its" without its apostrophe opened a clause only after a comma or "and", so in a
    run-on with no punctuation what it said of the target was lost."""
    p = parse_instruction(text)
    assert p.attributes.get(attr) == value, p.attributes


def test_its_after_a_preposition_stays_a_possessive() -> None:
    p = parse_instruction("the car outside the shop with its black door")
    assert "colour" not in p.attributes, p.attributes


@pytest.mark.parametrize(("text", "cls", "sub"), [
    ("The lorries outside the Crown on Fenwick Road", "vehicle", "truck"),
    ("Three lorries parked in the yard of Mossop Timber", "vehicle", "truck"),
    ("The nurseries on Morley Close", "school", "kindergarten"),
])
def test_a_plural_in_ies_is_its_noun(text: str, cls: str, sub: str) -> None:
    """Before: only "-s" and "-es" plurals were read, so "lorries" named nothing (the vehicle
    fell back to a plain vehicle of no type)."""
    p = parse_instruction(text)
    assert (p.target_class, p.target_subtype) == (cls, sub), p.target


@pytest.mark.parametrize(("text", "kind"), [
    ("Two vans outside the Crown on Fenwick Road. One is big and one is small. It's the big one.",
     "largest"),
    ("Two sheds behind Mossop Hall. One is tall and one is short. Its the tall one", "tallest"),
])
def test_its_the_size_one_of_a_pair_told_apart_by_size(text: str, kind: str) -> None:
    """Before: the pick "It's the big one" of a pair said "one is big and one is small" was no
    superlative, and both stayed sought (count 2)."""
    p = parse_instruction(text)
    assert p.superlative is not None and p.superlative[0] == kind, p.superlative
    assert p.count == 1, p.count


def test_a_wall_finish_describes_a_one_pointed_back_to() -> None:
    """Before: "pebbledash" was no describing word, so "The pebbledash one is the house I mean"
    pointed back to nothing and the other house stayed the target."""
    p = parse_instruction("On Mossop Road theres a white rendered cottage with a thatched one "
                          "next to it. The thatched one is the house I mean")
    assert p.target == "thatched one", p.target


def test_what_follows_the_speakers_pick_is_said_of_the_one_picked() -> None:
    """Before: "... is the house I mean and it has a grey roof" read the roof as part of the
    pointer's clause, so the picked house lost its roof colour."""
    p = parse_instruction("On Mossop Road theres a white cottage with a thatched one next "
                          "door. The thatched one is the house I mean and it has a grey roof")
    assert p.attributes.get("roof_colour") == "gray", p.attributes
