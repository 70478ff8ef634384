"""Heuristic Examiner on drawn and rendered images; heuristic Judge on weighted evidence."""

from __future__ import annotations

import numpy as np

from worlds_flow.agents.base import AgentsConfig, make_agents
from worlds_flow.agents.heuristic_examiner import HeuristicExaminer, full_mask
from worlds_flow.perception import lexicon
from worlds_flow.records import (
    Anchor,
    Candidate,
    Interpretation,
    Observation,
    Outcome,
    ReasonerRecord,
    Request,
    Verdict,
    View,
)
from worlds_flow.sws.runtime import Detection, PerceptionWriter, RuntimeLayer

GSD = 0.25


def _obs(cx: float, cy: float, alt: float = 30.0, ref: str = "p0s0") -> Observation:
    px = int(round(2 * alt / GSD))
    return Observation(ref=ref, view=View(view_id=ref, x=cx, y=cy, alt=alt), image_path="mem",
                       sha256="0", width_px=px, height_px=px, x_min=cx - alt, y_max=cy + alt,
                       gsd_m=GSD)


def _req(oid: str, q: str, concept: str | None, rid: str = "r0:q1") -> Request:
    return Request(request_id=rid, reasoner_id="r0", object_id=oid, question=q, concept=concept)


def _grade(sws, oid, reqs, obs, image, dets=()):
    return HeuristicExaminer().grade(instruction="x", object_id=oid, requests=reqs, sws=sws,
                                     observation=obs, image=image, detections=list(dets),
                                     memory=[])


def test_roof_colour_pass_and_fail_on_a_drawn_image(sws) -> None:
    obs = _obs(10, 10)
    img = np.full((obs.height_px, obs.width_px, 3), 128, np.uint8)
    hotel = sws.get("osm:way/1")
    img[full_mask(hotel.footprint, obs, img.shape[:2])] = lexicon.COLOUR_BY_NAME["red"].rgb
    red = _req("osm:way/1", "Is the roof red?", "red roof", "r0:q1")
    blue = _req("osm:way/1", "Is the roof blue?", "blue roof", "r0:q2")
    v_red, v_blue = _grade(sws, "osm:way/1", [red, blue], obs, img)
    assert v_red.outcome is Outcome.PASS and v_red.confidence > 0.8
    assert v_blue.outcome is Outcome.FAIL
    # out of view: UNKNOWN, never a guess
    far = _obs(300, 300)
    dark = np.zeros((far.height_px, far.width_px, 3), np.uint8)
    (v,) = _grade(sws, "osm:way/1", [red], far, dark)
    assert v.outcome is Outcome.UNKNOWN


def _det(x: float, y: float, colour: str) -> Detection:
    return Detection(concept=f"{colour} suv", cls="vehicle", subtype="suv",
                     attributes={"colour": colour}, score=0.8, observation_ref="p0s0",
                     footprint_wkt=f"POLYGON(({x-1} {y-2},{x+1} {y-2},{x+1} {y+2},{x-1} {y+2},"
                                   f"{x-1} {y-2}))")


def test_vehicle_presence_names_the_detected_node(sws) -> None:
    obs = _obs(30, 10)
    img = np.zeros((obs.height_px, obs.width_px, 3), np.uint8)
    q = _req("osm:way/3", "Is there a red suv in the lot?", "red suv")
    layer, ids = PerceptionWriter().apply(RuntimeLayer(), [_det(30, 10, "red"),
                                                           _det(10, 30, "red")])
    sws2 = sws.with_runtime(layer)
    dets = list(zip(ids, [_det(30, 10, "red"), _det(10, 30, "red")], strict=True))
    (v,) = _grade(sws2, "osm:way/3", [q], obs, img, dets)
    assert v.outcome is Outcome.PASS and v.other_object_id == ids[0]
    # only a blue SUV in the lot and the red one elsewhere: FAIL, naming the red one
    layer, ids = PerceptionWriter().apply(RuntimeLayer(), [_det(30, 10, "blue"),
                                                           _det(10, 30, "red")])
    dets = list(zip(ids, [_det(30, 10, "blue"), _det(10, 30, "red")], strict=True))
    (v,) = _grade(sws.with_runtime(layer), "osm:way/3", [q], obs, img, dets)
    assert v.outcome is Outcome.FAIL and v.other_object_id == ids[1]


