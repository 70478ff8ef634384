"""Judge (heuristic backend): after each pass, rank candidates on the observed evidence and commit,
extend, or make no commitment (paper §III-C "Adjudication").

Score of an object (any object with a world position, prior or runtime):

    score = W_VOTE * vote + W_NAME * exact names + Σ_verdicts w(source) * s(outcome) * confidence

- exact names: the readings that take the object as the target by its own name, which the map
  gives it exactly (`evidence.exact_own_names`): the strongest map fact, worth two geometric
  checks, so a look-alike passing the one relation the named object narrowly misses stays below;
- vote: the Reasoners' initial agreement, mean over records of 1 / (1 + rank) (0 when unranked);
- a verdict about the object counts +1 (PASS) / -1 (FAIL) / 0 (UNKNOWN), visual weight 1.0,
  geometric 0.6; the object a verdict names as ``other_object_id`` receives PASS credit at
  ``W_OTHER`` (a detected vehicle in a requested parking lot, a different building that has the
  asked roof), which is how the Judge can select an object absent from every initial ranking;
- when the target is absent from the prior (a vehicle), only objects of its class are committable
  while one is known; context objects (parking lots, roads) remain a fallback;
- an object whose map tags state another kind than the words (parking=surface for "the
  multi-storey parkade", `grounding.kinds.settled_against`) is not committed while one of the
  stated kind, or one the map leaves open, is a candidate;
- what perception saw on the object the description names, of the kind sought (the basin inside
  the named public pool), is that object seen: its credit goes to the named object.
- while an object of the kind sought that a request is about is still open (a verdict passed
  it), an object nothing asked about and no verdict names (a tree perception saw near the anchor)
  is not committed: being seen is no answer to what the requests asked.

Commit when the best score >= ``commit_min_score`` and leads the runner-up by ``commit_margin``;
otherwise, with extensions left, extend over the leading objects whose questions are still open,
or, when every question is answered but the lead is still a tie, over the tied objects (closer
views that can separate them): a tie is never committed while an extension is left. With none
left, commit to the best positive object, else make no commitment. When nothing of the class
sought was seen (a target the map cannot hold), the context committed in its place must be one a
verdict speaks of, never one with the vote alone: the best-evidenced (a PASS first), at low
confidence, else no commitment (not found). An anchor (an object the
instruction locates the target by) is never committed unless a Reasoner proposes it as the named
target; an instruction with no readable class and no grounded anchor gets no commitment. The
committed position is `WorldObject.scoring_point` (CityNav's success point of an area).
``tighter=True`` (the first fallback re-run) only admits objects with at least one PASS and never
extends.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence

from worlds_flow.agents.base import AgentsConfig, Usage, timed_role
from worlds_flow.agents.evidence import (
    a_view_can_tell,
    anchor_only,
    asked_kinds,
    examined,
    named_targets,
    readable,
    score_objects,
    views,
)
from worlds_flow.agents.geometry import fraction_inside
from worlds_flow.agents.grounding.kinds import (
    UMBRELLA_CLASSES,
    drawn_as,
    is_structure,
    of_kind,
    settled_against,
    structure_noun,
)
from worlds_flow.agents.grounding.structure_names import named_as, structure_heads
from worlds_flow.agents.heuristic_reasoner import matching_spec, sought_specs
from worlds_flow.errors import UnknownIdError
from worlds_flow.records import Candidate, JudgeDecision, Outcome, ReasonerRecord, Verdict
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState

W_SEEN = 0.4  # a runtime node with every sought feature near the anchors, no verdict naming it


class HeuristicJudge:
    def __init__(self, cfg: AgentsConfig, usage: Usage | None = None) -> None:
        self.cfg = cfg
        self.usage = usage or Usage()

    @timed_role("judge")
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
    ) -> JudgeDecision:
        via = "judge_tight" if tighter else "judge"
        if not readable(records):
            # Nothing says what is sought nor where: any object would be a guess.
            return JudgeDecision(pass_index=pass_index, action="none", ranking=(), via=via,
                                 rationale="no readable target class and no anchor: "
                                           "no commitment")
        score, passes, why = score_objects(records, verdicts, use_visual=self.cfg.examiner,
                                           sws=sws)
        # Only objects that exist and have a world position can be selected.
        objs: dict[str, WorldObject] = {}
        for oid in score:
            try:
                o = sws.get(oid)
            except UnknownIdError:
                continue
            if o.scoring_point is not None:
                objs[oid] = o
        target_cls = next((r.interpretation.target_class for r in records
                           if r.interpretation.target_class), None)
        absent = any(not r.interpretation.in_prior for r in records)
        sub = next((r.interpretation.target_subtype for r in records
                    if r.interpretation.target_subtype), None)
        noun = structure_noun(next((r.interpretation.target for r in records
                                    if r.interpretation.target), ""))

        heads = structure_heads(sws, noun) if target_cls else frozenset()

        def of_class(o: WorldObject) -> bool:
            # What the class word names (`grounding.kinds.of_kind`: the public pool mapped as
            # amenity=swimming_pool), and an object of an umbrella class of the kind sought (the
            # beer garden sought as a garden is the map's amenity=biergarten, `grounding.pools`),
            # and the structure the noun names whatever its class (the towers of a cathedral
            # drawn as man_made=tower building parts, `grounding.generic.of_structure`), and
            # what the map draws the kind as (a broad flight of steps as its landuse=steps area,
            # a river as its surface: `grounding.kinds.drawn_as`).
            return target_cls is not None and (of_kind(o, target_cls, sub) or (
                sub is not None and o.cls in UMBRELLA_CLASSES and o.subtype == sub)
                or is_structure(o, noun) or named_as(o, heads)
                or (o.cls, o.subtype) in drawn_as(target_cls, sub))

        if target_cls:
            named = [objs[i] for i in named_targets(records) if i in objs and of_class(objs[i])]
            for oid, add in self._seen_near_anchors(records, sws, target_cls).items():
                o = sws.get(oid)
                # What perception saw on the object the description names, of the kind sought
                # (the basin of the named public pool), is that object seen, not a rival.
                host = next((n for n in named if fraction_inside(o.footprint, n.footprint)
                             >= 0.5), None)
                if host is not None:
                    oid, o = host.id, host
                objs[oid] = o
                score[oid] = score.get(oid, 0.0) + add
                passes[oid] = passes.get(oid, 0) + 1
                why.setdefault(oid, []).append(f"perception saw it near the anchors (+{add:.2f})")
        pool = list(objs)
        found = True
        if target_cls:
            # Commit to the class sought: a vehicle the Examiner found in the lot sought is
            # evidence for the lot, not a target; a lot is only the fallback for a vehicle.
            of_cls = [i for i in pool if score[i] > 0 and of_class(objs[i])]
            found = bool(of_cls) or not absent
            if of_cls:
                pool = of_cls
            if of_cls and sub is not None:
                # A kind the map settles (parking=surface for "the multi-storey parkade") is
                # not overturned by any tally of views and checks: such an object is not the
                # target while one of the stated kind, or one the map leaves open, is left.
                pool = [i for i in pool if not settled_against(objs[i], sub)] or pool
            pool = self._requested_while_open(pool, objs, records, verdicts, passes, of_class,
                                              {n.id for n in named})
        # An anchor locates the target; it is not the target (while anything else is left).
        anchors = anchor_only(records)
        pool = [i for i in pool if i not in anchors] or pool
        if tighter:
            pool = [i for i in pool if passes.get(i, 0) > 0] or pool
        ranked = sorted(pool, key=lambda i: (-score[i], i))
        # The ranking records the tally itself (not capped at 1): two objects whose every check
        # passed both read 1.0 capped, and a trace then showed a tie the Judge did not see.
        ranking = tuple(
            Candidate(object_id=i, score=round(max(0.0, score[i]), 4),
                      justification="; ".join(why.get(i, [])[:6]) or "vote")
            for i in ranked[:10])
        if not ranked:
            return JudgeDecision(pass_index=pass_index, action="none", ranking=(),
                                 rationale="no candidate with a world position", via=via)
        best = ranked[0]
        lead = score[best] - (score[ranked[1]] if len(ranked) > 1 else 0.0)
        confident = score[best] >= self.cfg.commit_min_score and lead >= self.cfg.commit_margin
        # A target the map cannot hold is only found once perception has seen it: until then
        # the context (the lot) is a fallback, and another look at it is worth an extension.
        confident = confident and found
        if not confident and extensions_left > 0 and not tighter:
            open_ids = (self._open_objects(ranked[:4], verdicts) if found
                        else list(ranked[:3]))
            seen = views(verdicts)
            # Another look only helps an object not yet seen twice: the same view of it again
            # gives the same verdicts, and every extension costs the movement budget.
            open_ids = [i for i in open_ids if seen.get(i, 0) < 2]
            asked = asked_kinds(records)
            presence = bool(sought_specs([c for r in records for c in r.interpretation.concepts]))
            if found:
                # Another look answers only the questions asked: an object no request is about
                # gets no verdict from any view (a look-alike ranked below, never asked).
                open_ids = [i for i in open_ids if i in asked]
            if pass_index >= 1:
                # After a pass, an object no verdict names could not be judged from its views
                # (no question about it, or never in a footprint): looking again does not help.
                judged = {v.object_id for v in verdicts}
                open_ids = [i for i in open_ids if i in judged]
            # A closer view only changes what the eye answers: the map's answers (geometric
            # verdicts) are the same from any view, so a tie of objects asked only those stays,
            # as does one of objects never asked (`a_view_can_tell`).
            tied = [i for i in ranked[:4] if score[best] - score[i] < self.cfg.commit_margin
                    and seen.get(i, 0) < 2 and a_view_can_tell(i, asked, sws, presence)]
            if not open_ids and len(tied) > 1:
                # A tie with an extension left is never committed: look again at the tied
                # objects (closer views) so the next verdicts can separate them.
                open_ids = tied
            if open_ids:
                return JudgeDecision(
                    pass_index=pass_index, action="extend", extension_object_ids=tuple(open_ids),
                    ranking=ranking, via=via,
                    rationale=(f"best {best} at {score[best]:.2f}, lead {lead:.2f}: "
                               f"insufficient; more views of {len(open_ids)} object(s)"))
        if not found:
            # Nothing of the class sought was seen: the context committed in its place must rest
            # on evidence, the best-supported object a verdict speaks of (a PASS first: the lot
            # that is where the instruction says, an anchor or not); one nothing examined has the
            # Reasoners' vote alone. With none, the target is not found.
            seen_of = examined(verdicts, use_visual=self.cfg.examiner)
            backed = sorted((i for i in objs if i in seen_of),
                            key=lambda i: (passes.get(i, 0) == 0, -score[i], i))
            backed = [i for i in backed if i not in anchors] or backed
            if not backed:
                return JudgeDecision(
                    pass_index=pass_index, action="none", ranking=ranking, via=via,
                    rationale=(f"no {target_cls} was seen and no candidate was examined: "
                               "not found, no commitment"))
            best = backed[0]
            return JudgeDecision(
                pass_index=pass_index, action="commit", target_id=best,
                target_xy=objs[best].scoring_point, ranking=ranking, via=via,
                rationale=(f"no {target_cls} was seen: {objs[best].label()}, the best-evidenced "
                           f"context ({passes.get(best, 0)} PASS, score {score[best]:.2f}; low "
                           "confidence)"))
        return JudgeDecision(
            pass_index=pass_index, action="commit", target_id=best,
            target_xy=objs[best].scoring_point, ranking=ranking, via=via,
            rationale=(f"{objs[best].label()} scores {score[best]:.2f} "
                       f"(lead {lead:.2f}; {'confident' if confident else 'best available'})"))

    def _seen_near_anchors(self, records: Sequence[ReasonerRecord],
                           sws: StructuredWorldState, target_cls: str) -> dict[str, float]:
        """Runtime nodes with every feature sought (type and colour per perception) that lie
        within the search radius of an anchor the Reasoners grounded: perception's own support
        for committing to a vehicle no verdict named (it was seen beside the object asked)."""
        specs = sought_specs([c for r in records for c in r.interpretation.concepts])
        if not specs:
            return {}
        anchor_ids = dict.fromkeys(i for r in records for a in r.interpretation.anchors
                                   for i in a.object_ids[:1])
        anchors = [sws.get(i) for i in anchor_ids if sws.exists(i)]
        if not anchors:
            return {}
        radius = self.cfg.search_radius_m
        out: dict[str, float] = {}
        for node in sws.runtime_objects():
            if not node.is_a(target_cls) or matching_spec(node, specs) is None:
                continue
            if any(a.footprint.distance(node.footprint) <= radius for a in anchors):
                out[node.id] = round(W_SEEN * node.evidence.confidence, 4)
        return out

    def _requested_while_open(self, pool: list[str], objs: dict[str, WorldObject],
                              records: Sequence[ReasonerRecord], verdicts: Sequence[Verdict],
                              passes: dict[str, int], of_class: Callable[[WorldObject], bool],
                              named: set[str]) -> list[str]:
        """While an object of the class sought that a request is about is still open (a verdict
        passed it), the pool holds only what the requests asked about, a verdict names, or a
        reading names as the target: an object perception saw that nothing asked about (a tree
        seen near the anchor) has only been seen, and does not outrank the requested one its
        eye-checks split on. Once every requested object of the class is refuted, it may."""
        asked = asked_kinds(records)
        open_ids = [i for i in objs if i in asked and passes.get(i, 0) > 0 and of_class(objs[i])]
        if not open_ids:
            return pool
        spoken = set(asked) | examined(verdicts, use_visual=self.cfg.examiner) | named
        return [i for i in pool if i in spoken] or open_ids

    @staticmethod
    def _open_objects(ids: Sequence[str], verdicts: Sequence[Verdict]) -> list[str]:
        """Leading objects with no decisive verdict yet (never graded, or only UNKNOWN)."""
        decided = {v.object_id for v in verdicts if v.outcome is not Outcome.UNKNOWN}
        return [i for i in ids if i not in decided]
