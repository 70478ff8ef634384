"""Heuristic Reasoner on the hand-built world: grounding, Ask, seeds, update, id validation."""

from __future__ import annotations

from worlds_flow.agents.base import AgentsConfig, make_agents
from worlds_flow.agents.geometric_requests import parse_geo
from worlds_flow.agents.heuristic_reasoner import cite
from worlds_flow.records import Candidate, Outcome, Verdict
from worlds_flow.sws.records import AgentRecordStore
from worlds_flow.sws.runtime import Detection, PerceptionWriter, RuntimeLayer


def _plan(sws, text: str, seed: int = 0, **cfg):
    agents = make_agents(AgentsConfig(**cfg))
    return agents.reasoner.plan(text, sws, reasoner_id=f"r{seed}", seed=seed), agents


def test_ground_named_anchor_and_relation(sws) -> None:
    rec, agents = _plan(sws, "the church west of Hotel Alpha")
    anchors = {a.phrase: a for a in rec.interpretation.anchors}
    assert anchors["Hotel Alpha"].object_ids == ("osm:way/1",)
    assert rec.leading is not None and rec.leading.object_id == "osm:way/2"
    assert "west of Hotel Alpha: pass" in rec.leading.justification
    assert agents.usage.as_dict()["reasoner"]["requests"] == 1


def test_ground_road_keeps_all_segments(sws) -> None:
    rec, _ = _plan(sws, "a house on Priory Road")
    ids = next(a.object_ids for a in rec.interpretation.anchors if a.phrase == "Priory Road")
    assert set(ids) == {"osm:way/7", "osm:way/8"}


def test_absent_target_is_grounded_through_context(sws) -> None:
    rec, _ = _plan(sws, "find my red SUV in the parking lot next to Hotel Alpha")
    assert not rec.interpretation.in_prior
    assert rec.leading is not None and rec.leading.object_id == "osm:way/3"  # the adjacent lot
    assert rec.context_ids and rec.context_ids[0] == "osm:way/3"
    vis = [r for r in rec.requests if r.kind == "visual" and r.object_id == "osm:way/3"]
    assert vis and vis[0].concept == "red suv" and "red suv" in vis[0].question


def test_requests_name_existing_objects_and_parse(sws) -> None:
    for text in ("the church west of Hotel Alpha", "a house with a red roof north of Hotel Alpha",
                 "the building between St Mary and the parking lot next to Hotel Alpha",
                 "a white van on Mill Lane"):
        rec, _ = _plan(sws, text)
        assert rec.valid, text
        for r in rec.requests:
            assert sws.exists(r.object_id)
            assert r.request_id.startswith(f"{rec.reasoner_id}:q")
            if r.kind == "geometric":
                spec = parse_geo(r.question)
                assert spec is not None and all(sws.exists(i) for i in spec[1])
    rec, _ = _plan(sws, "a house with a red roof north of Hotel Alpha")
    assert rec.leading.object_id == "osm:way/5"
    assert any(r.concept == "red roof" and r.object_id == "osm:way/5" for r in rec.requests)


def test_seeds_diversify_deterministically(sws) -> None:
    text = "a car parked next to the Kiosk"  # two kiosks of equal name and size
    picks = {s: _plan(sws, text, seed=s)[0] for s in range(6)}
    leads = {next(a.object_ids for a in r.interpretation.anchors)[0] for r in picks.values()}
    assert leads == {"osm:way/10", "osm:way/11"}
    again = _plan(sws, text, seed=3)[0]
    assert again == picks[3]


def test_unknown_id_is_returned_and_never_stored(sws) -> None:
    store = AgentRecordStore(sws)
    kept, errors = cite(store, "r0", [
        Candidate(object_id="osm:way/3", score=0.5, justification="x"),
        Candidate(object_id="osm:way/33", score=0.9, justification="y")])
    assert [c.object_id for c in kept] == ["osm:way/3"]
    assert errors and "osm:way/33" in errors[0] and "did you mean" in errors[0]
    assert [c.object_id for c in store.record("r0").candidates] == ["osm:way/3"]


