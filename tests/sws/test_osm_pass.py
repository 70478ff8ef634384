"""The parse's shortcuts equal what they replace: an area's origin from its id alone, the nodes'
coordinates from their point WKB, the clip's envelope test, and one record per distinct tag map
(the whole-map output is pinned by test_loader_identity)."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest
import shapely

from worlds_flow import paths
from worlds_flow.sws.osm import _clip, _same_dim
from worlds_flow.sws.osm_pass import Collected, _Distinct, area_origin

_NEGATIVE_IDS = """<?xml version='1.0' encoding='UTF-8'?>
<osm version="0.6">
  <node id="1" lat="0.0" lon="0.0"/><node id="2" lat="0.0" lon="0.001"/>
  <node id="3" lat="0.001" lon="0.001"/><node id="4" lat="0.001" lon="0.0"/>
  <node id="5" lat="0.002" lon="0.0"/><node id="6" lat="0.002" lon="0.001"/>
  <node id="7" lat="0.003" lon="0.001"/>
  <way id="-7"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/>
    <tag k="building" v="yes"/></way>
  <way id="-8"><nd ref="1"/><nd ref="2"/><nd ref="3"/><nd ref="4"/><nd ref="1"/></way>
  <way id="9"><nd ref="5"/><nd ref="6"/><nd ref="7"/><nd ref="5"/></way>
  <relation id="-3"><member type="way" ref="-8" role="outer"/>
    <tag k="type" v="multipolygon"/><tag k="landuse" v="grass"/></relation>
  <relation id="4"><member type="way" ref="9" role="outer"/>
    <tag k="type" v="multipolygon"/><tag k="leisure" v="park"/></relation>
</osm>
"""


def _areas(path: Path) -> list[tuple[int, bool, int]]:
    import osmium

    fp = osmium.FileProcessor(str(path)).with_areas()
    fp = fp.with_filter(osmium.filter.EntityFilter(osmium.osm.AREA))
    return [(o.id, o.from_way(), o.orig_id()) for o in fp]


def test_area_origin_is_libosmiums_own(tmp_path: Path) -> None:
    """Positive and negative way and relation ids (editors write negative ones) come out as
    ``from_way()`` / ``orig_id()`` give them."""
    f = tmp_path / "negative.osm"
    f.write_text(_NEGATIVE_IDS)
    areas = _areas(f)
    assert {(w, i) for _, w, i in areas} == {(True, -7), (False, -3), (False, 4)}
    for aid, from_way, orig_id in areas:
        assert area_origin(aid) == (from_way, orig_id)


def test_area_origin_on_a_real_map() -> None:
    m = paths.shared_map("london_city")
    if m is None or not m.is_file():
        pytest.skip("../shared/data/osm/london_city.osm.pbf is absent")
    areas = _areas(m)
    assert len(areas) > 1000
    assert all(area_origin(aid) == (w, i) for aid, w, i in areas)


def test_point_lonlat_reads_every_layout() -> None:
    """Little-endian 2D points (what osmium writes) are read as records; any other WKB (big
    endian here) falls back to shapely, with the same coordinates."""
    xy = [(-0.1278, 51.5074), (8.6, 41.15), (180.0, -90.0)]
    col = Collected()
    col.pt_wkb = [struct.pack("<BIdd", 1, 1, x, y).hex() for x, y in xy]
    assert col.point_lonlat().tolist() == [list(p) for p in xy]
    col.pt_wkb[1] = struct.pack(">BIdd", 0, 1, *xy[1]).hex()
    assert col.point_lonlat().tolist() == [list(p) for p in xy]


def _plain_clip(
    geoms: np.ndarray, box: tuple[float, float, float, float]
) -> tuple[np.ndarray, np.ndarray]:
    """The clip as it was: GEOS's predicates on every object, then the same cut of the spill."""
    aoi = shapely.box(*box)
    inside = shapely.contains(aoi, geoms)
    hit = shapely.intersects(aoi, geoms)
    spill = hit & ~inside
    out = geoms.copy()
    dims = shapely.get_dimensions(geoms[spill])
    cut = shapely.intersection(geoms[spill], aoi)
    out[spill] = np.array([_same_dim(g, d) for g, d in zip(cut, dims, strict=True)], dtype=object)
    return out, hit & ~shapely.is_empty(out)


