"""Observe (Algorithm 1, line 8): acquire the stop's observation, segment it with the frozen
concepts, project the masks into the map frame, and let the perception writer update the SWS
runtime layer. The image goes to the run folder; the state keeps its path and hash."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

from langgraph.runtime import Runtime
from worlds_flow.nodes.common import ctx_of

from worlds_flow.context import FlowContext
from worlds_flow.errors import SensingError
from worlds_flow.state import FlowState, StopLog
from worlds_flow.sws.runtime import Detection


def observe(state: FlowState, runtime: Runtime[FlowContext]) -> dict[str, Any]:
    from worlds_flow.perception.project import project

    ctx = ctx_of(runtime)
    stop = state.stops[state.stop_cursor]
    ctx.fault_hook(stop.index)
    ctx.count("observe")
    ref = f"p{stop.pass_index}s{stop.index}"
    prepare = getattr(ctx.observer, "prepare_tour", None)
    if prepare is not None:  # a flying observer checks the rest of the pass (geofence) first
        prepare(state.stops[state.stop_cursor:])
    observation, image = ctx.observer.observe(stop.view, ref=ref, out_dir=ctx.run.images_dir)
    detections = []
    unsupported: list[str] = []
    if state.concepts:
        seg = ctx.segmenter.segment(image, state.concepts, gsd_m=observation.gsd_m)
        unsupported = list(seg.unsupported)
        detections = project(seg.instances, observation)
    layer, node_ids = ctx.writer.apply(state.runtime, detections)
    det_path, det_sha = write_detections(
        ctx.run.images_dir / f"{ref}.detections.json", node_ids, detections
    )
    log = StopLog(
        stop_index=stop.index,
        pass_index=stop.pass_index,
        observation_ref=ref,
        node_ids=tuple(node_ids),
        detections_path=str(det_path),
        detections_sha256=det_sha,
        unsupported_concepts=tuple(unsupported),
    )
    ctx.run.trace(
        "observe",
        stop=stop.index,
        pass_index=stop.pass_index,
        ref=ref,
        view=[round(stop.view.x, 1), round(stop.view.y, 1), round(stop.view.alt, 1)],
        image=observation.image_path,
        sha256=observation.sha256,
        detections=len(detections),
        node_ids=node_ids,
        unsupported=unsupported,
    )
    ctx.say(
        f"observe  stop {stop.index} (pass {stop.pass_index}) at "
        f"({stop.view.x:.0f}, {stop.view.y:.0f}, {stop.view.alt:.0f} m): "
        f"{len(detections)} detections -> {len(set(node_ids))} runtime nodes"
    )
    return {"observations": [observation], "stop_logs": [log], "runtime": layer}


def write_detections(
    path: Path, node_ids: list[str], detections: list[Detection]
) -> tuple[Path, str]:
    """The stop's projected detections (with the runtime node each became) as a JSON file."""
    doc = [
        {"node_id": n, **d.model_dump(mode="json")}
        for n, d in zip(node_ids, detections, strict=True)
    ]
    blob = json.dumps(doc, separators=(",", ":")).encode()
    path.write_bytes(blob)
    return path, hashlib.sha256(blob).hexdigest()


def read_detections(log: StopLog) -> list[tuple[str, Detection]]:
    """Load a stop's detections back (checked against the hash the state recorded)."""
    p = Path(log.detections_path)
    blob = p.read_bytes() if p.is_file() else b""
    if not blob or hashlib.sha256(blob).hexdigest() != log.detections_sha256:
        raise SensingError(
            f"detections file {str(p)!r} is missing or changed",
            where=f"stop {log.stop_index}",
            fix="the run folder's images/ must stay as written to resume a run",
        )
    return [(d.pop("node_id"), Detection.model_validate(d)) for d in json.loads(blob)]