def test_roof_colour_on_a_synthetic_render(prior, sws, tmp_path) -> None:
    from worlds_flow.sim.observers import SyntheticObserver
    from worlds_flow.sim.scenegen.generate import generate_scene

    scene = generate_scene(prior, seed=3)
    roof = scene.roofs.get("osm:way/12")
    assert roof is not None
    obs, image = SyntheticObserver(prior, scene).observe(
        View(view_id="v", x=80.0, y=-10.0, alt=20.0), ref="p0s0", out_dir=tmp_path)
    fam = lexicon.colour_family(roof.colour)
    other = next(f for f in ("blue", "green", "red", "white") if f != fam)
    good = _req("osm:way/12", "roof colour?", f"{fam} roof", "r0:q1")
    bad = _req("osm:way/12", "roof colour?", f"{other} roof", "r0:q2")
    v_good, v_bad = _grade(sws, "osm:way/12", [good, bad], obs, image)
    assert v_good.outcome is Outcome.PASS, v_good.rationale
    assert v_bad.outcome is Outcome.FAIL, v_bad.rationale


# --- Judge ---------------------------------------------------------------------------------------
def _record(rid: str, ids: list[str], in_prior: bool = True, cls: str = "building",
            kind: str = "visual"):
    """A Reasoner's record that asks one question (of ``kind``) about each of its candidates."""
    return ReasonerRecord(
        reasoner_id=rid, seed=0,
        interpretation=Interpretation(target="t", target_class=cls, in_prior=in_prior),
        candidates=tuple(Candidate(object_id=i, score=0.5, justification="") for i in ids),
        requests=tuple(Request(request_id=f"{rid}:q{k + 1}", reasoner_id=rid, object_id=i,
                               question="?", kind=kind)  # type: ignore[arg-type]
                       for k, i in enumerate(ids)))


def _v(rid: str, oid: str, out: Outcome, conf: float, other: str | None = None,
       source: str = "visual") -> Verdict:
    return Verdict(request_id=rid, object_id=oid, observation_ref="p0s0", outcome=out,
                   confidence=conf, other_object_id=other, source=source)  # type: ignore[arg-type]


def test_judge_picks_best_weighted_evidence_over_the_vote(sws) -> None:
    judge = make_agents().judge
    recs = [_record("r0", ["osm:way/5", "osm:way/6"]), _record("r1", ["osm:way/5", "osm:way/6"])]
    vs = [_v("r0:q1", "osm:way/5", Outcome.FAIL, 0.9), _v("r0:q2", "osm:way/6", Outcome.PASS, 0.9)]
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws, pass_index=0,
                     extensions_left=2)
    assert d.action == "commit" and d.target_id == "osm:way/6"
    assert d.target_xy == sws.get("osm:way/6").centroid
    assert d.ranking[0].object_id == "osm:way/6"


def test_judge_extends_when_undecided_and_commits_when_out_of_extensions(sws) -> None:
    judge = make_agents().judge
    recs = [_record("r0", ["osm:way/5", "osm:way/6"]), _record("r1", ["osm:way/6", "osm:way/5"])]
    vs = [_v("r0:q1", "osm:way/5", Outcome.UNKNOWN, 0.3)]
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws, pass_index=0,
                     extensions_left=1)
    assert d.action == "extend" and set(d.extension_object_ids) == {"osm:way/5", "osm:way/6"}
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws, pass_index=1,
                     extensions_left=0)
    assert d.action == "commit" and d.target_id in ("osm:way/5", "osm:way/6")


def test_judge_selects_a_runtime_node_named_by_the_examiner(sws) -> None:
    layer, ids = PerceptionWriter().apply(RuntimeLayer(), [_det(30, 10, "red")])
    sws2 = sws.with_runtime(layer)
    recs = [_record("r0", ["osm:way/3", "osm:way/4"], in_prior=False, cls="vehicle")]
    vs = [_v("r0:q1", "osm:way/3", Outcome.PASS, 0.9, other=ids[0])]
    d = make_agents().judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws2,
                                   pass_index=0, extensions_left=2)
    assert d.action == "commit" and d.target_id == ids[0]  # absent from every initial ranking


