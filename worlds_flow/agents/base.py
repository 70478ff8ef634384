"""The agent roles of WORLDS (paper §III-C) as protocols, their configuration, and the factory.

Nodes call `make_agents(cfg)` once per run and then only the role methods below, so they never know
which backend runs: `heuristic` (deterministic, offline, the embedded default) or `llm` (a LangChain
chat model over an OpenAI-compatible server or a hosted provider).

Every object id an agent cites is validated against the SWS (`validate_record`); an invalid id is an
error handed back to the agent (a tool message in the `llm` backend), never stored in a record.
"""

from __future__ import annotations

import functools
import re
import threading
import time
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal, Protocol, TypeVar, runtime_checkable

import numpy as np
from pydantic import BaseModel, ConfigDict, Field, field_validator

from worlds_flow.errors import AgentError, ConfigError, UnknownIdError
from worlds_flow.records import (
    JudgeDecision,
    Observation,
    ReasonerRecord,
    Request,
    Verdict,
)

if TYPE_CHECKING:
    from worlds_flow.sws.runtime import Detection
    from worlds_flow.sws.state import StructuredWorldState


# --------------------------------------------------------------------------------------------
# Configuration
# --------------------------------------------------------------------------------------------
_API_KEY_VAR = re.compile(r"[A-Z][A-Z0-9_]*_API_KEY")


