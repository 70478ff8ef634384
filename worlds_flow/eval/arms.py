"""Benchmark arms (paper §IV-A, tables I-III): the WORLDS control, the K sweep, the no-Examiner
ablation, and two adapted baselines that run on the same inputs (episode, OSM prior, synthetic
observer, segmenter, heuristic Reasoner) and record the same stops + commitment shape.

- ``control``        L = 5 launched, M = 3 retained, Examiner on.
- ``k1 .. k8``       K launched and K retained.
- ``no_examiner``    L = 5, M = 3, the Examiner switched off (agents.examiner = false).
- ``commit_first``   GeoNav-like, adapted: one Reasoner grounds one landmark region (its first
                     resolved anchor, else its leading candidate), one stop is flown over that
                     region, the best local detection of the target concepts is committed (no
                     competing hypotheses, no Examiner, no extension). With no detection it commits
                     the Reasoner's best candidate inside the view, else the region's centre.
- ``nearest_match``  the best map-only candidate of one Reasoner (its leading candidate; for a
                     target absent from the map, its first grounded context object), flown directly.

Baselines write a run folder (config.yaml, trace.jsonl with the same record types, result.json)
so `worlds eval score RUN_ID` scores them like flow runs.
"""

from __future__ import annotations

import time
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict

from worlds_flow.errors import ConfigError
from worlds_flow.eval.episodes import Episode
from worlds_flow.eval.outcome import ArmOutcome, candidate_positions, object_xy
from worlds_flow.records import JudgeDecision, Pose, Stop, View


