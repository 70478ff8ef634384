"""Graph shape (Algorithm 1), retention order and concept cap, and the Studio entry point."""

from __future__ import annotations

import importlib.util
import json

from worlds_flow.nodes.retain import concept_union, ordered_plans

from tests.flow.support import FAST_MISSION as MISSION
from worlds_flow.graph import build_graph, reasoner_seed
from worlds_flow.paths import REPO_ROOT
from worlds_flow.records import Interpretation, ReasonerRecord, Request
from worlds_flow.state import PlanEntry


def _entry(i: int, finished: int, concepts: tuple[str, ...] = (), valid: bool = True):
    rid = f"r{i}"
    reqs = (Request(request_id=f"{rid}:q0", reasoner_id=rid, object_id="osm:way/1",
                    question="?"),) if valid else ()
    rec = ReasonerRecord(reasoner_id=rid, seed=i, interpretation=Interpretation(
        target="x", concepts=concepts), requests=reqs)
    return PlanEntry(reasoner_id=rid, index=i, seed=i, finished_ns=finished, record=rec)


def test_graph_reads_like_algorithm_1() -> None:
    g = build_graph().compile().get_graph()
    edges = {(e.source, e.target) for e in g.edges}
    for e in [("__start__", "reason"), ("reason", "retain"), ("retain", "tour"),
              ("retain", "finalize"), ("tour", "observe"), ("observe", "examine"),
              ("examine", "update"), ("update", "observe"), ("update", "judge"),
              ("judge", "tour"), ("judge", "finalize"), ("finalize", "__end__")]:
        assert e in edges, e


def test_retention_order_and_concept_cap() -> None:
    plans = [_entry(0, 30, ("red car",)), _entry(1, 10, ("Red  Car", "suv"), valid=False),
             _entry(2, 20, tuple(f"c{k}" for k in range(40)))]
    assert [p.reasoner_id for p in ordered_plans(plans, "completion")] == ["r1", "r2", "r0"]
    assert [p.reasoner_id for p in ordered_plans(plans, "deterministic")] == ["r0", "r1", "r2"]
    # First M *valid* plans: r1 finished first but asked nothing.
    valid = [p.reasoner_id for p in ordered_plans(plans, "completion") if p.valid][:1]
    assert valid == ["r2"]
    cs = concept_union(plans, 32)
    assert len(cs) == 32 and cs[0] == "red car" and cs.count("red car") == 1
    assert len({reasoner_seed(0, i) for i in range(8)}) == 8  # seeds differ per Reasoner


def test_langgraph_json_points_at_a_graph_factory(monkeypatch) -> None:
    spec = json.loads((REPO_ROOT / "langgraph.json").read_text())
    module, name = spec["graphs"]["worlds"].split(":")
    graph = getattr(importlib.import_module(module), name)()
    assert set(graph.get_graph().nodes) >= {"reason", "retain", "tour", "judge", "finalize"}
    # A run started the way Studio starts one: empty input, services from $WORLDS_MISSION.
    monkeypatch.setenv("WORLDS_MISSION", str(MISSION))
    from worlds_flow.studio import studio_context

    studio_context.cache_clear()
    out = graph.invoke({"seed": 0}, {"recursion_limit": 200})
    studio_context.cache_clear()
    assert out["result"].status in ("committed", "no_commitment")
    assert len(out["plans"]) == 5


def test_compiled_once_per_process_with_each_callers_checkpointer(monkeypatch) -> None:
    """A benchmark worker asks for the graph twice per episode: it is compiled once, and each
    copy carries the checkpointer it was asked with."""
    from langgraph.checkpoint.memory import InMemorySaver

    from worlds_flow import graph

    builds = []
    real = graph.build_graph
    monkeypatch.setattr(graph, "build_graph", lambda *a, **k: builds.append(1) or real(*a, **k))
    monkeypatch.setattr(graph, "_COMPILED", [])
    s1, s2 = InMemorySaver(), InMemorySaver()
    g1, g2, g0 = graph.compile_graph(s1), graph.compile_graph(s2), graph.compile_graph()
    assert len(builds) == 1
    assert g1.checkpointer is s1 and g2.checkpointer is s2 and g0.checkpointer is None
    assert g1.get_graph().to_json() == g2.get_graph().to_json()
