"""`worlds regrade RUN --prompt examiner=FILE`: the Examiner and the Judge again over a finished
run's recorded observations (its images, detections and runtime nodes), with a new prompt or model,
as a new run — without flying again.

The Reasoners' records are the recorded ones (their updates are not re-run); geometric verdicts are
kept as recorded (they do not depend on a prompt). The new run folder holds the config, trace.jsonl
(the new verdicts per stop, the Judge's decision, every model call), model_calls.jsonl and a
result.json with the regraded decision next to the original one and what changed.
"""

from __future__ import annotations

import math
import secrets
import time
from typing import Any

from worlds_flow.errors import ConfigError, WorldsError


def regrade(run_id: str, *, prompts: list[str] | None = None, sets: list[str] | None = None,
            new_run_id: str | None = None, progress=None) -> dict[str, Any]:
    from worlds_flow.agents.base import make_agents, validate_decision, validate_verdict
    from worlds_flow.agents.provenance import agents_changes, prompt_overrides
    from worlds_flow.checkpoint import open_saver
    from worlds_flow.config import config_from_dict
    from worlds_flow.graph import compile_graph
    from worlds_flow.nodes.examine import _load_image, observed_objects, served_requests
    from worlds_flow.nodes.observe import read_detections
    from worlds_flow.runbinding import due_tasks, load_run, thread_config
    from worlds_flow.rundrive import SUCCESS_RADIUS_M
    from worlds_flow.runfolder import RunFolder
    from worlds_flow.services import prior_of, target_xy
    from worlds_flow.state import FlowState
    from worlds_flow.sws.state import StructuredWorldState

    run, cfg = load_run(run_id)
    overrides = [*(sets or []), *prompt_overrides(prompts)]
    if not overrides:
        raise ConfigError("nothing to change", where="worlds regrade",
                          fix="pass --prompt examiner=FILE, --prompt judge=FILE or --set agents.*")
    new_cfg = config_from_dict(cfg.model_dump(mode="json"), source=f"regrade of {run_id}",
                               overrides=overrides)
    if new_cfg.model_dump(exclude={"agents"}) != cfg.model_dump(exclude={"agents"}):
        raise ConfigError("a regrade can change only agents.* (prompts, models)",
                          where="--set", fix="use `worlds fork` for other settings")
    with open_saver(cfg.checkpoint) as saver:
        snap = compile_graph(saver).get_state(thread_config(run_id))
    if due_tasks(snap) or not snap.values.get("result"):
        raise WorldsError(f"run {run_id!r} is not finished", where="RUN_ID",
                          fix=f"worlds resume {run_id} first")
    state = FlowState.model_validate(dict(snap.values))
    new_id = new_run_id or f"{run_id}-regrade-{secrets.token_hex(2)}"
    new = RunFolder(new_id)
    if new.exists():
        raise ConfigError(f"run {new_id!r} already exists", where="--run-id", fix="pick a new id")
    changed = agents_changes(cfg.agents, new_cfg.agents)
    t0 = time.perf_counter()
    prior = prior_of(new_cfg)
    new.create(new_cfg.to_yaml(), {"status": "running", "kind": "regrade",
                                   "mission": new_cfg.mission.name,
                                   "regraded_from": {"run_id": run_id, "changed": changed}})
    agents = make_agents(new_cfg.agents)
    agents.attach(new.root, new.trace)
    sws = StructuredWorldState(prior, state.runtime)
    requests = state.all_requests()
    say = progress or (lambda s: None)
    verdicts = [v for v in state.verdicts if v.source == "geometric"]
    errors: list[str] = []
    for obs, log in zip(state.observations, state.stop_logs, strict=False):
        objects = observed_objects(requests, sws, obs, served_requests(state, log))
        dets = read_detections(log)
        image = _load_image(obs.image_path) if objects else None
        graded = []
        for oid, reqs in objects.items():
            visual = [r for r in reqs if r.kind == "visual"]
            if not (visual and new_cfg.agents.examiner):
                continue
            try:
                graded += [validate_verdict(v, sws) for v in agents.examiner.grade(
                    instruction=new_cfg.mission.instruction, object_id=oid, requests=visual,
                    sws=sws, observation=obs, image=image, detections=dets,
                    memory=[v for v in verdicts if v.object_id == oid])]
            except WorldsError as e:
                errors.append(e.message)
        verdicts += graded
        at_stop = [v for v in verdicts if v.observation_ref == obs.ref and v.source ==
                   "geometric"] + graded
        new.trace("examine", stop=log.stop_index, ref=obs.ref, regrade=True,
                  verdicts=[[v.request_id, v.object_id, v.outcome.value, round(v.confidence, 3),
                             v.other_object_id, v.source] for v in at_stop])
        say(f"examine  stop {log.stop_index}: {len(graded)} verdicts (regraded)")
    records = [state.records[rid] for rid in state.retained]
    try:
        d = validate_decision(agents.judge.decide(
            instruction=new_cfg.mission.instruction, records=records, verdicts=verdicts, sws=sws,
            pass_index=state.pass_index, extensions_left=0), sws)
    except WorldsError as e:
        errors.append(e.message)
        d = None
    new.trace("judge", regrade=True, pass_index=state.pass_index,
              action=d.action if d else "invalid",
              target_id=d.target_id if d else None, errors=errors)
    old = state.result
    target = d.target_id if d is not None and d.action == "commit" else None
    txy = target_xy(new_cfg, prior)
    scoring = None
    if txy is not None:
        err = math.dist(d.target_xy, txy) if (target and d.target_xy) else None
        scoring = {"commit_error_m": round(err, 3) if err is not None else None,
                   "commit_success": bool(err is not None and err <= SUCCESS_RADIUS_M)}
    result = {
        "run_id": new_id, "kind": "regrade", "regraded_from": run_id, "changed": changed,
        "status": "committed" if target else "no_commitment", "target_id": target,
        "target_xy": list(d.target_xy) if target and d.target_xy else None,
        "via": d.via if d else "invalid", "original": {"status": old.status,
                                                        "target_id": old.target_id,
                                                        "via": old.via},
        "verdicts": {"original": len([v for v in state.verdicts if v.source != "geometric"]),
                     "regraded": len([v for v in verdicts if v.source != "geometric"])},
        "errors": errors, "scoring": scoring, "usage": agents.usage.as_dict(),
        "model_ids": dict(agents.model_ids), "prompt_hashes": dict(agents.prompt_hashes),
        "wall_s": round(time.perf_counter() - t0, 3),
    }
    new.write_result(result)
    new.update_manifest(status="finished", result_status=result["status"], target_id=target,
                        finished=time.time())
    say(f"regrade  {run_id} -> {new_id}: {old.status} {old.target_id} -> {result['status']} "
        f"{target}")
    return result


__all__ = ["regrade"]
