"""Anchors the reader missed, misplaced or invented (issue 11, reading set 8): coordination after
a fronted relation, a corner of one area, a street's pavement, the buildings of a sports ground,
"its" that is the target's own, "the shop" after a brand name, and burial grounds. Invented
sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of, flat_anchors


def test_a_fronted_relation_places_every_coordinated_object() -> None:
    got = anchors_of("The target is a red barn by the river. To the west of the barn there is "
                     "a pond and a car park.")
    assert ("pond", "east_of", "water") in got and ("car park", "east_of", "parking") in got, got


def test_in_the_corner_of_one_area_is_inside_it() -> None:
    assert flat_anchors("The bench in the south corner of Parker's Piece.") == [
        ("Parker's Piece", "inside")]
    # Guard: the corner of two streets is their junction
    assert flat_anchors("A kiosk in the corner of Mill Road and Elm Street.") == [
        ("Mill Road", "at_corner_of"), ("Elm Street", "at_corner_of")]


def test_the_pavement_of_a_named_road_is_that_road() -> None:
    assert flat_anchors("A red van parked on the pavement on Elm Road.") == [("Elm Road", "along")]
    # Guard: with nothing else said the pavement is the only place said (beside a place,
    # "outside number 5", it is where on the street the van stands: context in every gold
    # that says so, optional in the others)
    assert ("pavement", "along") in flat_anchors("A red van parked on the pavement.")


def test_the_changing_rooms_of_a_sports_ground_are_a_building() -> None:
    got = anchors_of("Find the tennis court nearest the changing rooms at Coldham's Common.")
    assert ("changing rooms", "near", "building") in got, got


def test_its_in_a_sentence_about_the_target_is_the_targets() -> None:
    # "It has ... on its east side": the yard is the shed's own, no side of Elm Road
    assert flat_anchors("The target is a low white shed between the canal and Elm Road. It has "
                        "bins standing in the yard on its east side.") == [
        ("canal", "between"), ("Elm Road", "between")]
    # another object's sentence: "its" is still the target's, which lies on that side's far side
    got = anchors_of("This is a small lawn beside the library. Oak Street runs along its west "
                     "side.")
    assert ("Oak Street", "east_of", "road") in got, got
    # ... once: the side refines no relation of the subject to the target
    assert flat_anchors("This is a small lawn. Mill Road is on its north side.") == [
        ("Mill Road", "south_of")]


def test_the_shop_after_a_brand_name_is_that_brand() -> None:
    # "the Lidl" names a shop without saying so; "the shop entrance" later is the Lidl's
    got = flat_anchors("The white van in the car park of the Lidl on Mill Road, in the row "
                       "nearest to the shop entrance.")
    assert [p for p, _ in got] == ["Lidl", "Mill Road"], got
    # Guard: a noun of another class is another object
    got = flat_anchors("The bench between McDonalds and the gas station.")
    assert ("gas station", "between") in got, got


def test_a_list_of_things_each_with_an_article_is_coordinated() -> None:
    got = flat_anchors("The park. To the south of it there is a pond, a cafe and a playground.")
    assert [p for p, _ in got] == ["pond", "cafe", "playground"], got
    # Guard: an apposition after a comma is no list
    assert [p for p, _ in flat_anchors("The shed next to the church, a big old building.")] == [
        "church"]


def test_a_side_of_its_after_another_noun_is_that_nouns_side() -> None:
    # "a tree in the garden on its south side": the garden is on that side, not the tree twice
    assert flat_anchors("The target is a house. There is a tree in the garden on its south "
                        "side.") == [("garden", "north_of")]


def test_a_churchyard_or_cemetery_is_a_landuse() -> None:
    got = anchors_of("The bench in the north-east corner of the churchyard.")
    assert got == [("churchyard", "inside", "landuse")], got
    got = anchors_of("the yew tree in the cemetery behind the chapel")
    assert ("cemetery", "inside", "landuse") in got, got
