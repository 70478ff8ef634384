"""`worlds bench perception`: the synthetic sensing stack measured against its truth layer.

For each scene seed of the map (london_city when ../shared is present, else the bundled demo map),
views are centred on randomly drawn vehicles (and on a few courts, pools and buses/trucks), plus a
second view shifted by half a footprint for each (overlapping pairs). Per concept: precision and
recall at IoU >= 0.5 between projected masks and truth footprints. Truth objects cut by the image
edge, vehicles touching a tree canopy or a roof, and pools or courts more than 10 % covered are
"don't care": they count neither as misses nor, when detected, as false positives. Also:
localisation error of matched vehicles after projection, merge correctness of the perception
writer across each overlapping pair (exactly one runtime node per true vehicle seen in both), and
render / segment time per 2016 px view (p50).

Synthetic renders say nothing about accuracy on real imagery: the renderer and the segmenter share
the colour palette and the object models, so these figures are an upper bound that checks the
plumbing (geometry, projection, merging, speed), not a perception result.
"""

from __future__ import annotations

import statistics
import tempfile
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from worlds_flow.perception.lexicon import ConceptSpec, colour_matches, parse_concept
from worlds_flow.perception.project import project
from worlds_flow.perception.segment_cv import OpenCVSegmenter
from worlds_flow.records import View
from worlds_flow.sim.observers import SyntheticObserver, write_image
from worlds_flow.sim.scene import Scene
from worlds_flow.sim.scenegen.generate import generate_scene
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.runtime import Detection, PerceptionWriter, RuntimeLayer

CONCEPTS: tuple[str, ...] = (
    "vehicle", "car", "suv", "van", "truck", "bus", "red vehicle", "white car", "black suv",
    "gray vehicle", "swimming pool", "tree", "court", "flat roof", "gable roof", "hip roof",
)
HIDDEN_SHARE = {"vehicle": 0.0, "pool": 0.1, "court": 0.1}  # occluded beyond this: don't care
RENDER_TARGET_S = 0.3
SEGMENT_TARGET_S = 0.5


def _truth(spec: ConceptSpec, scene: Scene, prior: PriorLayer, fp: BaseGeometry) -> list[
        tuple[str, BaseGeometry]]:
    """(id, footprint) of the truth objects a concept asks for, intersecting ``fp``."""
    if spec.kind == "vehicle":
        return [(v.id, v.footprint) for v in scene.items_in(fp, "vehicle")
                if (spec.subtype is None or v.subtype == spec.subtype)
                and (spec.colour is None or colour_matches(spec.colour, v.colour or ""))]
    if spec.kind in ("pool", "tree", "court"):
        return [(v.id, v.footprint) for v in scene.items_in(fp, spec.kind)
                if spec.accepts_colour(v.colour)]
    if spec.kind == "roof":
        out = []
        for o in prior.query_geometry(fp):
            roof = scene.roofs.get(o.id)
            if roof and (spec.subtype is None or roof.shape == spec.subtype) and (
                    spec.accepts_colour(roof.colour)):
                out.append((o.id, o.footprint))
        return out
    return []


def _occluders(scene: Scene, prior: PriorLayer, fp: BaseGeometry) -> list[BaseGeometry]:
    trees = [t.footprint for t in scene.items_in(fp, "tree")]
    roofs = [o.footprint for o in prior.query_geometry(fp) if o.id in scene.roofs]
    return trees + roofs


def _iou(a: BaseGeometry, b: BaseGeometry) -> float:
    inter = a.intersection(b).area
    return inter / (a.area + b.area - inter) if inter > 0 else 0.0


def _score(dets: list[Detection], truth: list[tuple[str, BaseGeometry]], view_fp: BaseGeometry,
           occ: list[BaseGeometry], hidden_share: float | None) -> tuple[int, int, int,
                                                                       list[float]]:
    """(tp, fp, fn, centroid errors) with don't-care truths: cut by the image edge, or covered
    by trees / roofs beyond ``hidden_share`` of their area (0: any contact; None: never)."""
    inner = view_fp.buffer(-0.5)
    care: list[tuple[str, BaseGeometry]] = []
    dontcare: list[BaseGeometry] = []
    occ_tree = shapely.STRtree(occ) if occ else None
    for tid, g in truth:
        cut = not inner.contains(g)
        hidden = False
        if hidden_share is not None and occ_tree is not None:
            near = occ_tree.query(g, predicate="intersects")
            if len(near):
                cover = shapely.union_all([occ[i] for i in near]).intersection(g).area
                hidden = cover > hidden_share * g.area
        if cut or hidden:
            dontcare.append(g)
        else:
            care.append((tid, g))
    used: set[str] = set()
    tp = fp = 0
    errs: list[float] = []
    for d in sorted(dets, key=lambda d: -d.score):
        g = d.footprint
        best: tuple[float, str, BaseGeometry] | None = None
        for tid, tg in care:
            if tid in used:
                continue
            iou = _iou(g, tg)
            if iou >= 0.5 and (best is None or iou > best[0]):
                best = (iou, tid, tg)
        if best is not None:
            used.add(best[1])
            tp += 1
            errs.append(float(g.centroid.distance(best[2].centroid)))
        elif any(_iou(g, tg) >= 0.3 or g.intersection(tg).area > 0.5 * g.area
                 for tg in dontcare):
            continue
        else:
            fp += 1
    return tp, fp, len(care) - len(used), errs


