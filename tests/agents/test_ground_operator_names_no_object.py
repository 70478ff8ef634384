"""Who runs an object (its operator) names it no more exactly than its address does: a brand or
company's short name said before a class noun ("the KRX jubilee plaque") is the object of that
class whose own name holds the word ("KRX:n juhlalaatta"), not a train stop the map marks
operator=KRX, and no pick ("the one nearest the KRX plaque") is measured from that stop. An object
known only by its operator is still found by it. Blind helsinki-unseen-v10 010 (issue 11): the
plaque resolved to a stop 80 m off, and the carrier nearest that stop was committed to.
Invented map, objects classified by the loader's own rule."""

from __future__ import annotations

from shapely.geometry import Point, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.grounding.names import name_match
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.classify import classify_area, classify_point
from worlds_flow.sws.state import StructuredWorldState

PLAQUE = "osm:node/20"
STOP = "osm:node/30"
BY_THE_PLAQUE = "osm:node/12"
BY_THE_STOP = "osm:node/10"
DEPOT = "osm:node/40"


def _map(plaque: bool = True) -> StructuredWorldState:
    carriers = [Point(x, 0) for x in (0, 20, 40, 60)]
    objs = [
        tagged("osm:way/1", box(-10, 1, 70, 40), classify_area, building="train_station",
               name="Keskusasema"),
        # four sculptures of one name on the station's front
        *(tagged(f"osm:node/{10 + k}", p, classify_point, tourism="artwork",
                 artwork_type="sculpture", name="Lamppujen kantajat",
                 **{"name:en": "The Lamp Bearers"}) for k, p in enumerate(carriers)),
        # a train stop run by KRX by the first one
        tagged(STOP, Point(-6, -3), classify_point, public_transport="stop_position",
               train="yes", name="Keskusasema", operator="KRX"),
        # a signal box run by KRX 300 m off: known by its operator only
        tagged(DEPOT, Point(300, -200), classify_point, man_made="tower", operator="KRX"),
    ]
    if plaque:  # the company's plaque by the third one
        objs.append(tagged(PLAQUE, Point(42, -4), classify_point, historic="memorial",
                           memorial="plaque", name="KRX:n juhlalaatta"))
    return world(objs, f"krx{int(plaque)}", origin=(60.17, 24.94))


def test_an_operator_is_no_exact_name_when_an_own_name_holds_the_word() -> None:
    hits = name_match(_map(), "KRX", [0])
    assert hits[0][0].id == PLAQUE
    assert all(o.id != STOP or s < hits[0][1] for o, s in hits)


def test_the_pick_is_measured_from_the_plaque_not_the_operators_stop() -> None:
    text = "Of the four Lamp Bearers on the station front, I mean the one nearest the KRX " \
        "jubilee plaque."
    interp, parse = interpret(text)
    g = ground(interp, parse, _map(), seed=0, instruction=text)
    plaque = next(a for a in g.anchors if a.phrase.startswith("KRX"))
    assert plaque.object_ids[:1] == (PLAQUE,)
    assert g.candidates[0].object_id == BY_THE_PLAQUE


def test_an_object_known_only_by_its_operator_is_still_found_by_it() -> None:
    ids = {o.id for o, _s in name_match(_map(plaque=False), "KRX", [0])}
    assert STOP in ids
