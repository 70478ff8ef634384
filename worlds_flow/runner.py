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
a time writes it (its writer lock): those helpers are `worlds_flow.runbinding`. Stepping the graph
and turning its end into a scored RunResult is `worlds_flow.rundrive`. The services a run uses come
from `worlds_flow.services`; reading runs back (`inspect_run`, `list_runs`, `draw_run_map`) is
`worlds_flow.runs`. Imports go one way: runs -> runner -> rundrive -> runbinding, services.
"""

from __future__ import annotations

import secrets
import time
from pathlib import Path
from typing import Any

from worlds_flow.config import MissionConfig, config_from_dict, load_config
from worlds_flow.errors import ConfigError, WorldsError
from worlds_flow.flight.guard import flight_guard
from worlds_flow.graph import compile_graph
from worlds_flow.runbinding import (
    binding_of,
    check_config_unchanged,
    discard_killed_in_setup,
    discard_unstarted,
    due_tasks,
    load_run,
    new_run_id,
    stored_binding,
    thread_config,
    writer,
)
from worlds_flow.rundrive import RunResult, drive, finish, run_meta
from worlds_flow.runfolder import RunFolder, check_run_id
from worlds_flow.runstore import Binding, RunBindingError, RunStore
from worlds_flow.services import build_context, prior_of
from worlds_flow.state import STATE_SCHEMA_VERSION, check_schema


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
    with writer(cfg, run_id, progress) as (saver, store):  # one writer, set-up included
        discard_killed_in_setup(run, saver, store)
        stored = stored_binding(store, saver, binding_of(cfg, run_id, ""))
        if stored is not None:  # mission and config first: no map needed to refuse
            store.check_binding(binding_of(cfg, run_id, stored.prior_hash), stored=stored)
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
        want = binding_of(cfg, run_id, prior.content_hash)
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
            config = {**thread_config(run_id), "metadata": run_meta(cfg, ctx, run_id, None)}
            ctx.say(
                f"run      {run_id}: {cfg.mission.instruction!r} on {cfg.mission.map} "
                f"(L={cfg.flow.reasoners.launched}, M={cfg.flow.reasoners.m}, "
                f"seed {cfg.flow.seed}, scene {cfg.mission.scene_seed})"
            )
            with flight_guard(ctx.observer):
                drive(graph, inp, config, ctx)
        except BaseException:
            discard_unstarted(run, saver, store)
            raise
        return finish(cfg, ctx, graph, run, t0, resumed=False)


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
    old_hash = check_config_unchanged(run, cfg, allow=allow_config_change)
    with writer(cfg, run_id, progress) as (saver, store):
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
    store.check_binding(want, stored=stored_binding(store, saver, want))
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
        f"resume   {run_id} at {', '.join(due_tasks(snap)) or 'end'} "
        f"(checkpoint {snap.config['configurable']['checkpoint_id']})"
    )
    config = {
        **thread_config(run_id),
        "metadata": {**run_meta(cfg, ctx, run_id, manifest.get("forked_from")), "resumed": True},
    }
    if due_tasks(snap):
        with flight_guard(ctx.observer):
            drive(graph, None, config, ctx)
    return finish(cfg, ctx, graph, run, t0, resumed=True, forked_from=manifest.get("forked_from"))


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
    check_config_unchanged(run, cfg, allow=False)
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
    want = binding_of(new_cfg, new_id, prior.content_hash)
    with writer(cfg, new_id, progress) as (saver, store):
        if stored_binding(store, saver, want) is not None:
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
        meta = {
            **dict(src.metadata),
            **run_meta(new_cfg, ctx, new_id, provenance),
            "source": "fork",
        }
        try:
            saver.put(
                thread_config(new_id), src.checkpoint, meta, src.checkpoint["channel_versions"]
            )
        except BaseException:
            discard_unstarted(new, saver, store)
            raise
        new.trace(
            "fork", source_run=run_id, checkpoint_id=checkpoint_id, overrides=list(overrides or [])
        )
        graph = compile_graph(saver)
        ctx.say(
            f"fork     {run_id}@{checkpoint_id} -> {new_id} "
            f"({', '.join(overrides or []) or 'no overrides'})"
        )
        config = {**thread_config(new_id), "metadata": run_meta(new_cfg, ctx, new_id, provenance)}
        with flight_guard(ctx.observer):
            drive(graph, None, config, ctx)
        return finish(new_cfg, ctx, graph, new, t0, resumed=False, forked_from=provenance)
