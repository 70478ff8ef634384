"""Examine (Algorithm 1, line 9): for each observed object with open questions, the Examiner grades
all questions about it in one round (PASS / FAIL / UNKNOWN, confidence, another object's id when
that one satisfies the question); geometric requests get deterministic checks on the graph.

With the no-Examiner ablation (``agents.examiner: false``) only the geometric checks run. Every id
in a verdict is validated against the SWS; a verdict citing an unknown id is dropped and traced.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Collection
from typing import Any

import numpy as np
from langgraph.runtime import Runtime
from worlds_flow.nodes.common import ctx_of
from worlds_flow.nodes.observe import read_detections

from worlds_flow.agents.base import validate_verdict
from worlds_flow.agents.geometry import geometric_verdicts
from worlds_flow.context import FlowContext
from worlds_flow.errors import ServiceError, WorldsError
from worlds_flow.records import Observation, Request, Verdict
from worlds_flow.state import FlowState, StopLog
from worlds_flow.sws.state import StructuredWorldState


def served_requests(state: FlowState, log: StopLog) -> frozenset[str]:
    """The requests the tour placed a stop for (its `Stop.request_ids`)."""
    stop = next((s for s in state.stops if s.index == log.stop_index), None)
    return frozenset(stop.request_ids) if stop is not None else frozenset()


def observed_objects(
    requests: list[Request], sws: StructuredWorldState, observation: Observation,
    served: Collection[str] = (),
) -> dict[str, list[Request]]:
    """Requested objects the view observes: those whose representative point lies in its
    footprint, and those the tour placed the stop for. An object larger than one view (a lot at a
    low ceiling) is tiled over several stops, most of which hold no centroid; each sees a part."""
    import shapely

    box = observation.view.footprint()
    by_obj: dict[str, list[Request]] = defaultdict(list)
    for r in requests:
        by_obj[r.object_id].append(r)
    out: dict[str, list[Request]] = {}
    for oid, reqs in by_obj.items():
        if not sws.exists(oid):
            continue
        x, y = sws.get(oid).centroid
        if any(r.request_id in served for r in reqs) or (
                np.isfinite(x) and shapely.contains_xy(box, x, y)):
            out[oid] = reqs
    return out


def _load_image(path: str) -> np.ndarray:
    import cv2

    img = cv2.imread(path, cv2.IMREAD_COLOR)
    if img is None:
        from worlds_flow.errors import SensingError

        raise SensingError(
            f"observation image {path!r} is unreadable",
            where="examine",
            fix="the run folder's images/ must stay in place to resume a run",
        )
    return np.ascontiguousarray(img[..., ::-1])


def examine(state: FlowState, runtime: Runtime[FlowContext]) -> dict[str, Any]:
    ctx = ctx_of(runtime)
    ctx.count("examine")
    observation = state.observations[-1]
    log = state.stop_logs[-1]
    sws = ctx.sws(state.runtime)
    requests = state.all_requests()
    objects = observed_objects(requests, sws, observation, served_requests(state, log))
    graded_geo = {v.request_id for v in state.verdicts if v.source == "geometric"}
    dets = read_detections(log)
    use_examiner = ctx.agents.config.examiner
    image = _load_image(observation.image_path) if (use_examiner and objects) else None
    new: list[Verdict] = []
    errors: list[str] = []
    for oid, reqs in objects.items():
        for r in reqs:
            if r.kind == "geometric" and r.request_id not in graded_geo:
                v = geometric_verdicts(r, sws, observation.ref)
                if v is not None:
                    new.append(v)
        visual = [r for r in reqs if r.kind == "visual"]
        if not (use_examiner and visual):
            continue
        memory = [v for v in state.verdicts if v.object_id == oid]
        try:
            graded = ctx.agents.examiner.grade(
                instruction=ctx.cfg.mission.instruction,
                object_id=oid,
                requests=visual,
                sws=sws,
                observation=observation,
                image=image,
                detections=dets,
                memory=memory,
            )
        except ServiceError:  # the model server is down: stop, resumable
            raise
        except WorldsError as e:
            errors.append(e.message)
            continue
        for v in graded:
            try:
                new.append(validate_verdict(v, sws))
            except WorldsError as e:
                errors.append(e.message)
    ctx.run.trace(
        "examine",
        stop=log.stop_index,
        ref=observation.ref,
        objects=sorted(objects),
        examiner=use_examiner,
        verdicts=[
            [
                v.request_id,
                v.object_id,
                v.outcome.value,
                round(v.confidence, 3),
                v.other_object_id,
                v.source,
            ]
            for v in new
        ],
        errors=errors,
    )
    ctx.say(
        f"examine  stop {log.stop_index}: {len(objects)} observed objects, "
        f"{len(new)} verdicts" + ("" if use_examiner else " (no Examiner: geometric only)")
    )
    return {"verdicts": new, "pending_verdicts": new}
