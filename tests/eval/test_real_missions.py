"""The real-map mission suite: its facts verified on the map (the Helsinki missions run on the
embedded demo map, so this needs no ../shared), the checker's own failure modes, and the
object-level bench metrics (identity, candidate recall)."""

from __future__ import annotations

import pytest

from worlds_flow.eval.episodes import load_episode_set
from worlds_flow.eval.mission_check import check_episode, check_episode_set
from worlds_flow.eval.outcome import ArmOutcome
from worlds_flow.eval.report import render_markdown, summarise
from worlds_flow.paths import REPO_ROOT, resolve_map
from worlds_flow.records import Pose
from worlds_flow.sws.osm import load_prior
from worlds_flow.sws.state import StructuredWorldState

SUITE = REPO_ROOT / "configs" / "bench" / "episodes" / "real-maps-v1.json"


@pytest.fixture(scope="module")
def helsinki():
    es = load_episode_set(SUITE)
    eps = [e for e in es.episodes if e.map == "helsinki_centre"]
    return eps, StructuredWorldState(load_prior(resolve_map("helsinki_centre")))


def test_suite_shape() -> None:
    es = load_episode_set(SUITE)
    assert len(es.episodes) >= 40
    assert len({e.map for e in es.episodes}) >= 3 and "london_city" not in {e.map for e in
                                                                              es.episodes}
    assert {e.meta["difficulty"] for e in es.episodes} == {"easy", "medium", "hard"}
    for e in es.episodes:
        assert e.target_id and e.meta.get("facts") and e.start.z == 50.0
        assert not any(w in e.instruction.lower() for w in ("red", "blue", "grey", "gray",
                                                            "white", "brown", "green"))


def test_helsinki_missions_state_true_and_unique_facts(helsinki) -> None:
    eps, sws = helsinki
    assert len(eps) >= 10
    bad = [(r.episode_id, r.problems) for r in (check_episode(e, sws) for e in eps) if not r.ok]
    assert not bad


def test_checker_finds_a_false_fact_and_a_look_alike(helsinki) -> None:
    eps, sws = helsinki
    ep = next(e for e in eps if any(f["kind"] == "levels" for f in e.meta["facts"]))
    facts = [dict(f, value=f["value"] + 7) if f["kind"] == "levels" else f
             for f in ep.meta["facts"]]
    r = check_episode(ep.model_copy(update={"meta": {**ep.meta, "facts": facts}}), sws)
    assert not r.ok and any("the target fails" in p for p in r.problems)
    loose = [f for f in ep.meta["facts"] if f["kind"] == "class"]  # "a building": not unique
    r = check_episode(ep.model_copy(update={"meta": {**ep.meta, "facts": loose}}), sws)
    assert not r.ok and any("not unique" in p for p in r.problems)
    near = ep.model_copy(update={"start": Pose(x=ep.target_xy[0] + 10, y=ep.target_xy[1], z=50)})
    assert any("start is" in p for p in check_episode(near, sws).problems)
    assert len(check_episode_set(eps[:2])) == 2


def test_checker_rejects_a_target_xy_off_the_scoring_point(helsinki, tmp_path, capsys) -> None:
    """Success is measured at target_xy: a recorded point more than a metre from the target's
    scoring point is a BAD mission (what, where, the point to write), and the CLI fails."""
    from worlds_flow.cli import main
    from worlds_flow.eval.episodes import EpisodeSet, save_episode_set
    from worlds_flow.geo import commitment_point

    eps, sws = helsinki
    ep = eps[0]
    sx, sy = commitment_point(sws.get(ep.target_id).footprint)
    assert check_episode(ep.model_copy(update={"target_xy": (sx, sy)}), sws).ok
    off = ep.model_copy(update={"target_xy": (sx + 6.0, sy)})
    r = check_episode(off, sws)
    assert not r.ok and any(f"is 6.0 m from the scoring point of {ep.target_id}" in p
                            and f"[{sx:.2f}, {sy:.2f}]" in p for p in r.problems)
    f = save_episode_set(EpisodeSet(name="off", episodes=(off,)), tmp_path / "off.json")
    assert main(["bench", "check-missions", str(f)]) != 0
    out = capsys.readouterr()
    assert f"BAD {ep.episode_id}: target_xy" in out.out and "target_xy" in out.err


def test_identity_and_candidate_recall() -> None:
    out = ArmOutcome(run_id="r", start=Pose(x=0, y=0, z=50), committed=True, target_id="osm:a",
                     target_xy=(1.0, 1.0), via="judge", candidate_ids=("osm:b", "osm:a"))
    assert out.identity("osm:a") and not out.identity("osm:b") and out.identity(None) is None
    assert out.candidate_recall("osm:a") and not out.candidate_recall("osm:c")
    rows = [{"episode_id": f"e{i}", "arm": "control", "status": "done", "scores": {},
             "identity": ident, "candidate_recall": rec}
            for i, (ident, rec) in enumerate([(True, True), (False, True), (None, None)])]
    s = summarise(rows, budgets=(200,))
    assert s["main"]["control"]["identity"] == pytest.approx(50.0)
    assert s["main"]["control"]["candidate_recall"] == pytest.approx(100.0)
    assert "| identity | cand. recall |" in render_markdown(s)
