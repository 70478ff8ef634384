"""Ground (heuristic backend): resolve anchors to graph objects and enumerate ranked candidates with
justifications (paper §III-C), through the same retrieval the LLM backend's tools use
(`worlds_flow.tools.sws.sws_find` / `sws_inspect` over `worlds_flow.sws` find/inspect).

- Named anchors ("Priory Road", "the One Stop building") are matched by name (fuzzy, accent- and
  case-insensitive); a road name keeps all segments of the best-matching name. When several objects
  match about equally well, the Reasoner's seed picks which one leads (diversity across Reasoners).
- Generic anchors ("the parking lot", "the park") are resolved near the named ones.
- Candidates of a target the prior holds are objects of its class near the anchors, scored by the
  geometric checks of the stated relations (`agents.geometry.check_relation`).
- A target the prior cannot hold (a vehicle) is grounded through its context: parking areas and the
  road or building the anchors name; those context objects become the candidates and `context_ids`.
- Phrases that resolve to nothing are recorded in `unresolved`.
"""

from __future__ import annotations

import math
import random
from collections.abc import Sequence
from dataclasses import dataclass, field, replace

from worlds_flow.agents.geometry import (
    NEAR_M,
    check_relation,
    fraction_inside,
    has_geometric_check,
    superlative_rank,
)
from worlds_flow.agents.heuristic_interpret import Parse, ParsedAnchor
from worlds_flow.records import Anchor, Candidate, Interpretation, Outcome
from worlds_flow.sws.model import WorldObject, building_levels
from worlds_flow.sws.names import normalize_name
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import find_objects

NAME_MIN_SCORE = 0.72
# The justification of a candidate that is the object the instruction names (the target itself,
# not an anchor): the Judge may commit to such an object even though it is also an anchor.
NAMED_TARGET_NOTE = "named in the instruction"
CONTEXT_JITTER = 0.12
TIE_BAND = 0.08
TIE_MARGIN = 0.06
_CONTEXT_CLASSES = ("parking", "road")
_LOT_RELATIONS = ("in_parking_of", "inside", "on_top_of")
# Target classes perception detects that maps often lack, and where they would be found.
_DETECTABLE = ("swimming_pool", "tree", "pitch")
_PLACE_CLASSES = ("building", "park", "grass")
# Streets where cars stand at the kerb (not footways, paths, motorways or steps).
_PARKABLE_ROADS = ("primary", "secondary", "tertiary", "residential", "unclassified",
                   "living_street", "service")


@dataclass
class Grounding:
    anchors: list[Anchor] = field(default_factory=list)
    candidates: list[Candidate] = field(default_factory=list)
    context_ids: list[str] = field(default_factory=list)
    unresolved: list[str] = field(default_factory=list)
    anchor_objects: dict[str, list[WorldObject]] = field(default_factory=dict)  # phrase -> objects
    target_class: str | None = None  # the class sought, when grounding settled it (a named target)


def edit_distance(a: str, b: str) -> int:
    """Levenshtein distance (insert, delete, substitute: 1 each)."""
    if len(a) < len(b):
        a, b = b, a
    prev = list(range(len(b) + 1))
    for i, ca in enumerate(a, 1):
        cur = [i]
        for j, cb in enumerate(b, 1):
            cur.append(min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (ca != cb)))
        prev = cur
    return prev[-1]


def typo_budget(norm: str) -> int:
    """Edits a name may carry and still be the same name: 1 up to 8 letters, 2 up to 16, 3 beyond
    ("Marstalplatz" is Marstallplatz; "Hotel Alfa" is Hotel Alpha)."""
    n = len(norm)
    return 1 if n <= 8 else (2 if n <= 16 else 3)


def _phrase_forms(phrase: str) -> set[str]:
    """The normalised phrase, also without a leading article ("the Ateneum")."""
    q = normalize_name(phrase)
    forms = {q}
    for art in ("the ", "a ", "an "):
        if q.startswith(art):
            forms.add(q[len(art):])
    return {f for f in forms if f}