def test_no_examiner_switch_ignores_visual_verdicts(sws) -> None:
    recs = [_record("r0", ["osm:way/5", "osm:way/6"]), _record("r1", ["osm:way/5", "osm:way/6"])]
    vs = [_v("r0:q1", "osm:way/6", Outcome.PASS, 1.0),
          _v("r0:q2", "osm:way/5", Outcome.PASS, 0.9, source="geometric")]
    with_ex = make_agents().judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws,
                                         pass_index=0, extensions_left=0)
    no_ex = make_agents(AgentsConfig(examiner=False)).judge.decide(
        instruction="x", records=recs, verdicts=vs, sws=sws, pass_index=0, extensions_left=0)
    assert with_ex.target_id == "osm:way/6"
    assert no_ex.target_id == "osm:way/5"


def test_judge_tighter_only_admits_supported_objects_and_never_extends(sws) -> None:
    recs = [_record("r0", ["osm:way/5", "osm:way/6"])]
    vs = [_v("r0:q2", "osm:way/6", Outcome.PASS, 0.3)]
    d = make_agents().judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws,
                                   pass_index=0, extensions_left=2, tighter=True)
    assert d.action == "commit" and d.target_id == "osm:way/6" and d.via == "judge_tight"
    empty = make_agents().judge.decide(instruction="x", records=[], verdicts=[], sws=sws,
                                       pass_index=0, extensions_left=2)
    assert empty.action == "none" and empty.target_id is None


def test_judge_extends_while_an_absent_target_is_unseen(sws) -> None:
    recs = [_record("r0", ["osm:way/3", "osm:way/4"], in_prior=False, cls="vehicle")]
    vs = [_v("r0:q1", "osm:way/3", Outcome.FAIL, 0.6),
          _v("r0:q2", "osm:way/3", Outcome.PASS, 0.9, source="geometric")]
    judge = make_agents().judge
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws, pass_index=0,
                     extensions_left=1)
    assert d.action == "extend" and d.extension_object_ids[0] == "osm:way/3"
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws, pass_index=1,
                     extensions_left=0)
    assert d.action == "commit" and d.target_id == "osm:way/3"  # the context, as a fallback


def test_judge_commits_to_the_class_sought_not_the_vehicle_found_in_it(sws) -> None:
    """'the parking area with the red SUV': the SUV the Examiner found makes the lot the answer."""
    layer, ids = PerceptionWriter().apply(RuntimeLayer(), [_det(30, 10, "red")])
    sws2 = sws.with_runtime(layer)
    rec = ReasonerRecord(
        reasoner_id="r0", seed=0,
        interpretation=Interpretation(target="parking", target_class="parking", in_prior=True,
                                      concepts=("red suv", "parking lot")),
        candidates=(Candidate(object_id=ids[0], score=0.6, justification="perception"),
                    Candidate(object_id="osm:way/3", score=0.5, justification=""),
                    Candidate(object_id="osm:way/4", score=0.4, justification="")))
    vs = [_v("r0:q1", "osm:way/3", Outcome.PASS, 0.9, other=ids[0])]
    d = make_agents().judge.decide(instruction="x", records=[rec], verdicts=vs, sws=sws2,
                                   pass_index=0, extensions_left=0)
    assert d.action == "commit" and d.target_id == "osm:way/3"


