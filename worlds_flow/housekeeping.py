"""Housekeeping of the runs folder: `worlds runs prune` and `worlds runs unlock`.

A run is a folder under ``runs/`` plus a checkpoint thread (and its binding row) in the database
its config names; pruning removes all three, so a pruned id can be used again. A run whose writer
lock is held by a live process is never pruned.
"""

from __future__ import annotations

import re
import shutil
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from worlds_flow.checkpoint import open_run_store, open_saver
from worlds_flow.config import CheckpointConfig
from worlds_flow.errors import ConfigError, WorldsError
from worlds_flow.runfolder import RunFolder, check_run_id, list_run_folders
from worlds_flow.runstore import LockHolder, pid_alive

_UNITS = {"s": 1, "m": 60, "h": 3600, "d": 86400, "w": 7 * 86400}


def parse_age(text: str) -> float:
    """``90s``, ``30m``, ``12h``, ``7d``, ``2w`` -> seconds."""
    m = re.fullmatch(r"\s*(\d+(?:\.\d+)?)\s*([smhdw])\s*", text or "")
    if not m:
        raise ConfigError(
            f"age {text!r} is not a number with a unit",
            where="--older-than",
            fix="write e.g. 90s, 30m, 12h, 7d or 2w",
        )
    return float(m[1]) * _UNITS[m[2]]


def _checkpoint_cfg(run: RunFolder) -> CheckpointConfig:
    from worlds_flow.config import load_config

    try:
        return load_config(run.config_path, check_map=False).checkpoint
    except WorldsError:
        return CheckpointConfig()


def _dir_bytes(p: Path) -> int:
    return sum(f.stat().st_size for f in p.rglob("*") if f.is_file())


@dataclass
class PruneReport:
    removed: list[str] = field(default_factory=list)
    kept: list[str] = field(default_factory=list)
    busy: list[str] = field(default_factory=list)
    freed_bytes: int = 0
    dry_run: bool = False

    def as_dict(self) -> dict[str, Any]:
        return {
            "removed": self.removed,
            "kept": len(self.kept),
            "busy": self.busy,
            "freed_bytes": self.freed_bytes,
            "dry_run": self.dry_run,
        }


def _age_ref(run: RunFolder) -> float:
    try:
        m = run.manifest()
        t = m.get("finished") or m.get("resumed") or m.get("created")
        if isinstance(t, int | float):
            return float(t)
    except WorldsError:
        pass
    return run.root.stat().st_mtime


def prune_runs(
    *, older_than_s: float | None = None, keep: int | None = None, dry_run: bool = False
) -> PruneReport:
    """Remove runs last touched more than ``older_than_s`` ago, except the newest ``keep``
    (either rule alone works too); a run being written stays."""
    if older_than_s is None and keep is None:
        raise ConfigError(
            "nothing to prune by",
            where="worlds runs prune",
            fix="give --older-than (e.g. 7d) and/or --keep N",
        )
    if keep is not None and keep < 0:
        raise ConfigError(f"--keep must be >= 0, got {keep}", where="--keep", fix="e.g. --keep 20")
    runs = sorted(list_run_folders(), key=_age_ref, reverse=True)  # newest first
    now = time.time()
    rep = PruneReport(dry_run=dry_run)
    for i, run in enumerate(runs):
        protected = keep is not None and i < keep  # the newest `keep` always stay
        recent = older_than_s is not None and now - _age_ref(run) <= older_than_s
        prune = not protected and not recent
        if not prune:
            rep.kept.append(run.run_id)
            continue
        ck = _checkpoint_cfg(run)
        with open_run_store(ck) as store:
            h = store.holder(run.run_id)
            if h is not None and _live(h):
                rep.busy.append(run.run_id)
                continue
            size = _dir_bytes(run.root)
            if not dry_run:
                with open_saver(ck) as saver:
                    saver.delete_thread(run.run_id)
                store.unbind(run.run_id)
                store.force_unlock(run.run_id)
                shutil.rmtree(run.root)
        rep.removed.append(run.run_id)
        rep.freed_bytes += size
    return rep


def _live(h: LockHolder) -> bool:
    import socket

    return h.host != socket.gethostname() or pid_alive(h.pid, h.started_at)


def unlock_run(run_id: str) -> LockHolder | None:
    """Remove the writer lock of ``run_id`` (after a crash on another host); the old holder."""
    run = RunFolder(check_run_id(run_id))
    ck = _checkpoint_cfg(run) if run.exists() else CheckpointConfig()
    with open_run_store(ck) as store:
        return store.force_unlock(run_id)
