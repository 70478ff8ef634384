"""Loader on the hand-written small world: classes, geometry, relations, clipping, formats and
bad input."""

from __future__ import annotations

import bz2
import gzip
import math
import subprocess
import sys
from pathlib import Path

import pytest
import shapely

from worlds_flow.errors import MapError
from worlds_flow.sws import RELATIONS, PriorLayer, load_prior
from worlds_flow.sws.model import Provenance

TOL = 0.05  # metres: OSM stores 7 decimals (~1 cm)


def test_objects_classes_and_ids(small_prior: PriorLayer) -> None:
    by_id = {o.id: o for o in small_prior}
    assert set(by_id) == {
        "osm:way/1",
        "osm:way/2",
        "osm:way/3",
        "osm:way/4",
        "osm:way/5",
        "osm:relation/10",
        "osm:node/500",
        "osm:node/501",
        "osm:way/6",
        "osm:way/7",
        "osm:way/9",
        "osm:way/11",
    }
    assert by_id["osm:way/1"].cls == "building" and by_id["osm:way/1"].subtype == "yes"
    assert by_id["osm:way/9"].cls == "parking" and by_id["osm:way/9"].subtype == "multi-storey"
    assert by_id["osm:way/9"].is_a("building")
    assert by_id["osm:way/11"].footprint.geom_type == "LineString"  # roundabout stays a line
    assert by_id["osm:node/500"].cls == "tree"
    assert by_id["osm:way/2"].names["addr:street"] == "Main Street"
    assert all(
        o.provenance == Provenance.PRIOR and o.evidence.observation_count == 0 for o in small_prior
    )
    # the unnamed bench (node 502) and the multipolygon's untagged member ways are not objects
    assert "osm:node/502" not in small_prior and "osm:way/20" not in small_prior


def test_geometry_in_local_metres(small_prior: PriorLayer) -> None:
    a = small_prior.get("osm:way/1")
    assert a is not None
    assert a.area == pytest.approx(100.0, abs=0.2)
    assert a.centroid == pytest.approx((5.0, 5.0), abs=TOL)
    b = small_prior.get("osm:way/2")
    assert b is not None
    assert shapely.distance(a.footprint, b.footprint) == pytest.approx(10.0, abs=TOL)
    assert math.dist(a.centroid, b.centroid) == pytest.approx(20.0, abs=TOL)
    block = small_prior.get("osm:relation/10")  # multipolygon with a hole
    assert block is not None and block.cls == "building" and block.subtype == "apartments"
    assert block.area == pytest.approx(40 * 40 - 20 * 20, abs=1.0)
    assert not block.footprint.contains(shapely.Point(60, 60))
    # the centroid of a ring-shaped footprint lies on the footprint, not in the hole
    assert block.footprint.contains(shapely.Point(block.centroid))
    road = small_prior.get("osm:way/6")
    assert road is not None and road.footprint.length == pytest.approx(240.0, abs=TOL)
    assert small_prior.centroids.shape == (len(small_prior), 2)


def test_frame_round_trip(small_prior: PriorLayer) -> None:
    w, s, e, n = small_prior.bbox_wgs84 or (0, 0, 0, 0)
    assert small_prior.frame.lat0 == pytest.approx(
        (s + n) / 2
    ) and small_prior.frame.lon0 == pytest.approx((w + e) / 2)
    lon, lat = small_prior.frame.to_wgs84([5.0], [5.0])
    x, y = small_prior.frame.to_local(lon, lat)
    assert (float(x[0]), float(y[0])) == pytest.approx((5.0, 5.0), abs=1e-6)


def test_relations_exact(small_prior: PriorLayer) -> None:
    rel = small_prior.related
    assert rel("osm:way/4", "contains") == ("osm:way/5",)  # park contains the pond
    assert rel("osm:way/5", "inside") == ("osm:way/4",)
    assert rel("osm:way/1", "contains") == ("osm:node/501",)  # the café is inside Alpha House
    assert "osm:node/500" not in rel("osm:relation/10", "contains")  # tree in the courtyard hole
    assert rel("osm:way/1", "adjacent") == ("osm:way/3",)  # 2 m gap <= ADJACENT_GAP_M
    assert "osm:way/2" not in rel("osm:way/1", "adjacent")  # 10 m apart: not adjacent
    assert rel("osm:way/7", "overlaps") == ("osm:way/4",)  # footway runs through the park
    assert set(rel("osm:way/6", "adjacent")) == {
        "osm:way/4",
        "osm:way/7",
    }  # road 5 m from park; junction
    assert rel("osm:way/4", "adjacent") == ("osm:way/6",)
    for name in ("overlaps", "adjacent"):  # symmetric
        for a, bs in small_prior.relations[name].items():
            for b in bs:
                assert a in small_prior.related(b, name)
    for a, bs in small_prior.relations["contains"].items():
        for b in bs:
            assert a in small_prior.related(b, "inside")
    assert set(small_prior.relations) == set(RELATIONS)


