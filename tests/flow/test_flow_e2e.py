"""A demo mission end to end with the real services (OSM prior, synthetic scene and observer,
OpenCV segmenter, heuristic agents, OR-Tools tour, SqliteSaver): run folder, checkpoint metadata,
inspect, list, fork, ablations and L/M settings."""

from __future__ import annotations

import hashlib
import json
import sqlite3
from pathlib import Path

import pytest

from tests.flow.support import FAST_MISSION, MISSION, MISSIONS_DIR, Finished, skip_without_its_map
from worlds_flow.checkpoint import sqlite_path
from worlds_flow.cli import main
from worlds_flow.graph import compile_graph
from worlds_flow.runfolder import RunFolder
from worlds_flow.runner import fork, run_mission
from worlds_flow.runs import inspect_run, list_runs

NODES = ("reason", "retain", "tour", "observe", "examine", "update", "judge", "finalize")


def test_run_folder_holds_everything(in_runs: Finished) -> None:
    r = in_runs.result
    run = RunFolder(in_runs.run_id, in_runs.runs)
    assert r.status in ("committed", "no_commitment")
    assert r.wall_s < 60
    assert run.config_path.is_file() and not run.map_path.exists()  # drawn on request only
    stored = json.loads(run.result_path.read_text())
    assert stored["target_id"] == r.target_id and stored["scoring"]["target_object_id"]
    counts = run.node_counts()
    assert set(NODES) <= set(counts)
    assert counts["reason"] == 5 and counts["retain"] == 1 and counts["observe"] == r.stops
    # Every decision line names its inputs' ids.
    trace = run.read_trace()
    retain = next(e for e in trace if e["node"] == "retain")
    assert len(retain["retained"]) == 3 and retain["plans"] == ["r0", "r1", "r2", "r3", "r4"]
    judge = [e for e in trace if e["node"] == "judge"]
    assert all("ranking" in e and "verdicts" in e for e in judge)


def test_state_keeps_paths_and_hashes_not_images_or_the_prior(in_runs: Finished) -> None:
    info = inspect_run(in_runs.run_id)
    from worlds_flow.checkpoint import open_saver
    from worlds_flow.config import load_config

    cfg = load_config(MISSION)
    with open_saver(cfg.checkpoint) as saver:
        values = (
            compile_graph(saver).get_state({"configurable": {"thread_id": in_runs.run_id}}).values
        )
    for obs in values["observations"]:
        p = Path(obs.image_path)
        assert p.is_file() and p.parent.name == "images"
        assert hashlib.sha256(p.read_bytes()).hexdigest() == obs.sha256
    assert not any(hasattr(v, "shape") for v in values.values())  # no arrays in state
    assert values["prior_hash"] == info["metadata"]["prior_hash"]
    # The checkpoints are small: the prior map and images are not in them.
    assert info["checkpoint_stats"]["bytes"] < 2 * 1024 * 1024


def test_checkpoint_metadata_records_provenance(in_runs: Finished) -> None:
    md = inspect_run(in_runs.run_id)["metadata"]
    for key in (
        "config_hash",
        "seed",
        "scene_seed",
        "prior_hash",
        "model_ids",
        "prompt_hashes",
        "agents_backend",
        "run_id",
    ):
        assert key in md, key
    assert md["config_hash"] == in_runs.result.config_hash
    assert md["model_ids"]["reasoner"].startswith("heuristic")
    # ...and the SQLite file is the default one, with one thread per run id.
    db = sqlite3.connect(sqlite_path())
    threads = {t for (t,) in db.execute("SELECT DISTINCT thread_id FROM checkpoints")}
    assert in_runs.run_id in threads


