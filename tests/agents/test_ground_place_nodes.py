"""A place mapped as one node stands for the land around it (issue 11, monaco-unseen-v3 008: "two
tennis courts side by side near the beach at Cap d'Ail. The bigger one, about 1,900 m2 ..."). The
name was taken as the station named after the village (the seed picked among the village node,
the station and a city-limit sign), "the beach" was sought within 120 m of that point and found
nothing, and with no court near the anchors a house was committed. Now the village node is the
place its name stands for, the beaches are sought as far as a village reaches, every beach
found counts as near, and "near" the village holds within its reach. Invented sentence and map."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import Point, box

from worlds_flow.agents.geometry import Outcome, check_relation
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _obj(oid: str, cls: str, subtype: str, geom, tags: dict[str, str],
         name: str | None = None) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=subtype, footprint=geom,
                       names=MappingProxyType({"name": name} if name else {}),
                       tags=MappingProxyType(tags))


def _court(oid: str, geom) -> WorldObject:
    return _obj(oid, "pitch", "tennis", geom, {"leisure": "pitch", "sport": "tennis"})


def _beach(oid: str, geom, name: str | None = None) -> WorldObject:
    return _obj(oid, "landuse", "beach", geom, {"natural": "beach"}, name)


VILLAGE = _obj("n:village", "poi", "village", Point(0, 0), {"place": "village"}, "Varby")


@pytest.fixture(scope="module")
def coast() -> StructuredWorldState:
    """The village node of Varby, with a station and a city-limit sign named Varby 900 m and
    600 m off; a peak 300 m from the village, a bare beach 500 m off, and 1100 m off a beach
    with two tennis courts beside it (1900 and 1200 m2); a lone court by the station."""
    objs = [
        VILLAGE,
        _obj("n:a_station", "poi", "station", Point(-900, 0), {"railway": "station"}, "Varby"),
        _obj("n:a_sign", "poi", "yes", Point(0, 600), {"traffic_sign": "city_limit"}, "Varby"),
        _obj("n:peak", "landuse", "peak", Point(300, 0), {"natural": "peak"}, "Tête"),
        _beach("w:bare_beach", box(0, -560, 200, -500), "Plage Nue"),
        _beach("w:beach", box(1100, -100, 1300, 100)),
        _court("w:big", box(1030, 40, 1080, 78)),  # 1900 m2, 20 m from the beach
        _court("w:small", box(1030, -60, 1070, -30)),  # 1200 m2
        _court("w:station_court", box(-880, 10, -830, 48)),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(43.72, 7.40), source="memory:coast",
                                    content_hash="coast0000001")
    return StructuredWorldState(prior)


TEXT = ("There are two tennis courts side by side near the beach at Varby. The bigger one, about "
        "1,900 m², a good bit larger than its neighbour of about 1,200 m².")


def test_the_courts_by_the_beach_of_the_village_lead(coast: StructuredWorldState) -> None:
    interp, parse = interpret(TEXT)
    assert [(a.phrase, a.named) for a in parse.anchors] == [("beach", False), ("Varby", True)]
    for seed in range(3):
        g = ground(interp, parse, coast, seed=seed, instruction=TEXT)
        assert [o.id for o in g.anchor_objects["Varby"]] == ["n:village"], g.anchor_objects
        beaches = [o.id for o in g.anchor_objects["beach"]]
        assert "w:beach" in beaches and "n:peak" not in beaches, beaches
        assert g.candidates[0].object_id == "w:big", g.candidates


def test_near_a_village_node_is_within_its_reach() -> None:
    """A court 1100 m from a village's node is near the village; 1100 m from a station is not."""
    court = _court("w:c", box(1100, 0, 1140, 30))
    assert check_relation(court, [VILLAGE], "near")[0] is Outcome.PASS
    station = _obj("n:s", "poi", "station", Point(0, 0), {"railway": "station"}, "Varby")
    assert check_relation(court, [station], "near")[0] is Outcome.FAIL