def test_judge_commits_to_a_matching_vehicle_perception_saw_near_the_anchor(sws) -> None:
    """No verdict names it (it stands at a kerb beside the lot asked about), but perception found
    a red SUV 20 m from the hotel: the Judge commits to it rather than to the empty lot."""
    layer, ids = PerceptionWriter().apply(RuntimeLayer(), [_det(10, -20, "red"),
                                                           _det(150, 150, "red"),
                                                           _det(12, -14, "blue")])
    sws2 = sws.with_runtime(layer)
    rec = ReasonerRecord(
        reasoner_id="r0", seed=0,
        interpretation=Interpretation(
            target="red suv", target_class="vehicle", in_prior=False,
            concepts=("red suv", "suv"),
            anchors=(Anchor(phrase="Hotel Alpha", relation="near", object_ids=("osm:way/1",)),)),
        candidates=(Candidate(object_id="osm:way/3", score=0.5, justification=""),),
        context_ids=("osm:way/3",))
    vs = [_v("r0:q1", "osm:way/3", Outcome.FAIL, 0.9)]
    d = make_agents().judge.decide(instruction="x", records=[rec], verdicts=vs, sws=sws2,
                                   pass_index=0, extensions_left=0)
    assert d.action == "commit" and d.target_id == ids[0]  # not the far red one, not the blue one
    # The same world with no matching vehicle near the anchor falls back to the lot.
    layer, _ = PerceptionWriter().apply(RuntimeLayer(), [_det(150, 150, "red")])
    d = make_agents().judge.decide(instruction="x", records=[rec], verdicts=vs,
                                   sws=sws.with_runtime(layer), pass_index=0, extensions_left=0)
    assert d.target_id == "osm:way/3"


def test_the_ranking_records_the_tally_a_lead_above_one_stays_visible(sws) -> None:
    """Every check passed for both (tallies above 1): the recorded ranking keeps the lead the
    Judge committed on, instead of a capped 1.0 / 1.0 that reads as a tie."""
    judge = make_agents().judge
    recs = [_record(r, ["osm:way/5", "osm:way/6"]) for r in ("r0", "r1", "r2")]
    vs = [_v(f"{r}:q{k}", oid, Outcome.PASS, conf, source="geometric")
          for r in ("r0", "r1", "r2") for k, (oid, conf) in enumerate(
              [("osm:way/5", 0.95), ("osm:way/5", 0.9), ("osm:way/6", 0.9), ("osm:way/6", 0.6)])]
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws, pass_index=0,
                     extensions_left=2)
    assert d.action == "commit" and d.target_id == "osm:way/5"
    top, second = d.ranking[0], d.ranking[1]
    assert top.score > 1.0 and top.score - second.score >= make_agents().judge.cfg.commit_margin


def test_judge_does_not_extend_where_no_view_can_answer(sws) -> None:
    """Another look answers only the questions asked, and a geometric one the same from any
    view: two objects that passed every map question tie for good (commit the better), and an
    object no request is about gets no verdict from a view (monaco v2 004 flew two stops to
    never-asked look-alikes behind two fully checked ones)."""
    judge = make_agents().judge
    recs = [_record("r0", ["osm:way/5", "osm:way/6"], kind="geometric"),
            _record("r1", ["osm:way/6", "osm:way/5"], kind="geometric")]
    recs.append(_record("r2", ["osm:way/5", "osm:way/6", "osm:way/3"], kind="geometric")
                .model_copy(update={"requests": ()}))
    vs = [_v(f"{r}:q{k}", o, Outcome.PASS, 0.9, source="geometric")
          for r, ks in (("r0", (1, 2)), ("r1", (2, 1)))
          for k, o in zip(ks, ("osm:way/5", "osm:way/6"), strict=True)]
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws, pass_index=0,
                     extensions_left=2)
    assert d.action == "commit" and d.target_id in ("osm:way/5", "osm:way/6"), d.rationale
    # asked for the eye, the same tie is looked at again
    recs = [_record("r0", ["osm:way/5", "osm:way/6"]), _record("r1", ["osm:way/6", "osm:way/5"])]
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws, pass_index=0,
                     extensions_left=2)
    assert d.action == "extend" and set(d.extension_object_ids) == {"osm:way/5", "osm:way/6"}


def test_judge_does_not_extend_over_a_tie_of_objects_no_request_is_about(sws) -> None:
    """The one object asked failed; the two ranked next tie on the vote, never asked: a view of
    them gets no verdict (the Examiner answers requests only), so another pass cannot separate
    them. Synthetic munich v1 012 and demo 015 flew two extensions of four stops each that
    served no request, and the budget ran out before the commitment leg."""
    judge = make_agents().judge
    recs = [_record(r, ["osm:way/5"]).model_copy(update={"candidates": tuple(
        Candidate(object_id=i, score=0.5, justification="") for i in order)})
        for r, order in (("r0", ["osm:way/5", "osm:way/6", "osm:way/12"]),
                         ("r1", ["osm:way/5", "osm:way/12", "osm:way/6"]))]
    vs = [_v("r0:q1", "osm:way/5", Outcome.FAIL, 0.9), _v("r1:q1", "osm:way/5", Outcome.FAIL, 0.9)]
    d = judge.decide(instruction="x", records=recs, verdicts=vs, sws=sws, pass_index=0,
                     extensions_left=2)
    assert d.action == "commit" and d.target_id in ("osm:way/6", "osm:way/12"), d


