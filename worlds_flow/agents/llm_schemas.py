"""What the llm roles reply (pydantic schemas; json mode sends them as the grammar), and the
checks that prune a reply: each unknown id is named with close valid ids and the id namespaces that
exist at this point (no ``rt:`` ids before perception made any); a stated size not in the records'
form is named too (grounding reads it with `reading.measures.area_bounds`), and so is a storey
count or street number not in digits."""

from __future__ import annotations

import math
import re
from collections.abc import Sequence
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field

from worlds_flow.agents.reading.measures import area_bounds
from worlds_flow.records import Outcome
from worlds_flow.sws.model import PRIOR_CLASSES, RUNTIME_CLASSES
from worlds_flow.sws.state import StructuredWorldState


class _Out(BaseModel):
    model_config = ConfigDict(extra="ignore")


CLASSES: tuple[str, ...] = tuple(dict.fromkeys((*PRIOR_CLASSES, *RUNTIME_CLASSES)))
TargetClass = Literal[CLASSES]  # type: ignore[valid-type]  # the graph's classes (an enum)


class AnchorOut(_Out):
    phrase: str
    relation: str | None = None
    object_ids: list[str] = Field(default_factory=list)


class PhraseOut(_Out):
    """An anchor as read from the instruction (ids come with grounding)."""

    phrase: str
    relation: str | None = None
    # "within about 30 m of X": the reach of ``near``, metres (`Anchor.within_m`)
    within_m: float | None = Field(None, gt=0.0, allow_inf_nan=False)


class InterpretOut(_Out):
    target: str
    target_class: TargetClass | None = None
    target_subtype: str | None = None
    attributes: dict[str, str] = Field(default_factory=dict)
    anchors: list[PhraseOut] = Field(default_factory=list)
    readings: list[str] = Field(default_factory=list)
    concepts: list[str] = Field(default_factory=list, max_length=12)
    in_prior: bool = True


# The attributes whose value grounding parses: "LO..HI" m² / "LO..HI x NAME" (`records`)
STATED_SIZES: tuple[str, ...] = ("area", "area_against")


def _size_problem(key: str, value: str) -> str | None:
    """Why a stated size is not in the records' form ("LO..HI", either end open, and for
    ``area_against`` " x NAME" after it), or None when it is."""
    bounds, x, name = value.partition(" x ") if key == "area_against" else (value, "", "")
    form = '"LO..HI x NAME"' if key == "area_against" else '"LO..HI" square metres'
    problem = f"attributes.{key}: {value!r} is not {form}, either end open (dropped)"
    if key == "area_against" and not (x and name.strip()):
        return problem
    if ".." not in bounds:
        return problem
    try:
        lo, hi = area_bounds(bounds)
    except ValueError:
        return problem
    ends = [v for v in (lo, hi) if v is not None]
    return problem if not ends or any(not math.isfinite(v) or v < 0.0 for v in ends) else None


# The attributes grounding compares with a map number: a storey count with building:levels, a
# street number with addr:housenumber ("9", "12a"); "number 9" or "six" would match no object
STATED_NUMBERS: dict[str, tuple[re.Pattern[str], str]] = {
    "levels": (re.compile(r"[1-9]\d{0,2}"), "a storey count in digits: \"18\""),
    "address": (re.compile(r"\d{1,5}[a-z]?", re.IGNORECASE),
                "a street number alone: \"9\", \"12a\""),
}


def _number_problem(key: str, value: str) -> str | None:
    """Why a stated storey count or street number is not in the form grounding compares, or
    None when it is."""
    pattern, form = STATED_NUMBERS[key]
    if pattern.fullmatch(value.strip()):
        return None
    return f"attributes.{key}: {value!r} is not {form} (dropped)"


def prune_interpret(o: InterpretOut) -> tuple[InterpretOut, list[str]]:
    """The reading without stated sizes and numbers grounding could not read, one message per
    dropped one."""
    bad = {k: p for k in STATED_SIZES
           if k in o.attributes and (p := _size_problem(k, o.attributes[k])) is not None}
    bad |= {k: p for k in STATED_NUMBERS
            if k in o.attributes and (p := _number_problem(k, o.attributes[k])) is not None}
    if not bad:
        return o, []
    kept = {k: v for k, v in o.attributes.items() if k not in bad}
    return o.model_copy(update={"attributes": kept}), list(bad.values())


