"""The judge node's guard holds any Judge backend to the Judge's rules (issue 11): a commitment on
a tie while an extension is left becomes an extension over the tied objects, and a commitment to
an anchor is refused. The Judge here is a stub backend that always commits to what it is told;
the node (worlds_flow.nodes.judge) runs as the graph runs it."""

from __future__ import annotations

from types import MappingProxyType, SimpleNamespace

import pytest
from shapely.geometry import LineString, box
from worlds_flow.nodes.judge import judge
from worlds_flow.nodes.judge_guard import refuse_anchor, tie_extension

from worlds_flow.agents.base import AgentBackend, AgentsConfig
from worlds_flow.agents.grounding.facts import NAMED_TARGET_NOTE, OWN_NAME_NOTE
from worlds_flow.context import FlowContext
from worlds_flow.geo import LocalFrame
from worlds_flow.planning.contract import Contract
from worlds_flow.records import (
    Anchor,
    Candidate,
    Interpretation,
    JudgeDecision,
    Outcome,
    Pose,
    ReasonerRecord,
    Request,
    Verdict,
)
from worlds_flow.state import FlowState
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState

STREET = "osm:way/1"
HOUSES = ("osm:way/11", "osm:way/12", "osm:way/13")
FAR = "osm:way/19"  # a look-alike 6 km off, past what a 200-action budget can fly


def _o(oid: str, cls: str, geom, name: str | None = None) -> WorldObject:
    return WorldObject(id=oid, cls=cls, subtype="yes", footprint=geom,
                       names=MappingProxyType({"name": name} if name else {}),
                       tags=MappingProxyType({}))


@pytest.fixture(scope="module")
def prior() -> PriorLayer:
    objs = [_o(STREET, "road", LineString([(0, 0), (200, 0)]), "Elm Street"),
            *[_o(h, "building", box(20 + 40 * i, 5, 45 + 40 * i, 25))
              for i, h in enumerate(HOUSES)],
            _o(FAR, "building", box(6000, 5, 6025, 25))]
    return PriorLayer.from_objects(objs, LocalFrame(48.1, 11.5), source="memory:guard",
                                   content_hash="guard00001")


def _record(rid: str, order: tuple[str, ...], named: str | None = None) -> ReasonerRecord:
    street = Anchor(phrase="Elm Street", relation="along", named=True, cls="road",
                    object_ids=(STREET,))
    interp = Interpretation(target="house", target_class="building", anchors=(street,))
    cands = tuple(Candidate(object_id=o, score=0.9, justification=(
        f"{NAMED_TARGET_NOTE} as the target" if o == named else "along Elm Street: pass"))
        for o in order)
    return ReasonerRecord(reasoner_id=rid, seed=0, interpretation=interp, candidates=cands)


def _asked(r: ReasonerRecord, kind: str) -> ReasonerRecord:
    """``r`` asking one question of ``kind`` about each of its candidates."""
    return r.model_copy(update={"requests": tuple(
        Request(request_id=f"{r.reasoner_id}:q{k}", reasoner_id=r.reasoner_id,
                object_id=c.object_id, question="?", kind=kind)  # type: ignore[arg-type]
        for k, c in enumerate(r.candidates))})


def _verdicts(*ids: str, outcome: Outcome = Outcome.PASS) -> list[Verdict]:
    return [Verdict(request_id=f"q{k}", object_id=i, observation_ref="p0s0", outcome=outcome,
                    confidence=0.9, source="geometric") for k, i in enumerate(ids)]


class StubJudge:
    """A Judge backend that commits to one fixed object (as an LLM Judge may) and counts calls."""

    def __init__(self, target: str) -> None:
        self.target = target
        self.calls: list[int] = []

    def decide(self, *, instruction, records, verdicts, sws, pass_index, extensions_left,
               tighter=False) -> JudgeDecision:
        self.calls.append(extensions_left)
        return JudgeDecision(pass_index=pass_index, action="commit", target_id=self.target,
                             rationale="stub: always this one", via="judge")


def _run_node(prior: PriorLayer, stub: StubJudge, state: FlowState, max_extensions: int = 2,
              contract: Contract | None = None):
    trace: list[dict] = []
    cfg = SimpleNamespace(flow=SimpleNamespace(max_extensions=max_extensions),
                          mission=SimpleNamespace(instruction="a house on Elm Street"))
    ctx = FlowContext(cfg=cfg, prior=prior, observer=None, segmenter=None,  # type: ignore[arg-type]
                      agents=AgentBackend(reasoner=None, examiner=None, judge=stub,  # type: ignore[arg-type]
                                          name="stub", config=AgentsConfig()),
                      contract=contract or Contract(), planner=None,  # type: ignore[arg-type]
                      run=SimpleNamespace(trace=lambda node, **kw: trace.append(kw)),  # type: ignore[arg-type]
                      start=Pose(x=0, y=-200, z=50))
    out = judge(state, SimpleNamespace(context=ctx))  # type: ignore[arg-type]
    return out, trace[-1]