class AgentsConfig(BaseModel):
    """Which backend plays the roles, and the knobs both backends share.

    Turn caps are the paper's (§IV-A "Implementation"): grounding 60, per-stop Reasoner 6,
    Examiner 16.
    ``examiner=False`` is the no-Examiner ablation: no visual verdicts; Reasoners update from the
    geometric checks and the runtime nodes perception added (verdict-free stop logic), and the Judge
    prompt says the Examiner is absent.
    """

    model_config = ConfigDict(extra="forbid", frozen=True)

    backend: Literal["heuristic", "llm"] = "heuristic"
    interpreter: Literal["heuristic", "llm"] = Field(
        "heuristic", description="who reads the instruction for the heuristic Reasoner: the rule "
        "grammar, or the llm backend's Interpret step (needs the llm keys: model, base_url, ...)")
    # --- llm backend --------------------------------------------------------------------------
    model: str | None = Field(None, description="chat model, e.g. 'Qwen/Qwen2.5-VL-7B-Instruct'")
    model_provider: str = Field("openai", description="init_chat_model provider ('openai' for "
                                "any OpenAI-compatible server: SGLang, vLLM, ...)")
    base_url: str | None = Field(None, description="OpenAI-compatible endpoint, e.g. http://localhost:30000/v1")
    api_key_env: str = Field("OPENAI_API_KEY", description="environment variable holding the key")
    temperature: float = Field(0.7, ge=0.0, le=2.0)
    max_tokens: int = Field(4096, gt=0)
    timeout_s: float = Field(120.0, gt=0, description="seconds one attempt waits for the whole "
                             "reply (prompt + up to max_tokens generated): a slow server (a "
                             "loaded CPU) needs more; one call waits at most (max_retries + 1) "
                             "x timeout_s")
    examiner_model: str | None = Field(None, description="multimodal Examiner model (or model)")
    judge_model: str | None = Field(None, description="model for the Judge (default: model)")
    max_invalid_replies: int = Field(3, ge=0, description="bounded retries after a reply that is "
                                     "not valid JSON / cites an unknown id")
    tool_mode: Literal["native", "json"] = Field(
        "native", description="native: OpenAI tool calls (vLLM, SGLang, llama.cpp with a tool "
        "template); json: each turn one schema-constrained {tool, args} object or the final answer")
    response_format: Literal["json_schema", "llguidance", "none"] = Field(
        "json_schema", description="json mode: constrain replies with response_format json_schema; "
        "llguidance = llama.cpp's grammar field with the same schema and compact JSON (no "
        "whitespace: far fewer tokens); none = validate the reply and repair it (bounded)")
    max_retries: int = Field(3, ge=0, le=10, description="transport retries (unreachable, 429, "
                             "5xx, timeout) with exponential backoff and jitter")
    retry_backoff_s: float = Field(0.5, ge=0.0, le=60.0, description="first backoff; doubles")
    fallback: Literal["none", "heuristic"] | dict[Literal["reasoner", "examiner", "judge"],
                                                  Literal["none", "heuristic"]] = Field(
        "none", description="a role whose model still fails hands over to the heuristic role "
        "(recorded in trace.jsonl and result.json); one value or per role")
    tool_result_chars: int | None = Field(None, gt=0, description="cut each tool result to this "
                                          "many characters (small context windows)")
    context_items: int = Field(30, gt=0, description="at most this many runtime objects, "
                               "detections and earlier verdicts in a prompt (small models: fewer)")
    vision: bool = Field(True, description="the Examiner model takes image content parts (two "
                         "set-of-mark views); false = a text-only model grades from the detections")
    prompts: dict[str, str] = Field(default_factory=dict, description="prompt name -> Markdown "
                                    "file replacing it (worlds fork --prompt examiner=FILE)")
    # --- turn caps (paper) ---------------------------------------------------------------------
    grounding_turns: int = Field(60, gt=0)
    stop_turns: int = Field(6, gt=0)
    examiner_turns: int = Field(16, gt=0)
    judge_turns: int = Field(16, gt=0)
    # --- shared behaviour ------------------------------------------------------------------------
    examiner: bool = Field(True, description="False = the no-Examiner ablation")
    max_candidates: int = Field(8, gt=0)
    max_requests: int = Field(12, gt=0)
    search_radius_m: float = Field(120.0, gt=0, description="'near' / default anchor radius")
    commit_margin: float = Field(0.15, ge=0.0, description="Judge: lead over the runner-up needed "
                                 "to commit while extensions are left")
    commit_min_score: float = Field(0.35, ge=0.0, description="Judge: score needed to commit while "
                                    "extensions are left")
    prompts_dir: str | None = Field(None, description="folder of role prompts (default: prompts/)")

    def fallback_for(self, role: str) -> str:
        """The fallback of one role ('none' or 'heuristic')."""
        if isinstance(self.fallback, str):
            return self.fallback
        return self.fallback.get(role, "none")  # type: ignore[call-overload]

    @field_validator("api_key_env")
    @classmethod
    def _key_variable(cls, v: str) -> str:
        """Only a variable named like an API key may be read and sent to base_url: a mission
        file must not be able to ship $AWS_SECRET_ACCESS_KEY or $HOME to an arbitrary server."""
        if not _API_KEY_VAR.fullmatch(v):
            raise ValueError(
                f"{v!r} does not look like an API-key variable (an upper-case name ending in "
                "_API_KEY, e.g. OPENAI_API_KEY)"
            )
        return v


def load_agents_config(path: str | Path) -> AgentsConfig:
    """An AgentsConfig from a YAML file (configs/models/*.yaml); errors name the key."""
    from worlds_flow.yaml_io import load_model

    return load_model(path, AgentsConfig, section="agents", example="configs/models/heuristic.yaml")


# --------------------------------------------------------------------------------------------
# Role protocols
# --------------------------------------------------------------------------------------------
@runtime_checkable
class Reasoner(Protocol):
    """Interpret -> Ground (Find/Inspect loop) -> Ask before flight; update after each stop."""

    def plan(
        self, instruction: str, sws: StructuredWorldState, *, reasoner_id: str, seed: int
    ) -> ReasonerRecord: ...

    def update(
        self, record: ReasonerRecord, verdicts: Sequence[Verdict], sws: StructuredWorldState
    ) -> ReasonerRecord:
        """Revise leading candidate, alternatives and evidence; verdicts are weighted evidence."""
        ...


