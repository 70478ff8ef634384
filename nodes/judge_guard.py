"""The judge node's guard on any backend's decision (heuristic, LLM, ...): a commitment to an
anchor is refused (and goes only to an object the evidence speaks of), and a commitment on a tie
while an extension is left becomes an extension over the tied objects (closer views that can
separate them).

Ties and anchors are read from the backend-neutral evidence tally (`agents.evidence`): the
Reasoners' votes, the Examiner's verdicts and, for ties, the target's exact name on the map (the
heuristic Judge's own map fact, so the guard never calls a tie what that name decides), not the
Judge's own ranking, so a Judge that reports no scores (or all 1.0) is held to the same rule. An
anchor is an object the instruction locates the target by that no Reasoner proposes as the named
target itself. Two objects tie when their
tallies differ by less than the Judge's ``commit_margin``; an object already seen from two views
gains nothing from a third, so a tie among such objects stands and the commitment goes ahead.
"""

from __future__ import annotations

from collections.abc import Sequence

from worlds_flow.agents.evidence import (
    a_view_can_tell,
    anchor_only,
    asked_kinds,
    examined,
    score_objects,
    views,
)
from worlds_flow.agents.heuristic_reasoner import sought_specs
from worlds_flow.errors import UnknownIdError
from worlds_flow.records import JudgeDecision, ReasonerRecord, Verdict
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState

MAX_TIED = 4  # objects one tie-breaking extension looks at again


def _get(sws: StructuredWorldState, oid: str) -> WorldObject | None:
    try:
        return sws.get(oid)
    except UnknownIdError:
        return None


def _sought(records: Sequence[ReasonerRecord]) -> str | None:
    return next((r.interpretation.target_class for r in records
                 if r.interpretation.target_class), None)


def _committable(oid: str, sws: StructuredWorldState, anchors: set[str],
                 cls: str | None) -> WorldObject | None:
    """An object the Judge may commit to: known, positioned, no anchor, of the class sought."""
    o = _get(sws, oid)
    if o is None or oid in anchors or o.scoring_point is None:
        return None
    return o if cls is None or o.is_a(cls) else None


def refuse_anchor(d: JudgeDecision, records: Sequence[ReasonerRecord],
                  verdicts: Sequence[Verdict], sws: StructuredWorldState, *,
                  use_visual: bool = True) -> tuple[JudgeDecision, str | None]:
    """A commitment to an anchor goes to the best committable object of the Judge's ranking, else
    of the evidence tally, that a verdict speaks of (one nothing examined has the Reasoners' vote
    alone; a supported one first); with none, no commitment."""
    anchors = anchor_only(records)
    if d.action != "commit" or d.target_id not in anchors:
        return d, None
    cls = _sought(records)
    score, passes, _w = score_objects(records, verdicts, use_visual=use_visual)
    seen_of = examined(verdicts, use_visual=use_visual)
    order = [c.object_id for c in d.ranking] + sorted(score, key=lambda i: (-score[i], i))
    order = sorted(dict.fromkeys(i for i in order if i in seen_of),
                   key=lambda i: passes.get(i, 0) == 0)  # stable: supported first, else in order
    for cls_rule in (cls, None):
        for oid in order:
            o = _committable(oid, sws, anchors, cls_rule)
            if o is not None:
                note = f"commitment to anchor {d.target_id} refused: {oid} instead"
                return d.model_copy(update={
                    "target_id": oid, "target_xy": o.scoring_point,
                    "rationale": f"{d.rationale} [{note}]"}), note
    note = (f"commitment to anchor {d.target_id} refused: no other object any evidence speaks "
            "of to commit to")
    return d.model_copy(update={"action": "none", "target_id": None, "target_xy": None,
                                "rationale": f"{d.rationale} [{note}]"}), note


def tied_with(target_id: str, records: Sequence[ReasonerRecord], verdicts: Sequence[Verdict],
              sws: StructuredWorldState, *, margin: float,
              use_visual: bool = True) -> list[str]:
    """The committable objects whose tally differs from the target's by less than ``margin``,
    best first: the evidence does not tell them from it. The tally holds the target's exact name
    (`evidence.exact_own_names`), as the Judge's does: a named object that passed every check its
    unnamed look-alike passed is ahead by its name."""
    anchors = anchor_only(records)
    cls = _sought(records)
    score, _p, _w = score_objects(records, verdicts, use_visual=use_visual, sws=sws)
    mine = score.get(target_id, 0.0)
    return [i for i in sorted(score, key=lambda i: (-score[i], i))
            if i != target_id and abs(score[i] - mine) < margin
            and _committable(i, sws, anchors, cls) is not None]


def tie_extension(d: JudgeDecision, records: Sequence[ReasonerRecord],
                  verdicts: Sequence[Verdict], sws: StructuredWorldState, *,
                  extensions_left: int, margin: float,
                  use_visual: bool = True) -> tuple[JudgeDecision, str | None]:
    """A commitment whose target ties with other committable objects, while an extension is
    left, becomes an extension over the tied objects not yet seen from two views that a view can
    tell apart (`a_view_can_tell`)."""
    if d.action != "commit" or d.target_id is None or extensions_left <= 0:
        return d, None
    tied = tied_with(d.target_id, records, verdicts, sws, margin=margin, use_visual=use_visual)
    if not tied:
        return d, None
    seen = views(verdicts)
    asked = asked_kinds(records)
    # A view answers what the eye is asked; the map's answers (geometric) are the same from any,
    # and an object no request is about gets none (`a_view_can_tell`).
    presence = bool(sought_specs([c for r in records for c in r.interpretation.concepts]))
    look = [i for i in [d.target_id, *tied][:MAX_TIED] if seen.get(i, 0) < 2
            and a_view_can_tell(i, asked, sws, presence)]
    if not look:
        return d, None  # no tied object can look different: another pass cannot separate them
    note = (f"commitment to {d.target_id} on a {len(tied) + 1}-way tie (margin {margin:g}) "
            f"turned into an extension over {len(look)} object(s)")
    return JudgeDecision(pass_index=d.pass_index, action="extend", extension_object_ids=tuple(look),
                         ranking=d.ranking, via=d.via,
                         rationale=f"{d.rationale} [{note}]"), note