def _name_match(sws: StructuredWorldState, phrase: str,
                turns: list[int]) -> list[tuple[WorldObject, float]]:
    """Objects named ``phrase``: exact (normalised) names only when any exists, so a near-homonym
    never competes with the named object ("New Square" vs "New Street Square"); else fuzzy hits
    >= NAME_MIN_SCORE; else names within the typo budget of the phrase."""
    turns[0] += 1
    forms = _phrase_forms(phrase)
    hits = [(o, s.score or 0.0) for o, s in find_objects(sws, name=phrase, limit=40)]
    exact = [(o, 1.0) for o, _s in hits
             if any(normalize_name(v) in forms for v in o.names.values())]
    if exact:
        return exact
    good = [(o, s) for o, s in hits if s >= NAME_MIN_SCORE]
    if good:
        return good
    q = max(forms, key=len)
    near = []
    for o, _s in hits:
        d = min((edit_distance(q, normalize_name(v)) for v in o.names.values()), default=99)
        if d <= typo_budget(q):
            near.append((o, NAME_MIN_SCORE + 0.05 * (typo_budget(q) - d)))
    return near


def _resolve_named(sws: StructuredWorldState, a: ParsedAnchor, rng: random.Random,
                   turns: list[int]) -> list[WorldObject]:
    hits = _name_match(sws, a.phrase, turns)
    if not hits and len(a.phrase.split()) > 1:
        # "Police Custody Suite parking" -> try without the generic last word(s).
        words = a.phrase.split()
        for k in range(len(words) - 1, 0, -1):
            hits = _name_match(sws, " ".join(words[:k]), turns)
            if hits:
                break
    if not hits:
        return []
    if a.head_class is not None:
        same = [(o, s + 0.05) for o, s in hits if o.cls == a.head_class]
        hits = sorted(same + [(o, s) for o, s in hits if o.cls != a.head_class],
                      key=lambda t: (-t[1], t[0].id))
    best = hits[0][1]
    tied = [o for o, s in hits if s >= best - TIE_MARGIN]
    # A place is named by its footprint first: stops and stands named after it (points) come
    # last; among equally good footprints the seed picks which leads.
    kinds = [_extent_rank(o) for o in tied]
    top = min(kinds)
    tied = [o for o, k in zip(tied, kinds, strict=True) if k == top]
    if a.head_class is not None and any(o.is_a(a.head_class) for o in tied):
        tied = [o for o in tied if o.is_a(a.head_class)]
    tied.sort(key=lambda o: (-o.area, o.id))
    lead = tied[rng.randrange(min(len(tied), 3))] if len(tied) > 1 else tied[0]
    if lead.cls in ("road", "railway", "waterway"):
        # A street is many segments sharing one name: keep them all (bounded).
        same_name = [o for o, _s in hits if o.name == lead.name and o.cls == lead.cls]
        return [lead, *[o for o in same_name if o is not lead][:7]]
    return [lead]


def _second_object(sws: StructuredWorldState, a: ParsedAnchor, first: WorldObject,
                   rng: random.Random, turns: list[int], radius: float) -> WorldObject | None:
    """The second object of "between A and B" (named, or a generic one near A)."""
    b = a.second
    if a.relation != "between" or b is None:
        return None
    objs = (_resolve_named(sws, b, rng, turns) if b.named
            else _resolve_generic(sws, b, [first], turns, radius))
    objs = [o for o in objs if o.id != first.id]
    return objs[0] if objs else None


def _extent_rank(o: WorldObject) -> int:
    """0 areas, 1 lines, 2 points (and transit stops / stands named after a place)."""
    t = o.footprint.geom_type
    if t in ("Polygon", "MultiPolygon") and o.area > 0:
        return 0
    if t in ("LineString", "MultiLineString"):
        return 1
    return 2


