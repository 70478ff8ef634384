"""A denomination said of a church is met by a word of its name where the map tags none (issue
11): "the Lutheran church on X" and a church mapped with no denomination=* but named "St Paul's
Lutheran Church". A name of another denomination settles it against; a church whose tags and
name say none stays open. Invented sentences and map."""

from __future__ import annotations

import pytest
from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line

_CHURCH = {"building": "church", "amenity": "place_of_worship", "religion": "christian"}


def _map(luth_off: float, plain_off: float) -> list:
    """Elm Road (west to east) with two churches on it, neither tagged with a denomination: one
    named for its denomination, ``luth_off`` m off the road, and a plain one ``plain_off`` m
    off; on Oak Lane a church tagged Methodist, which the lane alone ranks first, and a plain
    one."""
    return [
        tagged("w:elm", LineString([(0, 0), (300, 0)]), classify_line, highway="residential",
               name="Elm Road"),
        tagged("w:luth", box(40, luth_off, 70, luth_off + 30), name="St Paul's Lutheran Church",
               **_CHURCH),
        tagged("w:plain", box(180, plain_off, 210, plain_off + 30), name="St John's Church",
               **_CHURCH),
        tagged("w:oak", LineString([(0, 400), (300, 400)]), classify_line, highway="residential",
               name="Oak Lane"),
        tagged("w:meth", box(100, 412, 130, 442), name="Wesley Hall", denomination="methodist",
               **_CHURCH),
        tagged("w:oakplain", box(200, 402, 230, 432), name="Holy Trinity", **_CHURCH),
        tagged("w:house", box(250, -80, 260, -70), building="house"),
    ]


@pytest.mark.parametrize(("text", "luth_off", "plain_off", "expected"), [
    # the road alone ranks the plain one first (its frontage 8 m off, the other's on the road)
    ("the Lutheran church on Elm Road", 2.0, 12.0, "w:luth"),
    # the road alone ranks the one named for another denomination first: its name settles it
    ("the Baptist church on Elm Road", 12.0, 2.0, "w:plain"),
])
def test_a_name_word_says_the_denomination_the_map_leaves_untagged(
        text: str, luth_off: float, plain_off: float, expected: str) -> None:
    """Before: both churches were open on the denomination, and the road's measure chose."""
    sws = world(_map(luth_off, plain_off), f"l38b-faith2-{expected}")
    interp, parse = interpret(text)
    assert interp.target_subtype in ("lutheran", "baptist"), interp
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == expected, g.candidates[:3]


def test_a_church_whose_tags_and_name_say_no_denomination_is_not_failed() -> None:
    """Guard: "the Presbyterian church on Oak Lane", where the church the lane alone ranks first
    is tagged Methodist and the other says no denomination in its tags or name: the plain one
    stays open (not failed) and leads; the tagged one is settled against."""
    sws = world(_map(2.0, 12.0), "l38b-faith-guard2")
    text = "the Presbyterian church on Oak Lane"
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "w:oakplain", g.candidates[:3]


def test_only_the_projects_denomination_words_are_read_from_a_name() -> None:
    """The words of `modifiers.DENOMINATIONS` (a nation before one kept); no other language's
    compounds, and no religion (a synagogue says no denomination)."""
    from worlds_flow.agents.reading.faiths import named_faith
    assert named_faith(["St Paul's Lutheran Church"]) == "lutheran"
    assert named_faith(["Greek Orthodox Cathedral of St Sophia"]) == "greek_orthodox"
    assert named_faith(["Lutherkirche", "St Luke's Church"]) is None
    assert named_faith(["Beth Shalom Synagogue"]) is None  # a religion, no denomination
