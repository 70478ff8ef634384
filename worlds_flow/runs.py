"""Reading runs: what a run recorded (`inspect_run`), every run folder (`list_runs`) and a
finished run's map (`draw_run_map`). Nothing here writes a checkpoint.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from worlds_flow.checkpoint import checkpoint_stats, decode_metadata, open_saver
from worlds_flow.errors import WorldsError
from worlds_flow.graph import compile_graph
from worlds_flow.runbinding import due_tasks, load_run, thread_config
from worlds_flow.runfolder import list_run_folders, render_run_map
from worlds_flow.services import prior_of, scene_of, target_xy
from worlds_flow.state import check_schema


def _jsonable(v: Any) -> Any:
    if hasattr(v, "model_dump"):
        return v.model_dump(mode="json")
    if isinstance(v, dict):
        return {k: _jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [_jsonable(x) for x in v]
    return v


def inspect_run(run_id: str, *, history: bool = True) -> dict[str, Any]:
    """Everything recorded about a run, as JSON-able data."""
    run, cfg = load_run(run_id, check_map=False)  # reading needs no map
    with open_saver(cfg.checkpoint, read_only=True) as saver:
        graph = compile_graph(saver)
        snap = graph.get_state(thread_config(run_id))
        values = dict(snap.values)
        hist: list[dict[str, Any]] = []
        if history:
            snaps = list(graph.get_state_history(thread_config(run_id)))
            snaps.reverse()  # oldest first; what a checkpoint wrote = the tasks due before it
            prev_next: list[str] = []
            for s in snaps:
                md = s.metadata or {}
                hist.append(
                    {
                        "checkpoint_id": s.config["configurable"]["checkpoint_id"],
                        "step": md.get("step"),
                        "source": md.get("source"),
                        "wrote": sorted({n for n in prev_next if not n.startswith("__")})
                        if md.get("source") == "loop"
                        else [],
                        "next": list(s.next),
                        "created_at": s.created_at,
                    }
                )
                prev_next = list(s.next)
        stats = checkpoint_stats(saver, run_id)
        meta = dict(snap.metadata or {})
    plans = values.get("plans") or []
    errors_by_reasoner: dict[str, list[str]] = {}
    for e in run.read_trace():
        if e.get("node") == "reason" and e.get("errors"):
            errors_by_reasoner.setdefault(e["reasoner_id"], []).extend(e["errors"])
    records = values.get("records") or {}
    reasoners = []
    for p in plans:
        rec = records.get(p.reasoner_id) or p.record
        reasoners.append(
            {
                "reasoner_id": p.reasoner_id,
                "seed": p.seed,
                "valid": p.valid,
                "retained": p.reasoner_id in (values.get("retained") or []),
                "errors": errors_by_reasoner.get(p.reasoner_id, []),
                "candidates_before_flight": [
                    [c.object_id, round(c.score, 3)]
                    for c in (p.record.candidates if p.record else ())
                ],
                "candidates_now": [
                    [c.object_id, round(c.score, 3)] for c in (rec.candidates if rec else ())
                ],
                "requests": [
                    {
                        "request_id": r.request_id,
                        "object_id": r.object_id,
                        "question": r.question,
                        "kind": r.kind,
                    }
                    for r in (rec.requests if rec else ())
                ],
            }
        )
    verdicts_by_stop: dict[str, list[dict[str, Any]]] = {}
    for v in values.get("verdicts") or []:
        verdicts_by_stop.setdefault(v.observation_ref, []).append(_jsonable(v))
    return {
        "run_id": run_id,
        "run_dir": str(run.root),
        "manifest": run.manifest(),
        "metadata": {
            k: v for k, v in decode_metadata(meta).items() if k not in ("writes", "parents")
        },
        "next": list(due_tasks(snap)),
        "checkpoint_id": (snap.config or {}).get("configurable", {}).get("checkpoint_id"),
        "concepts": values.get("concepts") or [],
        "reasoners": reasoners,
        "tours": _jsonable(values.get("tours") or []),
        "stops": [_jsonable(s) for s in values.get("stop_logs") or []],
        "verdicts_by_stop": verdicts_by_stop,
        "decisions": _jsonable(values.get("decisions") or []),
        "judge_errors": [
            e.get("error") for e in run.read_trace() if e.get("node") == "judge" and e.get("error")
        ],
        "result": run.result() or _jsonable(values.get("result")),
        "start": _jsonable(values.get("start")),
        "observations": _jsonable(values.get("observations") or []),
        "runtime_nodes": _jsonable(list(rt.nodes) if (rt := values.get("runtime")) else []),
        "finalize": next(
            (e for e in reversed(run.read_trace()) if e.get("node") == "finalize"), None
        ),
        "history": hist,
        "checkpoint_stats": stats,
        "trace_counts": dict(run.node_counts()),
    }


def list_runs() -> list[dict[str, Any]]:
    """One row per run folder; a folder whose run.json or result.json cannot be read is listed
    with status ``broken`` and the reason, and never hides the other runs."""
    out = []
    for r in list_run_folders():
        try:
            m = r.manifest()
            res = r.result() or {}
        except WorldsError as e:
            out.append(
                {
                    "run_id": r.run_id, "mission": None, "status": "broken", "result": None,
                    "target_id": None, "via": None, "commit_error_m": None, "forked_from": None,
                    "created": None, "run_dir": str(r.root), "error": e.what,
                }
            )
            continue
        out.append(
            {
                "run_id": r.run_id,
                "mission": m.get("mission"),
                "status": "finished"
                if res
                else ("interrupted" if m.get("status") == "running" else m.get("status")),
                "result": res.get("status"),
                "target_id": res.get("target_id"),
                "via": res.get("via"),
                "commit_error_m": (res.get("scoring") or {}).get("commit_error_m"),
                "forked_from": (m.get("forked_from") or {}).get("run_id"),
                "created": m.get("created"),
                "run_dir": str(r.root),
            }
        )
    return out


def draw_run_map(run_id: str, out: Path | None = None) -> Path:
    """Draw ``map.png`` of a finished run from its checkpointed final state (`worlds map`). A run
    does not draw it (0.5-1 s of matplotlib per mission; the HTML run report does not need it)."""
    run, cfg = load_run(run_id)
    with open_saver(cfg.checkpoint) as saver:
        values = check_schema(dict(compile_graph(saver).get_state(thread_config(run_id)).values))
    if values.get("result") is None:
        raise WorldsError(
            f"run {run_id!r} has not finished: no map to draw yet",
            where=str(run.root),
            fix=f"worlds resume {run_id}",
        )
    prior = prior_of(cfg)
    return render_run_map(
        out or run.map_path,
        prior,
        values,
        title=f"{run_id}: {cfg.mission.instruction[:90]}",
        scoring_target_xy=target_xy(cfg, prior, scene_of(cfg, prior)),
    )
