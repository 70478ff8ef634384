"""Reading and grounding classes of issue 11 found by blind monaco-unseen-v3. Invented sentences
on invented maps (the names' own words say no class, as foreign names do not to the lexicon)."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import building
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _obj(oid: str, cls: str, sub: str | None, geom, tags: dict[str, str] | None = None,
         **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType(names), tags=MappingProxyType(tags or {}))


def _world(objs: list[WorldObject], tag: str) -> StructuredWorldState:
    return StructuredWorldState(PriorLayer.from_objects(objs, LocalFrame(43.7, 7.4),
                                                        source=f"memory:{tag}", content_hash=tag))


def _leads(objs: list[WorldObject], text: str, tag: str, seeds: range = range(3)) -> list[str]:
    interp, parse = interpret(text)
    sws = _world(objs, tag)
    return [ground(interp, parse, sws, seed=s, instruction=text).candidates[0].object_id
            for s in seeds]


@pytest.fixture(scope="module")
def two_churches() -> list[WorldObject]:
    """"San Vito" (a church, no class word in its name) with a house 1 m from it and another
    9 m off; a second church 60 m away with a house against it too."""
    return [_obj("w:vito", "place_of_worship", "christian", box(0, 0, 30, 20), name="San Vito"),
            building("w:h1", box(31, 0, 45, 12)), building("w:h2", box(0, 29, 14, 40)),
            _obj("w:other", "place_of_worship", "christian", box(90, 0, 110, 20)),
            building("w:h3", box(111, 0, 125, 12))]


@pytest.mark.parametrize("text", [
    "Walk up to San Vito; the target is the house built right against the church.",
    "Start at San Vito; the target is the building next door to the church.",
])
def test_the_noun_said_after_a_name_of_its_class_is_that_named_object(
        two_churches: list[WorldObject], text: str) -> None:
    """Before: "the church" was sought as another church near San Vito (the named one is no
    object of its own neighbourhood), so the house against the other church led, or, with none
    mapped, nothing said which house touched it."""
    assert _leads(two_churches, text, "vito01") == ["w:h1"] * 3
