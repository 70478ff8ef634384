"""Per-agent records (candidates, justifications, evidence, rankings), stored apart from SWS facts.

The paper's rule (§III-B): agents record their evidence and rankings in their own records, every
identifier they cite is validated against the graph, and they cannot modify shared object facts.
`AgentRecordStore` holds one immutable `AgentRecord` per agent and never touches the SWS it
validates against; an unknown id raises `UnknownIdError` (with close matches) and nothing is
stored. The ``try_*`` variants return the error instead of raising, for tool loops that hand the
error back to the agent as the tool result.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Sequence
from typing import TypeVar

from pydantic import BaseModel, ConfigDict

from worlds_flow.errors import QueryError, UnknownIdError
from worlds_flow.records import Candidate, EvidenceNote
from worlds_flow.sws.state import StructuredWorldState

T = TypeVar("T")


class AgentRecord(BaseModel):
    """One agent's own record: candidates (with justifications), evidence notes and ranking."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    agent_id: str
    candidates: tuple[Candidate, ...] = ()
    evidence: tuple[EvidenceNote, ...] = ()
    ranking: tuple[str, ...] = ()

    @property
    def ranked(self) -> tuple[str, ...]:
        """The explicit ranking, else candidates by score (highest first)."""
        if self.ranking:
            return self.ranking
        return tuple(
            c.object_id for c in sorted(self.candidates, key=lambda c: (-c.score, c.object_id))
        )


class AgentRecordStore:
    """Validated, per-agent records beside (never inside) a Structured World State."""

    def __init__(self, sws: StructuredWorldState) -> None:
        self._sws = sws
        self._records: dict[str, AgentRecord] = {}

    @property
    def sws(self) -> StructuredWorldState:
        return self._sws

    def update_sws(self, sws: StructuredWorldState) -> None:
        """Point validation at a newer SWS (new runtime nodes); records are kept."""
        self._sws = sws

    def validate(self, object_ids: str | Iterable[str]) -> None:
        """Raise UnknownIdError for the first id that is not in the SWS."""
        for oid in [object_ids] if isinstance(object_ids, str) else object_ids:
            if not isinstance(oid, str) or not self._sws.exists(oid):
                raise UnknownIdError(str(oid), self._sws.close_matches(str(oid)))

    def record(self, agent_id: str) -> AgentRecord:
        return self._records.get(agent_id) or AgentRecord(agent_id=agent_id)

    def agents(self) -> list[str]:
        return sorted(self._records)

    def records(self) -> dict[str, AgentRecord]:
        return dict(self._records)

    def add_candidate(
        self, agent_id: str, object_id: str, score: float, justification: str
    ) -> Candidate:
        """Add or replace the agent's candidate for ``object_id``."""
        self.validate(object_id)
        cand = Candidate(object_id=object_id, score=float(score), justification=justification)
        rec = self.record(agent_id)
        kept = tuple(c for c in rec.candidates if c.object_id != object_id)
        self._records[agent_id] = rec.model_copy(update={"candidates": (*kept, cand)})
        return cand

    def add_evidence(
        self, agent_id: str, object_id: str, note: str, *, weight: float = 0.0, source: str = ""
    ) -> EvidenceNote:
        self.validate(object_id)
        ev = EvidenceNote(object_id=object_id, note=note, weight=float(weight), source=source)
        rec = self.record(agent_id)
        self._records[agent_id] = rec.model_copy(update={"evidence": (*rec.evidence, ev)})
        return ev

    def set_ranking(self, agent_id: str, object_ids: Sequence[str]) -> tuple[str, ...]:
        """Replace the agent's ranking (best first); every id must exist, no duplicates."""
        ids = tuple(object_ids)
        self.validate(ids)
        if len(set(ids)) != len(ids):
            raise QueryError(
                "ranking lists an id twice",
                where=f"ranking of {agent_id}",
                fix="list each object id once, best first",
            )
        rec = self.record(agent_id)
        self._records[agent_id] = rec.model_copy(update={"ranking": ids})
        return ids

    # --- tool-loop variants: the error is the result, nothing is stored ----------------------
    def try_add_candidate(
        self, agent_id: str, object_id: str, score: float, justification: str
    ) -> Candidate | UnknownIdError:
        return _attempt(lambda: self.add_candidate(agent_id, object_id, score, justification))

    def try_add_evidence(
        self, agent_id: str, object_id: str, note: str, *, weight: float = 0.0, source: str = ""
    ) -> EvidenceNote | UnknownIdError:
        return _attempt(
            lambda: self.add_evidence(agent_id, object_id, note, weight=weight, source=source)
        )

    def try_set_ranking(
        self, agent_id: str, object_ids: Sequence[str]
    ) -> tuple[str, ...] | UnknownIdError:
        return _attempt(lambda: self.set_ranking(agent_id, object_ids))


def _attempt(fn: Callable[[], T]) -> T | UnknownIdError:
    try:
        return fn()
    except UnknownIdError as e:
        return e