class CandidateOut(_Out):
    object_id: str
    score: float = Field(ge=0.0)
    justification: str = ""


class GroundOut(_Out):
    anchors: list[AnchorOut] = Field(default_factory=list)
    candidates: list[CandidateOut] = Field(default_factory=list)
    unresolved: list[str] = Field(default_factory=list)
    context_ids: list[str] = Field(default_factory=list)


class RequestOut(_Out):
    object_id: str
    question: str
    concept: str | None = None
    kind: Literal["visual", "geometric"] = "visual"
    relation: str | None = None
    anchor_ids: list[str] = Field(default_factory=list)


class AskOut(_Out):
    requests: list[RequestOut] = Field(default_factory=list)


class EvidenceOut(_Out):
    object_id: str
    note: str = ""
    weight: float = Field(0.0, ge=-1.0, le=1.0)


class UpdateOut(_Out):
    candidates: list[CandidateOut] = Field(default_factory=list)
    evidence: list[EvidenceOut] = Field(default_factory=list)


class VerdictOut(_Out):
    request_id: str
    outcome: Outcome
    confidence: float = Field(ge=0.0, le=1.0)
    other_object_id: str | None = None
    rationale: str = ""


class ExamineOut(_Out):
    verdicts: list[VerdictOut] = Field(default_factory=list)


class JudgeOut(_Out):
    action: Literal["commit", "extend", "none"]
    target_id: str | None = None
    extension_object_ids: list[str] = Field(default_factory=list)
    ranking: list[CandidateOut] = Field(default_factory=list)
    rationale: str = ""


class ReviseOut(_Out):
    candidates: list[CandidateOut] = Field(default_factory=list)
    requests: list[RequestOut] = Field(default_factory=list)


# --------------------------------------------------------------------------------------------
# Id checks for pruning
# --------------------------------------------------------------------------------------------
def _namespace(object_id: str) -> str:
    return object_id.rsplit("/", 1)[0] + "/" if "/" in object_id else object_id.split(":")[0] + ":"


class IdHints:
    """Explains an unknown id to the model: close valid ids (Find on what it seemed to mean)
    and which id namespaces exist now."""

    def __init__(self, sws: StructuredWorldState) -> None:
        self.sws = sws
        self._ns: list[str] | None = None

    def namespaces(self) -> list[str]:
        if self._ns is None:
            ns = {_namespace(i) for i in list(self.sws.prior.ids)[:20000]}
            ns |= {_namespace(o.id) for o in self.sws.runtime_objects()}
            self._ns = sorted(ns)
        return self._ns

    def close(self, object_id: str, hint: str | None = None, n: int = 4) -> list[str]:
        out = list(self.sws.close_matches(object_id, n=n))
        if hint:
            try:
                hits = self.sws.find(name=hint, limit=n)
            except Exception:  # a hint that is no valid query just gives no suggestions
                hits = []
            out += [f"{h.id} ({h.cls} {h.name!r})" if h.name else f"{h.id} ({h.cls})"
                    for h in hits[:n]]
        return list(dict.fromkeys(out))[:n + 2]

    def problem(self, object_id: str, where: str, hint: str | None = None) -> str | None:
        """None when the id exists, else the message for this dropped item."""
        if self.sws.exists(object_id):
            return None
        msg = f"{where}: unknown object id {object_id!r} (dropped)"
        ns = _namespace(object_id)
        if ns not in self.namespaces():
            msg += (f"; no {ns} ids exist yet (perception has not added any)" if ns == "rt:"
                    else f"; there are no {ns} ids") + \
                f"; id namespaces now: {', '.join(self.namespaces()[:8])}"
        close = self.close(object_id, hint)
        if close:
            msg += f"; did you mean: {', '.join(close)}?"
        return msg

    def keep(self, ids: Sequence[str], where: str, problems: list[str],
             hint: str | None = None) -> list[str]:
        """The ids that exist; a message per dropped one goes into ``problems``."""
        out = []
        for i, oid in enumerate(ids):
            p = self.problem(oid, f"{where}[{i}]", hint)
            if p is None:
                out.append(oid)
            else:
                problems.append(p)
        return out


__all__ = ["AnchorOut", "AskOut", "CandidateOut", "EvidenceOut", "ExamineOut", "GroundOut",
           "IdHints", "InterpretOut", "JudgeOut", "RequestOut", "ReviseOut", "UpdateOut",
           "VerdictOut", "prune_interpret"]