def _views(scene: Scene, rng: np.random.Generator, n: int, alt: float,
           extent: tuple[float, float, float, float]) -> list[tuple[View, View]]:
    """``n`` pairs centred on random vehicles, plus up to two each on courts, pools and
    buses/trucks (rare objects a vehicle-centred draw would seldom see)."""
    x0, y0, x1, y1 = extent

    def inside(items):
        return [v for v in items if x0 + alt < v.centroid[0] < x1 - 2 * alt
                and y0 + alt < v.centroid[1] < y1 - alt]

    vehicles = scene.of_kind("vehicle")
    centres = []
    for group, k in ((inside(vehicles) or vehicles, n), (inside(scene.of_kind("court")), 2),
                     (inside(scene.of_kind("pool")), 2),
                     (inside([v for v in vehicles if v.subtype in ("bus", "truck")]), 2)):
        if group:
            picks = rng.choice(len(group), size=min(k, len(group)), replace=False)
            centres += [group[int(i)].centroid for i in picks]
    out = []
    for k, (cx, cy) in enumerate(centres):
        a = View(view_id=f"v{k}a", x=round(cx, 2), y=round(cy, 2), alt=alt)
        b = View(view_id=f"v{k}b", x=round(cx + alt, 2), y=round(cy, 2), alt=alt)  # half overlap
        out.append((a, b))
    return out


def run_perception_bench(map_spec: str = "london_city", *, seeds: int = 2, views: int = 6,
                         alt: float = 60.0, say: Callable[[str], Any] = print,
                         prior: PriorLayer | None = None) -> dict[str, Any]:
    """The benchmark report (see the module doc); ``prior`` replaces the map (tests)."""
    from worlds_flow import paths
    from worlds_flow.sws import load_prior

    if prior is None:
        spec = map_spec
        if map_spec == "london_city" and paths.shared_map("london_city") is None:
            say("london_city is absent (no ../shared/data/osm): using the bundled demo map")
            spec = "demo"
        prior = load_prior(spec)
    seg = OpenCVSegmenter()
    specs = {c: parse_concept(c) for c in CONCEPTS}
    counts = {c: [0, 0, 0] for c in CONCEPTS}
    loc_err: list[float] = []
    render_s: list[float] = []
    seg_all_s: list[float] = []
    seg_vehicle_s: list[float] = []
    write_s: list[float] = []
    merge = {"truth_in_overlap": 0, "one_node": 0, "no_node": 0, "split": 0, "nodes_fused": 0}
    tmp = Path(tempfile.mkdtemp(prefix="wf-bench-perception-"))
    for seed in range(seeds):
        t = time.perf_counter()
        scene = generate_scene(prior, seed)
        observer = SyntheticObserver(prior, scene)
        say(f"seed {seed}: scene {scene.counts()} + renderer in {time.perf_counter() - t:.1f} s")
        rng = np.random.default_rng([seed, 2024])
        for a, b in _views(scene, rng, views, alt, observer.extent):
            layer = RuntimeLayer()
            for view in (a, b):
                t = time.perf_counter()
                rgb = observer.renderer.render(view.x, view.y, view.alt)
                render_s.append(time.perf_counter() - t)
                t = time.perf_counter()
                write_image(rgb, tmp, view.view_id, "png")
                write_s.append(time.perf_counter() - t)
                obs, img = observer.observe(view, ref=view.view_id, out_dir=tmp)
                t = time.perf_counter()
                seg.segment(img, ["vehicle"], gsd_m=obs.gsd_m)
                seg_vehicle_s.append(time.perf_counter() - t)
                t = time.perf_counter()
                res = seg.segment(img, list(CONCEPTS), gsd_m=obs.gsd_m)
                seg_all_s.append(time.perf_counter() - t)
                fp = view.footprint()
                occ = _occluders(scene, prior, fp)
                for c in CONCEPTS:
                    dets = project(res.by_concept(c), obs)
                    share = HIDDEN_SHARE.get(specs[c].kind)
                    tp, fpos, fn, errs = _score(dets, _truth(specs[c], scene, prior, fp), fp, occ,
                                                share)
                    counts[c][0] += tp
                    counts[c][1] += fpos
                    counts[c][2] += fn
                    if c == "vehicle":
                        loc_err += errs
                        layer, _ = PerceptionWriter().apply(layer, dets)
            _score_merge(layer, scene, prior, a, b, merge)
    rows = []
    for c in CONCEPTS:
        tp, fpos, fn = counts[c]
        rows.append({"concept": c, "tp": tp, "fp": fpos, "fn": fn,
                     "precision": round(tp / (tp + fpos), 3) if tp + fpos else None,
                     "recall": round(tp / (tp + fn), 3) if tp + fn else None})

    def p50(v: list[float]) -> float:
        return round(statistics.median(v), 4) if v else float("nan")

    n_merge = merge["truth_in_overlap"]
    return {
        "map": prior.source, "seeds": seeds, "view_pairs": views, "alt_m": alt,
        "views": len(render_s), "concepts": rows,
        "localisation_error_m": {"median": p50(loc_err),
                                 "p90": round(float(np.percentile(loc_err, 90)), 4)
                                 if loc_err else None, "n": len(loc_err)},
        "merge": {**merge, "correct_share": round(merge["one_node"] / n_merge, 3)
                  if n_merge else None},
        "timing_s": {"render_p50": p50(render_s), "png_write_p50": p50(write_s),
                     "segment_vehicle_p50": p50(seg_vehicle_s),
                     "segment_all_concepts_p50": p50(seg_all_s),
                     "render_vs_target": round(p50(render_s) / RENDER_TARGET_S, 3),
                     "segment_vehicle_vs_target": round(p50(seg_vehicle_s) / SEGMENT_TARGET_S, 3),
                     "render_vs_png_write": round(p50(render_s) / p50(write_s), 3)},
        "note": "synthetic renders say nothing about accuracy on real imagery",
    }


