"""The Python API of missions: run, resume, fork. The CLI and the evaluation
harness (process pool / Ray) call these; they take a config (or a run id) and return plain,
picklable results, and each run is one LangGraph thread whose id is the run id.

- `run_mission(cfg, run_id)`: a finished run is never re-run (its stored result comes back); an
  interrupted one with the same config resumes from its last checkpoint.
- `resume(run_id)`: rebuilds the services from the run folder's config copy and continues; only
  unfinished tasks run again (checked by the kill -9 test through trace.jsonl call counts).
- `fork(run_id, checkpoint_id, overrides)`: copies that checkpoint into a new thread (a new run id)
  and runs on with the changed settings; the new run's metadata says where it branched from.

Each run id is bound to its mission, config and map in the checkpoint database, and one process at
a time writes it (its writer lock). The services a run uses come from `worlds_flow.services`;
reading runs back (`inspect_run`, `list_runs`, `draw_run_map`) is `worlds_flow.runs`.

Scoring against the mission's target happens here, after the graph ended: the target never enters
the graph state or the runtime context.
"""

from __future__ import annotations

import math
import os
import re
import secrets
import shutil
import time
import unicodedata
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from worlds_flow.checkpoint import open_run_store, open_saver, run_metadata
from worlds_flow.config import MissionConfig, config_from_dict, load_config
from worlds_flow.context import FlowContext
from worlds_flow.errors import ConfigError, WorldsError
from worlds_flow.flight.guard import flight_guard
from worlds_flow.graph import compile_graph
from worlds_flow.runfolder import RunFolder, check_run_id, list_run_folders
from worlds_flow.runstore import Binding, RunBindingError, RunStore
from worlds_flow.services import build_context, prior_of, target_xy
from worlds_flow.state import STATE_SCHEMA_VERSION, check_schema

SUCCESS_RADIUS_M = 20.0  # CityNav's success region (scoring only)


@dataclass
class RunResult:
    """What a run decided, where its folder is, and (when the mission names a target) its score."""

    run_id: str
    status: str  # committed | no_commitment | aborted | interrupted
    target_id: str | None = None
    target_xy: tuple[float, float] | None = None
    via: str = "none"
    passes: int = 0
    stops: int = 0
    requests: int = 0
    retained: tuple[str, ...] = ()
    run_dir: str = ""
    config_hash: str = ""
    wall_s: float = 0.0
    resumed: bool = False
    reused: bool = False  # a finished run: result read back, nothing re-ran
    forked_from: dict[str, str] | None = None
    scoring: dict[str, Any] | None = None
    usage: dict[str, Any] = field(default_factory=dict)
    setup_s: float = 0.0  # building services (map, scene, agents) and loading the checkpoint
    stage_s: dict[str, float] = field(default_factory=dict)  # wall per stage, this process
    calls: dict[str, int] = field(default_factory=dict)  # node calls made by this process

    def to_dict(self) -> dict[str, Any]:
        d = asdict(self)
        d["retained"] = list(self.retained)
        return d

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> RunResult:
        known = {k: v for k, v in d.items() if k in cls.__dataclass_fields__}
        if known.get("target_xy") is not None:
            known["target_xy"] = tuple(known["target_xy"])
        known["retained"] = tuple(known.get("retained") or ())
        return cls(**known)


# --------------------------------------------------------------------------------------------
# Driving the graph
# --------------------------------------------------------------------------------------------
def thread_config(run_id: str, checkpoint_id: str | None = None) -> dict[str, Any]:
    """The LangGraph config of a run's thread (the run id), at ``checkpoint_id`` when given."""
    c: dict[str, Any] = {"thread_id": run_id, "checkpoint_ns": ""}
    if checkpoint_id:
        c["checkpoint_id"] = checkpoint_id
    return {"configurable": c}


def _meta(cfg: MissionConfig, ctx: FlowContext, run_id: str, fork: dict | None) -> dict[str, Any]:
    return run_metadata(
        run_id=run_id,
        config_hash=cfg.config_hash(),
        seed=cfg.flow.seed,
        scene_seed=cfg.mission.scene_seed,
        prior_hash=ctx.prior.content_hash,
        agents_meta=ctx.agents.metadata(),
        fork=fork,
        mission=cfg.mission.name,
    )


