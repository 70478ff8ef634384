"""The evidence tally every Judge reads the same way (backend-neutral): the Reasoners' votes and
the Examiner's verdicts per object, which objects are anchors only, and how many views each object
has visual verdicts from. The heuristic Judge ranks by it; the judge node's guard
(`worlds_flow.nodes.judge_guard`) uses it to tell a tie or an anchor in any backend's decision.

    score = W_VOTE * vote + Σ_verdicts w(source) * s(outcome) * confidence

vote is the mean over records of 1 / (1 + rank); a verdict counts +1 (PASS) / -1 (FAIL) / 0
(UNKNOWN), visual weight 1.0, geometric 0.6; the object a verdict names as ``other_object_id``
receives PASS credit at ``W_OTHER``. A geometric check of a relation to an object another reading
takes as the target by its own name carries no weight (`relations_to_own_targets`). An object a
reading takes as the target by its own name, which the map gives it exactly, gains ``W_NAME`` per
such reading (`exact_own_names`).
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence

from worlds_flow.agents.geometric_requests import parse_geo
from worlds_flow.agents.grounding.facts import NAMED_TARGET_NOTE, OWN_NAME_NOTE
from worlds_flow.agents.grounding.names import own_names
from worlds_flow.errors import UnknownIdError
from worlds_flow.records import Outcome, ReasonerRecord, Verdict
from worlds_flow.sws.model import Provenance
from worlds_flow.sws.names import normalize_name
from worlds_flow.sws.state import StructuredWorldState

W_VOTE = 0.3
W_OTHER = 0.9
W_SOURCE = {"visual": 1.0, "geometric": 0.6}
# The target's exact name on the map is the strongest map fact: worth two geometric checks passed,
# so a look-alike that passes one relation the named object misses ("beside" 3.4 m against a 3 m
# limit, the end of a funicular whose last piece the map spells otherwise) does not outrank it,
# while one that passes two it fails still does.
W_NAME = 2 * W_SOURCE["geometric"]
_SIGN = {Outcome.PASS: 1.0, Outcome.FAIL: -1.0, Outcome.UNKNOWN: 0.0}


def named_targets(records: Sequence[ReasonerRecord]) -> set[str]:
    """Objects some Reasoner proposes as the target the instruction names ("Lasipalatsi on
    Postikatu", "the swimming stadium, the Stade Nautique")."""
    return {c.object_id for r in records for c in r.candidates
            if NAMED_TARGET_NOTE in c.justification}


def anchor_only(records: Sequence[ReasonerRecord]) -> set[str]:
    """Objects the instruction uses to locate the target (anchors) that no Reasoner proposes as
    the target itself (a named target). They are never committed."""
    anchors = {i for r in records for a in r.interpretation.anchors for i in a.object_ids}
    return anchors - named_targets(records)


def readable(records: Sequence[ReasonerRecord]) -> bool:
    """Some Reasoner read what is sought (a class) or where (a grounded anchor)."""
    return any(r.interpretation.target_class or any(a.object_ids for a in r.interpretation.anchors)
               for r in records)


def relations_to_own_targets(records: Sequence[ReasonerRecord]) -> set[str]:
    """Geometric requests whose relation is to an object some reading takes as the target by its
    own name ("near Deloitte Building" asked by a reading that anchored on it while the others
    read that name as the target's): passing such a check places an object beside the target,
    which says nothing of whether it is the target."""
    own = {c.object_id for r in records for c in r.candidates
           if OWN_NAME_NOTE in c.justification}
    out: set[str] = set()
    for r in records:
        for q in r.requests:
            geo = parse_geo(q.question)
            if geo is not None and own & (set(geo[1]) - {q.object_id}):
                out.add(q.request_id)
    return out


def guessed_relations_of_own_target(records: Sequence[ReasonerRecord]) -> set[str]:
    """Geometric requests about the one object the readings take as the target by its own name
    whose relation is to a generic anchor only ("the National X Memorial ... right by the
    river": the waterway nearest the named street): which object of a class the words mean is
    the reading's guess, the name is not, so failing such a check does not rule the named
    object out. Where several objects carry the name, the relation is what tells them apart."""
    own = {c.object_id for r in records for c in r.candidates
           if OWN_NAME_NOTE in c.justification}
    if len(own) != 1:
        return set()
    out: set[str] = set()
    for r in records:
        anchors = r.interpretation.anchors
        named = {i for a in anchors if a.named for i in a.object_ids}
        generic = [set(a.object_ids) for a in anchors if not a.named and a.object_ids]
        for q in r.requests:
            geo = parse_geo(q.question)
            if geo is None or q.object_id not in own:
                continue
            ids = set(geo[1])
            if ids and not ids & named and any(ids <= g for g in generic):
                out.add(q.request_id)
    return out


def exact_own_names(records: Sequence[ReasonerRecord],
                    sws: StructuredWorldState) -> dict[str, int]:
    """Per object, the readings that take it as the target by its own name (``OWN_NAME_NOTE``)
    where the map gives it that name exactly, not a near-spelling or a longer name that holds
    it ("Largo X" stated, "Largo X" mapped): counted per reading, as its verdicts are."""
    out: dict[str, int] = defaultdict(int)
    for r in records:
        it = r.interpretation
        stated = {normalize_name(a.phrase) for a in it.anchors if a.named}
        if it.target_name:
            stated.add(normalize_name(it.target_name))
        for c in r.candidates:
            if OWN_NAME_NOTE not in c.justification:
                continue
            try:
                o = sws.get(c.object_id)
            except UnknownIdError:
                continue
            if any(n in stated for n, _w in own_names(o)):
                out[c.object_id] += 1
    return dict(out)


def score_objects(
    records: Sequence[ReasonerRecord],
    verdicts: Sequence[Verdict],
    *,
    use_visual: bool = True,
    sws: StructuredWorldState | None = None,
) -> tuple[dict[str, float], dict[str, int], dict[str, list[str]]]:
    """Per object: score, number of PASS verdicts, and the reasons (for the ranking). With
    ``sws``, the target's exact name counts (`exact_own_names`)."""
    score: dict[str, float] = defaultdict(float)
    passes: dict[str, int] = defaultdict(int)
    why: dict[str, list[str]] = defaultdict(list)
    n = max(1, len(records))
    for r in records:
        for rank, c in enumerate(r.candidates):
            score[c.object_id] += W_VOTE / (1 + rank) / n
    for oid in list(score):
        why[oid].append(f"vote {score[oid]:.2f}")
    for oid, k in (exact_own_names(records, sws) if sws is not None else {}).items():
        score[oid] += W_NAME * k
        why[oid].append(f"its exact name, as the target (+{W_NAME * k:.2f})")
    beside_target = relations_to_own_targets(records)
    guessed = guessed_relations_of_own_target(records)
    # The latest verdict per (request, observation) counts once.
    for v in verdicts:
        if v.source == "visual" and not use_visual:
            continue
        if v.source == "geometric" and v.request_id in beside_target:
            why[v.object_id].append(f"{v.request_id}: a relation to a named target, no weight")
            continue
        if v.outcome is Outcome.FAIL and v.request_id in guessed:
            why[v.object_id].append(f"{v.request_id}: a generic anchor fails the named target, "
                                    "no weight")
            continue
        w = W_SOURCE.get(v.source, 0.5) * v.confidence
        s = _SIGN[v.outcome]
        score[v.object_id] += s * w
        if v.outcome is Outcome.PASS:
            passes[v.object_id] += 1
        if s:
            why[v.object_id].append(f"{v.request_id} {v.outcome.value} {v.confidence:.2f}")
        if v.other_object_id and v.other_object_id != v.object_id:
            credit = W_OTHER * w * (1.0 if v.outcome is Outcome.PASS else 0.6)
            score[v.other_object_id] += credit
            passes[v.other_object_id] += 1
            why[v.other_object_id].append(f"named by {v.request_id} ({v.outcome.value})")
    return dict(score), dict(passes), dict(why)


def examined(verdicts: Sequence[Verdict], *, use_visual: bool = True) -> set[str]:
    """Objects some counted verdict is about or names: what the evidence speaks of at all (an
    object outside it has only the Reasoners' vote)."""
    out: set[str] = set()
    for v in verdicts:
        if v.source == "visual" and not use_visual:
            continue
        out.add(v.object_id)
        if v.other_object_id:
            out.add(v.other_object_id)
    return out


def views(verdicts: Sequence[Verdict]) -> dict[str, int]:
    """How many distinct observations each object has visual verdicts from."""
    refs: dict[str, set[str]] = defaultdict(set)
    for v in verdicts:
        if v.source == "visual":
            refs[v.object_id].add(v.observation_ref)
    return {k: len(r) for k, r in refs.items()}


def asked_kinds(records: Sequence[ReasonerRecord]) -> dict[str, str]:
    """Each object some request is about: "visual" when any question about it is for the eye,
    else "geometric" (only the map answers it, the same from any view)."""
    out: dict[str, str] = {}
    for r in records:
        for q in r.requests:
            if out.get(q.object_id) != "visual":
                out[q.object_id] = q.kind
    return out


def a_view_can_tell(oid: str, asked: dict[str, str], sws: StructuredWorldState,
                    presence: bool) -> bool:
    """Whether another view of ``oid`` can change its tally: a question about it is for the eye
    (the map answers a geometric one alike from any view), or perception may find something in
    it: what it saw (a runtime node, whose detections another view adds to), or, when a
    presence is sought (``presence``: a vehicle, a pool, a tree, a court), any object, as what
    it finds there counts for the place without a verdict. Else a map object no request is
    about gets nothing from any view: the Examiner answers requests only."""
    if oid in asked:
        return asked[oid] == "visual"
    return presence or (sws.exists(oid) and sws.get(oid).provenance is Provenance.RUNTIME)
