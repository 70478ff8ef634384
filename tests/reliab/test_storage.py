"""Storage faults (issue 12 items 5, 8, 9): a corrupt or truncated checkpoint DB, a corrupt
run.json, a read-only runs folder, a full disk at the first image, an edited config.yaml on
resume, a fork after the map changed, `worlds runs prune`. Each is a clear error (exit 2) or works
as asked, and loses no data. Before the fixes these were tracebacks, a silent resume under an
edited config, a fork on another map, and `worlds runs` failing for every run because of one bad
file."""

from __future__ import annotations

import json
import os
import shutil
import signal
import sqlite3
import subprocess
from pathlib import Path

import pytest

from tests.reliab.support import FAST, assert_what_where_fix, console_script, worlds
from worlds_flow.context import KILL_AT_STOP_ENV


@pytest.fixture(scope="module")
def finished(tmp_path_factory: pytest.TempPathFactory, shared_cache: Path) -> Path:
    """A runs folder holding one finished run `done` (its checkpoints in runs/)."""
    base = tmp_path_factory.mktemp("storage")
    runs = base / "runs"
    r = worlds("run", FAST, "--run-id", "done", "-q", "--set",
               "agents.base_url=http://user:s3cret@127.0.0.1:9/v1",
               env={"WORLDS_RUNS": str(runs), "WORLDS_CACHE": str(shared_cache)})
    assert r.rc == 0, str(r)
    return runs


def _copy(runs: Path, tmp: Path) -> Path:
    dst = tmp / "runs"
    shutil.copytree(runs, dst)
    return dst


def test_credentials_never_reach_the_run_folder_or_the_db(finished: Path) -> None:
    assert "s3cret" not in (finished / "done" / "config.yaml").read_text()
    assert "user@127.0.0.1:9" in (finished / "done" / "config.yaml").read_text()
    assert b"s3cret" not in (finished / "checkpoints.sqlite").read_bytes()
    wal = finished / "checkpoints.sqlite-wal"
    assert not wal.exists() or b"s3cret" not in wal.read_bytes()