def _drive(graph: Any, inp: Any, config: dict[str, Any], ctx: FlowContext) -> None:
    """Run to the end (or the next crash), writing every step before the next (durability sync);
    wall time per stage is summed from the step boundaries (node work + checkpoint write)."""
    t = time.perf_counter()
    for chunk in graph.stream(inp, config, context=ctx, stream_mode="updates", durability="sync"):
        now = time.perf_counter()
        names = [k for k in chunk if not k.startswith("__")] if isinstance(chunk, dict) else []
        for name in set(names):
            ctx.stage_s[name] = ctx.stage_s.get(name, 0.0) + (now - t) / len(set(names))
        ctx.run.save_usage(_session(ctx), ctx.agents.usage.as_dict())
        t = now


def _session(ctx: FlowContext) -> str:
    return f"{os.getpid()}-{id(ctx):x}"


def _run_usage(ctx: FlowContext) -> dict[str, Any]:
    """Model usage of the whole run: this process's plus that of every earlier process that
    worked on it (a killed one's up to its last finished step; the step it was in re-ran here)."""
    from worlds_flow.agents.base import RoleUsage, Usage

    ctx.run.save_usage(_session(ctx), ctx.agents.usage.as_dict())
    total = Usage()
    fields = set(RoleUsage.__dataclass_fields__)

    def into(table: dict[str, RoleUsage], rows: Any) -> None:
        for name, u in rows.items() if isinstance(rows, dict) else ():
            if isinstance(u, dict):
                table.setdefault(name, RoleUsage()).add({k: v for k, v in u.items() if k in fields})

    for doc in ctx.run.usage_sessions():
        into(total.roles, {k: v for k, v in doc.items() if k not in ("total", "stages")})
        into(total.stages, doc.get("stages"))
    return total.as_dict()


def _finish(
    cfg: MissionConfig,
    ctx: FlowContext,
    graph: Any,
    run: RunFolder,
    t0: float,
    *,
    resumed: bool,
    forked_from: dict | None = None,
) -> RunResult:
    snap = graph.get_state(thread_config(run.run_id))
    values = check_schema(dict(snap.values))
    res = values.get("result")
    if res is None or snap.next:
        raise WorldsError(
            f"run {run.run_id!r} stopped before finalize (next: {snap.next})",
            where=str(run.root),
            fix=f"worlds resume {run.run_id}",
        )
    scoring = None
    txy = target_xy(cfg, ctx.prior, ctx.scene)
    if txy is not None:
        start = values.get("start") or ctx.start
        d_start = math.dist((start.x, start.y), txy)
        d = math.dist(res.target_xy, txy) if res.target_xy else None
        scoring = {
            "target_xy": [round(txy[0], 3), round(txy[1], 3)],
            "target_object_id": cfg.mission.target.object_id if cfg.mission.target else None,
            "commit_error_m": round(d, 3) if d is not None else None,
            "commit_success": bool(d is not None and d <= SUCCESS_RADIUS_M),
            "start_distance_m": round(d_start, 3),
            "note": "distance from the committed object's centroid; trajectory metrics (SR, OSR, "
            "SPL) come from worlds_flow.eval replaying the recorded stops",
        }
    result = RunResult(
        run_id=run.run_id,
        status=res.status,
        target_id=res.target_id,
        target_xy=res.target_xy,
        via=res.via,
        passes=res.passes,
        stops=res.stops,
        requests=res.requests,
        retained=tuple(res.retained),
        run_dir=str(run.root),
        config_hash=cfg.config_hash(),
        wall_s=round(time.perf_counter() - t0, 3),
        resumed=resumed,
        forked_from=forked_from,
        scoring=scoring,
        usage=_run_usage(ctx),
        setup_s=round(ctx.setup_s, 4),
        stage_s={k: round(v, 4) for k, v in ctx.stage_s.items()},
        calls=dict(ctx.calls),
    )
    result.wall_s = round(time.perf_counter() - t0, 3)
    run.write_result(result.to_dict())
    run.update_manifest(
        status="finished",
        result_status=result.status,
        target_id=result.target_id,
        finished=time.time(),
    )
    return result


