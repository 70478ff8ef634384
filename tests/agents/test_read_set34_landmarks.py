"""Classes left over from the blind held-out set 34 (issue 11): a vehicle counted from a car
park's barrier, a sentence opened by a hyphened kind of its target, the compass end of an area,
a tree of a kind the reader did not know. Invented sentences, one failure class per test."""

from __future__ import annotations

from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_barrier_a_vehicle_is_counted_from_is_context() -> None:
    """Before: "the second van from the barrier" made the barrier a near anchor of the van (the
    golds read a car park's barrier, as its shelters and gates, as context beside a vehicle)."""
    p = parse_instruction("Second van from the barrier in the Tollerby Lane car park, a grey one")
    assert all(a.phrase != "barrier" for a in p.anchors), p.anchors
    assert any(a.phrase == "Tollerby Lane car park" for a in p.anchors), p.anchors
    assert [(o.n, o.anchor) for o in p.ordinals] == [(2, None)], p.ordinals
    p = parse_instruction("The red car parked next to the barrier behind Pellow House")
    assert "barrier" in p.context and [a.phrase for a in p.anchors] == ["Pellow House"], p
    # Guard: a building beside a barrier stands against it as one mapped object by another
    p = parse_instruction("the kiosk next to the barrier on Tollerby Lane")
    assert any(a.phrase == "barrier" and a.relation == "next_to" for a in p.anchors), p.anchors


def test_a_hyphened_kind_opening_the_sentence_is_no_name() -> None:
    """Before: "Mid-terrace house on X" read "Mid-terrace house" as a named building and made it
    an anchor of the house sought (the target's own kind as a place beside it)."""
    for text in ("Mid-terrace house on Quillby Road w/ a slate roof",
                 "Ex-council house on Quillby Road, the one with the red door",
                 "End-of-terrace cottage on Quillby Road"):
        p = parse_instruction(text)
        assert p.target_class == "building", (text, p.target_class)
        assert [a.phrase for a in p.anchors] == ["Quillby Road"], (text, p.anchors)
    # Guard: a hyphened name keeps its capitals ("Stoke-on-Trent station" is a name)
    p = parse_instruction("The blue car outside Thornby-on-Wyre Library")
    assert any(a.phrase == "Thornby-on-Wyre Library" for a in p.anchors), p.anchors


def test_the_compass_end_of_an_area_is_inside_it() -> None:
    """Before: "at the north end of X Common" read at_end_of X beside north_of X: an area has
    no end the way a street has; a tree or a vehicle there is inside it, at that side (the golds
    read inside or the side; at_end_of only for a way, or a building by a park's end)."""
    p = parse_instruction("The old yew at the north end of Brindleby Common, by the pond")
    rels = {a.relation for a in p.anchors if a.phrase == "Brindleby Common"}
    assert rels == {"inside", "north_of"}, p.anchors
    p = parse_instruction("The silver van at the south end of the car park behind Quenby House")
    rels = {a.relation for a in p.anchors if a.phrase == "car park"}
    assert rels == {"inside", "south_of"}, p.anchors
    # Guards: a street's compass end is an end of it; a building at a park's end stands by it
    p = parse_instruction("The theatre at the west end of Quenby Park")
    rels = {a.relation for a in p.anchors if a.phrase == "Quenby Park"}
    assert rels == {"at_end_of", "west_of"}, p.anchors
    p = parse_instruction("The red car at the east end of Quenby Lane")
    rels = {a.relation for a in p.anchors if a.phrase == "Quenby Lane"}
    assert rels == {"at_end_of", "east_of"}, p.anchors


def test_a_tree_of_a_common_kind_is_a_tree() -> None:
    """Before: "beside the lone hawthorn", "by the rowan" gave no anchor: the kind was no word of
    the reader's, so the tree a vehicle stands by was lost."""
    for text, kind in (("Green pickup parked beside the lone hawthorn on Quenby Lane", "hawthorn"),
                       ("the blue hatchback by the rowan at the top of Quenby Lane", "rowan"),
                       ("the red car under the big alder behind Tolley House", "alder")):
        p = parse_instruction(text)
        trees = [a for a in p.anchors if a.head_class == "tree"]
        assert len(trees) == 1 and trees[0].head_subtype == kind, (text, p.anchors)


def test_a_tree_of_a_common_kind_matches_its_genus_on_the_map() -> None:
    """The grounding side of the same class: a stated hawthorn or larch is told by the map's
    genus and leaf type (a kind with no genus known matched none)."""
    from types import MappingProxyType

    from shapely.geometry import Point

    from worlds_flow.agents.grounding.tree_names import tree_kind_fact
    from worlds_flow.sws.model import WorldObject

    def tree(**tags: str) -> WorldObject:
        return WorldObject(id="t", cls="tree", subtype=None, footprint=Point(0, 0).buffer(2),
                           tags=MappingProxyType({"natural": "tree", **tags}))

    assert tree_kind_fact(tree(genus="Crataegus"), "hawthorn") == 1.0
    assert tree_kind_fact(tree(species="Crataegus monogyna"), "hawthorn") == 1.0
    assert tree_kind_fact(tree(genus="Quercus"), "hawthorn") == 0.1
    assert tree_kind_fact(tree(leaf_type="broadleaved"), "larch") == 0.1
    assert tree_kind_fact(tree(leaf_type="needleleaved"), "larch") is None