def test_a_view_can_still_find_a_sought_presence_in_a_lot_no_request_is_about(sws) -> None:
    """"The car park with a blue van in it": perception's van in a lot counts for the lot with
    no verdict (the Reasoners' runtime evidence), so a tie of lots never asked is looked at
    again (synthetic demo-v1 022 found the van so); with no presence sought, it is not."""
    judge = make_agents().judge

    def recs(concepts: tuple[str, ...]) -> list[ReasonerRecord]:
        out = []
        for r, order in (("r0", ["osm:way/5", "osm:way/3", "osm:way/4"]),
                         ("r1", ["osm:way/5", "osm:way/4", "osm:way/3"])):
            rec = _record(r, ["osm:way/5"], cls="parking")
            out.append(rec.model_copy(update={
                "interpretation": rec.interpretation.model_copy(update={"concepts": concepts}),
                "candidates": tuple(Candidate(object_id=i, score=0.5, justification="")
                                    for i in order)}))
        return out

    vs = [_v("r0:q1", "osm:way/5", Outcome.FAIL, 0.9), _v("r1:q1", "osm:way/5", Outcome.FAIL, 0.9)]
    d = judge.decide(instruction="x", records=recs(("blue van", "parking lot")), verdicts=vs,
                     sws=sws, pass_index=0, extensions_left=2)
    assert d.action == "extend" and set(d.extension_object_ids) == {"osm:way/3", "osm:way/4"}, d
    d = judge.decide(instruction="x", records=recs(("parking lot",)), verdicts=vs, sws=sws,
                     pass_index=0, extensions_left=2)
    assert d.action == "commit" and d.target_id in ("osm:way/3", "osm:way/4"), d


def test_an_unseen_target_never_falls_back_on_a_candidate_nothing_examined(sws) -> None:
    """The demo capped at 35 m: no yellow SUV was seen, the lot the instruction names (an anchor)
    passed its map check and failed its visual ones, and a far lot no request was about led the
    Reasoners' vote once the others failed: the Judge committed that far lot, on the vote alone.
    The context committed in the target's place must be one the evidence speaks of (a PASS
    first); with none examined, the target is not found."""
    lot = Anchor(phrase="the parking lot", relation="in", named=False, cls="parking",
                 object_ids=("osm:way/3",))
    rec = ReasonerRecord(
        reasoner_id="r0", seed=0,
        interpretation=Interpretation(target="yellow suv", target_class="vehicle",
                                      in_prior=False, anchors=(lot,),
                                      concepts=("yellow suv",)),
        candidates=(Candidate(object_id="osm:way/4", score=0.33, justification=""),
                    Candidate(object_id="osm:way/3", score=-1.8, justification="")),
        requests=(Request(request_id="r0:q1", reasoner_id="r0", object_id="osm:way/3",
                          question="?", kind="visual"),
                  Request(request_id="r0:q2", reasoner_id="r0", object_id="osm:way/3",
                          question="?", kind="geometric")))
    failed = _v("r0:q1", "osm:way/3", Outcome.FAIL, 0.66)
    placed = _v("r0:q2", "osm:way/3", Outcome.PASS, 0.91, source="geometric")
    judge = make_agents().judge
    d = judge.decide(instruction="x", records=[rec], verdicts=[failed, placed], sws=sws,
                     pass_index=1, extensions_left=0)
    assert d.action == "commit" and d.target_id == "osm:way/3", d
    assert "low confidence" in d.rationale
    d = judge.decide(instruction="x", records=[rec], verdicts=[], sws=sws, pass_index=1,
                     extensions_left=0)
    assert d.action == "none" and d.target_id is None, d
    assert "not found" in d.rationale
