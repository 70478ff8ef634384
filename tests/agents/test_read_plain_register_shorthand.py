"""The plain CityNav register's shorthand and slips (issue 11, held-out set 36): a tree named by
its leaf kind ("a tall conifer"), street furniture a shop stands by ("next to the cash
machine"), note-taking abbreviations ("nr the zebra xing"), a possessive written without its
apostrophe ("the courts surface is green"), the back of a generic building ("at the back of the
house"), a place a path leads to ("the path that runs down to the school") and a place where two
ways cross ("where the two lanes meet"). Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of, flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_tree_named_by_its_leaf_kind_is_a_tree() -> None:
    """Before: "conifer" was no tree word, so the target fell to the road named after it."""
    p = parse_instruction("A huge conifer just behind the bungalow on the corner of Ashby Road "
                          "and Mill Lane.")
    assert (p.target_class, p.target_subtype, p.attributes.get("size")) == (
        "tree", "conifer", "large"), p.target
    p = parse_instruction("the row of conifers along the back of Hollins Park")
    assert p.target_class == "tree", p.target
    # Guard: a street named after it stays a street
    anchors = anchors_of("the red car parked on Conifer Close")
    assert [a for a, _r, _c in anchors] == ["Conifer Close"], anchors


def test_a_conifer_is_checked_by_its_leaf_type_and_needled_genera() -> None:
    """Before: "conifer" named no genus, so every tree's kind was left open."""
    from types import MappingProxyType

    from shapely.geometry import Point

    from worlds_flow.agents.grounding.tree_names import tree_kind_fact
    from worlds_flow.sws.model import WorldObject

    def tree(**tags: str) -> WorldObject:
        return WorldObject(id="t", cls="tree", subtype=None, footprint=Point(0, 0).buffer(2),
                           tags=MappingProxyType({"natural": "tree", **tags}))

    assert tree_kind_fact(tree(leaf_type="needleleaved"), "conifer") == 1.0
    assert tree_kind_fact(tree(genus="Picea"), "conifer") == 1.0
    assert tree_kind_fact(tree(leaf_type="broadleaved"), "conifer") == 0.1
    assert tree_kind_fact(tree(genus="Quercus"), "conifer") == 0.1
    assert tree_kind_fact(tree(), "conifer") is None


def test_a_cash_machine_by_the_target_is_street_furniture() -> None:
    """Before: "the ATM" read as a named place (its capitals) and became a required anchor;
    the golds read a post box, a phone box or a bench on the pavement as context."""
    for text in ("Shop w/ a red sign on the corner of Farrow St, right next to the ATM",
                 "The small cafe beside the cashpoint on Morley Road"):
        phrases = [a for a, _r, _c in anchors_of(text)]
        assert not any("atm" in a.lower() or "cashpoint" in a.lower() for a in phrases), phrases
    # Guard: sought itself, it is the target
    p = parse_instruction("The ATM outside Barlow's Bank on High Street")
    assert (p.target_class, p.target_subtype) == ("amenity", "atm"), p.target


def test_a_crossing_written_xing_is_a_crossing() -> None:
    """Before: "xing" was no word of ours, so the crossing a note places the car by was lost."""
    anchors = anchors_of("Grey hatchback nr the zebra xing on Halden Rd")
    assert ("zebra xing", "near", "road") in anchors, anchors


def test_a_part_of_the_target_said_through_its_possessive_colours_it() -> None:
    """Before: "the huts roof is red" (or "the hut's roof") gave no roof colour, and "its
    surface is green" no colour of a court; only "its roof is red" did."""
    for text in ("The little hut beside Barrow Village Hall, the huts roof is red",
                 "The little hut beside Barrow Village Hall, the hut's roof is red"):
        assert parse_instruction(text).attributes.get("roof_colour") == "red", text
    for text in ("The netball court behind Barrow Village Hall, its surface is blue",
                 "The netball court behind Barrow Village Hall, the courts surface is blue"):
        assert parse_instruction(text).attributes.get("colour") == "blue", text
    # Guard: another object's part is not the target's
    p = parse_instruction("The little hut beside the chapel, the chapel's roof is red")
    assert p.attributes.get("roof_colour") is None, p.attributes


def test_a_participle_of_enclosing_written_apart_is_one_adjective() -> None:
    """Before: "the fenced in bowling green": "in" read as a relation, the green as a place the
    target lay inside and the target nameless."""
    p = parse_instruction("The fenced in bowling green next to Hartley Cricket Club")
    assert p.target_class is not None and p.target_class != "road", p.target
    assert [a.phrase for a in p.anchors] == ["Hartley Cricket Club"], p.anchors
    # Guard: the verb's own place phrase stays one
    p = parse_instruction("A white van boxed in by two lorries on Selby Road")
    assert p.target_class == "vehicle" and "Selby Road" in [a.phrase for a in p.anchors]


def test_an_extension_is_a_building_of_its_own_behind_its_house() -> None:
    """Before: "extension" was no noun of ours: the target came out nameless (or the road
    named last) and the house it is built on was lost."""
    p = parse_instruction("The single-storey extension at the back of the house on Kersey Rd")
    assert (p.target_class, p.attributes.get("levels")) == ("building", "1"), p.target
    assert ("house", "behind") in [(a.phrase, a.relation) for a in p.anchors], p.anchors


def test_a_corner_written_cnr_is_a_corner() -> None:
    """Before: "the cnr of A & B" placed the target only near each street."""
    flat = flat_anchors("Grey estate car on the cnr of Lowther St & Brampton Ave")
    assert flat == [("Lowther St", "at_corner_of"), ("Brampton Ave", "at_corner_of")], flat


def test_a_place_a_path_leads_over_to_is_an_anchor() -> None:
    """Before: "the footpath that goes over to the school" and "the path leading to X" lost the
    place the path comes out at (only "that leads to X" was read)."""
    for text in ("the bench near the footpath that goes over to the school",
                 "the bench near the footpath leading to the school",
                 "the bench by the track that runs across to the school"):
        phrases = [a for a, _r, _c in anchors_of(text)]
        assert "school" in phrases, (text, phrases)


def test_where_ways_said_together_cross_is_their_junction() -> None:
    """Before: "where the two paths meet" gave no anchor at all ("the two paths" follow no
    relation word); the golds read a crossroads as one generic way at_corner_of."""
    for text in ("The big oak where the two paths meet", "A bench where the footpaths cross, "
                 "near the pond in Morley Park"):
        got = [(r, c) for a, r, c in anchors_of(text) if "paths" in a]
        assert got == [("at_corner_of", "road")], (text, anchors_of(text))
    # Guard: a way said alone that crosses an object is no junction
    assert all(r != "at_corner_of" for _a, r, _c in anchors_of(
        "The hut where the footpath crosses the stream"))
