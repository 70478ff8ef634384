"""Ask (heuristic backend): yes/no questions about specific graph objects (paper §III-C).

Visual questions for the features the map cannot settle (colour, roof shape, presence of a vehicle,
the object type when the map's tags do not say), each with the segmentation concept its answer
depends on; geometric questions for the relations the instruction states, tagged with their
predicate so `agents.geometry.geometric_verdicts` can answer them on the graph (the stated storey
count too: a map fact asked like a relation).
"""

from __future__ import annotations

from worlds_flow.agents.geometric_requests import area_tag, geo_tag, has_geometric_check
from worlds_flow.agents.geometry import REACHED, check_relation
from worlds_flow.agents.grounding.facts import (
    ALL_FACTS_BONUS,
    FACT_OK,
    FULL_MATCH_NOTE,
    OWN_NAME_NOTE,
    TIE_BAND,
)
from worlds_flow.agents.grounding.kinds import loosely_named, settled_against, subtype_fact
from worlds_flow.agents.grounding.object_facts import area_fact, levels_wanted, tag_left_open
from worlds_flow.agents.grounding.predicates import GROUP_NOTE, ranked_from
from worlds_flow.agents.place_pieces import square_and_its_roads
from worlds_flow.agents.reading.nouns import USE_KINDS
from worlds_flow.records import Anchor, Candidate, Interpretation, Outcome, Request
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState

ASK_BAND = 0.35  # ask about candidates within this score of the leader
# Subtypes that say what a building is used for, which nothing seen from above shows: the map's
# tags settle them (grounding's subtype fact), no visual question does.
USE_SUBTYPES = frozenset({"public", "residential", "commercial", "retail", "office",
                          "industrial", "apartments", "hotel", "hospital", "civic",
                          "government", "university", "college", "dormitory"})

_REL_WORDS = {
    "next_to": "next to", "adjacent": "adjacent to", "inside": "inside", "on_top_of": "on",
    "in_parking_of": "in the parking area of", "near": "near", "along": "along",
    "between": "between", "across_from": "across the road from", "at_end_of": "at the end of",
    "at_corner_of": "at the corner of", "contains": "containing", "overlaps": "overlapping",
}


def _label(sws: StructuredWorldState, object_id: str) -> str:
    o = sws.get(object_id)
    return f"{o.label()} ({o.id})"


def _rel_words(rel: str) -> str:
    if rel.endswith("_of") and rel[:-3] in ("north", "south", "east", "west", "northeast",
                                             "northwest", "southeast", "southwest"):
        return rel.replace("_", " ")
    return _REL_WORDS.get(rel, rel.replace("_", " "))


def _superlative_members(grounded: list[Anchor], candidates: tuple[Candidate, ...]) -> list[str]:
    """The candidates a superlative ranks, as grounding ranked them."""
    # Over the set grounding ranked (`grounding.predicates.superlative_set`): the candidates that
    # satisfy every stated map fact, not every candidate (the largest building of the area is
    # not "the larger of the two on X Street").
    # (of the full matches, those whose map says every stated tag, when some does, as grounding
    # ranked them)
    full = [c for c in candidates if FULL_MATCH_NOTE in c.justification]
    full = [c for c in full if not tag_left_open(c.justification)] or full
    members = [c.object_id for c in candidates if c in full or GROUP_NOTE in c.justification]
    if not members:
        # Else the leading band of the objects sought: a place the reading locates them by is
        # none of them, though a candidate by its name ("the bigger of the two gardens in
        # Lincoln's Inn" ranks the gardens, not the Inn's park)
        placing = {i for a in grounded for i in a.object_ids}
        sought = [c for c in candidates if c.object_id not in placing] or list(candidates)
        top = max((c.score for c in sought), default=0.0)
        members = [c.object_id for c in sought if c.score >= top - 2 * TIE_BAND]
    return members