def _resolve_generic(sws: StructuredWorldState, a: ParsedAnchor,
                     around: Sequence[WorldObject], turns: list[int],
                     radius: float) -> list[WorldObject]:
    if a.head_class is None or not around:
        return []
    out: dict[str, tuple[float, WorldObject]] = {}
    for anchor in around[:4]:
        turns[0] += 1
        for o, s in find_objects(sws, cls=a.head_class, near=anchor.id, within_m=radius,
                                 limit=10):
            d = s.distance_m or 0.0
            if o.subtype == "underground":  # not visible from above
                continue
            if o.id not in out or d < out[o.id][0]:
                out[o.id] = (d, o)
    return [o for _d, o in sorted(out.values(), key=lambda t: (t[0], t[1].id))][:3]


def _relation_for(a: ParsedAnchor, rng: random.Random) -> str:
    """The relation to check; viewpoint relations (behind, in front of, facing) have two readings
    (next to / near) and the seed picks one."""
    if a.relation in ("behind", "in_front_of", "facing"):
        return rng.choice(("next_to", "near"))
    if a.relation in ("under", "on", "at"):
        return "near"
    # Neighbour relations of the reading's vocabulary (records.RELATIONS) without a check of
    # their own: the next house, a building attached to X, the side of X, left / right of X (no
    # viewer frame from above) are all "next to" on the map.
    if a.relation in ("next_door", "attached_to", "on_side_of", "left_of", "right_of"):
        return "next_to"
    return a.relation


# How descriptions open before naming their target ("Find the X, ...", "Go to X, the square ...",
# "X on Y Street"): a proper name there is the sought object itself, not an anchor.
_OPENERS = frozenset({
    "", "the", "find", "find the", "go to", "go to the", "locate", "locate the", "fly to",
    "fly to the", "head to", "head to the", "this is", "this is the", "it is", "it is the",
    "please find", "please find the", "please locate", "please locate the", "look for",
    "look for the", "search for", "search for the", "we want", "we want the",
})


def _own_name(sws: StructuredWorldState, interp: Interpretation, parse: Parse,
              instruction: str, g: Grounding, rng: random.Random,
              turns: list[int]) -> tuple[ParsedAnchor | None, list[WorldObject]]:
    """The target's own name and the objects it resolves to: the reading's ``target_name``
    (matched like any named anchor), else a name the description opens with."""
    if interp.target_name:
        want = normalize_name(interp.target_name)
        same = next((a for a in parse.anchors if a.named and normalize_name(a.phrase) == want),
                    None)
        if same is not None and g.anchor_objects.get(same.phrase):
            return same, g.anchor_objects[same.phrase]
        a = ParsedAnchor(phrase=interp.target_name, relation="near", named=True)
        objs = _resolve_named(sws, a, rng, turns)
        if objs:
            return a, objs
    own = named_target(instruction, parse.anchors) if instruction else None
    if own is not None and g.anchor_objects.get(own.phrase):
        return own, g.anchor_objects[own.phrase]
    return None, []


def named_target(instruction: str, anchors: Sequence[ParsedAnchor]) -> ParsedAnchor | None:
    """The named anchor the description opens with ("Lasipalatsi on Postikatu", "Find the
    Erzbischöfliche Finanzkammer, a six-storey building ..."): the target's own name."""
    low = instruction.lower()
    best: tuple[int, ParsedAnchor] | None = None
    for a in anchors:
        if not a.named:
            continue
        i = low.find(a.phrase.lower())
        if i < 0:
            continue
        prefix = " ".join("".join(c if c.isalpha() else " " for c in low[:i]).split())
        if prefix in _OPENERS and (best is None or i < best[0]):
            best = (i, a)
    return best[1] if best else None