def new_run_id(cfg: MissionConfig) -> str:
    """``<mission slug>-<UTC time>-<4 hex>``: the mission name folded to ASCII letters, digits and
    '-' (a natural name with spaces or accents still makes a valid id)."""
    ascii_name = unicodedata.normalize("NFKD", cfg.mission.name).encode("ascii", "ignore").decode()
    slug = re.sub(r"[^A-Za-z0-9._-]+", "-", ascii_name).strip("-._")[:64] or "run"
    return f"{slug}-{time.strftime('%Y%m%d-%H%M%S', time.gmtime())}-{secrets.token_hex(2)}"


def _binding(cfg: MissionConfig, run_id: str, prior_hash: str) -> Binding:
    return Binding(
        thread_id=run_id,
        config_hash=cfg.config_hash(),
        prior_hash=prior_hash,
        mission=cfg.mission.name,
    )


def _stored_binding(store: RunStore, saver: Any, want: Binding) -> Binding | None:
    """The thread's recorded binding; for threads older than the bindings table, the one its
    latest checkpoint's metadata implies (config and prior hash)."""
    b = store.binding(want.thread_id)
    if b is not None:
        return b
    tup = saver.get_tuple(thread_config(want.thread_id))
    if tup is None:
        return None
    md = tup.metadata or {}
    return Binding(
        thread_id=want.thread_id,
        config_hash=str(md.get("config_hash", "?")),
        prior_hash=str(md.get("prior_hash", "?")),
        mission=str(md.get("mission", want.mission)),
    )


@contextmanager
def _writer(cfg: MissionConfig, run_id: str, progress=None) -> Iterator[tuple[Any, RunStore]]:
    """The checkpointer and run store, with this process holding the run's writer lock."""
    with (
        open_saver(cfg.checkpoint) as saver,  # an unreachable server fails before any run folder
        open_run_store(cfg.checkpoint) as store,
        store.lock(run_id, notify=progress),
    ):
        yield saver, store


def _discard_unstarted(run: RunFolder, saver: Any, store: RunStore) -> None:
    """A run that failed before its first checkpoint leaves nothing behind (no orphan
    'interrupted' folder, no binding): there is nothing to resume."""
    if saver.get_tuple(thread_config(run.run_id)) is None:
        shutil.rmtree(run.root, ignore_errors=True)
        store.unbind(run.run_id)


def _discard_killed_in_setup(run: RunFolder, saver: Any, store: RunStore) -> None:
    """A run killed during set-up (bound, maybe a folder, no checkpoint in this database, no
    result) has nothing to resume: forget it so the id starts over. We hold the lock, so no other
    process is setting it up now."""
    if saver.get_tuple(thread_config(run.run_id)) is not None:
        return
    if run.exists():
        if run.result() is not None or run.manifest().get("checkpoint_db") != store.where:
            return  # finished, or its checkpoints live in another database: leave it alone
        shutil.rmtree(run.root, ignore_errors=True)
    store.unbind(run.run_id)


