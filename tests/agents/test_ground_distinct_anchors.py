"""Generic anchors resolved to distinct, well-chosen objects (issue 11, helsinki-unseen-v3 001:
"inside kaisaniemi park there's a small playground, about 400 square metres, on the west side of
the botanical garden"). Before, both lower-case anchors were generic, both resolved to one park
of the map, and the first 60 equally placed playgrounds were taken by id order. Now a name
written in lower case is matched as a name, a qualified noun said after it ("the botanical
garden") is another object, two anchors stand for two objects, and a cap on the objects sought
orders them by what the reading states first. Invented sentences and maps."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import Point, box

from tests.agents.invented_maps import world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


def _park(oid: str, geom, kind: str = "park", **names: str) -> WorldObject:
    return WorldObject(id=oid, cls="park", subtype=kind, footprint=geom,
                       names=MappingProxyType(dict(names)),
                       tags=MappingProxyType({"leisure": kind}))


def _world(objs: list[WorldObject], tag: str) -> StructuredWorldState:
    return world(objs, tag, (60.17, 24.94))


@pytest.fixture(scope="module")
def two_parks() -> StructuredWorldState:
    """Varvik Park (Finnish name, English name:en) with a botanical garden in its east part and
    a 400 m2 playground just west of the garden; a decoy park far east, of no such name, with
    a garden and a 400 m2 playground just west of it (first by id)."""
    return _world([
        _park("k:varvik", box(0, 0, 400, 300), name="Varvikin puisto",
              **{"name:en": "Varvik Park"}),
        _park("k:garden", box(250, 50, 380, 250), "garden",
              name="Varvikin kasvitieteellinen puutarha"),
        _park("t:target", box(200, 130, 220, 150), "playground"),
        _park("t:north", box(300, 265, 320, 285), "playground"),
        _park("a:decoy_park", box(2000, 0, 2300, 300)),
        _park("a:decoy_garden", box(2150, 50, 2250, 250), "garden"),
        _park("a:decoy_play", box(2100, 140, 2120, 160), "playground"),
    ], "varvik01")


TEXT = ("inside varvik park there's a small playground, about 400 square metres, on the west side "
        "of the botanical garden. head there please")


def test_a_lower_case_name_is_the_named_object_and_the_other_anchor_another(
        two_parks: StructuredWorldState) -> None:
    """Before: 'varvik park' was generic like 'botanical garden', both were sought by the
    playgrounds, and the decoy (first by id) led as often as the playground of Varvik Park."""
    interp, parse = interpret(TEXT)
    # "inside varvik park": an unknown word after a preposition with no article opens a name
    # even in lower case (`reading.lower_names`, set 30); "the botanical garden" stays generic
    assert [a.named for a in parse.anchors] == [True, False], parse.anchors
    for seed in range(3):
        g = ground(interp, parse, two_parks, seed=seed, instruction=TEXT)
        assert [o.id for o in g.anchor_objects["varvik park"]] == ["k:varvik"], g.anchor_objects
        assert g.anchor_objects["botanical garden"][0].id == "k:garden", g.anchor_objects
        assert g.candidates[0].object_id == "t:target", g.candidates


def test_a_phrase_of_known_words_is_no_name(two_parks: StructuredWorldState) -> None:
    """'the park' names no one object, even where one is mapped with the name "Park"."""
    sws = _world([_park("k:park", box(0, 0, 100, 100), name="Park"),
                  _park("t:play", box(110, 40, 130, 60), "playground")], "varvik02")
    text = "the small playground just east of the park"
    interp, parse = interpret(text)
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert not any(a.named for a in g.anchors), g.anchors


def test_two_generic_anchors_are_two_objects() -> None:
    """Nothing named: 'the big park' and 'the botanical garden' are both parks of no kind,
    sought by the playgrounds; before, both were resolved to the same objects (the garden the
    playground lies in and west of at once)."""
    sws = _world([
        _park("k:big", box(0, 0, 400, 300)),
        _park("k:garden", box(250, 50, 380, 250), "garden"),
        _park("t:target", box(200, 130, 220, 150), "playground"),
    ], "varvik03")
    text = "in the big park there is a small playground on the west side of the botanical garden"
    interp, parse = interpret(text)
    assert [a.phrase for a in parse.anchors] == ["big park", "botanical garden"], parse.anchors
    g = ground(interp, parse, sws, seed=0, instruction=text)
    first = g.anchor_objects["big park"][0].id
    assert g.anchor_objects["botanical garden"][0].id != first, g.anchor_objects


def test_a_cap_on_the_objects_sought_keeps_the_stated_size_first() -> None:
    """Seventy 100 m2 playgrounds, each just west of a garden, and the one of about 400 m2,
    last by id: the cap on the objects sought took the first 60 by id, so the 400 m2 one and
    its garden were never looked at and it was not even a candidate."""
    objs: list[WorldObject] = []
    for i in range(70):
        x, y = 300.0 * (i % 10), 300.0 * (i // 10)
        objs += [_park(f"p:{i:02d}", box(x, y, x + 10, y + 10), "playground"),
                 _park(f"g:{i:02d}", box(x + 20, y - 20, x + 60, y + 30), "garden")]
    x, y = 3000.0, 3000.0
    objs += [_park("z:target", box(x, y, x + 20, y + 20), "playground"),
             _park("z:garden", box(x + 30, y - 20, x + 70, y + 40), "garden")]
    sws = _world(objs, "varvik04")
    text = "a small playground, about 400 square metres, on the west side of a garden"
    interp, parse = interpret(text)
    assert interp.attributes.get("area"), interp
    g = ground(interp, parse, sws, seed=0, instruction=text)
    assert g.anchor_objects["garden"][0].id == "z:garden", g.anchor_objects
    assert g.candidates[0].object_id == "z:target", g.candidates


def test_a_noun_said_with_a_name_is_that_named_object() -> None:
    """"the Kivi fountain" is read as the name and a generic fountain: one object, so the
    fountain is Kivi, not the other fountain 30 m off (munich-unseen-v2 006 took another
    fountain for 'the Wittelsbacherbrunnen fountain' once anchors were kept distinct)."""
    def fountain(oid: str, x: float, **names: str) -> WorldObject:
        return WorldObject(id=oid, cls="water", subtype="fountain", footprint=Point(x, 50),
                           names=MappingProxyType(dict(names)),
                           tags=MappingProxyType({"amenity": "fountain"}))
    sws = _world([_park("k:varvik", box(-200, -200, 300, 300), name="Varvik Park"),
                  fountain("f:kivi", 50, name="Kivi"), fountain("f:other", 130),
                  _park("t:garden", box(0, 0, 100, 100), "garden")], "varvik05")
    text = "Inside Varvik Park there's a small garden with the Kivi fountain in it"
    interp, parse = interpret(text)
    # read as a generic fountain beside the name, or (as the reader now joins a name and a
    # small thing's noun after 'with') as the one anchor "Kivi" of class fountain: either way
    # the fountain meant is Kivi
    said = [a.phrase for a in parse.anchors if a.phrase in ("fountain", "Kivi")]
    assert said, parse.anchors
    g = ground(interp, parse, sws, seed=0, instruction=text)
    for phrase in said:
        assert g.anchor_objects[phrase][0].id == "f:kivi", g.anchor_objects