def _superlative_request(interp: Interpretation, members: list[str], grounded: list[Anchor],
                         oid: str) -> str | None:
    """The geometric tag of "is it the largest / tallest / closest to A of the candidates?":
    a superlative is a predicate over the candidate set (`_superlative_members`), answered on
    the graph."""
    sup = interp.superlative
    if sup is None:
        return None
    if oid not in members:
        # One outside the set is not its extreme whatever it measures: "closest of them" asked
        # against the set alone (a lone full match) would pass a lake that misses the stated
        # kind and size but lies nearer the anchor than the pond that meets them.
        return None
    others = [i for i in members if i != oid][:7]
    if sup.kind in ("closest_to", "farthest_from"):
        k = sup.anchor if sup.anchor is not None else 0
        ref = (interp.anchors[k].object_ids[:1] if 0 <= k < len(interp.anchors) else ()) or \
            next((a.object_ids[:1] for a in grounded), ())
        # the reference is not a member of the set it ranks (it is its own nearest, 0 m);
        # a candidate that is the reference itself is an anchor, not asked the superlative
        others = [i for i in others if i not in ref]
        if not ref or not others or oid in ref:
            return None
        return geo_tag(sup.kind, [*ref, *others])
    rel = f"{sup.kind}_of"
    if not others or not has_geometric_check(rel):
        return None
    return geo_tag(rel, others)


