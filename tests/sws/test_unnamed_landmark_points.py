"""Unnamed landmark points are SWS objects (issue 11): a sculpture mapped only as tourism=artwork
(+ artwork_type), and a free-standing structure mapped as a man_made node (an obelisk, a flagpole,
a mast), are what 'the sculpture in the square' or 'the flagpole by the gate' seek, with or
without a name. Before, the loader kept only named, branded and natural=* nodes, so they were
not loaded at all. A camera, a street cabinet or a survey point stays out (no one is sent to
one), as does any other unnamed tourism point (an information board). Invented map."""

from __future__ import annotations

from pathlib import Path

from worlds_flow.sws.classify import classify_point
from worlds_flow.sws.osm import load_prior

_MAP = """<?xml version='1.0' encoding='UTF-8'?>
<osm version="0.6">
  <node id="1" lat="51.5000" lon="-0.1000">
    <tag k="tourism" v="artwork"/><tag k="artwork_type" v="sculpture"/></node>
  <node id="2" lat="51.5001" lon="-0.1000"><tag k="man_made" v="obelisk"/></node>
  <node id="3" lat="51.5002" lon="-0.1000"><tag k="man_made" v="flagpole"/></node>
  <node id="4" lat="51.5003" lon="-0.1000"><tag k="man_made" v="mast"/></node>
  <node id="5" lat="51.5004" lon="-0.1000"><tag k="man_made" v="surveillance"/></node>
  <node id="6" lat="51.5005" lon="-0.1000"><tag k="tourism" v="information"/></node>
  <node id="7" lat="51.5006" lon="-0.1000"><tag k="man_made" v="street_cabinet"/></node>
  <node id="8" lat="51.5007" lon="-0.1000"><tag k="natural" v="tree"/></node>
</osm>
"""


def test_the_rule() -> None:
    assert classify_point({"tourism": "artwork", "artwork_type": "statue"}) == \
        ("poi", "artwork", ())
    assert classify_point({"man_made": "obelisk"}) == ("landuse", "obelisk", ())
    assert classify_point({"man_made": "mast"}) == ("poi", "mast", ())
    assert classify_point({"man_made": "surveillance"}) is None
    assert classify_point({"tourism": "information"}) is None


def test_unnamed_landmark_points_are_loaded(tmp_path: Path) -> None:
    f = tmp_path / "landmarks.osm"
    f.write_text(_MAP)
    prior = load_prior(f, use_cache=False)
    got = {o.id: (o.cls, o.subtype) for o in prior}
    assert got == {"osm:node/1": ("poi", "artwork"), "osm:node/2": ("landuse", "obelisk"),
                   "osm:node/3": ("landuse", "flagpole"), "osm:node/4": ("poi", "mast"),
                   "osm:node/8": ("tree", None)}