def ground(
    interp: Interpretation,
    parse: Parse,
    sws: StructuredWorldState,
    *,
    seed: int,
    max_candidates: int = 8,
    radius_m: float = 120.0,
    max_turns: int = 60,
    instruction: str = "",
) -> Grounding:
    """Resolve anchors and enumerate ranked candidates (deterministic for a seed). With the
    ``instruction`` text, a description that opens with a proper name names its target
    (`named_target`): that object is a candidate, and its class the class sought when the
    reading found none."""
    rng = random.Random(seed * 7919 + 17)
    g = Grounding()
    turns = [0]
    named = [a for a in parse.anchors if a.named]
    generic = [a for a in parse.anchors if not a.named]
    resolved: list[WorldObject] = []
    for a in named:
        if turns[0] >= max_turns:
            g.unresolved.append(a.phrase)
            continue
        objs = _resolve_named(sws, a, rng, turns)
        if objs:
            g.anchor_objects[a.phrase] = objs
            resolved.extend(objs[:1])
            pair = _second_object(sws, a, objs[0], rng, turns, radius_m)
            if pair is not None:  # "between A and B": the two objects, in order
                g.anchor_objects[a.phrase] = [objs[0], pair]
        else:
            g.unresolved.append(a.phrase)
    for a in generic:
        objs = _resolve_generic(sws, a, resolved, turns, radius_m) if turns[0] < max_turns else []
        if objs:
            g.anchor_objects[a.phrase] = objs
        else:
            g.unresolved.append(a.phrase)
    grounded: list[tuple[ParsedAnchor, list[WorldObject]]] = []
    for a in parse.anchors:
        read = replace(a, relation=_relation_for(a, rng))  # the reading this Reasoner checks
        g.anchors.append(Anchor(phrase=a.phrase, relation=read.relation, object_ids=tuple(
            o.id for o in g.anchor_objects.get(a.phrase, ())), named=a.named, cls=a.head_class,
            subtype=a.head_subtype))
        if a.phrase in g.anchor_objects:
            grounded.append((read, g.anchor_objects[a.phrase]))
    unmapped = False
    own, own_objs = _own_name(sws, interp, parse, instruction, g, rng, turns)
    own_obj = None
    if own is not None and own_objs:
        lead = own_objs[0]
        if lead.cls not in ("road", "railway", "waterway") and (
                interp.target_class is None or lead.is_a(interp.target_class)):
            own_obj = lead
            if interp.target_class is None:
                interp = interp.model_copy(update={"target_class": lead.cls, "in_prior": True})
                g.target_class = lead.cls
    if interp.target_class is None and not grounded:
        # Nothing says what is sought nor where: no candidate, no request (no commitment either,
        # through the Judge or any fallback), instead of guessing the parking lots of the map.
        g.unresolved.append("no readable target class and no anchor")
        return g
    if interp.in_prior and interp.target_class is not None:
        pool = _target_pool(sws, interp, grounded, turns, radius_m, max_candidates)
        if grounded and interp.target_class in _DETECTABLE and not _near_any(pool, grounded,
                                                                            radius_m):
            # Pools, trees and courts are often unmapped (a pool in a back yard): with none
            # mapped near the anchors, look for it at the places it would be in or beside.
            unmapped = True
            pool = _places_pool(sws, grounded, turns, radius_m, max_candidates)
            scored = [_score_context(o, grounded, sws) for o in pool]
        else:
            if own_obj is not None and own_obj.id not in {o.id for o in pool}:
                pool.append(own_obj)
            # The target's own name is not a relation the candidates must satisfy.
            facts = [(a, objs) for a, objs in grounded if own_obj is None or objs[0] is not own_obj]
            scored = [_score_candidate(o, interp, facts, sws, pool, own_obj) for o in pool]
            if interp.superlative is not None:
                scored = _apply_superlative(scored, interp, grounded)
    else:
        pool = _context_pool(sws, grounded, turns, radius_m, max_candidates)
        scored = [_score_context(o, grounded, sws) for o in pool]
        g.context_ids = [o.id for o in pool]
    # Seeded jitter breaks ties differently per Reasoner, deterministically. Context objects of
    # a target the map cannot hold are near-equal guesses (any street or lot around the anchor
    # may hold the vehicle): a wider jitter makes each Reasoner lead with a different subset, so
    # K Reasoners cover more of the surroundings.
    spread = CONTEXT_JITTER if not interp.in_prior or unmapped else 0.02
    scored = [(s + rng.uniform(0.0, spread), o, why) for s, o, why in scored]
    scored.sort(key=lambda t: (-t[0], t[1].id))
    scored = _shuffle_ties(scored, rng)
    for s, o, why in scored[:max_candidates]:
        g.candidates.append(Candidate(object_id=o.id, score=round(max(0.0, min(1.0, s)), 4),
                                      justification=why))
    if interp.in_prior and not unmapped:
        g.context_ids = []
    else:
        g.context_ids = [c.object_id for c in g.candidates]
    return g