class ArmSpec(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    name: str
    kind: Literal["flow", "commit_first", "nearest_match"]
    label: str
    launched: int = 5
    retained: int | None = 3
    examiner: bool = True


ARMS: dict[str, ArmSpec] = {
    "control": ArmSpec(name="control", kind="flow", label="WORLDS (control)"),
    "k1": ArmSpec(name="k1", kind="flow", label="K=1", launched=1, retained=1),
    "k2": ArmSpec(name="k2", kind="flow", label="K=2", launched=2, retained=2),
    "k4": ArmSpec(name="k4", kind="flow", label="K=4", launched=4, retained=4),
    "k8": ArmSpec(name="k8", kind="flow", label="K=8", launched=8, retained=8),
    "no_examiner": ArmSpec(name="no_examiner", kind="flow", label="No Examiner", examiner=False),
    "commit_first": ArmSpec(
        name="commit_first",
        kind="commit_first",
        label="Commit-first (GeoNav-like, adapted)",
        launched=1,
        retained=1,
        examiner=False,
    ),
    "nearest_match": ArmSpec(
        name="nearest_match",
        kind="nearest_match",
        label="Nearest map match",
        launched=1,
        retained=1,
        examiner=False,
    ),
}
LABELS = {k: v.label for k, v in ARMS.items()}


def resolve_arms(names: list[str] | tuple[str, ...] | None) -> list[ArmSpec]:
    if not names:
        return list(ARMS.values())
    out = []
    for n in names:
        if n not in ARMS:
            raise ConfigError(
                f"unknown arm {n!r}", where="--arms", fix=f"choose from {', '.join(ARMS)}"
            )
        out.append(ARMS[n])
    return out


def run_id_for(bench: str, arm: str, episode: Episode) -> str:
    """One LangGraph thread per (episode, arm): the run id derives from both, so reruns find it."""
    rid = f"{bench}.{arm}.{episode.run_key}"
    rid = "".join(c if c.isalnum() or c in "._-" else "_" for c in rid)
    return rid[:128]


def mission_doc(
    episode: Episode, arm: ArmSpec, base: dict[str, Any] | None = None
) -> dict[str, Any]:
    """The MissionConfig document of an episode under an arm (base = the bench's mission keys)."""
    base = dict(base or {})
    s = episode.start
    mission: dict[str, Any] = {
        "name": episode.episode_id,
        "instruction": episode.instruction,
        "map": episode.map,
        "scene_seed": episode.scene_seed,
        "start": {"x": s.x, "y": s.y, "z": s.z, "yaw_deg": s.yaw_deg},
    }
    if episode.target_xy is not None:
        mission["target"] = {
            "x": episode.target_xy[0],
            "y": episode.target_xy[1],
            "description": episode.target_kind or "",
        }
    elif episode.target_id is not None:
        mission["target"] = {"object_id": episode.target_id}
    if "bbox" in base.get("mission", {}):
        mission["bbox"] = base["mission"]["bbox"]
    flow = dict(base.get("flow", {}))
    flow["reasoners"] = {
        **flow.get("reasoners", {}),
        "launched": arm.launched,
        "retained": arm.retained,
    }
    agents = {**base.get("agents", {}), "examiner": arm.examiner}
    doc = {k: v for k, v in base.items() if k not in ("mission", "flow", "agents")}
    return {"mission": mission, "flow": flow, "agents": agents, **doc}


# --------------------------------------------------------------------------------------------
# Flow arms
# --------------------------------------------------------------------------------------------
def outcome_from_state(
    run_id: str, values: Any, sws: Any, *, wall_s: float, usage: dict[str, Any] | None = None
) -> ArmOutcome:
    """Read the recorded decisions out of a finished flow state (FlowState or its dict)."""
    from worlds_flow.state import FlowState

    st = values if isinstance(values, FlowState) else FlowState.model_validate(values)
    sws = sws.with_runtime(st.runtime) if hasattr(sws, "with_runtime") else sws
    res = st.result
    retained = set(st.retained)
    pre = [p.record for p in st.plans if p.record is not None and p.reasoner_id in retained]
    requested = {r.object_id for rec in pre for r in rec.requests}
    cands = [c.object_id for rec in st.records.values() for c in rec.candidates]
    target_id = res.target_id if res else None
    prov = None
    if target_id is not None and sws.exists(target_id):
        prov = str(sws.get(target_id).provenance.value)
    total = (usage or {}).get("total", {})
    return ArmOutcome(
        run_id=run_id,
        start=st.start or Pose(x=0, y=0, z=50),
        stops=tuple(st.stops[: st.stop_cursor] if st.stop_cursor else ()),
        initial_stops=len(st.tours[0].stops) if st.tours else 0,
        committed=bool(res and res.status == "committed" and res.target_xy is not None),
        target_id=target_id,
        target_xy=res.target_xy if res else None,
        via=res.via if res else "none",
        selected_provenance=prov,
        requested_objects=len(requested),
        candidate_xys=candidate_positions(sws, cands),
        candidate_ids=tuple(dict.fromkeys(
            [c.object_id for rec in pre for c in rec.candidates] + cands)),
        requests=int(total.get("requests", 0)),
        input_tokens=int(total.get("input_tokens", 0)),
        output_tokens=int(total.get("output_tokens", 0)),
        wall_s=wall_s,
        status=res.status if res else "unfinished",
    )


def final_state(cfg: Any, run_id: str) -> dict[str, Any]:
    """The last checkpointed state of a run's LangGraph thread."""
    from worlds_flow.checkpoint import open_saver
    from worlds_flow.graph import compile_graph

    with open_saver(cfg.checkpoint, read_only=True) as saver:
        snap = compile_graph(saver).get_state(
            {"configurable": {"thread_id": run_id, "checkpoint_ns": ""}}
        )
        return dict(snap.values)


def _clear_unstarted(run_id: str, cfg: Any) -> None:
    """A run folder left without any checkpoint (killed during set-up) cannot resume: start over."""
    import shutil

    from worlds_flow.runfolder import RunFolder

    run = RunFolder(run_id)
    if run.exists() and run.result() is None and not final_state(cfg, run_id):
        shutil.rmtree(run.root)


def run_flow_arm(
    episode: Episode, arm: ArmSpec, run_id: str, base: dict[str, Any] | None, sws_for: Any
) -> ArmOutcome:
    """Run, resume, or just read back the flow for one episode (one LangGraph thread per run id:
    `runner.run_mission` returns a finished run's result and resumes an interrupted one)."""
    from worlds_flow import runner
    from worlds_flow.config import config_from_dict

    cfg = config_from_dict(mission_doc(episode, arm, base), source=f"bench arm {arm.name}")
    _clear_unstarted(run_id, cfg)
    t0 = time.perf_counter()
    result = runner.run_mission(cfg, run_id)
    wall = time.perf_counter() - t0
    values = final_state(cfg, run_id)
    return outcome_from_state(
        run_id,
        values,
        sws_for(cfg),
        wall_s=float(result.wall_s or wall),
        usage=result.usage,
    )


# --------------------------------------------------------------------------------------------
# Adapted baselines
# --------------------------------------------------------------------------------------------
def _services(cfg: Any, run_id: str) -> Any:
    """The same services a flow run gets (prior, scene-backed observer, segmenter, agents)."""
    from worlds_flow import services
    from worlds_flow.runfolder import RunFolder

    return services.build_context(cfg, RunFolder(run_id))


def _plan_one(svc: Any, instruction: str, seed: int) -> Any:
    from worlds_flow.agents.base import validate_record
    from worlds_flow.nodes.common import strip_unknown_ids
    from worlds_flow.sws.state import StructuredWorldState

    sws = StructuredWorldState(svc.prior)
    rec = svc.agents.reasoner.plan(instruction, sws, reasoner_id="r0", seed=seed)
    rec, _errors = strip_unknown_ids(rec, sws)
    return validate_record(rec, sws)


def _view_over(svc: Any, center: tuple[float, float], half_extent: float) -> View:
    geo = svc.cfg.contract.observation
    alt = (half_extent + 25.0) * 2.0 / geo.footprint_factor
    alt = min(max(alt, geo.alt_min_m), geo.alt_max_m)
    return View(view_id="p0s0", x=center[0], y=center[1], alt=alt)


def _finish(
    svc: Any,
    run_id: str,
    start: Pose,
    stops: list[Stop],
    decision: JudgeDecision,
    record: Any,
    sws: Any,
    t0: float,
    extra_candidates: list[str],
    status: str,
    kind: str,
) -> ArmOutcome:
    committed = decision.action == "commit" and decision.target_xy is not None
    svc.run.trace("judge", pass_index=0, decision=decision.model_dump(mode="json"), arm=kind)
    result = {
        "status": status,
        "target_id": decision.target_id,
        "target_xy": decision.target_xy,
        "via": decision.via,
        "stops": len(stops),
        "arm": kind,
    }
    svc.run.write_result(result)
    usage = svc.agents.usage.total()
    prov = None
    if decision.target_id and sws.exists(decision.target_id):
        prov = str(sws.get(decision.target_id).provenance.value)
    cands = [c.object_id for c in record.candidates] + extra_candidates if record else []
    out = ArmOutcome(
        run_id=run_id,
        start=start,
        stops=tuple(stops),
        initial_stops=len(stops),
        committed=committed,
        target_id=decision.target_id,
        target_xy=decision.target_xy,
        via=decision.via if committed else "none",
        selected_provenance=prov,
        requested_objects=len({r.object_id for r in record.requests}) if record else 0,
        candidate_xys=candidate_positions(sws, cands),
        candidate_ids=tuple(dict.fromkeys(cands)),
        requests=usage.requests,
        input_tokens=usage.input_tokens,
        output_tokens=usage.output_tokens,
        wall_s=time.perf_counter() - t0,
        status=status,
    )
    svc.run.update_manifest(
        status="finished", result_status=status, target_id=decision.target_id, finished=time.time()
    )
    return out


def _create_run(svc: Any, cfg: Any, kind: str) -> None:
    """The baseline's run folder: the full config copy (target included, for scoring), like a
    flow run's; the policy itself only ever saw ``svc.cfg``, the policy view."""
    svc.run.create(
        cfg.to_yaml(),
        {
            "arm": kind,
            "status": "running",
            "config_hash": cfg.config_hash(),
            "mission": cfg.mission.name,
            "scene_seed": cfg.mission.scene_seed,
        },
    )


def run_nearest_match(
    episode: Episode, arm: ArmSpec, run_id: str, base: dict[str, Any] | None
) -> ArmOutcome:
    from worlds_flow.config import config_from_dict
    from worlds_flow.sws.state import StructuredWorldState

    t0 = time.perf_counter()
    cfg = config_from_dict(mission_doc(episode, arm, base), source=f"bench arm {arm.name}")
    svc = _services(cfg, run_id)
    _create_run(svc, cfg, arm.name)
    sws = StructuredWorldState(svc.prior)
    record = _plan_one(svc, episode.instruction, cfg.flow.seed)
    svc.run.trace("reason", reasoner="r0", record=record.model_dump(mode="json"))
    pick = record.leading.object_id if record.leading else None
    if pick is None and record.context_ids:
        pick = record.context_ids[0]
    if pick is None:
        pick = next((o for a in record.interpretation.anchors for o in a.object_ids), None)
    xy = object_xy(sws, pick) if pick else None
    if xy is None:
        decision = JudgeDecision(
            pass_index=0, action="none", via="none", rationale="no map-only candidate"
        )
        status = "no_commitment"
    else:
        decision = JudgeDecision(
            pass_index=0,
            action="commit",
            target_id=pick,
            target_xy=xy,
            ranking=record.candidates,
            via="judge",
            rationale="best map-only candidate, flown directly",
        )
        status = "committed"
    return _finish(svc, run_id, episode.start, [], decision, record, sws, t0, [], status, arm.name)


def run_commit_first(
    episode: Episode, arm: ArmSpec, run_id: str, base: dict[str, Any] | None
) -> ArmOutcome:
    import shapely

    from worlds_flow.config import config_from_dict
    from worlds_flow.perception.project import project
    from worlds_flow.sws.runtime import PerceptionWriter, RuntimeLayer
    from worlds_flow.sws.state import StructuredWorldState

    t0 = time.perf_counter()
    cfg = config_from_dict(mission_doc(episode, arm, base), source=f"bench arm {arm.name}")
    svc = _services(cfg, run_id)
    _create_run(svc, cfg, arm.name)
    sws = StructuredWorldState(svc.prior)
    record = _plan_one(svc, episode.instruction, cfg.flow.seed)
    svc.run.trace("reason", reasoner="r0", record=record.model_dump(mode="json"))
    interp = record.interpretation
    # Ground one landmark region: the first resolved anchor, else the leading candidate.
    region_id = next((o for a in interp.anchors for o in a.object_ids), None)
    if region_id is None and record.leading is not None:
        region_id = record.leading.object_id
    if region_id is None and record.context_ids:
        region_id = record.context_ids[0]
    if region_id is None:
        decision = JudgeDecision(
            pass_index=0,
            action="none",
            via="none",
            rationale="no landmark grounded: abort before takeoff",
        )
        return _finish(
            svc, run_id, episode.start, [], decision, record, sws, t0, [], "no_commitment", arm.name
        )
    region = sws.get(region_id)
    minx, miny, maxx, maxy = region.footprint.bounds
    half = max(maxx - minx, maxy - miny) / 2.0
    view = _view_over(svc, region.centroid, half)
    stop = Stop(index=0, view=view, pass_index=0, origin="cover")
    svc.run.trace("tour", pass_index=0, stops=[stop.model_dump(mode="json")], arm=arm.name)
    observation, image = svc.observer.observe(view, ref="p0s0", out_dir=svc.run.images_dir)
    concepts = list(interp.concepts)[: cfg.flow.concept_cap]
    detections = []
    if concepts:
        seg = svc.segmenter.segment(image, concepts, gsd_m=observation.gsd_m)
        detections = project(seg.instances, observation)
    layer, node_ids = PerceptionWriter().apply(RuntimeLayer(), detections)
    sws_rt = sws.with_runtime(layer)
    svc.run.trace("observe", stop=0, ref="p0s0", detections=len(detections), node_ids=node_ids)
    # Pick the best local detection of the described target (no competing hypotheses, no
    # Examiner): the most specific concept first (the interpreter lists attribute-bearing
    # concepts such as "brown roof" before the bare class), then the segmenter's score.
    want = interp.target_class
    rank = {c: i for i, c in enumerate(concepts)}
    best: tuple[int, float, str] | None = None
    for det, nid in zip(detections, node_ids, strict=False):
        if want is not None and det.cls != want:
            continue
        key = (-rank.get(det.concept, len(rank)), det.score, nid)
        if best is None or key[:2] > best[:2]:
            best = key
    pick = best[2] if best else None
    via_note = "best local detection"
    if pick is None:
        fp = view.footprint()
        inside = [
            c.object_id
            for c in record.candidates
            if sws.exists(c.object_id) and shapely.contains_xy(fp, *sws.get(c.object_id).centroid)
        ]
        pick = inside[0] if inside else region_id
        via_note = "best candidate in view" if inside else "landmark region centre"
    xy = object_xy(sws_rt, pick)
    decision = JudgeDecision(
        pass_index=0,
        action="commit",
        target_id=pick,
        target_xy=xy,
        via="judge",
        rationale=f"commit-first: {via_note}",
    )
    extra = [pick] if pick else []
    return _finish(
        svc,
        run_id,
        episode.start,
        [stop],
        decision,
        record,
        sws_rt,
        t0,
        extra,
        "committed",
        arm.name,
    )


def run_arm(
    episode: Episode,
    arm: ArmSpec,
    run_id: str,
    base: dict[str, Any] | None = None,
    sws_for: Any = None,
) -> ArmOutcome:
    """Dispatch one (episode, arm) to its policy; the outcome is also written to the run folder
    (outcome.json) so `worlds eval score RUN_ID` can replay it under any budget."""
    from worlds_flow.runfolder import RunFolder

    if arm.kind == "flow":
        out = run_flow_arm(episode, arm, run_id, base, sws_for or default_sws_for)
    elif arm.kind == "nearest_match":
        out = run_nearest_match(episode, arm, run_id, base)
    else:
        out = run_commit_first(episode, arm, run_id, base)
    write_outcome(RunFolder(run_id), out)
    return out


OUTCOME_FILE = "outcome.json"


def write_outcome(run: Any, outcome: ArmOutcome) -> None:
    run.root.mkdir(parents=True, exist_ok=True)
    tmp = run.root / (OUTCOME_FILE + ".tmp")
    tmp.write_text(outcome.model_dump_json(indent=2), encoding="utf-8")
    tmp.replace(run.root / OUTCOME_FILE)


def read_outcome(run: Any) -> ArmOutcome | None:
    p = run.root / OUTCOME_FILE
    return ArmOutcome.model_validate_json(p.read_text(encoding="utf-8")) if p.is_file() else None


def default_sws_for(cfg: Any) -> Any:
    """The run's SWS over the prior the run used (the worker's memoised one, not a reload)."""
    from worlds_flow import services
    from worlds_flow.sws.state import StructuredWorldState

    return StructuredWorldState(services.prior_of(cfg))