def _state(records: list[ReasonerRecord], verdicts: list[Verdict], used: int = 0) -> FlowState:
    return FlowState(start=Pose(x=0, y=-200, z=50), retained=[r.reasoner_id for r in records],
                     records={r.reasoner_id: r for r in records}, verdicts=verdicts,
                     extensions_used=used)


# --- the node with a stub backend ----------------------------------------------------------------
def test_a_commitment_on_a_tie_becomes_an_extension_over_the_tied_objects(prior) -> None:
    # Three Reasoners, each leading with a different house and asking the eye about each; every
    # house passes the same checks.
    recs = [_asked(r, "visual") for r in (_record("r0", HOUSES),
                                          _record("r1", HOUSES[1:] + HOUSES[:1]),
                                          _record("r2", HOUSES[2:] + HOUSES[:2]))]
    stub = StubJudge(HOUSES[0])
    out, tr = _run_node(prior, stub, _state(recs, _verdicts(*HOUSES)))
    d = out["decisions"][0]
    assert d.action == "extend", d
    assert set(d.extension_object_ids) == set(HOUSES)
    assert out["pass_index"] == 1 and out["extensions_used"] == 1
    assert "3-way tie" in tr["guard"]


def test_no_extension_left_or_a_clear_lead_keeps_the_commitment(prior) -> None:
    recs = [_record("r0", HOUSES), _record("r1", HOUSES[1:] + HOUSES[:1])]
    out, tr = _run_node(prior, StubJudge(HOUSES[0]), _state(recs, _verdicts(*HOUSES), used=2))
    assert out["decisions"][0].action == "commit" and tr["guard"] is None
    # House 1 passes; the others fail: no tie.
    verdicts = _verdicts(HOUSES[0]) + _verdicts(*HOUSES[1:], outcome=Outcome.FAIL)
    out, tr = _run_node(prior, StubJudge(HOUSES[0]), _state(recs, verdicts))
    assert out["decisions"][0].action == "commit" and tr["guard"] is None


def test_a_commitment_to_an_anchor_is_refused(prior) -> None:
    recs = [_record("r0", HOUSES)]
    verdicts = _verdicts(HOUSES[1]) + _verdicts(HOUSES[0], HOUSES[2], outcome=Outcome.FAIL)
    out, tr = _run_node(prior, StubJudge(STREET), _state(recs, verdicts), max_extensions=0)
    d = out["decisions"][0]
    assert d.action == "commit" and d.target_id == HOUSES[1], d
    assert d.target_xy is not None
    assert "anchor" in tr["guard"]


def test_an_anchor_refused_goes_only_to_an_object_the_evidence_speaks_of(prior) -> None:
    """No verdict is about any house (the Reasoners' vote alone ranks them): refusing the anchor
    must not move the commitment to an object nothing examined; no commitment instead. A house
    the evidence speaks of (here: it failed its check, the others were never examined) takes it."""
    recs = [_record("r0", HOUSES)]
    out, tr = _run_node(prior, StubJudge(STREET), _state(recs, []), max_extensions=0)
    d = out["decisions"][0]
    assert d.action == "none" and d.target_id is None, d
    assert "no other object any evidence speaks of" in tr["guard"]
    failed = _verdicts(HOUSES[2], outcome=Outcome.FAIL)
    out, tr = _run_node(prior, StubJudge(STREET), _state(recs, failed), max_extensions=0)
    assert out["decisions"][0].target_id == HOUSES[2]


def test_a_tie_out_of_the_budgets_reach_goes_to_the_tied_object_within_it(prior) -> None:
    """Two readings, each leading with another look-alike (no verdict separates them); the one
    the Judge picked lies 6 km off, past the budget: the commitment goes to the one within it.
    A clear lead, or no budget, keeps the commitment."""
    recs = [_record("r0", (FAR, HOUSES[0])), _record("r1", (HOUSES[0], FAR))]
    budget = Contract(action_budget=200)
    out, tr = _run_node(prior, StubJudge(FAR), _state(recs, [], used=2), contract=budget)
    d = out["decisions"][0]
    assert d.action == "commit" and d.target_id == HOUSES[0], d
    assert "reach" in tr["guard"]
    out, tr = _run_node(prior, StubJudge(FAR), _state(recs, [], used=2))
    assert out["decisions"][0].target_id == FAR and tr["guard"] is None
    out, _tr = _run_node(prior, StubJudge(FAR), _state(recs, _verdicts(FAR), used=2),
                         contract=budget)
    assert out["decisions"][0].target_id == FAR


