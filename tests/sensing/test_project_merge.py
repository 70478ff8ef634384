"""Masks -> map frame, and the perception writer's merge rule across stops."""

from __future__ import annotations

import numpy as np
import pytest
from shapely.geometry import box

from worlds_flow.perception.project import mask_footprint, project
from worlds_flow.perception.segment_cv import OpenCVSegmenter
from worlds_flow.perception.types import Instance
from worlds_flow.records import Observation, View
from worlds_flow.sim.observers import SyntheticObserver
from worlds_flow.sim.scenegen.generate import generate_scene
from worlds_flow.sws.runtime import Detection, PerceptionWriter, RuntimeLayer
from worlds_flow.sws.state import StructuredWorldState


def _obs(x_min=100.0, y_max=200.0, gsd=0.05, ref="p0s0") -> Observation:
    return Observation(ref=ref, view=View(view_id="v", x=x_min + 50, y=y_max - 50, alt=50),
                       image_path="x.png", sha256="0", width_px=2000, height_px=2000,
                       x_min=x_min, y_max=y_max, gsd_m=gsd)


def test_mask_projects_exactly():
    """A 40 x 20 px mask at col 100, row 60 at 0.05 m/px is a 2 x 1 m box at a known place."""
    m = np.zeros((200, 300), dtype=bool)
    m[60:80, 100:140] = True
    inst = Instance.from_mask("car", "vehicle", "car", {"colour": "red"}, m, 0.9)
    fp = mask_footprint(inst, _obs())
    want = box(100 + 100 * 0.05, 200 - 80 * 0.05, 100 + 140 * 0.05, 200 - 60 * 0.05)
    assert fp.symmetric_difference(want).area < 0.02 * want.area
    (det,) = project([inst], _obs())
    assert det.cls == "vehicle" and det.attributes == {"colour": "red"} and det.score == 0.9
    assert np.array_equal(inst.mask, m) and inst.bbox == (100, 60, 140, 80)


def test_projection_error_is_small_on_renders(world, tmp_path):
    scene = generate_scene(world, 7)
    obs, img = SyntheticObserver(world, scene).observe(View(view_id="v", x=-30, y=-15, alt=50),
                                                       ref="p0s0", out_dir=tmp_path)
    dets = project(OpenCVSegmenter().segment(img, ["vehicle"], gsd_m=obs.gsd_m).instances, obs)
    errs = []
    for d in dets:
        near = scene.items_in(d.footprint, "vehicle")
        if near:
            t = max(near, key=lambda t: t.footprint.intersection(d.footprint).area)
            errs.append(d.footprint.centroid.distance(t.footprint.centroid))
    assert len(errs) > 20 and np.median(errs) < 0.15 and np.percentile(errs, 90) < 0.3


def _det(x, y, colour="red", ref="p0s0", cls="vehicle", score=0.8, w=4.5, h=1.8, sub="car"):
    fp = box(x - w / 2, y - h / 2, x + w / 2, y + h / 2)
    return Detection(concept=f"{colour} car", cls=cls, subtype=sub, attributes={"colour": colour},
                     footprint_wkt=fp.wkt, score=score, observation_ref=ref)


def test_same_object_from_two_stops_is_one_node():
    w = PerceptionWriter()
    layer, ids1 = w.apply(RuntimeLayer(), [_det(10, 10, ref="p0s0")])
    layer, ids2 = w.apply(layer, [_det(10.2, 10.1, ref="p0s1", score=0.9)])
    assert ids1 == ids2 == ["rt:1"] and len(layer.nodes) == 1
    node = layer.nodes[0]
    assert node.evidence.observation_count == 2
    assert node.evidence.observation_refs == ("p0s0", "p0s1")
    assert node.evidence.confidence == pytest.approx(1 - 0.2 * 0.1, abs=1e-3)
    c = node.footprint.centroid
    assert 10.0 < c.x < 10.2 and 10.0 < c.y < 10.1  # refined towards the weighted centroid


def test_two_cars_stay_two_nodes():
    w = PerceptionWriter()
    # neighbours in a parking row, 2.9 m apart, seen in one image and again from another stop
    layer, ids = w.apply(RuntimeLayer(), [_det(0, 0, w=1.8, h=4.5), _det(2.9, 0, w=1.8, h=4.5)])
    assert ids == ["rt:1", "rt:2"]
    layer, ids = w.apply(layer, [_det(0.1, 0, ref="p0s1", w=1.8, h=4.5),
                                 _det(3.0, 0, ref="p0s1", w=1.8, h=4.5)])
    assert ids == ["rt:1", "rt:2"] and len(layer.nodes) == 2
    # a blue car where a red one was: a different object
    layer, ids = w.apply(layer, [_det(0, 0, colour="blue", ref="p0s2", w=1.8, h=4.5)])
    assert ids == ["rt:3"]
    # two overlapping instances in one image never collapse into one node
    layer2, ids = w.apply(RuntimeLayer(), [_det(0, 0), _det(0.3, 0)])
    assert ids == ["rt:1", "rt:2"]


def test_never_merged_into_prior(world):
    """A detected building on top of a prior building is a runtime node of its own."""
    fp = world.get("osm:way/10").footprint
    det = Detection(concept="gray roof", cls="building", subtype="gable",
                    attributes={"colour": "dark gray"}, footprint_wkt=fp.wkt, score=0.7,
                    observation_ref="p0s0")
    layer, ids = PerceptionWriter().apply(RuntimeLayer(), [det])
    sws = StructuredWorldState(world, layer)
    assert ids == ["rt:1"] and sws.get("rt:1").provenance == "runtime"
    assert sws.get("osm:way/10").evidence.observation_count == 0
    assert len(sws) == len(world) + 1


def test_overlapping_views_merge_per_object(world, tmp_path):
    """Two overlapping stops over the lot: about one runtime node per true vehicle."""
    scene = generate_scene(world, 7)
    o, seg, w = SyntheticObserver(world, scene), OpenCVSegmenter(), PerceptionWriter()
    layer = RuntimeLayer()
    both = View(view_id="a", x=-40, y=-20, alt=40).footprint().intersection(
        View(view_id="b", x=-20, y=-20, alt=40).footprint())
    for ref, x in (("p0s0", -40), ("p0s1", -20)):
        obs, img = o.observe(View(view_id=ref, x=x, y=-20, alt=40), ref=ref, out_dir=tmp_path)
        layer, _ = w.apply(layer, project(seg.segment(img, ["vehicle"], gsd_m=obs.gsd_m)
                                          .instances, obs))
    truth = [t for t in scene.items_in(both, "vehicle") if both.contains(t.footprint)]
    nodes = [n for n in layer.nodes if both.contains(n.footprint.centroid)]
    twice = [n for n in nodes if n.evidence.observation_count == 2]
    assert len(truth) > 10
    assert abs(len(nodes) - len(truth)) <= max(1, int(0.1 * len(truth)))
    assert len(twice) >= 0.85 * len(truth)


def test_same_instance_under_two_concepts_is_one_node():
    """"red car" and "car" prompt the same mask in one image: one node, both concepts, and it
    counts as one observation (not two)."""
    w = PerceptionWriter()
    a = _det(0, 0, w=2.0, h=5.0)
    b = a.model_copy(update={"concept": "car"})
    layer, ids = w.apply(RuntimeLayer(), [a, b])
    assert ids == ["rt:1", "rt:1"] and len(layer.nodes) == 1
    node = layer.nodes[0]
    assert set(node.concepts) == {"red car", "car"}
    assert node.evidence.observation_count == 1
