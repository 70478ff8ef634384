"""A square the map names only on the roads that ring it ("In New Square there are two
gardens": London maps New Square as highway ways named so): "inside" it is a distance from those
lines, not a share of an area they do not have; and what the target lies in is not the target
when something of its kind lies in it (issue 11, blind london-unseen-v6 014, london-unseen-v2
006)."""

from __future__ import annotations

from types import MappingProxyType

from shapely.geometry import LineString, box

from tests.agents.invented_maps import world
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.grounding.relation_facts import apart
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.records import Outcome
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


def _obj(oid: str, cls: str, sub: str | None, geom, **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType(names), tags=MappingProxyType({}))


def _world(objs: list[WorldObject], tag: str) -> StructuredWorldState:
    return world(objs, tag)


def _first_candidate(objs: list[WorldObject], text: str, tag: str) -> str:
    interp, parse = interpret(text)
    g = ground(interp, parse, _world(objs, tag), seed=0, instruction=text)
    return g.candidates[0].object_id


def test_inside_a_square_mapped_as_its_roads() -> None:
    """Before: 0 % of the garden lies inside a line, a FAIL for the garden in the square's
    middle as for one streets away."""
    ring = _obj("w:sq", "road", "residential",
                LineString([(0, 0), (100, 0), (100, 100), (0, 100), (0, 0)]), name="New Square")
    middle = _obj("w:g1", "park", "garden", box(30, 30, 70, 70))
    away = _obj("w:g2", "park", "garden", box(400, 0, 440, 40))
    assert check_relation(middle, [ring], "inside", None, None)[0] is Outcome.PASS
    assert check_relation(away, [ring], "inside", None, None)[0] is Outcome.FAIL


def test_what_the_target_lies_in_is_not_the_target() -> None:
    """Before: the named park the target is said to lie in was itself a candidate of the class
    sought, satisfied "inside itself" by skipping the check, and led by the bonus for a name of
    the instruction (london-unseen-v6 014: the garden named "Lincoln's Inn" for "in Lincoln's
    Inn")."""
    objs = [_obj("w:p", "park", "park", box(0, 0, 60, 60), name="Elm Park"),
            _obj("w:g", "park", "garden", box(70, 0, 130, 60)),
            _obj("w:h", "park", "garden", box(10, 10, 40, 40))]
    assert _first_candidate(objs, "The park in Elm Park, over 800 m2.", "gardens001") == "w:h"


def test_the_garden_of_a_square_named_after_it_is_the_target() -> None:
    """A map names a square's garden after the square ("the garden in the middle of Charterhouse
    Square": the garden carries the name). When nothing of the garden's kind lies inside it, the
    named anchor the target lies in is the target itself; before, the rule above set it apart
    and a park 90 m off was committed (london-unseen-v2 006). The grounding case passes both ways
    in this small world (a guard); the rule's own check below fails before."""
    objs = [_obj("w:sq", "park", "garden", box(0, 0, 60, 60), name="Elm Square"),
            _obj("w:g", "park", "park", box(90, 0, 150, 60)),
            _obj("w:s", "school", "school", box(0, 80, 60, 120), name="Elm School")]
    text = "The garden in the middle of Elm Square, south of Elm School."
    assert _first_candidate(objs, text, "square001") == "w:sq"
    # The rule itself: apart when a garden lies inside the named anchor, not when none does.
    sws = _world(objs, "square001")
    assert not apart("inside", sws.prior.get("w:sq"), sws)
    sws2 = _world(objs + [_obj("w:in", "park", "garden", box(10, 10, 30, 30))], "square002")
    assert apart("inside", sws2.prior.get("w:sq"), sws2)
    assert apart("west_of", sws.prior.get("w:sq"), sws)