def run_mission(
    cfg: MissionConfig | str | Path,
    run_id: str | None = None,
    *,
    overrides: list[str] | None = None,
    progress=None,
    agents: Any = None,
) -> RunResult:
    """Run one mission to its end (or return the stored result of a finished run).
    ``agents``: an AgentBackend to use instead of the configured one (Python callers only).

    The run id is bound to this mission in the checkpoint database: an id whose thread was
    started by another mission, config or map is refused (RunBindingError), and only one process
    writes a run at a time (RunBusyError names the holder)."""
    if not isinstance(cfg, MissionConfig):
        cfg = load_config(cfg, overrides)
    elif overrides:
        cfg = config_from_dict(cfg.model_dump(mode="json"), source="<config>", overrides=overrides)
    run_id = check_run_id(run_id) if run_id is not None else new_run_id(cfg)
    run = RunFolder(run_id)
    t0 = time.perf_counter()
    with _writer(cfg, run_id, progress) as (saver, store):  # one writer, set-up included
        _discard_killed_in_setup(run, saver, store)
        stored = _stored_binding(store, saver, _binding(cfg, run_id, ""))
        if stored is not None:  # mission and config first: no map needed to refuse
            store.check_binding(_binding(cfg, run_id, stored.prior_hash), stored=stored)
        if run.exists():
            prev = run.manifest()
            if prev.get("config_hash") != cfg.config_hash():
                raise ConfigError(
                    f"run {run_id!r} exists with another config (hash {prev.get('config_hash')})",
                    where="--run-id",
                    fix="pick a new run id, or `worlds resume` / `worlds fork` it",
                )
            return _resume_locked(run, cfg, saver, store, progress=progress, agents=agents)
        if stored is not None:
            raise RunBindingError(
                f"run id {run_id!r} already has a checkpoint thread but no run folder in "
                f"{run.root.parent}",
                where=f"--run-id {run_id} in {store.where}",
                fix="pick a new --run-id, or run from the folder where that run was made "
                "($WORLDS_RUNS)",
            )
        prior = prior_of(cfg)
        want = _binding(cfg, run_id, prior.content_hash)
        # Services first: a config error found while building them leaves no run folder.
        ctx = build_context(cfg, run, progress, prior=prior, agents=agents)
        try:
            run.create(
                cfg.to_yaml(),
                {
                    "status": "running",
                    "config_hash": cfg.config_hash(),
                    "seed": cfg.flow.seed,
                    "scene_seed": cfg.mission.scene_seed,
                    "mission": cfg.mission.name,
                    "prior_hash": prior.content_hash,
                    "schema_version": STATE_SCHEMA_VERSION,
                    "checkpoint_db": store.where,
                },
            )
            store.bind(want)
            ctx.setup_s = time.perf_counter() - t0
            launched = [f"r{i}" for i in range(cfg.flow.reasoners.launched)]
            inp = {
                "run_id": run_id,
                "instruction": cfg.mission.instruction,
                "seed": cfg.flow.seed,
                "prior_hash": prior.content_hash,
                "start": ctx.start,
                "launched": launched,
            }
            graph = compile_graph(saver)
            config = {**thread_config(run_id), "metadata": _meta(cfg, ctx, run_id, None)}
            ctx.say(
                f"run      {run_id}: {cfg.mission.instruction!r} on {cfg.mission.map} "
                f"(L={cfg.flow.reasoners.launched}, M={cfg.flow.reasoners.m}, "
                f"seed {cfg.flow.seed}, scene {cfg.mission.scene_seed})"
            )
            with flight_guard(ctx.observer):
                _drive(graph, inp, config, ctx)
        except BaseException:
            _discard_unstarted(run, saver, store)
            raise
        return _finish(cfg, ctx, graph, run, t0, resumed=False)


def load_run(run_id: str, *, check_map: bool = True) -> tuple[RunFolder, MissionConfig]:
    """A run's folder and its config copy; an unknown id is a ConfigError naming recent runs."""
    run = RunFolder(run_id)
    if not run.exists():
        known = [r.run_id for r in list_run_folders()][-5:]
        raise ConfigError(
            f"no run {run_id!r} in {run.root.parent}",
            where="RUN_ID",
            fix="list runs with `worlds runs`"
            + (f" (recent: {', '.join(known)})" if known else ""),
        )
    cfg = load_config(run.config_path, check_map=check_map)
    return run, cfg


def _check_config_unchanged(run: RunFolder, cfg: MissionConfig, *, allow: bool) -> str | None:
    """The config hash the run started with, when its config.yaml was edited since (None when
    unchanged); refused unless ``allow`` (``worlds resume --allow-config-change``). The edit is
    seen in the file's sha256 recorded at creation (older runs: in the config hash)."""
    m = run.manifest()
    recorded = m.get("config_sha256")
    if recorded is not None:
        changed = recorded != run.config_sha256()
    else:
        changed = m.get("config_hash") not in (None, cfg.config_hash())
    if not changed:
        return None
    if not allow:
        raise ConfigError(
            f"{run.config_path.name} was edited since run {run.run_id!r} started (config hash "
            f"{m.get('config_hash')} -> {cfg.config_hash()}); resuming would mix two configs "
            "in one run",
            where=str(run.config_path),
            fix="restore the file, fork the run with --set overrides, or pass "
            "--allow-config-change to resume under the edited config (recorded in run.json)",
        )
    return str(m.get("config_hash"))