SUPERLATIVE_BONUS = 0.25
STREET_POOL = 300  # candidates kept per street segment anchor


def superlative_set(scored: list[tuple[float, WorldObject, str]]) -> list[WorldObject]:
    """The objects a superlative ranks ("the larger of the two next to X"): those satisfying every
    stated map fact; when none does, the leading band (within 2 x TIE_BAND of the best)."""
    full = [o for _s, o, why in scored if "stated map fact" in why]
    if full:
        return full
    if not scored:
        return []
    top = max(t[0] for t in scored)
    return [o for s, o, _w in scored if s >= top - 2 * TIE_BAND]


def _apply_superlative(scored: list[tuple[float, WorldObject, str]], interp: Interpretation,
                       grounded) -> list[tuple[float, WorldObject, str]]:
    """The superlative as a predicate over the candidate set (`geometry.superlative_rank`): the
    extreme member of the set gets SUPERLATIVE_BONUS, the rest of the set keeps its score."""
    sup = interp.superlative
    assert sup is not None
    members = superlative_set(scored)
    ref = None
    if sup.kind in ("closest_to", "farthest_from") and grounded:
        k = sup.anchor if sup.anchor is not None else 0
        phrases = [a.phrase for a in interp.anchors]
        want = phrases[k] if 0 <= k < len(phrases) else None
        ref = next((objs[0] for a, objs in grounded if a.phrase == want), grounded[0][1][0])
    ranked = superlative_rank(members, sup.kind, ref)
    if not ranked or len(members) < 2:
        return scored
    win = ranked[0].id
    out = []
    for s, o, why in scored:
        if o.id == win:
            s += SUPERLATIVE_BONUS
            why = f"{why}; {sup.kind.replace('_', ' ')} of the {len(members)} matching"
        out.append((s, o, why))
    return out


def _shuffle_ties(scored: list[tuple[float, WorldObject, str]],
                  rng: random.Random) -> list[tuple[float, WorldObject, str]]:
    """Candidates within ``TIE_BAND`` of the best of their band are equally plausible on the map
    (five houses that all pass "next to X"): the seed orders each band, so Reasoners lead with,
    and ask about, different members instead of all probing the same few. Bands keep their
    order, so a clearly better candidate still leads every Reasoner."""
    out: list[tuple[float, WorldObject, str]] = []
    i = 0
    while i < len(scored):
        top = scored[i][0]
        j = i
        while j < len(scored) and scored[j][0] >= top - TIE_BAND:
            j += 1
        band = scored[i:j]
        rng.shuffle(band)
        out.extend(band)
        i = j
    return out


def _near_any(pool: Sequence[WorldObject], grounded, radius: float) -> bool:
    return any(o.footprint.distance(objs[0].footprint) <= radius
               for o in pool for _a, objs in grounded)