def test_clip_by_envelope_equals_the_predicates() -> None:
    """Inside, outside, straddling, touching the box from without, lying on its edge, a point on
    its corner, empty: the kept mask and the geometries are those of GEOS's contains /
    intersects on every object."""
    box = (0.0, 0.0, 10.0, 10.0)
    geoms = np.array(
        [
            shapely.box(1, 1, 2, 2),  # inside
            shapely.box(20, 20, 21, 21),  # apart
            shapely.box(9, 9, 11, 11),  # straddles
            shapely.box(10, 2, 12, 3),  # touches the east edge from without
            shapely.box(0, 2, 1, 3),  # inside, on the west edge
            shapely.LineString([(-1, 5), (11, 5)]),  # crosses
            shapely.LineString([(0, 0), (0, 10)]),  # on the edge
            shapely.Point(10, 10),  # the corner
            shapely.Point(5, 5),
            shapely.Point(5, 10.5),  # apart, inside the x range
            shapely.Polygon(),  # empty
            shapely.box(-1e-12, 1, 1, 2),  # over the edge by a hair
        ],
        dtype=object,
    )
    out, keep = _clip(geoms, box)
    want_out, want_keep = _plain_clip(geoms, box)
    assert keep.tolist() == want_keep.tolist()
    assert keep.tolist() == [True, False, True, False, True, True, True, True, True, False,
                             False, True]  # fmt: skip
    assert shapely.to_wkb(out[keep]).tolist() == shapely.to_wkb(want_out[keep]).tolist()
    assert out[0] is geoms[0] and out[8] is geoms[8]  # inside: kept as they are


def test_one_record_per_distinct_tag_map() -> None:
    """Equal tags give the very same record (views and class), and the rule runs once for
    each distinct map."""
    seen: list[dict[str, str]] = []

    def rule(d: dict[str, str]) -> tuple[str, str | None, tuple[str, ...]] | None:
        seen.append(d)
        return ("building", d.get("building"), ())

    memo = _Distinct(rule)
    a = memo[(("building", "yes"), ("name", "Casa"))]
    b = memo[(("building", "yes"), ("name", "Casa"))]
    c = memo[(("building", "yes"),)]
    assert a is b and a is not c and len(seen) == 2
    tags, names, cls = a
    assert dict(tags) == {"building": "yes", "name": "Casa"} and dict(names) == {"name": "Casa"}
    assert cls == ("building", "yes", ())
    with pytest.raises(TypeError):
        tags["x"] = "y"  # type: ignore[index]  # read-only views: shared by every equal object
    assert len(c[1]) == 0


def test_line_point_count_from_the_hex_length() -> None:
    """The parse reads a way's point count from its WKB hex's length (9-byte header, 16 bytes a
    point): the count field osmium writes, on every line of a real map."""
    import osmium

    m = paths.shared_map("london_city")
    if m is None or not m.is_file():
        pytest.skip("../shared/data/osm/london_city.osm.pbf is absent")
    wkb = osmium.geom.WKBFactory()
    fp = osmium.FileProcessor(str(m)).with_locations()
    fp = fp.with_filter(osmium.filter.KeyFilter("highway").enable_for(osmium.osm.WAY))
    counts = []
    for o in fp.with_filter(osmium.filter.EntityFilter(osmium.osm.WAY)):
        try:
            g = wkb.create_linestring(o)
        except Exception:  # noqa: S112 - fewer than 2 usable nodes: the parse skips it too
            continue
        counts.append(((len(g) - 18) >> 5, int.from_bytes(bytes.fromhex(g[10:18]), "little")))
    assert len(counts) > 1000
    assert all(a == b for a, b in counts)