@runtime_checkable
class Examiner(Protocol):
    """Grades, for one observed object, all questions about it in one round."""

    def grade(
        self,
        *,
        instruction: str,
        object_id: str,
        requests: Sequence[Request],
        sws: StructuredWorldState,
        observation: Observation,
        image: np.ndarray,
        detections: Sequence[tuple[str, Detection]],
        memory: Sequence[Verdict],
    ) -> list[Verdict]: ...


@runtime_checkable
class Judge(Protocol):
    """After each pass: commit to any object with a world position, extend, or commit to none."""

    def decide(
        self,
        *,
        instruction: str,
        records: Sequence[ReasonerRecord],
        verdicts: Sequence[Verdict],
        sws: StructuredWorldState,
        pass_index: int,
        extensions_left: int,
        tighter: bool = False,
    ) -> JudgeDecision: ...


# --------------------------------------------------------------------------------------------
# Usage accounting
# --------------------------------------------------------------------------------------------
@dataclass
class RoleUsage:
    """Counts of one role (or stage). Tokens are the server's own usage fields."""

    requests: int = 0
    input_tokens: int = 0
    output_tokens: int = 0
    cached_tokens: int = 0  # prompt tokens the server reused from its prefix cache
    latency_s: float = 0.0
    tool_calls: int = 0
    invalid_replies: int = 0
    retries: int = 0  # transport retries (unreachable, 429, 5xx, timeouts)
    replayed: int = 0  # replies answered from the run's journal on resume (not re-sent)
    dropped_items: int = 0  # invalid items dropped from a salvaged reply
    fallbacks: int = 0  # calls a heuristic role answered after the model failed

    def add(self, other: RoleUsage | dict[str, Any]) -> None:
        for k, v in (vars(other) if isinstance(other, RoleUsage) else other).items():
            setattr(self, k, getattr(self, k) + v)

    def as_dict(self) -> dict[str, float]:
        d = dict(vars(self))
        d["latency_s"] = round(d["latency_s"], 4)
        d["cached_fraction"] = round(self.cached_tokens / self.input_tokens, 4) if (
            self.input_tokens) else 0.0
        return d


F = TypeVar("F", bound=Callable[..., Any])


def timed_role(role: str) -> Callable[[F], F]:
    """Method decorator: count one request of ``role`` and its wall time on ``self.usage``."""

    def wrap(method: F) -> F:
        @functools.wraps(method)
        def timed_method(self: Any, *args: Any, **kwargs: Any) -> Any:
            with self.usage.timed(role):
                return method(self, *args, **kwargs)

        return timed_method  # type: ignore[return-value]

    return wrap


def _task_key() -> str:
    """The LangGraph task the caller runs in ("" outside one). Task ids are derived from the
    checkpoint, so a task that a crash interrupted re-runs under the same id on resume."""
    try:
        from langgraph.config import get_config

        return str(get_config().get("metadata", {}).get("langgraph_checkpoint_ns") or "")
    except (ImportError, RuntimeError):
        return ""


def _rows(doc: Any) -> dict[str, dict[str, Any]]:
    return {k: v for k, v in doc.items() if isinstance(v, dict)} if isinstance(doc, dict) else {}


