"""OpenCV segmenter: finds rendered vehicles of the asked colour/type and not others; reports
unsupported concepts; rejects bad input. It sees only pixels (no scene argument exists)."""

from __future__ import annotations

import logging

import numpy as np
import pytest

from worlds_flow.errors import SensingError
from worlds_flow.perception.lexicon import colour_matches
from worlds_flow.perception.project import project
from worlds_flow.perception.segment_cv import OpenCVSegmenter
from worlds_flow.records import View
from worlds_flow.sim.observers import SyntheticObserver
from worlds_flow.sim.scenegen.generate import generate_scene


@pytest.fixture(scope="module")
def shot(world, tmp_path_factory):
    scene = generate_scene(world, 7)
    obs, img = SyntheticObserver(world, scene).observe(
        View(view_id="lot", x=-30, y=-15, alt=45), ref="p0s0",
        out_dir=tmp_path_factory.mktemp("img"))
    return scene, obs, img


def _truth(scene, obs, kind="vehicle"):
    fp = obs.view.footprint()
    return [v for v in scene.items_in(fp, kind) if fp.contains(v.footprint)]


def _match(dets, truth, iou_min=0.5):
    """Greedy IoU matching: {truth id: detection}."""
    out = {}
    for d in sorted(dets, key=lambda d: -d.score):
        best = None
        for t in truth:
            if t.id in out:
                continue
            iou = d.footprint.intersection(t.footprint).area / d.footprint.union(t.footprint).area
            if iou >= iou_min and (best is None or iou > best[0]):
                best = (iou, t)
        if best:
            out[best[1].id] = d
    return out


def test_vehicles_found_with_type_and_colour(shot):
    scene, obs, img = shot
    truth = _truth(scene, obs)
    res = OpenCVSegmenter().segment(img, ["vehicle"], gsd_m=obs.gsd_m)
    dets = project(res.instances, obs)
    matched = _match(dets, truth)
    assert len(matched) / len(truth) >= 0.85
    assert len(matched) / len(dets) >= 0.9
    by_id = {t.id: t for t in truth}
    types_ok = sum(by_id[i].subtype == d.subtype for i, d in matched.items())
    colours_ok = sum(colour_matches(by_id[i].colour, d.attributes["colour"])
                     or by_id[i].colour == "silver" for i, d in matched.items())
    assert types_ok / len(matched) >= 0.9 and colours_ok / len(matched) >= 0.95


@pytest.mark.parametrize("concept,colour,vtype", [("white car", "white", "car"),
                                                  ("black SUV", "black", "suv"),
                                                  ("grey sedan", "gray", "car")])
def test_asked_colour_and_type_only(shot, concept, colour, vtype):
    scene, obs, img = shot
    truth = [t for t in _truth(scene, obs) if colour_matches(colour, t.colour)
             and t.subtype == vtype]
    others = [t for t in _truth(scene, obs) if t not in truth]
    res = OpenCVSegmenter().segment(img, [concept], gsd_m=obs.gsd_m)
    assert all(i.concept == concept and i.cls == "vehicle" for i in res.instances)
    dets = project(res.instances, obs)
    hit = _match(dets, truth)
    wrong = _match(dets, others)
    assert len(hit) >= max(1, int(0.75 * len(truth)))
    assert len(wrong) <= max(1, int(0.15 * len(dets)))


def test_unsupported_concepts_are_reported(shot, caplog):
    _, obs, img = shot
    with caplog.at_level(logging.WARNING):
        res = OpenCVSegmenter().segment(img, ["red car", "zebra crossing", "helicopter pad"],
                                        gsd_m=obs.gsd_m)
    assert res.unsupported == ["zebra crossing", "helicopter pad"]
    assert "zebra crossing" in caplog.text
    assert all(i.concept == "red car" for i in res.instances)


def test_an_unsupported_concept_is_logged_once_per_segmenter_but_reported_every_time(
        shot, caplog):
    """A benchmark asks one segmenter for the same concept view after view: the result says
    'unsupported' each time, the log says it once (it printed a line per view)."""
    _, obs, img = shot
    seg = OpenCVSegmenter()
    with caplog.at_level(logging.WARNING):
        results = [seg.segment(img, ["plaza", "red car"], gsd_m=obs.gsd_m) for _ in range(3)]
    assert all(r.unsupported == ["plaza"] for r in results)
    assert sum("'plaza'" in r.getMessage() for r in caplog.records) == 1


def test_other_kinds(world, tmp_path):
    scene = generate_scene(world, 7)
    o = SyntheticObserver(world, scene)
    obs, img = o.observe(View(view_id="y", x=65, y=40, alt=30), ref="y", out_dir=tmp_path)
    res = OpenCVSegmenter().segment(img, ["swimming pool", "tree", "hip roof"], gsd_m=obs.gsd_m)
    pools = project(res.by_concept("swimming pool"), obs)
    truth_pools = _truth(scene, obs, "pool")
    assert truth_pools and len(_match(pools, truth_pools)) == len(truth_pools)
    assert len(project(res.by_concept("tree"), obs)) >= 3
    roofs = project(res.by_concept("hip roof"), obs)
    hip_ids = [b for b, r in scene.roofs.items() if r.shape == "hip"]
    assert any(d.footprint.intersection(world.get(b).footprint).area > 0.5 * world.get(b).area
               for d in roofs for b in hip_ids)
    obs, img = o.observe(View(view_id="c", x=-32, y=-100, alt=30), ref="c", out_dir=tmp_path)
    res = OpenCVSegmenter().segment(img, ["tennis court", "parking lot"], gsd_m=obs.gsd_m)
    courts = project(res.by_concept("tennis court"), obs)
    truth_courts = _truth(scene, obs, "court") or scene.items_in(obs.view.footprint(), "court")
    assert courts and _match(courts, truth_courts, 0.5)


def test_bad_inputs(shot):
    _, _, img = shot
    seg = OpenCVSegmenter()
    with pytest.raises(SensingError, match="empty concept"):
        seg.segment(img, [])
    with pytest.raises(SensingError):
        seg.segment(img, "red car")  # type: ignore[arg-type]
    with pytest.raises(SensingError, match="RGB"):
        seg.segment(np.zeros((10, 10)), ["car"])
    with pytest.raises(SensingError, match="uint8"):
        seg.segment(np.zeros((10, 10, 3), dtype=np.float32), ["car"])
