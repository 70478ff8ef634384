"""What a run report shows, gathered from what the run already recorded: `inspect_run` (the
checkpointed state and trace), result.json, the observation images and their detections JSON, and
the prior map the run's config names. Nothing is recomputed except the SWS Inspect records of the
objects drawn on the map (the same `sws.inspect` the agents call).

The output is one JSON-able dict; the HTML template (`worlds_flow.report.html`) draws it.
Geometry stays in the run's local metric frame (ENU metres); images are scaled down and embedded
as JPEG data URIs so the report is one self-contained file.
"""

from __future__ import annotations

import base64
import json
from datetime import datetime
from pathlib import Path
from typing import Any

import shapely
from shapely.geometry.base import BaseGeometry

from worlds_flow.errors import ConfigError

MAP_PAD_M = 80.0  # map margin around everything the run touched
MAX_FOOTPRINTS = 6000  # prior objects drawn (largest first beyond this)
IMAGE_PX = 720  # embedded observation images (longest side)
JPEG_QUALITY = 82


# --- geometry as SVG paths (y flipped: SVG y grows down, north grows up) -------------------
def svg_path(geom: BaseGeometry, nd: int = 1, *, flip_y: bool = True) -> str:
    """An SVG path ``d`` for a (multi)polygon or (multi)line (map frame: y flipped)."""
    parts: list[str] = []
    sy = -1.0 if flip_y else 1.0

    def ring(coords: Any, close: bool) -> None:
        pts = [f"{x:.{nd}f} {sy * y:.{nd}f}" for x, y in coords]
        if pts:
            parts.append("M" + " L".join(pts) + (" Z" if close else ""))

    for g in getattr(geom, "geoms", [geom]):
        if g.is_empty:
            continue
        if g.geom_type == "Polygon":
            ring(g.exterior.coords, True)
            for hole in g.interiors:
                ring(hole.coords, True)
        elif g.geom_type in ("LineString", "LinearRing"):
            ring(g.coords, False)
        elif g.geom_type == "Point":
            parts.append(f"M{g.x - 1:.{nd}f} {sy * g.y:.{nd}f} h2")
    return " ".join(parts)


def _r(v: float | None, nd: int = 2) -> float | None:
    return None if v is None else round(float(v), nd)


# --- images -------------------------------------------------------------------------------
def image_data_uri(path: str | Path, max_px: int = IMAGE_PX) -> tuple[str, float] | None:
    """A scaled JPEG of an observation as a data URI, and the scale applied (new px / old px)."""
    import cv2

    img = cv2.imread(str(path), cv2.IMREAD_COLOR)
    if img is None:
        return None
    h, w = img.shape[:2]
    scale = min(1.0, max_px / max(h, w))
    if scale < 1.0:
        img = cv2.resize(img, (round(w * scale), round(h * scale)), interpolation=cv2.INTER_AREA)
    ok, buf = cv2.imencode(".jpg", img, [cv2.IMWRITE_JPEG_QUALITY, JPEG_QUALITY])
    if not ok:
        return None
    return "data:image/jpeg;base64," + base64.b64encode(buf.tobytes()).decode("ascii"), scale


def _pixel_path(geom: BaseGeometry, obs: dict[str, Any], scale: float) -> str:
    """A map-frame footprint as an SVG path in the (scaled) image's pixel frame (north-up)."""
    gsd, x0, y1 = obs["gsd_m"], obs["x_min"], obs["y_max"]
    # col = (x - x_min) / gsd, row = (y_max - y) / gsd (Observation's georeference)
    px = shapely.transform(geom, lambda c: (c - [x0, y1]) * [1.0, -1.0] / gsd * scale)
    return svg_path(px, nd=1, flip_y=False)


def _detections(stop_log: dict[str, Any], run_dir: Path) -> list[dict[str, Any]]:
    p = Path(stop_log.get("detections_path") or "")
    if p and not p.is_absolute():
        p = run_dir / p
    if not p.is_file():
        return []
    try:
        return json.loads(p.read_text(encoding="utf-8"))
    except (OSError, json.JSONDecodeError):
        return []


