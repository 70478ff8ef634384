"""A person's short name names what the map names after them in full: "Harlow's plaque" is the
memorial the map names "Dame Edith Harlow", "R J Quennell's memorial" the one named "Robert
James Quennell" (initials open the given names in order; a title is no given name). A plaque
is a memorial to the map (historic=memorial, memorial=plaque). london-unseen-v16 003 / 005's
class (issue 11): the named memorial was never a candidate and a plaque 700 m off was
committed. Invented map and names."""

from __future__ import annotations

from shapely.geometry import LineString, Point

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.names import name_match
from worlds_flow.agents.grounding.person_names import person_named
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_line, classify_point
from worlds_flow.sws.state import StructuredWorldState

HARLOW = "osm:node/1"
QUENNELL = "osm:node/2"


def _map() -> StructuredWorldState:
    objs = [
        tagged(HARLOW, Point(40, 6), classify_point, historic="memorial",
               memorial="blue_plaque", name="Dame Edith Harlow"),
        tagged(QUENNELL, Point(160, 6), classify_point, historic="memorial",
               memorial="plaque", name="Robert James Quennell"),
        tagged("osm:node/3", Point(100, 6), classify_point, historic="memorial",
               memorial="plaque", name="The Lantern Press"),
        tagged("osm:node/4", Point(250, 6), classify_point, historic="memorial",
               memorial="plaque", name="Quennell Walk Trust"),
        tagged("osm:way/5", LineString([(0, 0), (300, 0)]), classify_line,
               highway="footway", name="Tallow Court"),
    ]
    return world(objs, "harlow01")


def test_a_surname_owner_names_the_person_named_in_full() -> None:
    text = "Harlow's plaque on Tallow Court, if I remember right, where she worked."
    interp, parse = interpret(text)
    assert interp.target_class == "poi" and interp.target_subtype == "memorial"
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    assert g.candidates[0].object_id == HARLOW, g.candidates


def test_initials_before_the_surname_name_the_person() -> None:
    text = "R J Quennell's memorial, by Tallow Court."
    interp, parse = interpret(text)
    # the owner is read as the target's name or, as the golds read a possessive owner, as an
    # anchor of its own; either way grounding finds the person named in full
    names = [interp.target_name or "", *(a.phrase for a in interp.anchors)]
    assert any(n.startswith("R J Quennell") for n in names), names
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    assert g.candidates[0].object_id == QUENNELL, g.candidates


def test_a_compass_letter_as_an_initial_is_kept() -> None:
    """"W", "N", "E", "S" before another initial and a name are initials, not a side."""
    for text, want in (("W J Quennell's memorial", "W J Quennell"),
                       ("the memorial to N J Quennell", "N J Quennell")):
        interp, _parse = interpret(text)
        names = [interp.target_name or "", *(a.phrase for a in interp.anchors)]
        assert any(n.startswith(want) for n in names), (text, names)


def test_initials_and_titles() -> None:
    assert person_named(["r", "j"], "quennell", "robert james quennell")
    assert person_named(["j"], "quennell", "robert james quennell")  # known by a middle name
    assert person_named([], "harlow", "dame edith harlow")
    assert not person_named(["j", "r"], "quennell", "robert james quennell")  # out of order
    assert not person_named([], "harlow", "dame harlow")  # a title is no given name
    assert not person_named([], "quennell", "quennell walk trust")  # the name goes on
    assert not person_named([], "quennell", "west quennell")  # a place's name, no given name


def test_a_known_word_owner_is_no_person() -> None:
    """A possessive on a word of the vocabulary ("the Court's") names no person: no memorial
    named after someone answers it."""
    assert all(o.id not in (HARLOW, QUENNELL) for o, _s in name_match(_map(), "Court's", [0]))


def test_a_name_holding_the_possessive_as_written_comes_first() -> None:
    """"Harlow's" is first the object whose own name holds the word as written ("Harlows Old
    Bakery", as a mapper writes "Londons first drinking fountain"); a person named in full
    answers only where no name does."""
    objs = [
        tagged("osm:node/1", Point(0, 0), classify_point, historic="memorial",
               memorial="plaque", name="Dame Edith Harlow"),
        tagged("osm:node/2", Point(90, 0), classify_point, shop="bakery",
               name="Harlows Old Bakery"),
    ]
    assert [o.id for o, _s in name_match(world(objs, "harlow02"), "Harlow's", [0])] == \
        ["osm:node/2"]
