"""Grounding classes of issue 11 (blind porto-unseen-v2), on an invented map."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import building
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _obj(oid: str, geom, cls: str, sub: str | None, tags: dict[str, str],
         name: str | None = None) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType({"name": name} if name else {}),
                       tags=MappingProxyType(tags))


def _tree(oid: str, x: float, y: float) -> WorldObject:
    return _obj(oid, Point(x, y), "tree", None, {"natural": "tree"})


@pytest.fixture(scope="module")
def terrace() -> StructuredWorldState:
    """A paved terrace "Bastião Alto" (a plaza the words give no class) with two trees on it,
    and the church "Santa Halde" just east of it with a street tree nearer to it outside the
    terrace."""
    objs = [
        _obj("osm:way/1", box(0, 0, 60, 40), "plaza", "pedestrian",
             {"highway": "pedestrian", "area": "yes"}, "Bastião Alto"),
        building("osm:way/2", box(80, 0, 110, 40), "church",
                 tags={"amenity": "place_of_worship"}, name="Santa Halde"),
        _tree("osm:node/10", 50, 20),  # on the terrace, 30 m from the church
        _tree("osm:node/11", 10, 20),  # on the terrace, 70 m off
        _tree("osm:node/12", 72, 45),  # beside the street, 8.6 m from the church
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(41.14, -8.61), source="memory:terrace",
                                    content_hash="terrace001")
    return StructuredWorldState(prior)


def test_a_tree_on_a_place_the_words_give_no_class_stands_inside_it(terrace) -> None:
    """Before: "on" a name of no known class was read as near (60 m), so the tree nearest the
    church of all those near the terrace won, one standing in the street off it."""
    text = "Tree on the Bastião Alto nearest the Santa Halde."
    interp, parse = interpret(text)
    assert [(a.phrase, a.relation) for a in interp.anchors][0] == ("Bastião Alto", "inside")
    g = ground(interp, parse, terrace, seed=0, instruction=text)
    assert g.candidates[0].object_id == "osm:node/10", g.candidates


def _parking(oid: str, x: float, y: float, name: str | None = None) -> WorldObject:
    return _obj(oid, box(x, y, x + 30, y + 30), "parking", "surface", {"amenity": "parking"},
                name)


@pytest.fixture(scope="module")
def yards() -> StructuredWorldState:
    """The chapel "Elm Chapel" and three car parks all named "Birch Yard", 200, 340 and 500 m
    east of it, with unnamed car parks beside the chapel."""
    objs = [
        building("osm:way/1", box(0, 0, 20, 20), "chapel", tags={"amenity": "place_of_worship"},
                 name="Elm Chapel"),
        _parking("osm:way/2", 220, 0, "Birch Yard"),
        _parking("osm:way/3", 360, 0, "Birch Yard"),
        _parking("osm:way/4", 520, 0, "Birch Yard"),
        _parking("osm:way/5", 30, 0),
        _parking("osm:way/6", 0, 30),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(41.15, -8.60), source="memory:yards",
                                    content_hash="yards00001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_the_nearest_of_the_named_ones_from_the_start(yards, seed: int) -> None:
    """Before: the "(there are 3 of them)" clause left no class sought, so the car parks by the
    chapel (any parking, a vehicle's place) were sought."""
    text = ("Starting from the Elm Chapel, head for the nearest of the car parks called Birch "
            "Yard (there are 3 of them in the area).")
    interp, parse = interpret(text)
    g = ground(interp, parse, yards, seed=seed, instruction=text)
    assert g.candidates[0].object_id == "osm:way/2", g.candidates


@pytest.fixture(scope="module")
def quay() -> StructuredWorldState:
    """The quay "Elm Quay" with two car parks side by side on it (5600 and 4800 m2, touching)
    and a small one behind."""
    objs = [
        _obj("osm:way/1", box(0, 0, 300, 20), "plaza", "pedestrian",
             {"highway": "pedestrian", "area": "yes"}, "Elm Quay"),
        _obj("osm:way/2", box(0, 20, 80, 90), "parking", "surface", {"amenity": "parking"}),
        _obj("osm:way/3", box(80, 20, 140, 100), "parking", "surface", {"amenity": "parking"}),
        _obj("osm:way/4", box(150, 30, 160, 40), "parking", "surface", {"amenity": "parking"}),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(41.14, -8.62), source="memory:quay",
                                    content_hash="quay000001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("seed", [0, 1, 2])
def test_a_bit_smaller_than_the_look_alike(quay, seed: int) -> None:
    """Before: both big car parks met the quay and the area, and "a bit smaller than the ferry
    car park that it touches" was not read, so the larger one could lead."""
    text = ("The car park of about 5000 m2 right on the Elm Quay, a bit smaller than the ferry "
            "car park that it touches.")
    interp, parse = interpret(text)
    g = ground(interp, parse, quay, seed=seed, instruction=text)
    assert g.candidates[0].object_id == "osm:way/3", g.candidates


@pytest.fixture(scope="module")
def split_quay() -> StructuredWorldState:
    """A quay "Ash Quay" the map holds as two pedestrian areas 300 m apart, a 1000 m2 car park
    beside the western piece and a 200 m2 one beside the eastern piece."""
    objs = [
        _obj("osm:way/1", box(0, 0, 100, 20), "plaza", "pedestrian",
             {"highway": "pedestrian", "area": "yes"}, "Ash Quay"),
        _obj("osm:way/2", box(400, 0, 480, 20), "plaza", "pedestrian",
             {"highway": "pedestrian", "area": "yes"}, "Ash Quay"),
        _obj("osm:way/3", box(20, 20, 70, 40), "parking", "surface", {"amenity": "parking"}),
        _obj("osm:way/4", box(420, 20, 440, 30), "parking", "surface", {"amenity": "parking"}),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(41.14, -8.62), source="memory:squay",
                                    content_hash="squay00001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("seed", range(6))
def test_a_place_in_pieces_is_every_piece(split_quay, seed: int) -> None:
    """Before: the seed picked one piece of "Ash Quay" as the anchor, and the Reasoners that took
    the eastern one never had the 1000 m2 car park, which is beside the western one."""
    text = "The car park of about 1000 m2 right beside Ash Quay."
    interp, parse = interpret(text)
    g = ground(interp, parse, split_quay, seed=seed, instruction=text)
    assert {o.id for o in g.anchor_objects["Ash Quay"]} == {"osm:way/1", "osm:way/2"}
    assert g.candidates[0].object_id == "osm:way/3", g.candidates


def test_along_a_street_of_segments_of_two_kinds_holds_for_any() -> None:
    """Guard for the pieces rule: a street's segments may differ in kind (secondary and
    tertiary ways of one Rua), and 'along' it still holds when it holds for any segment."""
    from shapely.geometry import LineString

    from worlds_flow.agents.geometry import Outcome, check_relation

    def road(oid: str, x0: float, sub: str) -> WorldObject:
        return _obj(oid, LineString([(x0, 0), (x0 + 100, 0)]), "road", sub,
                    {"highway": sub, "name": "Rua Halde"}, "Rua Halde")

    segs = [road("osm:way/1", 0, "secondary"), road("osm:way/2", 100, "tertiary")]
    lot = _obj("osm:way/3", box(150, 5, 170, 20), "parking", "surface", {"amenity": "parking"})
    assert check_relation(lot, segs, "along")[0] is Outcome.PASS