def test_incomplete_ways_counted(small_prior: PriorLayer) -> None:
    assert small_prior.stats["incomplete_ways"] == 1
    assert "osm:way/8" not in small_prior


def test_bbox_clips(small_world_path: Path) -> None:
    from worlds_flow.geo import LocalFrame

    f = LocalFrame(lat0=60.0, lon0=25.0)
    lon, lat = f.to_wgs84([-130.0, 15.0], [-70.0, 90.0])  # west part only: Main Street cut at x=15
    box = (float(lon[0]), float(lat[0]), float(lon[1]), float(lat[1]))
    prior = load_prior(small_world_path, box, use_cache=False)
    assert "osm:way/2" not in prior and "osm:way/9" not in prior and "osm:relation/10" not in prior
    assert "osm:way/4" in prior and "osm:way/1" in prior
    road = prior.get("osm:way/6")
    assert road is not None
    x0, _y0, x1, _y1 = road.footprint.bounds
    # clipped to the box; the frame is now centred on the new bbox, so compare lengths
    assert x1 - x0 == pytest.approx(135.0, abs=0.5)
    assert prior.stats["dropped_outside_bbox"] > 0


@pytest.mark.parametrize("compress", ["gz", "bz2"])
def test_compressed_xml(small_world_path: Path, tmp_path: Path, compress: str) -> None:
    data = small_world_path.read_bytes()
    out = tmp_path / f"small_world.osm.{compress}"
    out.write_bytes(gzip.compress(data) if compress == "gz" else bz2.compress(data))
    prior = load_prior(out, use_cache=False)
    assert len(prior) == 12


def test_pbf_round_trip(small_world_path: Path, tmp_path: Path) -> None:
    import osmium

    out = tmp_path / "small_world.osm.pbf"
    with osmium.SimpleWriter(str(out), header=osmium.io.Header()) as w:
        for o in osmium.FileProcessor(str(small_world_path)):
            w.add(o)
    # a PBF without a header bbox falls back to the data's extent
    prior = load_prior(out, use_cache=False)
    assert len(prior) == 12 and prior.stats["bbox_source"] == "data extent"


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(MapError, match="not found") as e:
        load_prior(tmp_path / "nope.osm.pbf")
    assert e.value.fix and "demo" in e.value.fix


def test_corrupt_files(tmp_path: Path, small_world_path: Path) -> None:
    bad = tmp_path / "bad.osm"
    bad.write_text(small_world_path.read_text()[:2000])  # truncated XML
    with pytest.raises(MapError, match="cannot read OSM data"):
        load_prior(bad, use_cache=False)
    junk = tmp_path / "junk.osm.pbf"
    junk.write_bytes(b"\x00\x01not a pbf at all" * 50)
    with pytest.raises(MapError, match="cannot read OSM data"):
        load_prior(junk, use_cache=False)
    txt = tmp_path / "map.txt"
    txt.write_text("x")
    with pytest.raises(MapError, match="unsupported"):
        load_prior(txt)


def test_empty_and_bad_bbox(small_world_path: Path) -> None:
    with pytest.raises(MapError, match="no map objects inside") as e:
        load_prior(small_world_path, (10.0, 10.0, 10.01, 10.01), use_cache=False)
    assert "bbox" in (e.value.fix or "")
    with pytest.raises(MapError, match="not a valid"):
        load_prior(small_world_path, (25.1, 60.0, 25.0, 60.1))
    with pytest.raises(MapError, match="four numbers"):
        load_prior(small_world_path, "1,2,3")


def test_cold_build_imports_no_project_module(small_world_path: Path) -> None:
    """Everything a cold build and its content hash use is imported with the loader: the build's
    clock (and `worlds bench sws`, which times it after the imports, like its pyosmium floor)
    pays for work, not for loading a module (10-18 ms where bytecode is not cached). In a fresh
    interpreter, so the modules other tests loaded do not hide one."""
    code = (
        "import sys\n"
        "from pathlib import Path\n"
        "from worlds_flow.sws.osm import build_prior, content_hash\n"
        "before = set(sys.modules)\n"
        f"p = Path({str(small_world_path)!r})\n"
        "build_prior(p, None, content_hash=content_hash(p, None))\n"
        "print(sorted(m for m in set(sys.modules) - before if m.startswith('worlds_flow')))\n"
    )
    out = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, check=True, timeout=120
    )
    assert out.stdout.strip().splitlines()[-1] == "[]"
