"""The Judge and a kind the map settles (issue 11, vancouver-unseen-v5 009): "the multi-storey
parkade" against car parks the map tags parking=surface. The tag says what each lot is; a tally
of relation checks that favours a surface lot by a wrongly grounded anchor does not make it a
multi-storey one."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.conftest import FRAME, obj
from worlds_flow.agents.base import make_agents
from worlds_flow.agents.grounding.kinds import settled_against
from worlds_flow.agents.heuristic_ask import ask
from worlds_flow.records import (
    Anchor,
    Candidate,
    Interpretation,
    Outcome,
    ReasonerRecord,
    Verdict,
)
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState


def _lots_world() -> StructuredWorldState:
    objs = [
        obj("osm:way/30", "parking", "multi-storey", box(0, 30, 40, 60), "Parkade",
            amenity="parking", parking="multi-storey"),
        obj("osm:way/31", "parking", "surface", box(0, -80, 30, -60), amenity="parking",
            parking="surface"),
        obj("osm:way/32", "parking", "surface", box(40, -80, 70, -60), amenity="parking",
            parking="surface"),
        obj("osm:way/33", "park", "garden", box(0, 0, 30, 20), "Village Garden",
            leisure="garden"),
        obj("osm:way/34", "road", "secondary", LineString([(-20, -100), (-20, 100)]),
            "Burrard Street", highway="secondary"),
        obj("osm:way/35", "building", "yes", box(0, -110, 60, -90), building="yes"),
    ]
    return StructuredWorldState(PriorLayer.from_objects(
        objs, FRAME, source="memory:lots-world", content_hash="lotsworld01"))


def _v(rid: str, oid: str, out: Outcome, source: str = "geometric",
       conf: float = 0.9) -> Verdict:
    return Verdict(request_id=rid, object_id=oid, observation_ref="p0s0", outcome=out,
                   confidence=conf, source=source)  # type: ignore[arg-type]


def test_a_lot_the_map_tags_surface_is_not_the_multi_storey_sought() -> None:
    """Every reading ranks the Parkade first; the surface lots pass both checks of the wrongly
    grounded "hospital" (a plain building beside them), the Parkade fails that one, and the eye
    cannot say whether a lot is a multi-storey (UNKNOWN). The Judge commits to the Parkade."""
    interp = Interpretation(target="parkade", target_class="parking",
                            target_subtype="multi-storey", in_prior=True)
    cands = (("osm:way/30", 0.6), ("osm:way/31", 0.48), ("osm:way/32", 0.47))
    recs = [ReasonerRecord(reasoner_id=f"r{k}", seed=k, interpretation=interp,
                           candidates=tuple(Candidate(object_id=i, score=s, justification="")
                                            for i, s in cands)) for k in range(3)]
    vs = []
    for k in range(3):
        vs += [_v(f"r{k}:q1", "osm:way/30", Outcome.PASS), _v(f"r{k}:q2", "osm:way/30",
                                                               Outcome.FAIL),
               _v(f"r{k}:q3", "osm:way/30", Outcome.PASS)]
        for n, lot in enumerate(("osm:way/31", "osm:way/32")):
            vs += [_v(f"r{k}:q{4 + 3 * n}", lot, Outcome.PASS),
                   _v(f"r{k}:q{5 + 3 * n}", lot, Outcome.PASS),
                   _v(f"r{k}:q{6 + 3 * n}", lot, Outcome.UNKNOWN, "visual", 0.2)]
    d = make_agents().judge.decide(instruction="x", records=recs, verdicts=vs,
                                   sws=_lots_world(), pass_index=0, extensions_left=2)
    assert d.action == "commit" and d.target_id == "osm:way/30", d.ranking


def test_only_a_kind_the_map_states_otherwise_is_settled() -> None:
    """A surface lot is settled against "multi-storey"; a pitch with no sport tag is open for
    "soccer"; a building's use is not settled by its building=* value (mappers tag an office
    block building=commercial)."""
    world = _lots_world()
    assert settled_against(world.get("osm:way/31"), "multi-storey")
    assert not settled_against(world.get("osm:way/30"), "multi-storey")
    pitch = obj("osm:way/40", "pitch", "pitch", box(0, 0, 10, 10), leisure="pitch")
    assert not settled_against(pitch, "soccer")
    tennis = obj("osm:way/41", "pitch", "tennis", box(0, 0, 10, 10), leisure="pitch",
                 sport="tennis")
    assert settled_against(tennis, "soccer")
    office = obj("osm:way/42", "building", "commercial", box(0, 0, 10, 10),
                 building="commercial")
    assert not settled_against(office, "office")


def test_no_stop_is_spent_on_a_lot_the_map_settles_as_another_kind() -> None:
    """Ask: the surface lots stand within the ask band of the Parkade on the relations, but the
    Judge never commits them while the Parkade is a candidate, so no question (and no stop, a
    flight of 230 m in vancouver-unseen-v5 009) is spent on them."""
    interp = Interpretation(target="parkade", target_class="parking",
                            target_subtype="multi-storey", in_prior=True,
                            anchors=(Anchor(phrase="Burrard Street", relation="near",
                                            object_ids=("osm:way/34",)),))
    cands = tuple(Candidate(object_id=i, score=s, justification="")
                  for i, s in (("osm:way/30", 0.6), ("osm:way/31", 0.48), ("osm:way/32", 0.47)))
    reqs = ask(interp, interp.anchors, cands, _lots_world(), reasoner_id="r0")
    assert reqs and {q.object_id for q in reqs} == {"osm:way/30"}, reqs
    # Guard: with only lots of another kind, they are asked (the Judge falls back on them)
    reqs = ask(interp, interp.anchors, cands[1:], _lots_world(), reasoner_id="r0")
    assert {q.object_id for q in reqs} == {"osm:way/31", "osm:way/32"}, reqs