def _places_pool(sws: StructuredWorldState,
                 grounded: list[tuple[ParsedAnchor, list[WorldObject]]], turns: list[int],
                 radius: float, cap: int) -> list[WorldObject]:
    """Houses, gardens and grounds near the anchors: where an unmapped pool, tree or court is."""
    pool: dict[str, WorldObject] = {}
    for _a, objs in grounded:
        for cls in _PLACE_CLASSES:
            turns[0] += 1
            for hit, _d in find_objects(sws, cls=cls, near=objs[0].id, within_m=radius,
                                        limit=3 * cap):
                if hit.id != objs[0].id:
                    pool.setdefault(hit.id, hit)
    return list(pool.values())


def _target_pool(sws: StructuredWorldState, interp: Interpretation,
                 grounded: list[tuple[ParsedAnchor, list[WorldObject]]], turns: list[int],
                 radius: float, cap: int) -> list[WorldObject]:
    cls = interp.target_class
    assert cls is not None
    pool: dict[str, WorldObject] = {}
    noun = interp.target.split()[-1].lower() if interp.target else ""
    # Parts of an anchor building (building:part pieces of the cathedral) are not beside it; a
    # building standing in an anchor park or square is.
    anchor_geoms = [objs[0].footprint for _a, objs in grounded if objs[0].is_a("building")]
    for a, objs in grounded:
        # A named anchor that carries the target's noun may be the target itself
        # ("Peterhouse Chapel" for "the chapel ...").
        lead = objs[0]
        if a.named and noun and noun in a.phrase.lower() and lead.is_a(cls):
            pool[lead.id] = lead
        for o in objs:
            turns[0] += 1
            # Along a street every house is about as near: keep them all (bounded), the stated
            # facts rank them; around a place, the nearest few.
            k = STREET_POOL if o.cls in ("road", "railway", "waterway") else 4 * cap
            for hit in _nearest(sws, cls, o, radius, k):
                if hit.id in {x.id for x in objs}:
                    continue
                if a.relation not in ("inside", "on_top_of") and any(
                        fraction_inside(hit.footprint, ag) >= 0.5 for ag in anchor_geoms):
                    continue
                pool[hit.id] = hit
    if len(grounded) >= 2:
        # Objects near every anchor ("on X Street, close to Y") are kept whatever their rank
        # by distance to any one of them.
        near_all: set[str] | None = None
        objs_by: dict[str, WorldObject] = {}
        for _a, objs in grounded:
            ids: set[str] = set()
            for o in objs:
                turns[0] += 1
                for hit in _nearest(sws, cls, o, radius, 300):
                    ids.add(hit.id)
                    objs_by[hit.id] = hit
            near_all = ids if near_all is None else near_all & ids
        anchor_ids = {x.id for _a, objs in grounded for x in objs}
        for i in sorted(near_all or ()):
            if i not in anchor_ids:
                pool.setdefault(i, objs_by[i])
    if not pool:
        turns[0] += 1
        hits = find_objects(sws, cls=cls, subtype=interp.target_subtype, limit=4 * cap)
        if not hits and interp.target_subtype:
            hits = find_objects(sws, cls=cls, limit=4 * cap)
        pool = {o.id: o for o, _ in hits}
    return list(pool.values())


def _nearest(sws: StructuredWorldState, cls: str, anchor: WorldObject, radius: float,
             k: int) -> list[WorldObject]:
    """The ``k`` objects of ``cls`` whose footprints come closest to the anchor's footprint.
    Find orders by distance to the anchor's centroid, which for a long street keeps the houses
    around its middle and drops those along the rest: ask for more and re-rank by footprint gap."""
    hits = [o for o, _s in find_objects(sws, cls=cls, near=anchor.id, within_m=radius,
                                        limit=max(k, 200))]
    hits.sort(key=lambda o: (float(o.footprint.distance(anchor.footprint)), o.id))
    return hits[:k]