@dataclass
class Usage:
    """Requests, tokens and latency per role and per stage; thread-safe (Reasoners run in
    parallel). Stages are the llm backend's steps (interpret, ground, ask, update, examine, ...).

    Counts are also kept per LangGraph task (`snapshot`), so the usage of a run that several
    processes drove adds up without double counting (`merge_snapshots`): a task a crash cut off
    is re-run by the resumed process, whose counts for it replace the killed attempt's."""

    roles: dict[str, RoleUsage] = field(default_factory=dict)
    stages: dict[str, RoleUsage] = field(default_factory=dict)
    started: float = field(default_factory=time.time)  # orders the snapshots of one run
    _tasks: dict[str, Usage] = field(default_factory=dict, repr=False, compare=False)
    _lock: threading.Lock = field(default_factory=threading.Lock, repr=False, compare=False)

    def add(self, role: str, *, stage: str | None = None, **counts: float) -> None:
        task = _task_key()
        with self._lock:
            for u in (self, self._tasks.setdefault(task, Usage())):
                u.roles.setdefault(role, RoleUsage()).add(counts)
                if stage is not None:
                    u.stages.setdefault(stage, RoleUsage()).add(counts)

    def snapshot(self) -> dict[str, Any]:
        """This process's counts per task (JSON-able), saved in the run folder at every step."""
        with self._lock:
            return {"started": self.started,
                    "tasks": {k: {"roles": {r: dict(vars(u)) for r, u in t.roles.items()},
                                  "stages": {r: dict(vars(u)) for r, u in t.stages.items()}}
                              for k, t in self._tasks.items()}}

    @classmethod
    def merge_snapshots(cls, docs: Sequence[dict[str, Any]]) -> Usage:
        """The usage of a whole run from the snapshots of every process that drove it: per task
        the latest process's counts (a re-run task replaces its killed attempt; a task finished
        before a crash keeps the killed process's counts), outside tasks the sum. Snapshots in
        the older whole-process format (role -> counts) are summed."""
        total = cls()
        names = set(RoleUsage.__dataclass_fields__)

        def into(rows: Any, table: dict[str, RoleUsage]) -> None:
            for name, u in _rows(rows).items():
                table.setdefault(name, RoleUsage()).add({k: v for k, v in u.items() if k in names})

        latest: dict[str, dict[str, Any]] = {}
        for doc in sorted(docs, key=lambda d: float(d.get("started") or 0.0)):
            if "tasks" not in doc:  # whole-process snapshot
                into({k: v for k, v in doc.items() if k not in ("total", "stages")}, total.roles)
                into(doc.get("stages"), total.stages)
                continue
            for task, t in _rows(doc.get("tasks")).items():
                if task:
                    latest[task] = t
                else:
                    into(t.get("roles"), total.roles)
                    into(t.get("stages"), total.stages)
        for t in latest.values():
            into(t.get("roles"), total.roles)
            into(t.get("stages"), total.stages)
        return total

    @contextmanager
    def timed(self, role: str) -> Iterator[None]:
        """Count one request of `role` and its wall time (heuristic backend: no tokens)."""
        t0 = time.perf_counter()
        try:
            yield
        finally:
            self.add(role, requests=1, latency_s=time.perf_counter() - t0)

    def total(self) -> RoleUsage:
        with self._lock:
            t = RoleUsage()
            for u in self.roles.values():
                t.add(u)
            return t

    def as_dict(self) -> dict[str, Any]:
        """role -> counts, "total", and "stages" (stage -> counts) when any were recorded."""
        total = self.total()
        with self._lock:
            out: dict[str, Any] = {r: u.as_dict() for r, u in sorted(self.roles.items())}
            stages = {s: u.as_dict() for s, u in sorted(self.stages.items())}
        out["total"] = total.as_dict()
        if stages:
            out["stages"] = stages
        return out


# --------------------------------------------------------------------------------------------
# The backend bundle
# --------------------------------------------------------------------------------------------
@dataclass
class AgentBackend:
    """What the nodes get from the runtime context: three roles plus provenance for checkpoints."""

    reasoner: Reasoner
    examiner: Examiner
    judge: Judge
    name: str
    config: AgentsConfig
    model_ids: dict[str, str] = field(default_factory=dict)  # role -> model id
    prompt_hashes: dict[str, str] = field(default_factory=dict)  # prompt name -> sha256
    usage: Usage = field(default_factory=Usage)
    session: Any = None  # llm backend: the ModelSession (journal, trace, retries)

    def attach(self, root: Path, trace: Callable[..., None] | None) -> None:
        """Bind to a run folder (the llm backend's reply journal and model-call trace)."""
        if self.session is not None:
            self.session.attach(root, trace)

    def metadata(self) -> dict[str, object]:
        """Small, JSON-able provenance for checkpoint metadata / trace.jsonl."""
        meta: dict[str, object] = {
            "agents_backend": self.name,
            "model_ids": dict(self.model_ids),
            "prompt_hashes": dict(self.prompt_hashes),
            "examiner_enabled": self.config.examiner,
        }
        if self.name == "llm":
            meta["tool_mode"] = self.config.tool_mode
            meta["response_format"] = self.config.response_format
            meta["fallback"] = {r: self.config.fallback_for(r)
                                for r in ("reasoner", "examiner", "judge")}
        return meta