def test_plan_drops_a_cited_unknown_id(sws, monkeypatch) -> None:
    import worlds_flow.agents.heuristic_reasoner as hr

    real = hr.ground

    def bad_ground(*a, **k):
        g = real(*a, **k)
        g.candidates.insert(0, Candidate(object_id="osm:way/404", score=1.0, justification="bad"))
        return g

    monkeypatch.setattr(hr, "ground", bad_ground)
    rec, _ = _plan(sws, "the church west of Hotel Alpha")
    assert "osm:way/404" not in {c.object_id for c in rec.candidates}
    assert any("osm:way/404" in u for u in rec.unresolved)


def _with_red_suv(sws, at=(30.0, 10.0)):
    x, y = at
    det = Detection(concept="red suv", cls="vehicle", subtype="suv", attributes={"colour": "red"},
                    footprint_wkt=f"POLYGON(({x-1} {y-2},{x+1} {y-2},{x+1} {y+2},{x-1} {y+2},"
                                  f"{x-1} {y-2}))", score=0.9, observation_ref="p0s0")
    layer, ids = PerceptionWriter().apply(RuntimeLayer(), [det])
    return sws.with_runtime(layer), ids[0], det


def test_update_promotes_the_object_a_verdict_names(sws) -> None:
    rec, agents = _plan(sws, "find my red SUV in the parking lot next to Hotel Alpha")
    sws2, rt, _det = _with_red_suv(sws)
    q = next(r for r in rec.requests if r.object_id == "osm:way/3" and r.kind == "visual")
    v = Verdict(request_id=q.request_id, object_id="osm:way/3", observation_ref="p0s0",
                outcome=Outcome.PASS, confidence=0.9, other_object_id=rt)
    new = agents.reasoner.update(rec, [v], sws2)
    assert new.leading.object_id == rt
    assert any(n.object_id == rt for n in new.evidence)
    # idempotent: the same verdict again adds nothing
    again = agents.reasoner.update(new, [v], sws2)
    assert len(again.evidence) == len(new.evidence)


def test_update_without_examiner_uses_perception_only(sws) -> None:
    rec, agents = _plan(sws, "find my red SUV in the parking lot next to Hotel Alpha",
                        examiner=False)
    sws2, rt, _ = _with_red_suv(sws)
    q = next(r for r in rec.requests if r.kind == "visual")
    v = Verdict(request_id=q.request_id, object_id=q.object_id, observation_ref="p0s0",
                outcome=Outcome.FAIL, confidence=1.0)
    new = agents.reasoner.update(rec, [v], sws2)
    assert all(n.source != f"{q.request_id}@p0s0" for n in new.evidence)  # visual ignored
    assert any(n.source == f"runtime:{rt}" and n.weight > 0 for n in new.evidence)
    assert new.leading.object_id in (rt, "osm:way/3")


def test_runtime_evidence_needs_every_feature(sws) -> None:
    """A blue SUV in the lot is no evidence for the red SUV sought (concept "suv" alone is not)."""
    rec, agents = _plan(sws, "find my red SUV in the parking lot next to Hotel Alpha",
                        examiner=False)
    assert "suv" in rec.interpretation.concepts  # the generic concept is proposed too
    det = Detection(concept="suv", cls="vehicle", subtype="suv", attributes={"colour": "blue"},
                    footprint_wkt="POLYGON((29 8,31 8,31 12,29 12,29 8))", score=0.9,
                    observation_ref="p0s0")
    layer, _ids = PerceptionWriter().apply(RuntimeLayer(), [det])
    new = agents.reasoner.update(rec, [], sws.with_runtime(layer))
    assert not any(n.source.startswith("runtime:") for n in new.evidence)
    assert new.leading.object_id == "osm:way/3"


