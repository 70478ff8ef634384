"""Reading and grounding classes of issue 11 found by blind munich-unseen-v3 and
helsinki-unseen-v3. Invented sentences on invented maps (no ../shared needed)."""

from __future__ import annotations

from types import MappingProxyType

from shapely.geometry import Point, box

from tests.agents.invented_maps import building, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


def _obj(oid: str, cls: str, sub: str | None, geom, tags: dict[str, str] | None = None,
         **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType(names), tags=MappingProxyType(tags or {}))


def _world(objs: list[WorldObject], tag: str) -> StructuredWorldState:
    return world(objs, tag, (60.1, 24.9))


def _ids(objs: list[WorldObject], text: str, tag: str) -> list[str]:
    interp, parse = interpret(text)
    sws = _world(objs, tag)
    return [c.object_id for c in ground(interp, parse, sws, seed=0, instruction=text).candidates]


def test_a_storey_count_alone_finds_its_building_however_far() -> None:
    """Before: with no anchor, the pool was the first buildings the map lists (here the 60
    larger low blocks), so the one 13-storey tower 1 km off was never a
    candidate (helsinki-v3 011)."""
    objs = [building(f"w:b{i}", box(40 * i, 0, 40 * i + 30, 30), levels=4) for i in range(60)]
    objs.append(building("w:tower", box(1000, 1000, 1012, 1012), levels=13))
    objs.append(building("w:tall", box(1100, 1000, 1112, 1012), levels=12))
    ids = _ids(objs, "The 13-storey tower in the centre. Fly to it.", "storeys01")
    assert ids[0] == "w:tower", ids


def _relations(text: str) -> dict[str, str]:
    interp, _ = interpret(text)
    return {a.phrase: a.relation for a in interp.anchors}


def test_a_compass_side_said_later_of_a_place_first_only_near_is_its_relation() -> None:
    """Before: "Coming up from Karvaplatz" made Karvaplatz "near", and the later "north of
    Karvaplatz" was dropped as the same anchor again, so a tree 44 m north of a large square
    failed "near" and the Judge went to a runtime object (munich-v3 009)."""
    rel = _relations("Coming up from Karvaplatz, look for the old oak on the edge of the "
                     "Velden Garten, north of Karvaplatz.")
    assert rel.get("Karvaplatz") == "north_of", rel
    assert rel.get("Velden Garten") == "next_to", rel


def test_a_stated_relation_first_still_stands_over_a_later_one() -> None:
    """Guard: "next to X ... west of X" keeps the first stated relation (only a bare "near"
    gives way to a compass side)."""
    rel = _relations("The kiosk next to Karvaplatz, just west of Karvaplatz.")
    assert rel.get("Karvaplatz") == "next_to", rel


def test_a_lower_case_name_after_a_relation_is_an_anchor() -> None:
    """Before: in a text wholly in lower case, a place name with no article and a hyphenated
    one ("sendlinger-tor-platz") were no mention at all, so the playground north of the square
    had no anchor and any playground of the map was as good (munich-v3 010, 415 m off)."""
    assert _relations("the playground just north of vellinger-tor-platz") == {
        "vellinger-tor-platz": "north_of"}
    assert _relations("the kiosk north of karvaplatz") == {"karvaplatz": "north_of"}


def test_a_hyphenated_compound_of_known_words_is_no_name() -> None:
    """Guard: "a two-storey house north of the lidl": the compound is a modifier."""
    assert _relations("a two-storey house north of the lidl") == {"lidl": "north_of"}


def test_a_preposition_opening_a_lower_case_text_is_no_modifier() -> None:
    """Before: "inside" (no word of the vocabulary) was taken as a modifier of the lower-case
    park after it, so "inside vaisaniemi park" was the target and the playground said after
    "there's" was never sought (helsinki-v3 001, a park 542 m off committed)."""
    interp, _ = interpret("inside vaisaniemi park there's a small playground, about 400 "
                          "square metres, on the west side of the botanical garden. head there "
                          "please")
    assert (interp.target_class, interp.target_subtype) == ("park", "playground"), interp
    assert {a.phrase: a.relation for a in interp.anchors}.get("vaisaniemi park") == "inside", \
        interp.anchors


def test_a_part_inside_its_namesake_place_is_no_anchor_of_inside() -> None:
    """Before: the market, its square, a 43 m2 platform in it, a tram platform and a footway
    by it all carry the market's name; the seed picked a platform for most Reasoners, "inside"
    failed for the named fountain and the Judge committed another fountain 61 m off
    (munich-v3 012)."""
    objs = [_obj("w:market", "amenity", "marketplace", box(0, 0, 160, 120), name="Kornmarkt"),
            _obj("r:square", "plaza", "pedestrian", box(10, 10, 150, 110), name="Kornmarkt"),
            _obj("w:platform", "poi", "platform", box(100, 90, 107, 96), name="Kornmarkt"),
            _obj("w:stop", "poi", "platform", box(170, 0, 176, 7), name="Kornmarkt"),
            _obj("w:path", "road", "footway", box(163, 50, 168, 57), name="Kornmarkt"),
            _obj("n:lenz", "water", "fountain", Point(40, 40), name="Lenz-Brunnen"),
            _obj("n:f2", "water", "fountain", Point(103, 93)),
            _obj("n:f3", "water", "fountain", Point(120, 60))]
    text = "Lenz-Brunnen fountain inside the Kornmarkt"
    interp, parse = interpret(text)
    sws = _world(objs, "market01")
    for seed in range(6):
        g = ground(interp, parse, sws, seed=seed, instruction=text)
        assert g.anchor_objects["Kornmarkt"][0].id in ("w:market", "r:square"), seed
        assert g.candidates[0].object_id == "n:lenz", (seed, g.candidates)


def test_an_object_inside_a_place_another_name_matches_as_well_stays_an_anchor() -> None:
    """Guard: "the square by the Venner equestrian statue": the phrase matches the statue
    and the square it stands in about equally; the statue (its own name) is no part of the
    square's name and stays the anchor (helsinki-v3 003)."""
    objs = [_obj("r:sq", "plaza", "pedestrian", box(0, 0, 60, 60), name="Vennerin aukio"),
            _obj("w:statue", "poi", "memorial", box(28, 28, 33, 33),
                 name="Marsalkka Vennerin ratsastajapatsas"),
            _obj("r:sq2", "plaza", "pedestrian", box(300, 0, 360, 60))]
    text = "Go to Vennerin aukio, the square by the Venner equestrian statue."
    interp, parse = interpret(text)
    sws = _world(objs, "statue01")
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.anchor_objects["Venner equestrian"][0].id == "w:statue", g.anchor_objects