def _context_pool(sws: StructuredWorldState,
                  grounded: list[tuple[ParsedAnchor, list[WorldObject]]], turns: list[int],
                  radius: float, cap: int) -> list[WorldObject]:
    pool: dict[str, WorldObject] = {}
    # "in the parking lot next to X": the instruction puts the vehicle in a lot, not at a kerb.
    in_lot = any(a.relation in _LOT_RELATIONS or (not a.named and a.head_class == "parking")
                 for a, _objs in grounded)
    for a, objs in grounded:
        lead = objs[0]
        if lead.cls in _CONTEXT_CLASSES or a.relation in ("along", "at_end_of", "at_corner_of"):
            for o in objs[:3]:
                pool[o.id] = o
        # Parking areas near the anchor: "in the parking lot of X", "next to X", "on the top deck".
        limit = NEAR_M if a.relation in _LOT_RELATIONS else radius
        turns[0] += 1
        for hit, _d in find_objects(sws, cls="parking", near=lead.id, within_m=limit, limit=cap):
            if hit.subtype != "underground":  # not visible from above
                pool[hit.id] = hit
        if lead.cls not in _CONTEXT_CLASSES and not in_lot:
            # "parked near X": most vehicles stand at the kerb of a street around X, not only
            # in a lot; the drivable streets within reach are context too (closest first).
            turns[0] += 1
            streets = [hit for hit, _d in find_objects(sws, cls="road", near=lead.id,
                                                       within_m=limit, limit=50)
                       if hit.subtype in _PARKABLE_ROADS and hit.tags.get("tunnel") in
                       (None, "no")]
            for hit in streets[:cap]:
                pool.setdefault(hit.id, hit)
        if lead.cls not in _CONTEXT_CLASSES and lead.id not in pool and len(pool) < 2:
            pool[lead.id] = lead  # nothing around it: look at the anchor itself
    if not pool:
        turns[0] += 1
        pool = {o.id: o for o, _ in find_objects(sws, cls="parking", limit=2 * cap)
                if o.subtype != "underground"}
    return list(pool.values())


def _relation_score(o: WorldObject, grounded, sws, *,
                    skip_context_class: bool = False) -> tuple[float, list[str]]:
    vals, why = _relation_values(o, grounded, sws, skip_context_class=skip_context_class)
    return (sum(vals) / len(vals) if vals else 0.0), why


def _relation_values(o: WorldObject, grounded, sws, *,
                     skip_context_class: bool = False) -> tuple[list[float], list[str]]:
    """One value in [0, 1] per stated relation (PASS confidence, 0.35 UNKNOWN, 0 FAIL, with a
    closeness floor), and its reason."""
    vals: list[float] = []
    why: list[str] = []
    for a, objs in grounded:
        rel = a.relation
        if o.id in {x.id for x in objs}:
            continue
        if skip_context_class and not a.named and a.head_class == o.cls:
            continue  # "the parking lot": it defines the context pool, not a relation to check
        if not has_geometric_check(rel):
            rel = "near"
        anchors = objs if rel != "between" else objs[:2]
        best = None
        # A street is all its segments (`_resolve_named` keeps up to 8): "on X Street" holds
        # along any of them.
        for anchor in (objs if rel != "between" else [objs[0]]):
            use = [anchor, *anchors[1:2]] if rel == "between" else [anchor]
            out, conf, text = check_relation(o, use, rel, None, sws)
            val = conf if out is Outcome.PASS else (0.35 if out is Outcome.UNKNOWN else 0.0)
            # People say "next to" of things tens of metres apart: closeness still ranks.
            gap = float(o.footprint.distance(anchor.footprint))
            val = max(val, 0.3 * math.exp(-gap / 80.0))
            if best is None or val > best[0]:
                best = (val, f"{rel.replace('_', ' ')} {a.phrase}: {out.value.lower()} ({text})")
        if best is not None:
            vals.append(best[0])
            why.append(best[1])
    return vals, why



def _levels_wanted(interp: Interpretation) -> float | None:
    raw = interp.attributes.get("levels")
    if not raw:
        return None
    digits = "".join(c for c in str(raw) if c.isdigit() or c == ".")
    try:
        return float(digits) if digits else None
    except ValueError:
        return None


