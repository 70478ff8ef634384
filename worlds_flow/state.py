"""The checkpointed state of one WORLDS episode (one LangGraph thread = one run).

What lives here: ids, the agents' records, requests, the tour, verdicts, Judge decisions and the
SWS runtime layer, all small frozen pydantic records from `worlds_flow.records` and
`worlds_flow.sws.runtime`. What never lives here: the prior map graph (referred to by
``prior_hash``), images (files in the run folder; `Observation` keeps path and sha256), services
(runtime context, `worlds_flow.context`).

Keys that the L parallel Reasoner branches write in the same step (``plans``) carry a reducer.
``schema_version`` is checked on load (`check_schema`): an older checkpoint is migrated when a
migration exists, otherwise refused with a clear error instead of silently missing fields.
"""

from __future__ import annotations

import operator
from typing import Annotated, Any, Literal

from pydantic import BaseModel, ConfigDict, Field

from worlds_flow.errors import ConfigError
from worlds_flow.planning.tour import TourPlan, UncoveredRequest
from worlds_flow.records import (
    Anchor,
    Candidate,
    EvidenceNote,
    Interpretation,
    JudgeDecision,
    Observation,
    Ordinal,
    Pose,
    ReasonerRecord,
    Request,
    Stop,
    Superlative,
    Verdict,
    View,
)
from worlds_flow.sws.model import EvidenceSummary
from worlds_flow.sws.runtime import RuntimeLayer, RuntimeNode

STATE_SCHEMA_VERSION = 4
# 2: Interpretation.superlative/ordinals/count, Anchor.named/cls/subtype/second (all defaulted).
# 3: Interpretation.target_name (defaulted).
# 4: Superlative.among (defaulted).


class _Rec(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class PlanEntry(_Rec):
    """One launched Reasoner's pre-flight plan (Interpret -> Ground -> Ask), as it finished.

    ``record`` is None when the Reasoner failed. Validation errors (unknown ids) were handed back to
    the Reasoner and the offending items dropped; only their count is kept here (the messages, which
    name the unknown ids, go to trace.jsonl), so an unknown id is never stored in the state."""

    reasoner_id: str
    index: int
    seed: int
    finished_ns: int
    record: ReasonerRecord | None = None
    failed: bool = False
    rejected_items: int = 0

    @property
    def valid(self) -> bool:
        return self.record is not None and self.record.valid


class StopLog(_Rec):
    """What perception did at one stop: the observation, the runtime node id of each detection,
    and the projected detections as a JSON file beside the image (path + sha256: like images,
    detections are bulky and immutable, so the state refers to them instead of holding them)."""

    stop_index: int
    pass_index: int
    observation_ref: str
    node_ids: tuple[str, ...] = ()
    detections_path: str = ""
    detections_sha256: str = ""
    unsupported_concepts: tuple[str, ...] = ()


class FlowResult(_Rec):
    """The policy's outcome (no scoring: the runner adds distances outside the graph)."""

    status: Literal["committed", "no_commitment", "aborted"]
    target_id: str | None = None
    target_xy: tuple[float, float] | None = None
    via: str = "none"  # judge | judge_tight | agreement | prior_rank | none
    passes: int = 0
    stops: int = 0
    requests: int = 0
    retained: tuple[str, ...] = ()
    rationale: str = ""


class FlowState(BaseModel):
    """The graph state. Fields without a reducer are replaced by the node that writes them."""

    schema_version: int = STATE_SCHEMA_VERSION
    run_id: str = ""
    instruction: str = ""
    seed: int = 0
    prior_hash: str = ""
    start: Pose | None = None

    launched: list[str] = Field(default_factory=list)
    plans: Annotated[list[PlanEntry], operator.add] = Field(default_factory=list)
    retained: list[str] = Field(default_factory=list)
    records: dict[str, ReasonerRecord] = Field(default_factory=dict)  # latest per retained Reasoner
    concepts: list[str] = Field(default_factory=list)  # frozen union, <= 32
    aborted: bool = False

    # Append-only lists carry an add reducer so each step writes only its delta.
    tours: Annotated[list[TourPlan], operator.add] = Field(default_factory=list)  # one per pass
    stops: Annotated[list[Stop], operator.add] = Field(default_factory=list)  # all passes, in order
    stop_cursor: int = 0  # index into stops of the next stop to observe
    pass_index: int = 0
    extensions_used: int = 0

    observations: Annotated[list[Observation], operator.add] = Field(default_factory=list)
    stop_logs: Annotated[list[StopLog], operator.add] = Field(default_factory=list)
    runtime: RuntimeLayer = Field(default_factory=RuntimeLayer)
    verdicts: Annotated[list[Verdict], operator.add] = Field(default_factory=list)
    pending_verdicts: list[Verdict] = Field(default_factory=list)  # this stop's, for the update

    decisions: Annotated[list[JudgeDecision], operator.add] = Field(default_factory=list)
    judge_errors: int = 0  # invalid Judge decisions (messages in trace.jsonl)
    result: FlowResult | None = None

    def all_requests(self) -> list[Request]:
        out: list[Request] = []
        for rid in self.retained:
            rec = self.records.get(rid)
            if rec is not None:
                out.extend(rec.requests)
        return out


# Every pydantic type that can appear in a checkpoint (state fields and their nested records).
# The round-trip test iterates this; compile() allow-lists them under LANGGRAPH_STRICT_MSGPACK.
STATE_TYPES: tuple[type[BaseModel], ...] = (
    FlowState,
    PlanEntry,
    TourPlan,
    UncoveredRequest,
    StopLog,
    FlowResult,
    Pose,
    View,
    Stop,
    Request,
    Observation,
    Candidate,
    Anchor,
    Superlative,
    Ordinal,
    Interpretation,
    EvidenceNote,
    ReasonerRecord,
    Verdict,
    JudgeDecision,
    RuntimeNode,
    RuntimeLayer,
    EvidenceSummary,
)


def _migrate(values: dict[str, Any], version: int) -> dict[str, Any]:
    """Migrations from older schema versions.

    1 -> 2 -> 3 -> 4 only added defaulted fields to Interpretation, Anchor and Superlative, so
    older records deserialise into the current classes unchanged; only the version number
    moves."""
    if version in (1, 2, 3):
        values["schema_version"] = STATE_SCHEMA_VERSION
        return values
    raise ConfigError(
        f"checkpointed state has schema_version {version}, this code reads {STATE_SCHEMA_VERSION}"
        " and has no migration for it",
        where="state.schema_version",
        fix="resume it with the worlds-flow version that wrote it, or start a new run",
    )


def check_schema(values: dict[str, Any]) -> dict[str, Any]:
    """Validate checkpointed values against this schema version (migrating if possible)."""
    version = values.get("schema_version", STATE_SCHEMA_VERSION)
    if version != STATE_SCHEMA_VERSION:
        values = _migrate(dict(values), int(version))
    for key, val in values.items():
        if isinstance(val, dict) and key not in ("records",):
            raise ConfigError(
                f"state key {key!r} came back as a plain dict (an unregistered type)",
                where="checkpoint",
                fix="the checkpoint was written by incompatible code; start a new run",
            )
    return values