def resume(
    run_id: str,
    *,
    progress=None,
    agents: Any = None,
    connect: str | None = None,
    allow_config_change: bool = False,
) -> RunResult:
    """Continue an interrupted run from its last checkpoint; a finished run is returned as is.
    ``connect``: the vehicle's URL now (observer mavlink), when it differs from the recorded one.
    An edited config.yaml is refused unless ``allow_config_change`` (then recorded)."""
    run, cfg = load_run(run_id)
    if connect:
        cfg = config_from_dict(
            cfg.model_dump(mode="json"),
            source=str(run.config_path),
            overrides=[f"perception.mavlink.connect={connect}"],
        )
    stored = run.result()
    if stored is not None:
        r = RunResult.from_dict(stored)
        r.reused = True
        return r
    old_hash = _check_config_unchanged(run, cfg, allow=allow_config_change)
    with _writer(cfg, run_id, progress) as (saver, store):
        if old_hash is not None:
            prev = store.binding(run_id)
            note = f"config changed on resume: {old_hash} -> {cfg.config_hash()}"
            if prev is not None:
                store.rebind(
                    Binding(run_id, cfg.config_hash(), prev.prior_hash, cfg.mission.name), note
                )
            changes = [*run.manifest().get("config_changes", [])]
            changes.append({"from": old_hash, "to": cfg.config_hash(), "at": time.time()})
            run.update_manifest(
                config_hash=cfg.config_hash(),
                config_sha256=run.config_sha256(),
                config_changes=changes,
            )
            run.trace("config_change", old=old_hash, new=cfg.config_hash())
        return _resume_locked(run, cfg, saver, store, progress=progress, agents=agents)


def _resume_locked(
    run: RunFolder, cfg: MissionConfig, saver: Any, store: RunStore, *, progress, agents
) -> RunResult:
    run_id = run.run_id
    stored = run.result()  # another writer may have finished it while we waited
    if stored is not None:
        r = RunResult.from_dict(stored)
        r.reused = True
        return r
    t0 = time.perf_counter()
    ctx = build_context(cfg, run, progress, agents=agents)
    manifest = run.manifest()
    if manifest.get("prior_hash") not in (None, ctx.prior.content_hash):
        raise ConfigError(
            f"the map changed since run {run_id!r} started (prior hash "
            f"{manifest.get('prior_hash')} -> {ctx.prior.content_hash})",
            where=str(run.config_path),
            fix="restore the map file or start a new run",
        )
    # The identity the run folder records (config hash at creation, or after a recorded change).
    want = Binding(
        run_id,
        str(manifest.get("config_hash") or cfg.config_hash()),
        ctx.prior.content_hash,
        str(manifest.get("mission") or cfg.mission.name),
    )
    store.check_binding(want, stored=_stored_binding(store, saver, want))
    graph = compile_graph(saver)
    snap = graph.get_state(thread_config(run_id))
    if not snap.values:
        raise WorldsError(
            f"run {run_id!r} has no checkpoint yet",
            where=str(run.root),
            fix=f"start it again: worlds run {run.config_path} --run-id NEW",
        )
    check_schema(dict(snap.values))
    if store.binding(run_id) is None:
        store.bind(want)  # a thread from before bindings existed: bind it now
    ctx.setup_s = time.perf_counter() - t0
    run.update_manifest(status="running", resumed=time.time())
    ctx.say(
        f"resume   {run_id} at {', '.join(snap.next) or 'end'} "
        f"(checkpoint {snap.config['configurable']['checkpoint_id']})"
    )
    config = {
        **thread_config(run_id),
        "metadata": {**_meta(cfg, ctx, run_id, manifest.get("forked_from")), "resumed": True},
    }
    if snap.next:
        with flight_guard(ctx.observer):
            _drive(graph, None, config, ctx)
    return _finish(cfg, ctx, graph, run, t0, resumed=True, forked_from=manifest.get("forked_from"))