def ask(
    interp: Interpretation,
    anchors: tuple[Anchor, ...],
    candidates: tuple[Candidate, ...],
    sws: StructuredWorldState,
    *,
    reasoner_id: str,
    max_requests: int = 12,
    per_candidate: int = 3,
    context_ids: tuple[str, ...] = (),
) -> tuple[Request, ...]:
    """Requests for the leading candidates (best first), capped at `max_requests`. Context
    objects (``context_ids``) of a target the map holds no instance of get a presence question."""
    context = set(context_ids)
    out: list[Request] = []

    no_looks: set[str] = set()  # candidates asked nothing that needs a look of their own

    def add(object_id: str, question: str, concept: str | None, kind: str) -> None:
        if len(out) < max_requests and not (kind == "visual" and object_id in no_looks):
            out.append(Request(request_id=f"{reasoner_id}:q{len(out) + 1}",
                               reasoner_id=reasoner_id, object_id=object_id, question=question,
                               concept=concept, kind=kind))  # type: ignore[arg-type]

    attrs = interp.attributes
    # The target's own name stays in the reading as an anchor: it is no place to ask relations
    # to ("is the other school near the school we named?" would credit the look-alike).
    own = {c.object_id for c in candidates if OWN_NAME_NOTE in c.justification}
    grounded = [a for a in anchors if a.object_ids and not own & set(a.object_ids)]
    # The anchor a distance superlative ranks by is asked through the superlative alone.
    ranked = ranked_from(interp)
    relations = [a for a in grounded if a.phrase != ranked]
    n_cand = max(1, min(len(candidates), max(1, max_requests // max(1, per_candidate))))
    # Candidates the map already rules out (far below the leader on the stated facts) are not
    # worth a sensing stop: every stop costs movement budget before the commitment.
    best = max((c.score for c in candidates), default=0.0)
    # Behind a leader that satisfies every stated map fact, one that misses a fact and trails by
    # more than the full-match bonus (and a tie) trails on the facts themselves: ruled out too.
    full = any(FULL_MATCH_NOTE in c.justification for c in candidates if c.score >= best)
    asked = [c for c in candidates if c.score >= best - ASK_BAND and not (
        full and FULL_MATCH_NOTE not in c.justification
        and c.score < best - ALL_FACTS_BONUS - TIE_BAND)][:n_cand]
    sub = interp.target_subtype
    if sub:
        # One the map's tags settle as another kind (a surface lot for "the multi-storey
        # parkade") is never committed while one of the stated kind, or one the map leaves
        # open, is a candidate (the Judge's rule): no stop is spent on it.
        asked = [c for c in asked if not settled_against(sws.get(c.object_id), sub)] or asked
    if len(own) == 1 and any(c.object_id in own and c.score >= best and FULL_MATCH_NOTE in
                             c.justification for c in candidates):
        # The one object the description names leads and satisfies every stated map fact: an
        # unnamed look-alike that satisfies them too cannot match better (no eye reads a name
        # from above), so no stop is spent on it.
        asked = [c for c in asked if c.object_id in own]
    members = _superlative_members(grounded, candidates) if interp.superlative else []
    if members:
        # One outside the set a superlative ranks that trails its best member by more than a
        # tie cannot be the extreme the words ask for, and the map facts already rank it under:
        # no look is spent on it (asked nothing of the superlative, it got the look "is it the
        # X?", which tells nothing of which one is the extreme, and a stop of its own). What the
        # map answers of it is still asked: that needs it only seen, from any stop.
        top = max(c.score for c in candidates if c.object_id in members)
        no_looks.update(c.object_id for c in asked
                        if c.object_id not in members and c.score < top - TIE_BAND)
    scores = sorted((c.score for c in candidates), reverse=True)
    alone = full and (len(scores) < 2 or scores[0] - scores[1] > TIE_BAND)
    area = attrs.get("area")
    fits = [area_fact(sws.get(c.object_id), area)[0] for c in asked] if area is not None else []
    meets = [v >= FACT_OK for v in fits]
    outlines = [sws.get(c.object_id).area > 0.0 for c in asked]
    if area is not None and not (any(meets) and (not all(outlines) or not all(meets) and all(
            v > 0.0 for v in fits))):
        # Only candidates split on the stated area are told apart by asking it: an outline that
        # meets it beside a point or a line that maps none (a point passes "inside X" better
        # than any outline), or beside an outline just outside it (within AREA_SLACK: none
        # fails it). The verdicts of the other checks re-rank them after the tour; without the
        # area's, a compass check the one just outside passes more surely (against the anchor's
        # side, 0.90; the other 34 degrees off, 0.65) outweighs the area grounding ranked them
        # by. Among outlines one of which fails it, grounding's ranking stands (an area the
        # reading gave the target from an anchor, london-unseen-v6 010, would reach the Judge).
        area = None
    for cand in asked:
        oid = cand.object_id
        label = _label(sws, oid)
        obj = sws.get(oid)
        n_before = len(out)
        unmapped = bool(interp.target_class and not obj.is_a(interp.target_class)
                        and oid in context)
        if not interp.in_prior:
            vt = attrs.get("vehicle_type") or "car"
            concept = " ".join(w for w in (attrs.get("colour"), vt) if w)
            add(oid, f"Is there a {concept} in or at {label}?", concept, "visual")
        elif unmapped:  # an unmapped pool sought at the house or garden it would be beside
            concept = interp.concepts[0] if interp.concepts else interp.target
            add(oid, f"Is there a {concept} in or beside {label}?", concept, "visual")
        else:
            if "contains" in attrs:  # "the parking area with the beige SUV"
                c = attrs["contains"]
                add(oid, f"Is there a {c} in or at {label}?", c, "visual")
            if "roof_colour" in attrs:
                c = attrs["roof_colour"]
                add(oid, f"Is the roof of {label} {c}?", f"{c} roof", "visual")
            if "roof_shape" in attrs:
                sh = attrs["roof_shape"]
                add(oid, f"Does {label} have a {sh} roof?", f"{sh} roof", "visual")
            if "colour" in attrs and "roof_colour" not in attrs:
                c = attrs["colour"]
                add(oid, f"Is {label} {c} seen from above?", f"{c} roof", "visual")
            # A subtype a use tag already states (building=retail + amenity=marketplace for
            # "the market hall") needs no look: the question would crowd out a relation check.
            # Nor does what a building houses ("the school building": amenity=school), which
            # nothing seen from above shows either.
            if sub and subtype_fact(obj, sub) < 1.0 and sub not in USE_SUBTYPES and not (
                    obj.is_a("building") and sub in USE_KINDS) and not loosely_named(sub) \
                    and interp.target_class != "place_of_worship" and not obj.is_a("tree"):
                # (nor does a lake look unlike a pond from above, nor a park unlike a garden,
                # nor a synagogue unlike a church, nor a plane tree unlike a ginkgo: the map's
                # tag says it, and a look that passes any tree out-ranks the one tagged so)
                add(oid, f"Is {label} a {sub.replace('_', ' ')}?", None, "visual")
        sup = _superlative_request(interp, members, grounded, oid)
        if sup is not None:
            what = interp.superlative.kind.replace("_", " ") if interp.superlative else ""
            add(oid, f"Is {label} the {what} of the candidates? {sup}", None, "geometric")
        storeys = levels_wanted(interp)
        if storeys is not None and obj.is_a("building"):
            # The stated storey count is the target's own fact: its check reaches the Judge
            # (a look-alike that passes every relation but has other storeys is told apart).
            add(oid, f"Does {label} have {storeys:g} storeys? {geo_tag('levels', (), storeys)}",
                None, "geometric")
        checked: set[tuple[str, tuple[str, ...]]] = set()
        for a in relations:
            if len(out) - n_before >= per_candidate:
                break
            rel = a.relation or "near"
            if not has_geometric_check(rel) or oid in a.object_ids or \
                    (rel, a.object_ids) in checked:
                continue  # (two phrases of one object, a name split at its "and": one check)
            checked.add((rel, a.object_ids))
            ids = a.object_ids[:2] if rel == "between" else a.object_ids[:1]
            if len(a.object_ids) > 1 and rel not in ("between", "across_from", "at_corner_of") \
                    and sws.get(a.object_ids[0]).cls in ("road", "railway", "waterway"):
                ids = a.object_ids  # a street is all its segments, for the Examiner too
            if rel not in ("between", "across_from", "at_corner_of") and \
                    square_and_its_roads([sws.get(i) for i in a.object_ids]):
                ids = a.object_ids  # a square is its area and the roads that ring it
            if len(ids) == 1 and len(a.object_ids) > 1 and not a.named and \
                    rel not in ("between", "across_from", "at_corner_of"):
                # "with six trees in it": any of the trees the phrase found will do, so the
                # check names the one that bears the relation best for this candidate (as its
                # map fact was taken), not the first found, which may lie in a look-alike
                ids = (_best_for(obj, a.object_ids, rel, a.within_m if rel in REACHED else None,
                                 sws),)
            if rel in ("across_from", "at_corner_of") and a.second is not None and \
                    a.second.object_ids:
                ids = a.object_ids[:9]  # [Y, X's segments] / [A, B's segments]: both places
            if rel == "between" and len(ids) < 2:
                others = [x.object_ids[0] for x in grounded if x is not a and x.object_ids]
                ids = (*ids, *others[:1])
                if len(ids) < 2:
                    continue
            anchor_label = _label(sws, ids[0])
            reach = a.within_m if rel in REACHED else None  # "within about 30 m of X"
            words = _rel_words(rel) if reach is None else f"within {reach:g} m of"
            add(oid, f"Is {label} {words} {anchor_label}? {geo_tag(rel, ids, reach)}",
                None, "geometric")
        if len(out) == n_before:
            # Nothing distinguishing stated: ask whether it is what is sought at all.
            concept = interp.concepts[0] if interp.concepts else None
            add(oid, f"Is {label} the {interp.target}?", concept, "visual")
        if area is not None:
            # The stated area is then a map fact of the object's own, as its storeys are: its
            # check reaches the Judge ("the fountain basin, about 200 m2": the basin's outline,
            # not the fountain's node in the square, which maps none).
            add(oid, f"Does {label} cover {area} m²? {area_tag(area)}", None, "geometric")
        if alone and cand.score < best - TIE_BAND and all(
                r.kind == "geometric" for r in out[n_before:]):
            # Behind a lone leader that satisfies every stated map fact, a look-alike asked only
            # what the map answers (its relations, storeys, the superlative) gets the map's
            # answers at any stop, the ones that already ranked it below: no stop is spent on
            # it. (Behind a tie they stay: the Judge, which sees no grounding score, would take
            # a look-alike with no verdict for one still open and fly to it.)
            del out[n_before:]
    return tuple(out)


_OUTCOME_RANK = {Outcome.PASS: 2, Outcome.UNKNOWN: 1, Outcome.FAIL: 0}


def _best_for(obj: WorldObject, ids: tuple[str, ...], rel: str, reach: float | None,
              sws: StructuredWorldState) -> str:
    """Of a generic anchor's objects, the one the relation holds best of for ``obj``: a pass
    before an unknown before a fail, then the surer check, then the nearer object; the first
    on a tie."""
    def key(i: str) -> tuple[int, float, float]:
        anchor = sws.get(i)
        out, conf, _text = check_relation(obj, [anchor], rel, reach, sws)
        return (-_OUTCOME_RANK.get(out, 0), -conf, float(obj.footprint.distance(anchor.footprint)))
    return min(ids, key=key)