_SCRIPT = """
from tests.agents.conftest import build_prior
from tests.agents.test_heuristic_reasoner import _with_red_suv
from worlds_flow.agents import make_agents
from worlds_flow.sws.state import StructuredWorldState
sws = StructuredWorldState(build_prior())
a = make_agents()
rec = a.reasoner.plan("find my red SUV in the parking lot next to Hotel Alpha or Mill Lane", sws,
                      reasoner_id="r2", seed=2)
sws2, _rt, _d = _with_red_suv(sws, at=(43.5, 10.0))  # by the lot and the lane
print(a.reasoner.update(rec, [], sws2).model_dump_json())
"""


def test_same_record_in_processes_with_other_hash_seeds() -> None:
    """Checkpoint resume re-runs agents in a new process: their output must not depend on
    PYTHONHASHSEED (set iteration order)."""
    import os
    import subprocess
    import sys
    from pathlib import Path

    root = Path(__file__).resolve().parents[2]
    outs = []
    for hs in ("1", "2"):
        env = {**os.environ, "PYTHONHASHSEED": hs, "PYTHONPATH": str(root)}
        p = subprocess.run([sys.executable, "-c", _SCRIPT], env=env, cwd=root,
                           capture_output=True, text=True, timeout=120)
        assert p.returncode == 0, p.stderr[-2000:]
        outs.append(p.stdout)
    assert outs[0] == outs[1] and '"runtime:rt:1"' in outs[0]


def test_a_vehicle_near_a_place_is_looked_for_at_the_kerb_of_nearby_streets(sws) -> None:
    """"parked near X": the drivable streets around X are context, not only the lots."""
    rec, _ = _plan(sws, "Find the black van parked not far from Hotel Alpha")
    ctx = set(rec.context_ids)
    assert "osm:way/3" in ctx  # the lot beside the hotel
    assert ctx & {"osm:way/7", "osm:way/8"} and "osm:way/9" in ctx  # Priory Road, Mill Lane
    asked = {r.object_id for r in rec.requests if r.kind == "visual"}
    assert asked & {"osm:way/7", "osm:way/8", "osm:way/9"}
    # "in the parking lot of X" keeps the lots only.
    rec, _ = _plan(sws, "my red SUV in the parking lot next to Hotel Alpha")
    assert not set(rec.context_ids) & {"osm:way/7", "osm:way/8", "osm:way/9"}


def test_seeds_lead_with_different_context_objects(sws) -> None:
    """Context guesses are near-equal: Reasoners with other seeds lead with other ones."""
    text = "a white van parked near Hotel Alpha"
    leads = {_plan(sws, text, seed=s)[0].candidates[0].object_id for s in range(8)}
    assert len(leads) >= 2
    assert _plan(sws, text, seed=5)[0] == _plan(sws, text, seed=5)[0]


def test_parking_with_a_vehicle_feature_asks_for_the_vehicle_in_it(sws) -> None:
    rec, _ = _plan(sws, "There is a red SUV parked in a parking area near Hotel Alpha; take me "
                        "to that parking area")
    assert rec.interpretation.in_prior and rec.leading.object_id == "osm:way/3"
    vis = [r for r in rec.requests if r.kind == "visual" and r.object_id == "osm:way/3"]
    assert vis and vis[0].concept == "red suv"


def test_a_vehicle_in_a_place_sought_is_evidence_for_the_place(sws) -> None:
    rec, agents = _plan(sws, "The parking area near Hotel Alpha, the one with the red SUV",
                        examiner=False)
    sws2, rt, _det = _with_red_suv(sws)
    new = agents.reasoner.update(rec, [], sws2)
    assert any(n.source == f"runtime:{rt}" and n.object_id == "osm:way/3" for n in new.evidence)
    assert rt not in {c.object_id for c in new.candidates}
    assert new.leading.object_id == "osm:way/3"


