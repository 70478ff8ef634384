"""Observe (Algorithm 1, line 8): acquire the stop's observation, segment it with the frozen
concepts, project the masks into the map frame, and let the perception writer update the SWS
runtime layer. The image goes to the run folder; the state keeps its path and hash."""

from __future__ import annotations

from typing import Any

from langgraph.runtime import Runtime
from worlds_flow.nodes.common import ctx_of

from worlds_flow.context import FlowContext
from worlds_flow.state import FlowState, StopLog


def observe(state: FlowState, runtime: Runtime[FlowContext]) -> dict[str, Any]:
    from worlds_flow.perception.project import project

    ctx = ctx_of(runtime)
    stop = state.stops[state.stop_cursor]
    ctx.fault_hook(stop.index)
    ctx.count("observe")
    ref = f"p{stop.pass_index}s{stop.index}"
    observation, image = ctx.observer.observe(stop.view, ref=ref, out_dir=ctx.run.images_dir)
    detections = []
    unsupported: list[str] = []
    if state.concepts:
        seg = ctx.segmenter.segment(image, state.concepts, gsd_m=observation.gsd_m)
        unsupported = list(seg.unsupported)
        detections = project(seg.instances, observation)
    layer, node_ids = ctx.writer.apply(state.runtime, detections)
    log = StopLog(
        stop_index=stop.index,
        pass_index=stop.pass_index,
        observation_ref=ref,
        node_ids=tuple(node_ids),
        detections=tuple(detections),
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
    return {
        "observations": [*state.observations, observation],
        "stop_logs": [*state.stop_logs, log],
        "runtime": layer,
    }
