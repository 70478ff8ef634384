"""Report numbers from hand-made results rows: main table, paired counts, budgets, K table."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from worlds_flow.eval.executor import ExecPose, execute
from worlds_flow.eval.metrics import score
from worlds_flow.eval.outcome import ArmOutcome, score_outcome
from worlds_flow.eval.report import read_results, render_markdown, summarise, write_report
from worlds_flow.records import Pose, Stop, View


def _sc(success: bool, budget: int = 200) -> dict:
    # A real scored trajectory: committed 100 m east, target at 100 (success) or 300 (failure).
    t = execute(ExecPose(0, 0, 50), [], commitment_xy=(100.0, 0.0), budget=budget)
    return score(t, (100.0, 0.0) if success else (300.0, 0.0)).model_dump(mode="json")


def _row(ep: str, arm: str, s200: bool, s100: bool | None = None, **kw) -> dict:
    s100 = s200 if s100 is None else s100
    return {
        "episode_id": ep,
        "arm": arm,
        "status": "done",
        "target_kind": "building",
        "scores": {"200": _sc(s200), "100": _sc(s100, 100)},
        "committed": True,
        "requested_objects": kw.get("req", 2),
        "initial_stops": kw.get("stops", 1),
        "coverage": kw.get("cov", False),
        "requests": kw.get("requests", 10),
        "sensing_leg_errors": [[1.0, 0.5]],
    }


def test_paired_counts_and_tables(tmp_path: Path) -> None:
    ctrl = [True, True, False, False, True]
    noex = [True, False, True, False, False]
    rows = [_row(f"e{i}", "control", c) for i, c in enumerate(ctrl)]
    rows += [_row(f"e{i}", "no_examiner", x, s100=False) for i, x in enumerate(noex)]
    rows += [_row("e0", "k1", True, req=2, cov=False), _row("e1", "k1", False, req=4, cov=True)]
    rows.append({"episode_id": "e9", "arm": "control", "status": "error", "error": "boom"})
    s = summarise(rows)
    assert s["main"]["control"]["n"] == 5 and s["main"]["control"]["sr"] == pytest.approx(60.0)
    p = s["paired_vs_control"]["no_examiner"]
    assert (p["only_control"], p["only_arm"], p["both"], p["neither"]) == (2, 1, 1, 1)
    assert p["sr_diff_pts"] == pytest.approx(20.0)
    assert s["main"]["no_examiner"]["by_budget"]["100"]["sr"] == 0.0
    assert s["main"]["k1"]["requested_objects"] == pytest.approx(3.0)
    assert s["main"]["k1"]["coverage"] == pytest.approx(50.0)
    assert s["n_errors"] == 1
    md = render_markdown(s)
    assert "| control | 5 | 60.0 |" in md and "finish / enter" in md
    assert "Paired counts" in md and "SR@100" in md
    res = tmp_path / "results.jsonl"
    res.write_text("\n".join(json.dumps(r) for r in rows) + '\n{"cut": ')
    assert len(read_results(res)) == len(rows)  # the cut line is ignored
    out = write_report(res, tmp_path / "rep")
    assert {Path(x).name for x in out["plots"]} == {
        "sr_by_arm.png",
        "k_sweep.png",
        "success_vs_compute.png",
    }
    assert (tmp_path / "rep" / "report.md").is_file()


def test_last_row_per_task_wins(tmp_path: Path) -> None:
    res = tmp_path / "r.jsonl"
    first = {"episode_id": "e0", "arm": "control", "status": "error"}
    res.write_text(json.dumps(first) + "\n" + json.dumps(_row("e0", "control", True)) + "\n")
    rows = read_results(res)
    assert len(rows) == 1 and rows[0]["status"] == "done"


def _outcome(via: str, committed: bool = True) -> ArmOutcome:
    stop = Stop(index=0, view=View(view_id="p0s0", x=50.0, y=0.0, alt=50.0))
    return ArmOutcome(
        run_id="r",
        start=Pose(x=0, y=0, z=50),
        stops=(stop,),
        committed=committed,
        target_id="osm:way/1",
        target_xy=(150.0, 0.0),
        via=via,
        candidate_xys=((140.0, 5.0),),
    )


def test_commitment_leg_only_for_judge_commitments() -> None:
    judged, _ = score_outcome(_outcome("judge"), (150.0, 0.0), (200,))
    assert judged["200"].success and judged["200"].final_xy == pytest.approx((150.0, 0.0))
    fallback, legs = score_outcome(_outcome("prior_rank"), (150.0, 0.0), (200,))
    # A later fallback selection leaves the scored pose where motion ended (the last stop).
    assert not fallback["200"].success and fallback["200"].final_xy == pytest.approx((50.0, 0.0))
    assert legs == [(pytest.approx(0.0), pytest.approx(0.0))]
    assert _outcome("judge").coverage((150.0, 0.0)) and not _outcome("judge").coverage((0.0, 0.0))