def test_corrupt_and_truncated_checkpoint_db(finished: Path, tmp_path: Path) -> None:
    runs = _copy(finished, tmp_path)
    db = runs / "checkpoints.sqlite"
    with sqlite3.connect(db) as c:  # fold the WAL in, so truncating cuts real pages
        c.execute("PRAGMA wal_checkpoint(TRUNCATE)")
    data = db.read_bytes()
    db.write_bytes(data[: len(data) // 3])
    r = worlds("inspect", "done", env={"WORLDS_RUNS": str(runs)})
    assert_what_where_fix(r, "checkpoint", str(db))
    db.write_bytes(b"this is not a database" * 100)
    for args in (["inspect", "done"], ["run", str(FAST), "--run-id", "new"]):
        r = worlds(*args, env={"WORLDS_RUNS": str(runs)})
        assert_what_where_fix(r, "corrupt or not a SQLite file", "mv ")
    r = worlds("runs", env={"WORLDS_RUNS": str(runs)})  # the folders still list
    assert r.rc == 0 and "done" in r.out, str(r)


def test_one_corrupt_run_json_is_listed_as_broken(finished: Path, tmp_path: Path) -> None:
    runs = _copy(finished, tmp_path)
    shutil.copytree(runs / "done", runs / "bad")
    (runs / "bad" / "run.json").write_text('{"run_id": "bad", "crea')
    r = worlds("runs", env={"WORLDS_RUNS": str(runs)})
    assert r.rc == 0, str(r)
    lines = {ln.split()[0]: ln for ln in r.out.splitlines()}
    assert "broken" in lines["bad"] and "run.json is not valid JSON" in lines["bad"]
    assert "finished" in lines["done"]
    r = worlds("inspect", "bad", env={"WORLDS_RUNS": str(runs)})
    assert_what_where_fix(r, "run.json is not valid JSON")


def test_inspect_needs_no_map_and_eval_score_says_why_it_does(finished: Path, tmp_path: Path):
    runs = _copy(finished, tmp_path)
    cfg = runs / "done" / "config.yaml"
    cfg.write_text(cfg.read_text().replace("map: demo", f"map: {tmp_path / 'gone.osm.pbf'}"))
    doc = (runs / "done" / "run.json").read_text()
    (runs / "done" / "run.json").write_text(doc.replace('"config_sha256"', '"_sha"'))
    r = worlds("inspect", "done", env={"WORLDS_RUNS": str(runs)})
    assert r.rc == 0 and "result: committed" in r.out, str(r)
    r = worlds("eval", "score", "done", env={"WORLDS_RUNS": str(runs)})
    assert_what_where_fix(r, "is gone", "restore the map file")


def _ro_prefix(folder: Path) -> list[str]:
    """Run the command with ``folder`` read-only: chmod for a normal user; as root (which chmod
    does not stop) a read-only bind mount in a private mount namespace."""
    if os.geteuid() != 0:
        return []
    if shutil.which("unshare") is None:
        pytest.skip("running as root without unshare(1): cannot make a folder read-only")
    return ["unshare", "-m", "sh", "-c",
            'mount --bind "$0" "$0" && mount -o remount,bind,ro "$0" "$0" && exec "$@"',
            str(folder)]


def test_read_only_runs_folder(finished: Path, tmp_path: Path) -> None:
    runs = _copy(finished, tmp_path)
    prefix = _ro_prefix(runs)
    if not prefix:
        for p in [runs, *runs.rglob("*")]:
            p.chmod(p.stat().st_mode & ~0o222)
    env = {"WORLDS_RUNS": str(runs)}
    try:
        r = worlds("inspect", "done", env=env, prefix=prefix)
        if prefix and r.rc != 0 and "mount" in r.err and "Traceback" not in r.text:
            pytest.skip(f"no read-only bind mount here: {r.err.strip()[:200]}")
        assert r.rc == 0 and "result: committed" in r.out, str(r)
        r = worlds("runs", env=env, prefix=prefix)
        assert r.rc == 0 and "done" in r.out, str(r)
        r = worlds("run", FAST, "--run-id", "new", env=env, prefix=prefix)
        assert_what_where_fix(r, "read")
    finally:
        if not prefix:
            for p in [runs, *runs.rglob("*")]:
                p.chmod(p.stat().st_mode | 0o200)


FULL_DISK = r"""
set -u
runs="$0"
mount -t tmpfs -o size=160k tmpfs "$runs" || { echo "NO-TMPFS"; exit 0; }
"$@" run "$MISSION" --run-id full -q --set "checkpoint.path=$CKPT"; echo "RC1=$?"
ls -a "$runs/full/images" 2>/dev/null | sed 's/^/IMG /'
grep -o '"status": "[a-z]*"' "$runs/full/run.json" | sed 's/^/MANIFEST /'
mount -o remount,size=64m "$runs"
"$@" resume full; echo "RC2=$?"
"""


def test_full_disk_at_the_first_image_then_resume(tmp_path: Path, shared_cache: Path) -> None:
    if os.geteuid() != 0 or shutil.which("unshare") is None:
        pytest.skip("a tiny tmpfs needs root and unshare(1) (mount namespace); not available")
    runs = tmp_path / "runs"
    runs.mkdir()
    # The DB elsewhere: the tiny disk holds the run folder, whose first image does not fit.
    env = {"WORLDS_RUNS": str(runs), "MISSION": str(FAST), "WORLDS_CACHE": str(shared_cache),
           "CKPT": str(tmp_path / "ck.sqlite")}
    cmd = ["unshare", "-m", "sh", "-c", FULL_DISK, str(runs), console_script()]
    p = subprocess.run(cmd, env={**os.environ, **env}, capture_output=True, text=True,
                       timeout=300)
    out = p.stdout + p.stderr
    if "NO-TMPFS" in out:
        pytest.skip("tmpfs cannot be mounted here")
    assert "RC1=2" in out, out[-3000:]
    assert "No space left on device" in out and "fix: " in out, out[-3000:]
    assert "Traceback" not in out, out[-3000:]
    imgs = [ln.split()[1] for ln in out.splitlines() if ln.startswith("IMG ")]
    assert not [i for i in imgs if i.endswith(".png") or i.endswith(".tmp")], imgs
    assert "MANIFEST \"status\": \"running\"" in out  # interrupted, resumable
    assert "RC2=0" in out and "decision: commit" in out, out[-3000:]


def test_edited_config_on_resume_is_refused_or_recorded(tmp_path: Path) -> None:
    runs = tmp_path / "runs"
    env = {"WORLDS_RUNS": str(runs)}
    killed = worlds("run", FAST, "--run-id", "ed", env={**env, KILL_AT_STOP_ENV: "0"})
    assert killed.rc == -signal.SIGKILL, str(killed)
    cfg = runs / "ed" / "config.yaml"
    cfg.write_text(cfg.read_text().replace("wall_s: 30.0", "wall_s: 31.0"))
    r = worlds("resume", "ed", env=env)
    assert_what_where_fix(r, "was edited", "--allow-config-change")
    r = worlds("resume", "ed", "--allow-config-change", "--json", env=env)
    assert r.rc == 0 and "took over the stale lock" not in r.err, str(r)
    m = json.loads((runs / "ed" / "run.json").read_text())
    assert m["config_changes"] and m["config_changes"][0]["to"] == m["config_hash"]
    assert json.loads(r.out)["status"] == "committed"


def test_fork_after_the_map_changed_is_refused(finished: Path, tmp_path: Path) -> None:
    runs = _copy(finished, tmp_path)
    with sqlite3.connect(runs / "checkpoints.sqlite") as c:
        (ck,) = c.execute("SELECT checkpoint_id FROM checkpoints WHERE thread_id='done'"
                          " ORDER BY checkpoint_id LIMIT 1 OFFSET 2").fetchone()
    run_json = runs / "done" / "run.json"
    run_json.write_text(run_json.read_text().replace('"prior_hash": "', '"prior_hash": "0ld'))
    r = worlds("fork", "done", "--checkpoint", ck, "--set", "flow.seed=1",
               env={"WORLDS_RUNS": str(runs)})
    assert_what_where_fix(r, "the map changed", "restore the map file")
    assert [p.name for p in runs.iterdir() if p.is_dir()] == ["done"]


def test_prune_removes_folder_thread_and_binding(finished: Path, tmp_path: Path) -> None:
    runs = _copy(finished, tmp_path)
    env = {"WORLDS_RUNS": str(runs)}
    r = worlds("runs", "prune", "--keep", "0", "--dry-run", env=env)
    assert r.rc == 0 and "would remove done" in r.out, str(r)
    assert (runs / "done").is_dir()
    r = worlds("runs", "prune", "--older-than", "1000d", env=env)
    assert r.rc == 0 and "removed 0 run(s)" in r.out, str(r)
    r = worlds("runs", "prune", "--keep", "0", env=env)
    assert r.rc == 0 and "removed done" in r.out, str(r)
    assert not (runs / "done").exists()
    with sqlite3.connect(runs / "checkpoints.sqlite") as c:
        for table in ("checkpoints", "writes", "worlds_run_bindings"):
            n = c.execute(f"SELECT COUNT(*) FROM {table} WHERE thread_id='done'").fetchone()[0]
            assert n == 0, table
