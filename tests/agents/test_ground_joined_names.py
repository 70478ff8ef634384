"""Grounding (issue 11, sixth round), on an invented map: a name that the reading split at its
"and" ("south of the Keble and The Ashby medical school": the reading found "Keble" and "The
Ashby medical school") is the one object whose own name holds both halves. It is not a hospital
whose other name is "Keble" plus another school. Each of the two phrases resolves to it, and the
Examiner is asked the relation once."""

from __future__ import annotations

from types import MappingProxyType

import pytest
from shapely.geometry import box

from worlds_flow.agents.geometric_requests import parse_geo
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _o(oid: str, cls: str, sub: str | None, geom, tags: dict, **names: str) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype=sub, footprint=geom, also=(),
                       names=MappingProxyType(names), tags=MappingProxyType(tags))


@pytest.fixture(scope="module")
def town() -> StructuredWorldState:
    """A hospital whose other name is "Keble", south of two gardens; a medical school named
    "Keble and The Ashby School of Medicine" north of them; "Ashby School" further east."""
    objs = [
        _o("osm:way/1", "amenity", "hospital", box(0, 0, 100, 60), {"amenity": "hospital"},
           name="St Keble's Hospital", alt_name="Keble"),
        _o("osm:way/2", "school", "university", box(0, 300, 100, 360),
           {"amenity": "university"}, name="Keble and The Ashby School of Medicine"),
        _o("osm:way/3", "school", "school", box(400, 150, 460, 200), {"amenity": "school"},
           name="Ashby School"),
        _o("osm:way/10", "park", "garden", box(20, 200, 80, 260), {"leisure": "garden"}),
        _o("osm:way/11", "park", "garden", box(20, -120, 80, -60), {"leisure": "garden"}),
    ]
    prior = PriorLayer.from_objects(objs, LocalFrame(51.5, -0.1), source="memory:joined",
                                    content_hash="joined0001")
    return StructuredWorldState(prior)


@pytest.mark.parametrize("seed", range(3))
def test_a_name_split_at_its_and_is_one_object(town, seed: int) -> None:
    text = "The garden south of the Keble and The Ashby medical school."
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=seed, instruction=text)
    named = [a for a in g.anchors if a.named]
    assert named and all(a.object_ids == ("osm:way/2",) for a in named), named
    assert g.candidates[0].object_id == "osm:way/10", g.candidates
    reqs = ask(interp.model_copy(update={"anchors": tuple(g.anchors)}), tuple(g.anchors),
               tuple(g.candidates), town, reasoner_id="r0")
    south = [r for r in reqs if r.object_id == "osm:way/10"
             and (parse_geo(r.question) or ("",))[0] == "south_of"]
    assert len(south) == 1, [r.question for r in reqs]


def test_two_names_joined_by_and_stay_two_when_no_object_holds_both(town) -> None:
    """"north of St Keble's Hospital and Ashby School": no one object is named so."""
    text = "The garden north of St Keble's Hospital and Ashby School."
    interp, parse = interpret(text)
    g = ground(interp, parse, town, seed=0, instruction=text)
    ids = {a.phrase: a.object_ids[:1] for a in g.anchors if a.named}
    assert ids.get("St Keble's Hospital") == ("osm:way/1",), ids
    assert ids.get("Ashby School") == ("osm:way/3",), ids