def _score_merge(layer: RuntimeLayer, scene: Scene, prior: PriorLayer, a: View, b: View,
                 merge: dict[str, int]) -> None:
    both = a.footprint().buffer(-0.5).intersection(b.footprint().buffer(-0.5))
    occ = _occluders(scene, prior, both)
    occ_tree = shapely.STRtree(occ) if occ else None
    nodes = [n.footprint for n in layer.nodes]
    fused: dict[int, int] = {}
    for v in scene.items_in(both, "vehicle"):
        if not both.contains(v.footprint):
            continue
        if occ_tree is not None and len(occ_tree.query(v.footprint, predicate="intersects")):
            continue
        merge["truth_in_overlap"] += 1
        hits = [i for i, g in enumerate(nodes) if _iou(g, v.footprint) >= 0.5]
        if len(hits) == 1:
            merge["one_node"] += 1
            fused[hits[0]] = fused.get(hits[0], 0) + 1
        elif not hits:
            merge["no_node"] += 1
        else:
            merge["split"] += 1
    merge["nodes_fused"] += sum(1 for k in fused.values() if k > 1)


def format_table(r: dict[str, Any]) -> str:
    lines = [f"perception benchmark on {r['map']}: {r['seeds']} scene(s), {r['views']} views at "
             f"{r['alt_m']:g} m (2016 px)", "",
             f"{'concept':<15} {'TP':>5} {'FP':>5} {'FN':>5} {'precision':>10} {'recall':>8}"]
    for row in r["concepts"]:
        p = "-" if row["precision"] is None else f"{row['precision']:.3f}"
        q = "-" if row["recall"] is None else f"{row['recall']:.3f}"
        lines.append(f"{row['concept']:<15} {row['tp']:>5} {row['fp']:>5} {row['fn']:>5} "
                     f"{p:>10} {q:>8}")
    le, m, t = r["localisation_error_m"], r["merge"], r["timing_s"]
    lines += ["",
              f"vehicle localisation error after projection: median {le['median']} m, "
              f"p90 {le['p90']} m (n={le['n']})",
              f"merge across overlapping views: {m['one_node']}/{m['truth_in_overlap']} true "
              f"vehicles -> exactly one runtime node ({m['correct_share']}); {m['split']} split, "
              f"{m['no_node']} not detected, {m['nodes_fused']} nodes covering 2+ vehicles",
              f"render p50 {t['render_p50']} s ({t['render_vs_target']} x the 0.3 s target; "
              f"{t['render_vs_png_write']} x the PNG write of the same view, "
              f"{t['png_write_p50']} s)",
              f"segment p50: vehicle {t['segment_vehicle_p50']} s "
              f"({t['segment_vehicle_vs_target']} x the 0.5 s target), all {len(r['concepts'])} "
              f"concepts {t['segment_all_concepts_p50']} s",
              "", "note: " + r["note"] + " (renderer and segmenter share palette and shapes)."]
    return "\n".join(lines)