# --- the guard's rules on their own --------------------------------------------------------------
def test_a_named_target_is_no_anchor_and_objects_seen_twice_are_not_extended(prior) -> None:
    sws = StructuredWorldState(prior)
    # The street itself is proposed as the named target: committing to it is allowed.
    recs = [_record("r0", (STREET, *HOUSES), named=STREET)]
    d = JudgeDecision(pass_index=0, action="commit", target_id=STREET)
    assert refuse_anchor(d, recs, [], sws) == (d, None)
    # A tie among houses each seen from two views: another pass cannot separate them.
    recs = [_record("r0", HOUSES), _record("r1", HOUSES[1:] + HOUSES[:1])]
    seen = [Verdict(request_id=f"v{k}{n}", object_id=h, observation_ref=f"p{n}s0",
                    outcome=Outcome.PASS, confidence=0.9, source="visual")
            for k, h in enumerate(HOUSES) for n in range(2)]
    d = JudgeDecision(pass_index=1, action="commit", target_id=HOUSES[0])
    assert tie_extension(d, recs, seen, sws, extensions_left=1, margin=0.15) == (d, None)


def test_a_tie_of_objects_asked_only_map_questions_is_not_looked_at_again(prior) -> None:
    """A view answers what the eye is asked; a geometric question has the map's answer from
    any view, so houses asked only those stay tied however often they are flown to (monaco v2
    004 flew two extensions over two buildings that passed every map fact)."""
    base = [_record("r0", HOUSES), _record("r1", HOUSES[1:] + HOUSES[:1]),
            _record("r2", HOUSES[2:] + HOUSES[:2])]
    out, tr = _run_node(prior, StubJudge(HOUSES[0]),
                        _state([_asked(r, "geometric") for r in base], _verdicts(*HOUSES)))
    assert out["decisions"][0].action == "commit" and tr["guard"] is None
    out, tr = _run_node(prior, StubJudge(HOUSES[0]),
                        _state([_asked(r, "visual") for r in base], _verdicts(*HOUSES)))
    assert out["decisions"][0].action == "extend" and "3-way tie" in tr["guard"]
    # No request is about them: a view of them gets no verdict at all (synthetic munich v1 012
    # and demo 015 flew two extensions of four stops each that served no request, and the
    # budget ran out before the commitment leg)
    out, tr = _run_node(prior, StubJudge(HOUSES[0]), _state(base, _verdicts(*HOUSES)))
    assert out["decisions"][0].action == "commit" and tr["guard"] is None, tr


def test_a_target_ahead_by_its_exact_name_is_no_tie(prior) -> None:
    """The Judge counts the target's exact name on the map as a map fact (`evidence.W_NAME`); the
    guard reads the same tally, so a named house whose unnamed neighbour passed every check it
    passed (the house and the street asked of both alike) is ahead by its name, not tied with it,
    and no tie-breaking extension is flown (munich v8 008 flew a second pass over the named house
    and its look-alike that the Judge had already told apart by the name)."""
    named = "osm:way/21"
    objs = [_o(STREET, "road", LineString([(0, 0), (200, 0)]), "Elm Street"),
            _o(named, "building", box(20, 5, 45, 25), "Rose Cottage"),
            _o(HOUSES[1], "building", box(60, 5, 85, 25))]
    own = PriorLayer.from_objects(objs, LocalFrame(48.1, 11.5), source="memory:guard-name",
                                  content_hash="guard00002")
    street = Anchor(phrase="Elm Street", relation="along", named=True, cls="road",
                    object_ids=(STREET,))
    interp = Interpretation(target="house", target_class="building", target_name="Rose Cottage",
                            anchors=(street,))
    recs = [_asked(ReasonerRecord(
        reasoner_id=rid, seed=0, interpretation=interp,
        candidates=(Candidate(object_id=named, score=1.0, justification=OWN_NAME_NOTE),
                    Candidate(object_id=HOUSES[1], score=0.7,
                              justification="along Elm Street: pass"))), "visual")
        for rid in ("r0", "r1", "r2")]
    verdicts = [Verdict(request_id=f"q{k}", object_id=i, observation_ref="p0s0",
                        outcome=Outcome.PASS, confidence=0.9, source=src)
                for k, (i, src) in enumerate([(named, "visual"), (named, "geometric"),
                                              (HOUSES[1], "visual"), (HOUSES[1], "geometric")])]
    out, tr = _run_node(own, StubJudge(named), _state(recs, verdicts))
    assert out["decisions"][0].action == "commit", tr
    assert out["decisions"][0].target_id == named and tr["guard"] is None, tr
    # Without the name on the map the two are tied, and the guard still extends.
    anon = PriorLayer.from_objects([objs[0], _o(named, "building", box(20, 5, 45, 25)), objs[2]],
                                   LocalFrame(48.1, 11.5), source="memory:guard-anon",
                                   content_hash="guard00003")
    out, tr = _run_node(anon, StubJudge(named), _state(recs, verdicts))
    assert out["decisions"][0].action == "extend" and "tie" in tr["guard"], tr
