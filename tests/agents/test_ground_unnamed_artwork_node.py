"""An unnamed sculpture mapped only as a tourism=artwork node (+ artwork_type=sculpture) is the
candidate 'the sculpture / statue / artwork in X Square' seeks: the loader now keeps such nodes
(`sws.classify.classify_point`), where it kept only named ones and the pool held nothing of the
kind. Invented map, loaded from OSM XML as a real one is."""

from __future__ import annotations

from pathlib import Path

import pytest

from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.sws.osm import load_prior
from worlds_flow.sws.state import StructuredWorldState

_SQUARE = """<?xml version='1.0' encoding='UTF-8'?>
<osm version="0.6">
  <node id="1" lat="51.5000" lon="-0.1000"/><node id="2" lat="51.5000" lon="-0.0990"/>
  <node id="3" lat="51.5006" lon="-0.0990"/><node id="4" lat="51.5006" lon="-0.1000"/>
  <way id="10"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/>
    <tag k="highway" v="pedestrian"/><tag k="area" v="yes"/><tag k="name" v="Orrin Square"/>
  </way>
  <node id="20" lat="51.5003" lon="-0.0995">
    <tag k="tourism" v="artwork"/><tag k="artwork_type" v="sculpture"/></node>
</osm>
"""


@pytest.fixture(scope="module")
def square(tmp_path_factory) -> StructuredWorldState:
    f: Path = tmp_path_factory.mktemp("artwork") / "orrin.osm"
    f.write_text(_SQUARE)
    return StructuredWorldState(load_prior(f, use_cache=False))


@pytest.mark.parametrize("word", ["sculpture", "statue", "artwork"])
def test_the_unnamed_sculpture_is_the_candidate(square: StructuredWorldState, word: str) -> None:
    text = f"The {word} in Orrin Square."
    interp, parse = interpret(text)
    g = ground(interp, parse, square, seed=0, instruction=text)
    assert g.candidates and g.candidates[0].object_id == "osm:node/20", g.candidates