def collect_stops(info: dict[str, Any], image_px: int = IMAGE_PX) -> list[dict[str, Any]]:
    """One entry per observed stop: view, image (data URI), detections in pixel space, verdicts."""
    from shapely import wkt

    run_dir = Path(info["run_dir"])
    logs = {s["observation_ref"]: s for s in info.get("stops") or []}
    out = []
    for obs in info.get("observations") or []:
        ref = obs["ref"]
        log = logs.get(ref, {})
        img = image_data_uri(obs["image_path"], image_px)
        scale = img[1] if img else 1.0
        dets = []
        for d in _detections(log, run_dir):
            try:
                g = wkt.loads(d["footprint_wkt"])
            except Exception:  # a detection that cannot be drawn is listed without its mask
                g = None
            dets.append(
                {
                    "node_id": d.get("node_id"),
                    "concept": d.get("concept"),
                    "cls": d.get("cls"),
                    "subtype": d.get("subtype"),
                    "score": _r(d.get("score"), 3),
                    "attributes": d.get("attributes") or {},
                    "px_path": _pixel_path(g, obs, scale) if g is not None else "",
                }
            )
        out.append(
            {
                "ref": ref,
                "stop_index": log.get("stop_index"),
                "pass_index": log.get("pass_index"),
                "view": obs["view"],
                "image": img[0] if img else None,
                "image_path": obs["image_path"],
                "image_sha256": obs.get("sha256"),
                "image_w": round(obs["width_px"] * scale),
                "image_h": round(obs["height_px"] * scale),
                "source": obs.get("source"),
                "gsd_m": obs["gsd_m"],
                "node_ids": log.get("node_ids") or [],
                "unsupported_concepts": log.get("unsupported_concepts") or [],
                "detections": dets,
                "verdicts": info.get("verdicts_by_stop", {}).get(ref, []),
            }
        )
    return out


# --- the map ------------------------------------------------------------------------------
def _interesting_ids(info: dict[str, Any]) -> set[str]:
    ids: set[str] = set()
    for r in info.get("reasoners") or []:
        ids.update(c[0] for c in r.get("candidates_now") or [])
        ids.update(c[0] for c in r.get("candidates_before_flight") or [])
        ids.update(q["object_id"] for q in r.get("requests") or [])
    for d in info.get("decisions") or []:
        ids.update(c["object_id"] for c in d.get("ranking") or [])
        ids.update(d.get("extension_object_ids") or [])
        if d.get("target_id"):
            ids.add(d["target_id"])
    res = info.get("result") or {}
    if res.get("target_id"):
        ids.add(res["target_id"])
    return ids


def collect_map(info: dict[str, Any], sws: Any) -> dict[str, Any]:
    """Footprints, candidates, requests, tour, runtime nodes, target, truth and start (SVG paths
    in metres), plus the Inspect record of every object drawn."""
    res = info.get("result") or {}
    start = info.get("start")
    interesting = {i for i in _interesting_ids(info) if sws.exists(i)}
    pts: list[tuple[float, float]] = []
    if start:
        pts.append((start["x"], start["y"]))
    for o in info.get("observations") or []:
        v = o["view"]
        pts += [(v["x"] - v["alt"], v["y"] - v["alt"]), (v["x"] + v["alt"], v["y"] + v["alt"])]
    pts += [sws.get(i).centroid for i in interesting]
    truth = (res.get("scoring") or {}).get("target_xy")
    for xy in (res.get("target_xy"), truth):
        if xy:
            pts.append((xy[0], xy[1]))
    if not pts:
        pts = [(0.0, 0.0)]
    xs, ys = zip(*pts, strict=True)
    x0, y0 = min(xs) - MAP_PAD_M, min(ys) - MAP_PAD_M
    x1, y1 = max(xs) + MAP_PAD_M, max(ys) + MAP_PAD_M
    prior = sws.prior
    drawn = prior.query_geometry(shapely.box(x0, y0, x1, y1))
    if len(drawn) > MAX_FOOTPRINTS:
        drawn = sorted(drawn, key=lambda o: -o.area)[:MAX_FOOTPRINTS]
    footprints = [
        {"id": o.id, "cls": o.cls, "label": o.label(), "d": svg_path(o.footprint)} for o in drawn
    ]
    runtime = [
        {"id": o.id, "cls": o.cls, "label": o.label(), "d": svg_path(o.footprint, nd=2)}
        for o in sws.runtime_objects()
    ]
    shapes = {
        i: {"label": sws.get(i).label(), "d": svg_path(sws.get(i).footprint, nd=2)}
        for i in interesting
    }
    centroids = {i: [_r(c, 2) for c in sws.get(i).centroid] for i in interesting}
    for o in sws.runtime_objects():
        centroids[o.id] = [_r(c, 2) for c in o.centroid]
    # Inspect: the full SWS record for the objects the run talks about, the short one otherwise
    records: dict[str, Any] = {}
    for i in sorted(interesting | {o.id for o in sws.runtime_objects()}):
        records[i] = sws.inspect(i).model_dump(mode="json")
    for o in drawn:
        if o.id not in records:
            records[o.id] = {
                "id": o.id,
                "label": o.label(),
                "cls": o.cls,
                "subtype": o.subtype,
                "names": dict(o.names),
                "tags": dict(o.tags),
                "provenance": str(o.provenance),
                "area_m2": round(o.area, 1),
                "centroid": [_r(c, 2) for c in o.centroid],
            }
    return {
        "extent": [round(x0, 1), round(y0, 1), round(x1, 1), round(y1, 1)],
        "footprints": footprints,
        "runtime": runtime,
        "shapes": shapes,
        "centroids": centroids,
        "records": records,
        "start": start,
        "target_xy": res.get("target_xy"),
        "target_id": res.get("target_id"),
        "truth_xy": truth,
        "truth_id": (res.get("scoring") or {}).get("target_object_id"),
    }