def fork(
    run_id: str,
    checkpoint_id: str,
    overrides: list[str] | None = None,
    *,
    new_run_id: str | None = None,
    progress=None,
    agents: Any = None,
) -> RunResult:
    """Run on from a past checkpoint of ``run_id`` with changed settings, as a new run (thread);
    ``forked_from.changed`` names the prompts (hashes) and models that differ."""
    from worlds_flow.agents.provenance import agents_changes

    run, cfg = load_run(run_id)
    new_cfg = config_from_dict(
        cfg.model_dump(mode="json"), source=f"fork of {run_id}", overrides=overrides
    )
    if new_cfg.map_path() != cfg.map_path() or new_cfg.mission.bbox != cfg.mission.bbox:
        raise ConfigError(
            "a fork cannot change the map (its checkpoints refer to the prior by hash)",
            where="--set mission.map",
            fix="start a new run on the other map",
        )
    _check_config_unchanged(run, cfg, allow=False)
    new_id = check_run_id(new_run_id or f"{run_id}-fork-{secrets.token_hex(2)}")
    new = RunFolder(new_id)
    if new.exists():
        raise ConfigError(f"run {new_id!r} already exists", where="--run-id", fix="pick a new id")
    t0 = time.perf_counter()
    prior = prior_of(new_cfg)
    started_on = run.manifest().get("prior_hash")
    if started_on not in (None, prior.content_hash):
        raise ConfigError(
            f"the map changed since run {run_id!r} was made (prior hash {started_on} -> "
            f"{prior.content_hash}); its checkpoints refer to objects of the old map",
            where=str(new_cfg.map_path()),
            fix="restore the map file, or start a new run on the new map",
        )
    want = _binding(new_cfg, new_id, prior.content_hash)
    with _writer(cfg, new_id, progress) as (saver, store):
        if _stored_binding(store, saver, want) is not None:
            raise RunBindingError(
                f"run id {new_id!r} already names a checkpoint thread",
                where=f"--run-id {new_id} in {store.where}",
                fix="pick a new --run-id for the fork",
            )
        src = saver.get_tuple(thread_config(run_id, checkpoint_id))
        if src is None or src.config["configurable"].get("checkpoint_id") != checkpoint_id:
            ids = [
                t.config["configurable"]["checkpoint_id"]
                for t in saver.list(thread_config(run_id), limit=5)
            ]
            raise ConfigError(
                f"run {run_id!r} has no checkpoint {checkpoint_id!r}",
                where="--checkpoint",
                fix=f"pick one from `worlds inspect {run_id} --history` (latest: {', '.join(ids)})",
            )
        src_prior = (src.metadata or {}).get("prior_hash")
        if src_prior not in (None, prior.content_hash):
            raise ConfigError(
                f"checkpoint {checkpoint_id} was made on another map (prior hash {src_prior}, "
                f"the map now gives {prior.content_hash})",
                where=str(new_cfg.map_path()),
                fix="restore the map file, or start a new run on the new map",
            )
        provenance = {
            "run_id": run_id,
            "checkpoint_id": checkpoint_id,
            "overrides": list(overrides or []),
            "config_hash": cfg.config_hash(),
            "changed": agents_changes(cfg.agents, new_cfg.agents),
        }
        ctx = build_context(new_cfg, new, progress, prior=prior, agents=agents)
        new.create(
            new_cfg.to_yaml(),
            {
                "status": "running",
                "config_hash": new_cfg.config_hash(),
                "seed": new_cfg.flow.seed,
                "scene_seed": new_cfg.mission.scene_seed,
                "mission": new_cfg.mission.name,
                "prior_hash": prior.content_hash,
                "schema_version": STATE_SCHEMA_VERSION,
                "forked_from": provenance,
                "checkpoint_db": store.where,
            },
        )
        store.bind(want)
        # Copy the checkpoint into the new thread: an exact branch point. Its pending writes are
        # left behind on purpose: they are the results of the tasks that ran *after* it under the
        # old settings, and a fork re-runs those tasks under the new ones.
        meta = {**dict(src.metadata), **_meta(new_cfg, ctx, new_id, provenance), "source": "fork"}
        try:
            saver.put(
                thread_config(new_id), src.checkpoint, meta, src.checkpoint["channel_versions"]
            )
        except BaseException:
            _discard_unstarted(new, saver, store)
            raise
        new.trace(
            "fork", source_run=run_id, checkpoint_id=checkpoint_id, overrides=list(overrides or [])
        )
        graph = compile_graph(saver)
        ctx.say(
            f"fork     {run_id}@{checkpoint_id} -> {new_id} "
            f"({', '.join(overrides or []) or 'no overrides'})"
        )
        config = {**thread_config(new_id), "metadata": _meta(new_cfg, ctx, new_id, provenance)}
        with flight_guard(ctx.observer):
            _drive(graph, None, config, ctx)
        return _finish(new_cfg, ctx, graph, new, t0, resumed=False, forked_from=provenance)
