"""Prior cache hit/miss, GeoJSON export round trip, per-agent records that reject unknown ids."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest
import shapely

from worlds_flow import paths
from worlds_flow.errors import QueryError, UnknownIdError
from worlds_flow.sws import AgentRecordStore, StructuredWorldState, export_geojson, find, load_prior
from worlds_flow.sws.cache import CacheWarning, cache_path
from worlds_flow.sws.runtime import Detection, PerceptionWriter


def test_cache_hit_and_miss(small_world_path: Path, tmp_path: Path) -> None:
    first = load_prior(small_world_path)
    assert first.stats["cache"] == "miss" and cache_path(first.content_hash).is_file()
    assert cache_path(first.content_hash).parent == paths.cache_dir()
    second = load_prior(small_world_path)
    assert second.stats["cache"] == "hit" and second.content_hash == first.content_hash
    assert [o.id for o in second] == [o.id for o in first]
    for a, b in zip(first, second, strict=True):  # field by field, maps in their key order
        assert (a.cls, a.subtype, a.also) == (b.cls, b.subtype, b.also)
        assert list(a.tags.items()) == list(b.tags.items())
        assert list(a.names.items()) == list(b.names.items())
        assert shapely.to_wkb(a.footprint) == shapely.to_wkb(b.footprint)
        assert a.centroid == b.centroid
    assert {r: dict(m) for r, m in second.relations.items()} == {
        r: dict(m) for r, m in first.relations.items()
    }
    assert second.stats["incomplete_ways"] == 1
    assert find(StructuredWorldState(second), name="Alpha House")[0].id == "osm:way/1"
    # changed options: miss
    w, s, e, n = first.bbox_wgs84 or (0, 0, 0, 0)
    other = load_prior(small_world_path, (w, s, e, n - 0.001))
    assert other.stats["cache"] == "miss" and other.content_hash != first.content_hash
    # changed file bytes: miss
    copy = tmp_path / "copy.osm"
    shutil.copy(small_world_path, copy)
    assert load_prior(copy).stats["cache"] == "hit"  # same bytes, same options -> same prior
    copy.write_text(copy.read_text().replace("Alpha House", "Alpha Hall"))
    changed = load_prior(copy)
    assert changed.stats["cache"] == "miss" and changed.get("osm:way/1").name == "Alpha Hall"  # type: ignore[union-attr]
    # a corrupt cache entry is a miss, not an error
    cache_path(first.content_hash).write_bytes(b"garbage")
    with pytest.warns(CacheWarning, match="not usable"):
        assert load_prior(small_world_path).stats["cache"] == "miss"
    assert load_prior(small_world_path, use_cache=False).stats["cache"] == "off"


def test_geojson_round_trip(small_sws: StructuredWorldState, tmp_path: Path) -> None:
    det = Detection(
        concept="car",
        cls="vehicle",
        subtype="car",
        footprint_wkt="POLYGON ((1 1, 3 1, 3 2, 1 2, 1 1))",
        score=0.7,
        observation_ref="p0s0",
    )
    layer, _ = PerceptionWriter().apply(small_sws.runtime, [det])
    sws = small_sws.with_runtime(layer)
    out = tmp_path / "sws.geojson"
    n = export_geojson(sws, out)
    doc = json.loads(out.read_text(encoding="utf-8"))
    assert doc["type"] == "FeatureCollection" and n == len(doc["features"]) == len(sws)
    assert "OpenStreetMap contributors" in doc["properties"]["attribution"]
    by_id = {f["id"]: f for f in doc["features"]}
    assert set(by_id) == {o.id for o in sws.objects()}
    for o in sws.objects():
        f = by_id[o.id]
        assert f["properties"]["class"] == o.cls and f["properties"]["provenance"] == str(
            o.provenance
        )
        g = shapely.from_geojson(json.dumps(f["geometry"]))
        lon, lat = shapely.get_coordinates(g).T
        x, y = sws.frame.to_local(lon, lat)
        back = shapely.set_coordinates(g, list(zip(x, y, strict=True)))
        assert back.geom_type == o.footprint.geom_type
        assert (
            shapely.hausdorff_distance(back, o.footprint) < 0.05
        )  # within 5 cm after 7-decimal rounding
    assert by_id["rt:1"]["properties"]["observation_count"] == 1
    with pytest.raises(Exception, match="folder"):
        export_geojson(sws, tmp_path / "missing" / "x.geojson")


def test_records_validate_ids(small_sws: StructuredWorldState) -> None:
    store = AgentRecordStore(small_sws)
    store.add_candidate("r1", "osm:way/9", 0.8, "multi-storey garage named Top Deck")
    store.add_candidate("r1", "osm:way/1", 0.3, "a building near the café")
    store.add_evidence("r1", "osm:way/9", "roof deck visible", weight=0.5, source="p0s1")
    assert store.record("r1").ranked == ("osm:way/9", "osm:way/1")
    store.set_ranking("r1", ["osm:way/1", "osm:way/9"])
    assert store.record("r1").ranking == ("osm:way/1", "osm:way/9")
    before = store.record("r1")
    with pytest.raises(UnknownIdError) as e:
        store.add_candidate("r1", "osm:way/99", 0.9, "made up")
    assert e.value.close_matches
    with pytest.raises(UnknownIdError):
        store.set_ranking("r1", ["osm:way/1", "rt:7"])
    with pytest.raises(UnknownIdError):
        store.add_evidence("r2", "nonsense", "x")
    with pytest.raises(QueryError, match="twice"):
        store.set_ranking("r1", ["osm:way/1", "osm:way/1"])
    assert store.record("r1") == before and store.agents() == ["r1"]  # nothing invalid was stored
    err = store.try_add_candidate("r2", "osm:way/404", 1.0, "x")
    assert isinstance(err, UnknownIdError) and store.agents() == ["r1"]
    # records never reach the SWS facts
    assert small_sws.get("osm:way/9").evidence.observation_count == 0
    # a runtime node becomes citable once perception wrote it
    det = Detection(
        concept="car", cls="vehicle", footprint_wkt="POINT (5 5)", score=0.6, observation_ref="p0s0"
    )
    layer, assigned = PerceptionWriter().apply(small_sws.runtime, [det])
    store.update_sws(small_sws.with_runtime(layer))
    assert store.add_candidate("r2", assigned[0], 0.6, "seen").object_id == assigned[0]


def test_prior_by_hash_and_sws_methods(small_world_path: Path) -> None:
    from worlds_flow.errors import MapError
    from worlds_flow.sws.cache import prior_by_hash

    prior = load_prior(small_world_path)
    again = prior_by_hash(prior.content_hash)
    assert [o.id for o in again] == [o.id for o in prior]
    with pytest.raises(MapError, match="no cached prior"):
        prior_by_hash("0" * 64)
    sws = StructuredWorldState(again)
    assert [h.id for h in sws.find(name="Duck Pond")] == ["osm:way/5"]
    assert sws.inspect("osm:way/5").relations["inside"] == ["osm:way/4"]
