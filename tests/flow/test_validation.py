"""Node-level validation: an id an agent cites that the SWS does not hold is handed back as an
error and never stored; an invalid Judge decision goes down the fallback chain; no valid plan
aborts before flight. The agents are the real heuristic backend, wrapped to misbehave."""

from __future__ import annotations

import dataclasses
import json

from tests.flow.support import FAST_MISSION as MISSION
from worlds_flow.agents.base import make_agents
from worlds_flow.config import load_config
from worlds_flow.records import Candidate, JudgeDecision, ReasonerRecord, Request
from worlds_flow.runfolder import RunFolder
from worlds_flow.runner import run_mission
from worlds_flow.runs import inspect_run

BAD = "osm:way/27558599999"  # close to real ids, in no map


class CitesUnknownId:
    """The real Reasoner, plus one invented candidate and request; it can revise when told."""

    def __init__(self, real, *, revise: bool) -> None:
        self.real = real
        self.errors_received: list[str] = []
        if revise:
            self.revise = self._revise

    def plan(self, instruction, sws, *, reasoner_id, seed) -> ReasonerRecord:
        rec = self.real.plan(instruction, sws, reasoner_id=reasoner_id, seed=seed)
        return rec.model_copy(update={
            "candidates": (Candidate(object_id=BAD, score=9.0, justification="invented"),
                           *rec.candidates),
            "requests": (*rec.requests, Request(request_id=f"{reasoner_id}:bad",
                                                reasoner_id=reasoner_id, object_id=BAD,
                                                question="Is it there?")),
        })

    def _revise(self, record, errors, sws):
        self.errors_received += errors
        return record  # a stubborn agent: the node strips what is still unknown

    def update(self, record, verdicts, sws):
        return self.real.update(record, verdicts, sws)


def _state_json(run_id: str) -> str:
    """What inspect reads from the checkpointed state (not the trace-derived error lists)."""
    info = inspect_run(run_id, history=False)
    reasoners = [{k: v for k, v in r.items() if k != "errors"} for r in info["reasoners"]]
    return json.dumps([reasoners, *(info[k] for k in ("tours", "stops", "verdicts_by_stop",
                                                      "decisions", "result"))], default=str)


def _checkpoint_blobs() -> bytes:
    import sqlite3

    from worlds_flow.checkpoint import sqlite_path

    db = sqlite3.connect(sqlite_path())
    rows = db.execute("SELECT checkpoint FROM checkpoints").fetchall()
    rows += db.execute("SELECT value FROM writes").fetchall()
    return b"".join(bytes(r[0]) for r in rows if r[0] is not None)


def _small(overrides=()) -> list[str]:
    return ["flow.reasoners.launched=1", "flow.reasoners.retained=1", *overrides]


def test_unknown_id_is_handed_back_and_never_stored() -> None:
    cfg = load_config(MISSION, _small())
    backend = make_agents(cfg.agents)
    liar = CitesUnknownId(backend.reasoner, revise=True)
    r = run_mission(cfg, "liar", agents=dataclasses.replace(backend, reasoner=liar))
    assert r.status in ("committed", "no_commitment")
    assert r.target_id != BAD
    # The error went back to the Reasoner, naming the id and close matches.
    assert liar.errors_received and all(BAD in e for e in liar.errors_received)
    assert any("did you mean" in e for e in liar.errors_received)
    # ...it is in the trace (the audit log), and nowhere in the checkpointed state.
    trace = [e for e in RunFolder("liar").read_trace() if e["node"] == "reason"]
    assert all(any(BAD in m for m in e["errors"]) for e in trace)
    assert BAD not in _state_json("liar")
    assert BAD.encode() not in _checkpoint_blobs()
    info = inspect_run("liar", history=False)
    assert all(any(BAD in m for m in rr["errors"]) for rr in info["reasoners"])


def test_unknown_id_without_revise_is_stripped() -> None:
    cfg = load_config(MISSION, _small())
    backend = make_agents(cfg.agents)
    r = run_mission(cfg, "liar2", agents=dataclasses.replace(
        backend, reasoner=CitesUnknownId(backend.reasoner, revise=False)))
    assert r.target_id != BAD
    assert BAD.encode() not in _checkpoint_blobs()


class BadJudge:
    """Commits to an unknown id unless asked to decide under tighter constraints."""

    def __init__(self, real) -> None:
        self.real = real
        self.tight_calls = 0

    def decide(self, *, tighter=False, **kw) -> JudgeDecision:
        if tighter:
            self.tight_calls += 1
            return self.real.decide(tighter=True, **kw)
        return JudgeDecision(pass_index=kw["pass_index"], action="commit", target_id=BAD)


def test_invalid_judge_decision_goes_down_the_fallback_chain() -> None:
    cfg = load_config(MISSION, _small())
    backend = make_agents(cfg.agents)
    judge = BadJudge(backend.judge)
    r = run_mission(cfg, "badjudge", agents=dataclasses.replace(backend, judge=judge))
    assert judge.tight_calls == 1
    assert r.via in ("judge_tight", "agreement", "prior_rank") and r.target_id != BAD
    assert r.status == "committed" and r.target_xy is not None
    fin = [e for e in RunFolder("badjudge").read_trace() if e["node"] == "finalize"][0]
    assert fin["fallback_chain"][0] == "judge: no valid target"
    assert BAD.encode() not in _checkpoint_blobs()


class NoRequests:
    def __init__(self, real) -> None:
        self.real = real

    def plan(self, instruction, sws, *, reasoner_id, seed):
        return self.real.plan(instruction, sws, reasoner_id=reasoner_id, seed=seed).model_copy(
            update={"requests": ()})

    def update(self, record, verdicts, sws):
        return record


def test_no_valid_plan_aborts_before_flight() -> None:
    cfg = load_config(MISSION, _small())
    backend = make_agents(cfg.agents)
    r = run_mission(cfg, "abort", agents=dataclasses.replace(backend,
                                                             reasoner=NoRequests(backend.reasoner)))
    assert r.status == "aborted" and r.target_id is None and r.stops == 0
    assert "observe" not in r.calls and "tour" not in r.calls and "judge" not in r.calls
