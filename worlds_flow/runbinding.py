"""A run id's identity and its one writer: new ids, loading a run's folder and config, the
binding of a thread to its mission, config and map in the checkpoint database, the writer lock,
and forgetting runs that never reached their first checkpoint.

Kept apart from `worlds_flow.runner` (run, resume, fork) because reading runs back
(`worlds_flow.runs`, `worlds_flow.regrade`) needs `load_run` and `thread_config` without the
machinery that drives the graph.
"""

from __future__ import annotations

import re
import secrets
import shutil
import time
import unicodedata
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

from worlds_flow.checkpoint import open_run_store, open_saver
from worlds_flow.config import MissionConfig, load_config
from worlds_flow.errors import ConfigError
from worlds_flow.runfolder import RunFolder, list_run_folders
from worlds_flow.runstore import Binding, RunStore


def thread_config(run_id: str, checkpoint_id: str | None = None) -> dict[str, Any]:
    """The LangGraph config of a run's thread (the run id), at ``checkpoint_id`` when given."""
    c: dict[str, Any] = {"thread_id": run_id, "checkpoint_ns": ""}
    if checkpoint_id:
        c["checkpoint_id"] = checkpoint_id
    return {"configurable": c}


def due_tasks(snap: Any) -> tuple[str, ...]:
    """The tasks of a thread's next step, counting those whose writes are already saved.
    LangGraph saves each task's writes as the task ends and the step's checkpoint after the whole
    step; a process killed in between leaves every task of the step written but the step not
    taken, and ``StateSnapshot.next`` (tasks still without writes) is then empty although the run
    is not finished. Resuming applies the saved writes and goes on."""
    return tuple(t.name for t in snap.tasks)


def new_run_id(cfg: MissionConfig) -> str:
    """``<mission slug>-<UTC time>-<4 hex>``: the mission name folded to ASCII letters, digits and
    '-' (a natural name with spaces or accents still makes a valid id)."""
    ascii_name = unicodedata.normalize("NFKD", cfg.mission.name).encode("ascii", "ignore").decode()
    slug = re.sub(r"[^A-Za-z0-9._-]+", "-", ascii_name).strip("-._")[:64] or "run"
    return f"{slug}-{time.strftime('%Y%m%d-%H%M%S', time.gmtime())}-{secrets.token_hex(2)}"


def binding_of(cfg: MissionConfig, run_id: str, prior_hash: str) -> Binding:
    """What ``run_id``'s thread is bound to when ``cfg`` runs it on the map of ``prior_hash``."""
    return Binding(
        thread_id=run_id,
        config_hash=cfg.config_hash(),
        prior_hash=prior_hash,
        mission=cfg.mission.name,
    )


def stored_binding(store: RunStore, saver: Any, want: Binding) -> Binding | None:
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
def writer(cfg: MissionConfig, run_id: str, progress=None) -> Iterator[tuple[Any, RunStore]]:
    """The checkpointer and run store, with this process holding the run's writer lock."""
    with (
        open_saver(cfg.checkpoint) as saver,  # an unreachable server fails before any run folder
        open_run_store(cfg.checkpoint) as store,
        store.lock(run_id, notify=progress),
    ):
        yield saver, store


def discard_unstarted(run: RunFolder, saver: Any, store: RunStore) -> None:
    """A run that failed before its first checkpoint leaves nothing behind (no orphan
    'interrupted' folder, no binding): there is nothing to resume."""
    if saver.get_tuple(thread_config(run.run_id)) is None:
        shutil.rmtree(run.root, ignore_errors=True)
        store.unbind(run.run_id)


def discard_killed_in_setup(run: RunFolder, saver: Any, store: RunStore) -> None:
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


def check_config_unchanged(run: RunFolder, cfg: MissionConfig, *, allow: bool) -> str | None:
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