def _subtype_fact(o: WorldObject, sub: str) -> float:
    """The subtype the words imply (house, office, hotel ...), read from the map's tags: 1 when a
    tag says it, 0.5 when the map leaves it open (building=yes), else 0.1."""
    tagged = {o.subtype, o.tags.get("building"), o.tags.get("amenity"), o.tags.get("tourism"),
              o.tags.get("shop"), o.tags.get("leisure"), o.tags.get("parking")}
    if sub in tagged:
        return 1.0
    return 0.5 if o.subtype in (None, "yes") else 0.1


FACT_OK = 0.75  # a stated fact counts as satisfied at or above this value
ALL_FACTS_BONUS = 0.2  # candidates satisfying every stated map fact stand clear of the rest


def _score_candidate(o: WorldObject, interp: Interpretation, grounded, sws,
                     pool: Sequence[WorldObject],
                     own: WorldObject | None = None) -> tuple[float, WorldObject, str]:
    """Score = 0.2 + 0.55 x mean over the stated map facts (relations to anchors, storeys,
    subtype, size) + ALL_FACTS_BONUS when every fact is satisfied: a candidate that matches all
    the map says ranks clearly above one that misses a fact, before anything flies."""
    vals, why = _relation_values(o, grounded, sws)
    want_levels = _levels_wanted(interp)
    if want_levels is not None:
        have = building_levels(o)
        if have is None:
            vals.append(0.4)
            why.append(f"storeys not mapped ({want_levels:g} asked)")
        else:
            vals.append(1.0 if have == want_levels else (0.15 if abs(have - want_levels) <= 1
                                                         else 0.0))
            why.append(f"{have:g} storeys ({want_levels:g} asked)")
    if interp.target_subtype:
        v = _subtype_fact(o, interp.target_subtype)
        vals.append(v)
        if v >= 1.0:
            why.append(f"its map subtype is {interp.target_subtype}")
    size = interp.attributes.get("size")
    if size in ("large", "small") and pool and interp.superlative is None:
        biggest = max(p.area for p in pool) or 1.0
        frac = o.area / biggest
        vals.append(frac if size == "large" else 1.0 - frac)
        why.append(f"{o.area:.0f} m² ({size} asked)")
    if vals:
        s = 0.2 + 0.55 * sum(vals) / len(vals)
        if all(v >= FACT_OK for v in vals):
            s += ALL_FACTS_BONUS
            why.append(f"satisfies all {len(vals)} stated map fact(s)")
    else:
        s = 0.3
    if own is not None and o.id == own.id:
        s += 1.0  # the description opens with its name: the target itself, above any look-alike
        why.append(f"{NAMED_TARGET_NOTE} as the target ({o.name!r})")
    else:
        for a, objs in grounded:
            if o.id == objs[0].id and a.named:
                s += 0.3  # the instruction names it
                why.append(f"{NAMED_TARGET_NOTE} ({a.phrase!r})")
                break
    if o.subtype == "underground":
        s -= 0.15  # nothing of it can be seen from above
        why.append("underground: not visible from above")
    if not why:
        why.append(f"a {o.label()} (no anchor to rank it by)")
    return s, o, "; ".join(why)


def _score_context(o: WorldObject, grounded, sws) -> tuple[float, WorldObject, str]:
    rel, why = _relation_score(o, grounded, sws, skip_context_class=True)
    s = 0.2 + 0.6 * rel
    if o.cls == "parking":
        s += 0.05  # a lot holds many vehicles, but most stand at the kerb of the streets
        why.insert(0, "parking area: where a vehicle would stand")
    elif o.cls == "road":
        why.insert(0, "road the instruction names: a vehicle may be parked along it")
    if not why:
        why.append(f"context {o.label()} for a target the map does not hold")
    return s, o, "; ".join(why)
