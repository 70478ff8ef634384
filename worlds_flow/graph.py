"""The WORLDS flow as a LangGraph state machine; it reads like Algorithm 1 of the paper.

    START ─▶ reason ×L (Send: Interpret → Ground → Ask, seeds differ)
          ─▶ retain (first M valid plans; freeze the concept union ≤ 32) ─┬─ none valid ─▶ finalize
          ─▶ tour (cover + open path; on an extension: centroid stops)     │
          ─▶ for each stop: observe (perception writes runtime nodes)
                            ─▶ examine (Examiner + geometric checks) ─▶ update (Reasoners)
          ─▶ judge ─┬─ extend (≤ 2) ─▶ tour
                    └─ commit / none ─▶ finalize (validate target, fallback chain) ─▶ END

Nodes live in ``worlds_flow.nodes`` (one module per stage); services come from the runtime context
(`worlds_flow.context.FlowContext`), never from the state.
"""

from __future__ import annotations

import functools
from collections.abc import Callable
from typing import Any

from langgraph.graph import END, START, StateGraph
from langgraph.runtime import Runtime
from langgraph.types import Send

from worlds_flow.context import FlowContext
from worlds_flow.nodes.common import ctx_of
from worlds_flow.nodes.examine import examine
from worlds_flow.nodes.finalize import finalize
from worlds_flow.nodes.judge import extends, judge
from worlds_flow.nodes.observe import observe
from worlds_flow.nodes.reason import reason
from worlds_flow.nodes.retain import retain
from worlds_flow.nodes.tour import tour
from worlds_flow.nodes.update import update
from worlds_flow.state import FlowState

NODES = ("reason", "retain", "tour", "observe", "examine", "update", "judge", "finalize")


def reasoner_seed(flow_seed: int, index: int) -> int:
    """Reasoners differ only in their sampling seed (deterministic from the flow seed)."""
    return (flow_seed * 1_000_003 + 7919 * index) % (2**32)


# --- edges: Algorithm 1's control flow ----------------------------------------------------------
def launch_reasoners(state: FlowState, runtime: Runtime[FlowContext]) -> list[Send]:
    """Fan out L Reasoners; each Send carries only ids and a seed. (The runner names them in the
    input; a graph started from Studio with an empty input takes L from the config.)"""
    launched = state.launched
    if not launched:
        launched = [f"r{i}" for i in range(ctx_of(runtime).cfg.flow.reasoners.launched)]
    return [
        Send("reason", {"reasoner_id": rid, "index": i, "seed": reasoner_seed(state.seed, i)})
        for i, rid in enumerate(launched)
    ]


def after_retain(state: FlowState) -> str:
    return "finalize" if state.aborted else "tour"


def next_stop_or_judge(state: FlowState) -> str:
    return "observe" if state.stop_cursor < len(state.stops) else "judge"


def after_judge(state: FlowState) -> str:
    return "tour" if extends(state) else "finalize"


Node = Callable[[Any, Runtime[FlowContext]], dict[str, Any]]


def saving_usage(node: Node) -> Node:
    """``node``, saving the process's model usage as it returns (`FlowContext.save_usage`),
    before LangGraph saves the node's writes. Saved by the runner after each step instead, a kill
    in between lost the counts of a task the resumed run never repeats (demo-v1 001 k1 resumed
    after its examine step: 3 requests instead of 6)."""

    @functools.wraps(node)
    def run(state: Any, runtime: Runtime[FlowContext]) -> dict[str, Any]:
        out = node(state, runtime)
        ctx_of(runtime).save_usage()
        return out

    return run


def build_graph(context_schema: type = FlowContext) -> StateGraph:
    """``context_schema``: FlowContext for the runner; Studio's server passes its own small schema
    (`worlds_flow.studio.StudioContext`) that the nodes turn into a FlowContext."""
    g = StateGraph(FlowState, context_schema=context_schema)
    g.add_node("reason", saving_usage(reason))
    g.add_node("retain", saving_usage(retain))
    g.add_node("tour", saving_usage(tour))
    g.add_node("observe", saving_usage(observe))
    g.add_node("examine", saving_usage(examine))
    g.add_node("update", saving_usage(update))
    g.add_node("judge", saving_usage(judge))
    g.add_node("finalize", saving_usage(finalize))

    g.add_conditional_edges(START, launch_reasoners, ["reason"])
    g.add_edge("reason", "retain")
    g.add_conditional_edges("retain", after_retain, ["tour", "finalize"])
    g.add_conditional_edges("tour", next_stop_or_judge, ["observe", "judge"])
    g.add_edge("observe", "examine")
    g.add_edge("examine", "update")
    g.add_conditional_edges("update", next_stop_or_judge, ["observe", "judge"])
    g.add_conditional_edges("judge", after_judge, ["tour", "finalize"])
    g.add_edge("finalize", END)
    return g


_COMPILED: list[Any] = []  # this process's compiled graph, without a checkpointer


def compile_graph(checkpointer: Any = None):
    """The flow with ``checkpointer``. Compiling walks every node's bytecode (~40-70 ms), and a
    benchmark worker opens a checkpointer per episode (twice: the run, then its final state), so
    the graph is compiled once per process and each call gets a copy with its checkpointer."""
    if not _COMPILED:
        _COMPILED.append(build_graph().compile(checkpointer=None, name="worlds"))
    return _COMPILED[0].copy({"checkpointer": checkpointer})