def test_a_building_standing_in_an_anchor_park_is_a_candidate() -> None:
    """Only parts of an anchor building are left out; a pavilion in the named garden is not."""
    from shapely.geometry import box

    from tests.agents.conftest import FRAME, obj
    from worlds_flow.sws.prior import PriorLayer
    from worlds_flow.sws.state import StructuredWorldState

    prior = PriorLayer.from_objects([
        obj("osm:way/1", "park", None, box(0, 0, 100, 100), "Botanic Garden", leisure="garden"),
        obj("osm:way/2", "building", "yes", box(40, 40, 52, 50), building="yes"),
        obj("osm:way/3", "building", "yes", box(130, 0, 140, 10), building="yes"),
        obj("osm:way/4", "building", "cathedral", box(200, 0, 240, 40), "Great Minster",
            building="cathedral"),
        obj("osm:way/5", "building", "yes", box(210, 10, 220, 20), building="yes"),  # a part
        obj("osm:way/6", "building", "yes", box(250, 0, 260, 10), building="yes"),
    ], FRAME, source="memory:park-world", content_hash="parkworld01")
    world = StructuredWorldState(prior)
    rec, _ = _plan(world, "the building adjacent to Botanic Garden that has a brown hip roof")
    assert "osm:way/2" in {c.object_id for c in rec.candidates}
    rec, _ = _plan(world, "the building next to Great Minster")
    ids = {c.object_id for c in rec.candidates}
    assert "osm:way/6" in ids and "osm:way/5" not in ids


def test_an_unmapped_pool_is_sought_beside_the_houses_near_the_anchor(sws) -> None:
    """The map holds no pool near Hotel Alpha: the houses around it are asked about instead."""
    rec, agents = _plan(sws, "There is a house with a pool near Hotel Alpha; find the pool")
    assert rec.interpretation.target_class == "swimming_pool"
    ids = {c.object_id for c in rec.candidates}
    assert {"osm:way/5", "osm:way/6"} <= ids and set(rec.context_ids) == ids
    vis = [r for r in rec.requests if r.kind == "visual" and r.object_id == "osm:way/5"]
    assert vis and vis[0].concept == "pool" and "Is there a pool" in vis[0].question
    # A pool perception found beside a house near the anchor is what the Judge commits to.
    det = Detection(concept="pool", cls="swimming_pool", subtype=None, attributes={},
                    footprint_wkt="POLYGON((2 44,8 44,8 48,2 48,2 44))", score=0.9,
                    observation_ref="p0s0")
    layer, nodes = PerceptionWriter().apply(RuntimeLayer(), [det])
    sws2 = sws.with_runtime(layer)
    new = agents.reasoner.update(rec, [], sws2)
    d = agents.judge.decide(instruction="x", records=[new], verdicts=[], sws=sws2, pass_index=0,
                            extensions_left=0)
    assert d.action == "commit" and d.target_id == nodes[0]


def test_seeds_order_equally_plausible_candidates_differently() -> None:
    """Three houses beside the shop, a few hundredths apart in score ("large": 100, 75, 50 m²):
    each seed leads with its own one instead of every Reasoner probing the same; a house far
    beyond the band never leads."""
    from shapely.geometry import box

    from tests.agents.conftest import FRAME, obj
    from worlds_flow.sws.prior import PriorLayer
    from worlds_flow.sws.state import StructuredWorldState

    prior = PriorLayer.from_objects([
        obj("osm:way/1", "shop", "bakery", box(0, 0, 20, 10), "Corner Bakery", shop="bakery"),
        obj("osm:way/10", "building", "yes", box(0, 12, 10, 22), building="yes"),  # 100 m²
        obj("osm:way/11", "building", "yes", box(12, 12, 22, 19.5), building="yes"),  # 75 m²
        obj("osm:way/12", "building", "yes", box(-12, 0, -2, 5), building="yes"),  # 50 m²
        obj("osm:way/13", "building", "yes", box(22, 0, 24, 2), building="yes"),  # 4 m²
    ], FRAME, source="memory:terrace-world", content_hash="terraceworld01")
    world = StructuredWorldState(prior)
    text = "the large building next to Corner Bakery"
    leads = {_plan(world, text, seed=s, max_requests=3)[0].candidates[0].object_id
             for s in range(0, 8 * 7919, 7919)}
    assert len(leads) >= 2 and leads <= {"osm:way/10", "osm:way/11", "osm:way/12"}
    assert _plan(world, text, seed=7919)[0] == _plan(world, text, seed=7919)[0]