# --- timeline -----------------------------------------------------------------------------
def _ts(s: Any) -> float | None:
    if not s:
        return None
    try:
        return datetime.fromisoformat(str(s)).timestamp()
    except ValueError:
        return None


def collect_timeline(info: dict[str, Any]) -> list[dict[str, Any]]:
    """Checkpoints oldest first; each step's duration is the time since the previous checkpoint
    (the node work of the tasks it wrote plus the checkpoint write)."""
    out = []
    prev: float | None = None
    t_first: float | None = None
    for h in info.get("history") or []:
        t = _ts(h.get("created_at"))
        if t_first is None:
            t_first = t
        out.append(
            {
                **h,
                "t_s": round(t - t_first, 4) if t is not None and t_first is not None else None,
                "duration_s": round(t - prev, 4) if t is not None and prev is not None else None,
            }
        )
        prev = t if t is not None else prev
    return out


# --- the whole report ---------------------------------------------------------------------
def collect_run(run_id: str, *, image_px: int = IMAGE_PX) -> dict[str, Any]:
    """Everything the run report shows, as JSON-able data."""
    from worlds_flow.config import load_config
    from worlds_flow.runfolder import RunFolder
    from worlds_flow.runs import inspect_run
    from worlds_flow.sws.osm import load_prior
    from worlds_flow.sws.runtime import RuntimeLayer, RuntimeNode
    from worlds_flow.sws.state import StructuredWorldState

    info = inspect_run(run_id, history=True)
    run = RunFolder(run_id)
    cfg = load_config(run.config_path)
    prior = load_prior(cfg.map_path(), cfg.mission.bbox)
    if info["manifest"].get("prior_hash") not in (None, prior.content_hash):
        raise ConfigError(
            f"the map changed since run {run_id!r} ran (prior hash "
            f"{info['manifest'].get('prior_hash')} -> {prior.content_hash})",
            where=str(cfg.map_path()),
            fix="restore the map file the run used, then build the report again",
        )
    runtime = RuntimeLayer(
        nodes=tuple(RuntimeNode.model_validate(n) for n in info.get("runtime_nodes") or [])
    )
    sws = StructuredWorldState(prior, runtime)
    result = info.get("result") or {}
    return {
        "run_id": run_id,
        "instruction": cfg.mission.instruction,
        "mission": cfg.mission.name,
        "map_name": cfg.mission.map,
        "run_dir": info["run_dir"],
        "manifest": info["manifest"],
        "metadata": info["metadata"],
        "next": info["next"],
        "checkpoint_id": info["checkpoint_id"],
        "concepts": info["concepts"],
        "reasoners": info["reasoners"],
        "tours": info["tours"],
        "decisions": info["decisions"],
        "judge_errors": info["judge_errors"],
        "finalize": info.get("finalize"),
        "result": result,
        "usage": result.get("usage") or {},
        "stage_s": result.get("stage_s") or {},
        "timeline": collect_timeline(info),
        "trace_counts": info["trace_counts"],
        "checkpoint_stats": info["checkpoint_stats"],
        "stops": collect_stops(info, image_px),
        "map": collect_map(info, sws),
        "config_yaml": run.config_path.read_text(encoding="utf-8"),
    }