def make_agents(cfg: AgentsConfig | None = None) -> AgentBackend:
    """Build the configured backend. The heuristic one needs nothing; the llm one needs `[llm]`."""
    cfg = cfg or AgentsConfig()
    if cfg.backend == "heuristic":
        from worlds_flow.agents.heuristic import make_heuristic_agents

        return make_heuristic_agents(cfg)
    if cfg.backend == "llm":
        from worlds_flow.agents.llm import make_llm_agents

        return make_llm_agents(cfg)
    raise ConfigError(f"unknown agents backend {cfg.backend!r}", where="agents.backend",
                      fix="use 'heuristic' or 'llm'")


# --------------------------------------------------------------------------------------------
# Validation: every id an agent cites must exist in the SWS
# --------------------------------------------------------------------------------------------
def check_id(sws: StructuredWorldState, object_id: str, *, where: str) -> str:
    """Return the id if it names an SWS object, else raise AgentError with close matches."""
    try:
        sws.get(object_id)
    except UnknownIdError as e:
        raise AgentError(e.what, where=where, fix=e.fix) from e
    return object_id


def validate_record(record: ReasonerRecord, sws: StructuredWorldState) -> ReasonerRecord:
    """Raise AgentError naming the first unknown id in a record (candidates, requests, anchors,
    evidence, context); a record that passes cites only graph objects."""
    rid = record.reasoner_id
    for i, a in enumerate(record.interpretation.anchors):
        for oid in a.object_ids:
            check_id(sws, oid, where=f"{rid}.anchors[{i}]")
    for i, c in enumerate(record.candidates):
        check_id(sws, c.object_id, where=f"{rid}.candidates[{i}]")
    for i, r in enumerate(record.requests):
        check_id(sws, r.object_id, where=f"{rid}.requests[{i}] ({r.request_id})")
    for i, n in enumerate(record.evidence):
        check_id(sws, n.object_id, where=f"{rid}.evidence[{i}]")
    for i, oid in enumerate(record.context_ids):
        check_id(sws, oid, where=f"{rid}.context_ids[{i}]")
    return record


def validate_verdict(verdict: Verdict, sws: StructuredWorldState) -> Verdict:
    check_id(sws, verdict.object_id, where=f"verdict {verdict.request_id}.object_id")
    if verdict.other_object_id is not None:
        check_id(sws, verdict.other_object_id,
                 where=f"verdict {verdict.request_id}.other_object_id")
    return verdict


def validate_decision(decision: JudgeDecision, sws: StructuredWorldState) -> JudgeDecision:
    if decision.target_id is not None:
        check_id(sws, decision.target_id, where="judge.target_id")
    for i, oid in enumerate(decision.extension_object_ids):
        check_id(sws, oid, where=f"judge.extension_object_ids[{i}]")
    for i, c in enumerate(decision.ranking):
        check_id(sws, c.object_id, where=f"judge.ranking[{i}]")
    return decision


__all__ = [
    "AgentBackend",
    "AgentsConfig",
    "Examiner",
    "Judge",
    "Reasoner",
    "RoleUsage",
    "Usage",
    "check_id",
    "load_agents_config",
    "make_agents",
    "validate_decision",
    "validate_record",
    "validate_verdict",
]
