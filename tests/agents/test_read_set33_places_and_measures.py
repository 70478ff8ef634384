"""Places, vehicles and measures said the way held-out set 33's annotators said them (issue 11):
uncommon outbuildings and structures (a gazebo, a carport, polytunnels, a telephone exchange)
are map objects, as target or anchor; a trailer or a caravan is a vehicle; a generic place of
one kind said after a named place of another kind ("the X Hotel, near the kiosk") is a place of
its own, as is a noun of its own for the target's kind ("next to the polytunnels" of a
greenhouse); a clock direction from a place ("at 4 o'clock from the bandstand") places the
target by it, in the map frame where the text takes north as 12; a distance down, up or along a
way from a place ("200 metres up the road from the station") is along the way and near the
place; "beyond X" is near X. Invented sentences, one failure class per test."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction


@pytest.mark.parametrize(("text", "phrase", "subtype"), [
    ("A silver hatchback parked beside the gazebo on Brindle Green", "gazebo", None),
    ("the grey van next to the carport at Wexcombe Farm", "carport", None),
    ("The shed behind the polytunnels at Marsh End", "polytunnels", "greenhouse"),
    ("A white lorry outside the telephone exchange on Coldharbour Lane",
     "telephone exchange", None),
])
def test_an_outbuilding_or_structure_is_a_building_anchor(text: str, phrase: str,
                                                           subtype: str | None) -> None:
    got = {(p, c) for p, _r, c in anchors_of(text)}
    assert (phrase, "building") in got, anchors_of(text)
    a = next(a for a in parse_instruction(text).anchors if a.phrase == phrase)
    assert a.head_subtype == subtype, a


@pytest.mark.parametrize(("text", "anchor"), [
    ("The gazebo in the corner of Tansley Park", "Tansley Park"),
    ("Polytunnel at the far end of Pitt Farm", "Pitt Farm"),
    ("Summerhouse at the bottom of the garden of Ashby Lodge", "Ashby Lodge"),
])
def test_an_outbuilding_or_structure_is_a_building_target(text: str, anchor: str) -> None:
    p = parse_instruction(text)
    assert p.target_class == "building", p
    assert [a.phrase for a in p.anchors if a.named] == [anchor], p.anchors


def test_a_flat_roofed_carport_has_a_flat_roof() -> None:
    i, _p = interpret("The flat-roofed carport behind Rowan Cottage")
    assert i.target_class == "building" and i.attributes.get("roof_shape") == "flat", i


@pytest.mark.parametrize(("text", "colour"), [
    ("A green trailer at the back of Elstow Depot", "green"),
    ("White caravan on the drive of Holmlea", "white"),
])
def test_a_trailer_or_caravan_is_a_vehicle(text: str, colour: str) -> None:
    i, _p = interpret(text)
    assert i.target_class == "vehicle" and i.attributes.get("colour") == colour, i


@pytest.mark.parametrize(("text", "generic"), [
    ("A black car outside the Granby Hotel, near the kiosk", "kiosk"),
    ("A black car outside the Granby Hotel, by the greenhouse", "greenhouse"),
    ("The blue van beside the Wyvern Library, next to the shed", "shed"),
])
def test_a_place_of_another_kind_after_a_named_one_is_its_own(text: str, generic: str) -> None:
    phrases = [p for p, _r, _c in anchors_of(text)]
    assert generic in phrases and len(phrases) == 2, anchors_of(text)


def test_the_named_kind_said_again_is_still_that_place() -> None:
    """"the Granby Hotel ... the hotel": the same place, one anchor."""
    assert [p for p, _r, _c in anchors_of(
        "A black car outside the Granby Hotel, on the left of the hotel")] == ["Granby Hotel"]


@pytest.mark.parametrize(("text", "phrase", "relation"), [
    ("A blue car at 4 o'clock from the bandstand, facing the pavilion", "bandstand", "near"),
    ("The red van at 8 o'clock from the statue when you look from the gate", "statue", "near"),
    ("The oak at 9 o'clock from Hartley chapel, taking north as 12 o'clock", "Hartley chapel",
     "west_of"),
    ("The hut at 1 o'clock from the war memorial if north is 12 o'clock", "war memorial",
     "northeast_of"),
])
def test_a_clock_direction_from_a_place_places_the_target_by_it(text: str, phrase: str,
                                                                relation: str) -> None:
    got = {(p, r) for p, r, _c in anchors_of(text)}
    assert (phrase, relation) in got, anchors_of(text)


@pytest.mark.parametrize(("text", "way", "place"), [
    ("The bakery about 200 metres up the road from the station", "road", "station"),
    ("A grey car 50 yards down the street from Mellor School", "street", "Mellor School"),
    ("A bungalow some 300 m along the lane from the chapel", "lane", "chapel"),
    ("The white van a short way up the road from the pub", "road", "pub"),
])
def test_a_distance_down_a_way_from_a_place(text: str, way: str, place: str) -> None:
    got = {(p, r) for p, r, _c in anchors_of(text)}
    assert (way, "along") in got and (place, "near") in got, anchors_of(text)


@pytest.mark.parametrize(("text", "phrase"), [
    ("A blue car just beyond the bridge", "bridge"),
    ("The barn beyond the church on the left", "church"),
])
def test_beyond_a_place_is_near_it(text: str, phrase: str) -> None:
    assert (phrase, "near") in {(p, r) for p, r, _c in anchors_of(text)}, anchors_of(text)


@pytest.mark.parametrize(("text", "phrase"), [
    ("The greenhouse next to the polytunnels at Marsh End", "polytunnels"),
    ("A bungalow behind the almshouses on Crane Street", "almshouses"),
])
def test_a_narrower_noun_of_the_targets_kind_is_another_object(text: str, phrase: str) -> None:
    """"the polytunnels" of a greenhouse sought: another object of that kind, an anchor."""
    assert phrase in [p for p, _r, _c in anchors_of(text)], anchors_of(text)


def test_the_kinds_own_word_is_still_the_target() -> None:
    """"The cottage ... The house has a red door": the cottage said again, no anchor."""
    assert [p for p, _r, _c in anchors_of("The cottage on Mill Lane. The house has a red door")
            ] == ["Mill Lane"]