def test_inspect_shows_stages_reasoners_tour_verdicts_decisions(in_runs: Finished) -> None:
    info = inspect_run(in_runs.run_id)
    assert [h["wrote"] for h in info["history"] if h["wrote"]][:3] == [
        ["reason"],
        ["retain"],
        ["tour"],
    ]
    assert all(h["checkpoint_id"] for h in info["history"])
    assert len(info["reasoners"]) == 5 and sum(r["retained"] for r in info["reasoners"]) == 3
    assert any(r["requests"] for r in info["reasoners"])
    assert info["tours"][0]["stops"]
    assert info["decisions"] and info["result"]["status"] == in_runs.result.status
    assert not info["next"]


def test_cli_inspect_runs_and_errors(in_runs: Finished, capsys: pytest.CaptureFixture) -> None:
    assert main(["inspect", in_runs.run_id, "--history"]) == 0
    out = capsys.readouterr().out
    assert "reasoner r0" in out and "tour pass 0" in out and "judge pass 0" in out
    assert main(["runs"]) == 0
    assert in_runs.run_id in capsys.readouterr().out
    assert main(["inspect", "no-such-run"]) == 2
    assert "no run 'no-such-run'" in capsys.readouterr().err
    assert main(["run", str(MISSION), "--set", "flow.reasoners.launched=x"]) == 2
    assert "flow.reasoners.launched: input should be a valid integer" in capsys.readouterr().err
    rows = {r["run_id"]: r for r in list_runs()}
    assert rows[in_runs.run_id]["status"] == "finished"


def test_fork_runs_on_from_a_past_checkpoint_as_a_new_branch(in_runs: Finished) -> None:
    info = inspect_run(in_runs.run_id)
    after_retain = next(h for h in info["history"] if h["wrote"] == ["retain"])
    n_hist = len(info["history"])
    r = fork(
        in_runs.run_id,
        after_retain["checkpoint_id"],
        ["agents.examiner=false"],
        new_run_id="forked",
    )
    assert r.forked_from["checkpoint_id"] == after_retain["checkpoint_id"]
    new = inspect_run("forked")
    assert new["metadata"]["forked_from"]["run_id"] == in_runs.run_id
    assert new["metadata"]["examiner_enabled"] is False
    counts = RunFolder("forked", in_runs.runs).node_counts()
    assert counts["reason"] == 0 and counts["retain"] == 0 and counts["tour"] == 1
    assert all(v["source"] == "geometric" for vs in new["verdicts_by_stop"].values() for v in vs)
    # The source run's history is untouched.
    assert len(inspect_run(in_runs.run_id)["history"]) == n_hist
    with pytest.raises(Exception, match="no checkpoint"):
        fork(in_runs.run_id, "not-a-checkpoint")
    with pytest.raises(Exception, match="cannot change the map"):
        # another map that exists everywhere (no ../shared needed): a small test fixture
        other = Path(__file__).parent.parent / "fixtures" / "small_world.osm"
        fork(in_runs.run_id, after_retain["checkpoint_id"], [f"mission.map={other}"])


def test_k_arm_and_completion_order(in_runs: Finished) -> None:
    r = run_mission(
        FAST_MISSION,
        "k2",
        overrides=[
            "flow.reasoners.launched=2",
            "flow.reasoners.retained=null",
            "flow.reasoners.order=completion",
        ],
    )
    assert r.retained == ("r0", "r1") or sorted(r.retained) == ["r0", "r1"]
    assert r.calls["reason"] == 2


@pytest.mark.parametrize("path", sorted(MISSIONS_DIR.glob("*.yaml")), ids=lambda p: p.stem)
def test_all_missions_are_valid_and_demo_scale(path: Path, in_runs: Finished) -> None:
    from worlds_flow.config import load_config
    from worlds_flow.services import prior_of, scene_of, start_pose, target_xy

    skip_without_its_map(path)
    cfg = load_config(path)
    prior = prior_of(cfg)
    s = start_pose(cfg, prior)
    t = target_xy(cfg, prior, scene_of(cfg, prior))  # the mission's own scene (and window)
    assert t is not None, path
    d = ((s.x - t[0]) ** 2 + (s.y - t[1]) ** 2) ** 0.5
    assert 150 <= d <= 500 and s.z == 50.0, (path, d)
