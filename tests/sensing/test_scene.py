"""Scene truth layer: deterministic for a seed, no overlapping vehicles, GeoJSON round trip."""

from __future__ import annotations

import json

import numpy as np
import pytest
from shapely.geometry import Point, box
from shapely.strtree import STRtree

from worlds_flow.errors import ConfigError, MapError, UnknownIdError
from worlds_flow.sim.scene import Scene
from worlds_flow.sim.scenegen.generate import generate_scene
from worlds_flow.sim.scenegen.landscape import MIN_MAPPED_CANOPY_M
from worlds_flow.sim.scenegen.vehicles import VEHICLE_SIZES
from worlds_flow.sws.prior import PriorLayer

from .conftest import FRAME, _obj


def test_deterministic_for_a_seed(world):
    a, b = generate_scene(world, 7), generate_scene(world, 7)
    assert [i.id for i in a.items] == [i.id for i in b.items]
    assert all(x.footprint.equals(y.footprint) and x.colour == y.colour and x.subtype == y.subtype
               for x, y in zip(a.items, b.items, strict=True))
    assert dict(a.roofs).keys() == dict(b.roofs).keys()
    assert [(r.colour, r.shape) for r in a.roofs.values()] == [
        (r.colour, r.shape) for r in b.roofs.values()]
    c = generate_scene(world, 8)
    assert [(i.colour, i.centroid) for i in c.of_kind("vehicle")] != [
        (i.colour, i.centroid) for i in a.of_kind("vehicle")]


def test_vehicles_do_not_overlap_and_stay_off_buildings(world):
    s = generate_scene(world, 3, parking_occupancy=1.0, street_parking=2.0)
    veh = s.of_kind("vehicle")
    assert len(veh) > 50
    geoms = np.array([v.footprint for v in veh], dtype=object)
    a, b = STRtree(geoms).query(geoms, predicate="intersects")
    assert np.all(a == b), "two vehicles overlap"
    buildings = [o.footprint for o in world.objects if o.cls == "building"]
    assert not any(v.footprint.intersects(bd) for v in veh for bd in buildings)
    for v in veh:  # sizes are the documented ones
        (l0, l1), (w0, w1) = VEHICLE_SIZES[v.subtype]
        assert l0 - 1e-6 <= float(v.attributes["length_m"]) <= l1 + 1e-6
        assert w0 - 1e-6 <= float(v.attributes["width_m"]) <= w1 + 1e-6
    kinds = {v.attributes["placement"] for v in veh}
    assert kinds == {"stall", "kerb"}
    # vehicles on the multi-storey garage are on its top deck
    deck = [v for v in veh if v.on == "osm:way/30"]
    assert deck and all(v.attributes["level"] == "top deck" for v in deck)


def test_scene_contents(world):
    s = generate_scene(world, 7)
    counts = s.counts()
    assert counts["tree"] > 10 and counts["court"] >= 1 and counts["pool"] >= 1
    assert {r.shape for r in s.roofs.values()} <= {"flat", "gable", "hip"}
    assert "osm:way/30" not in s.roofs  # a parking deck, not a roof
    assert s.surfaces["osm:way/20"] in ("light green", "green")
    v = s.of_kind("vehicle")[0]
    assert s.get(v.id) is v
    assert v in s.items_in(v.footprint.centroid.buffer(0.1))
    with pytest.raises(UnknownIdError):
        s.get("scene:vehicle/99999")
    with pytest.raises(ConfigError):
        generate_scene(world, 1, cars_per_m2=3.0)


def test_geojson_round_trip(world, tmp_path):
    s = generate_scene(world, 5)
    p = s.save_geojson(tmp_path / "scene.geojson", world.frame)
    doc = json.loads(p.read_text())
    assert doc["type"] == "FeatureCollection"
    head = doc["worlds_scene"]
    assert head["seed"] == 5 and head["map_hash"] == world.content_hash
    lon, lat = doc["features"][0]["geometry"]["coordinates"][0][0]
    assert -0.2 < lon < 0.0 and 51.4 < lat < 51.6  # WGS84 around the frame origin
    back = Scene.load_geojson(p)
    assert [i.id for i in back.items] == [i.id for i in s.items]
    for a, b in zip(s.items, back.items, strict=True):
        assert a.footprint.symmetric_difference(b.footprint).area < 0.01 * a.footprint.area + 0.01
        assert (a.kind, a.subtype, a.colour, a.heading_deg) == (b.kind, b.subtype, b.colour,
                                                                b.heading_deg)
    assert {k: (r.colour, r.shape) for k, r in back.roofs.items()} == {
        k: (r.colour, r.shape) for k, r in s.roofs.items()}
    assert dict(back.surfaces) == dict(s.surfaces)
    assert back.markings.keys() == s.markings.keys()
    bad = tmp_path / "bad.geojson"
    bad.write_text('{"type": "FeatureCollection", "features": []}')
    with pytest.raises(MapError):
        Scene.load_geojson(bad)


def test_every_mapped_tree_is_rendered_its_canopy_shrunk_to_fit():
    """A mapped tree is ground truth: one by a wall, one under the eaves, two a pace apart and one
    beside a pool are all drawn (the generator dropped any whose crown touched a building, pool or
    another crown, so a mapped target by a church was never seen: porto-unseen-v1 012)."""
    church = box(0, 0, 30, 20)
    trees = {"osm:node/1": Point(32.0, 10.0),  # 2 m from the wall
             "osm:node/2": Point(29.5, 10.0),  # under the eaves, inside the outline
             "osm:node/3": Point(10.0, 40.0), "osm:node/4": Point(11.5, 40.0),  # 1.5 m apart
             "osm:node/5": Point(60.0, 0.0),  # 3 m from a pool
             "osm:node/6": Point(60.0, 60.0)}  # in the open
    objs = [_obj("osm:way/1", "building", "church", church, building="church"),
            _obj("osm:way/2", "swimming_pool", None, box(63, -5, 70, 5),
                 leisure="swimming_pool")]
    objs += [_obj(i, "tree", None, p, natural="tree") for i, p in trees.items()]
    prior = PriorLayer.from_objects(objs, FRAME, source="memory:trees", content_hash="trees01")
    drawn = {it.on: it for it in generate_scene(prior, 0).of_kind("tree")}
    assert set(trees) <= set(drawn)
    radius = {i: float(drawn[i].attributes["radius_m"]) for i in trees}
    assert all(r >= MIN_MAPPED_CANOPY_M - 1e-9 for r in radius.values())
    assert radius["osm:node/1"] <= 2.0 + 1e-9 and not drawn["osm:node/1"].footprint.intersects(
        church.buffer(-0.01))
    assert radius["osm:node/3"] <= 0.75 + MIN_MAPPED_CANOPY_M and radius["osm:node/5"] <= 3.0
    assert radius["osm:node/6"] >= 2.5  # room to spare: the drawn crown


def test_scene_generation_leaves_no_prior_footprint_prepared(world):
    """The prior is shared by the K Reasoner threads; a footprint prepared in place (as
    shapely.contains_xy does to a lone geometry) carries a GEOS index built lazily on first use,
    which two threads racing on crashed `worlds bench run` (general protection faults in GEOS)."""
    import shapely

    fps = np.array([o.footprint for o in world.objects], dtype=object)
    assert not shapely.is_prepared(fps).any()
    scene = generate_scene(world, 7)
    assert scene.of_kind("tree")  # the park is planted (the path that prepared its footprint)
    assert not shapely.is_prepared(fps).any()
