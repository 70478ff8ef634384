"""Ground (heuristic backend): resolve anchors to graph objects and enumerate ranked candidates with
justifications (paper §III-C), through the same retrieval the LLM backend's tools use
(`worlds_flow.tools.sws.sws_find` / `sws_inspect` over `worlds_flow.sws` find/inspect).

- Named anchors ("Priory Road", "the One Stop building") are matched by name (fuzzy, accent- and
  case-insensitive); a road name keeps the segments of the best-matching name (of a long street,
  those nearest the other places named: `street_part`). When several objects
  match about equally well, the Reasoner's seed picks which one leads (diversity across Reasoners).
- Generic anchors ("the parking lot", "the park") are resolved near the named ones.
- Candidates of a target the prior holds are objects of its class near the anchors, scored by the
  geometric checks of the stated relations (`agents.geometry.check_relation`).
- A target the prior cannot hold (a vehicle) is grounded through its context: parking areas and the
  road or building the anchors name; those context objects become the candidates and `context_ids`.
- Phrases that resolve to nothing are recorded in `unresolved`.
"""

from __future__ import annotations

import random
import re
from dataclasses import dataclass, field, replace

from worlds_flow.agents.geometric_requests import is_direction
from worlds_flow.agents.grounding.addresses import address_anchor
from worlds_flow.agents.grounding.anchors import (
    bracketed_aliases,
    by_the_other_places,
    by_the_places,
    joined_name,
    other_places,
    pieces_of,
    resolve_named,
    said_again,
    same_named,
    second_objects,
    street_by_the_places,
)
from worlds_flow.agents.grounding.facts import (
    TIE_BAND,
    score_candidate,
    score_context,
    separate_own,
    stated_facts,
)
from worlds_flow.agents.grounding.generic import (
    distinct,
    gap_to,
    holding_as_many,
    relation_for,
    resolve_generic,
)
from worlds_flow.agents.grounding.kinds import of_kind, where_it_stands
from worlds_flow.agents.grounding.name_led import (
    as_its_kind,
    carries_the_name,
    led_by_its_class,
    with_name_led,
)
from worlds_flow.agents.grounding.named_kinds import (
    class_from_name,
    kin_named,
    mapped_otherwise,
    same_kind,
    use_of_named,
)
from worlds_flow.agents.grounding.names import written_name
from worlds_flow.agents.grounding.own_name import own_name
from worlds_flow.agents.grounding.parts import LINE_CLASSES, street_part
from worlds_flow.agents.grounding.pools import (
    basins_pool,
    context_pool,
    near_any,
    places_pool,
    ranks_the_class,
    target_pool,
)
from worlds_flow.agents.grounding.predicates import (
    apply_ordinal,
    apply_region,
    apply_superlative,
    counted_from,
    measured_from,
    ranked_from,
)
from worlds_flow.agents.grounding.sides import nearest_on_the_side
from worlds_flow.agents.grounding.sized_anchors import of_the_size_said
from worlds_flow.agents.grounding.street_refs import places_else_streets
from worlds_flow.agents.grounding.unnamed import unnamed_anchors
from worlds_flow.agents.grounding.yardsticks import area_by_anchor, area_by_yardstick
from worlds_flow.agents.heuristic_interpret import Parse, ParsedAnchor
from worlds_flow.records import Anchor, Candidate, Interpretation
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.names import normalize_name
from worlds_flow.sws.state import StructuredWorldState

CONTEXT_JITTER = 0.12
# Target classes perception detects that maps often lack, and where they would be found.
DETECTABLE = ("swimming_pool", "tree", "pitch")


@dataclass
class Grounding:
    anchors: list[Anchor] = field(default_factory=list)
    candidates: list[Candidate] = field(default_factory=list)
    context_ids: list[str] = field(default_factory=list)
    unresolved: list[str] = field(default_factory=list)
    anchor_objects: dict[str, list[WorldObject]] = field(default_factory=dict)  # phrase -> objects
    target_class: str | None = None  # the class sought, when grounding settled it (a named target)
    # The class the words gave is only the head of the target's own name ("Barbican Library"
    # read as a building): the named object's kind (an amenity=library point) is sought.
    class_from_name: bool = False
    target_subtype: str | None = None  # the named object's subtype, with `class_from_name`
    area: str | None = None  # the area bounds (m²) of a size stated against a named object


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
    # "a bit larger than X": X's area, shared; X itself is no candidate
    g.area, yardstick = area_by_yardstick(sws, interp, turns)
    if g.area is not None:
        interp = interp.model_copy(update={"attributes": {**interp.attributes, "area": g.area}})
    # A name written in lower case ("inside kaisaniemi park") is a name: matched as one, before
    # any generic resolution
    parse = replace(parse, anchors=[replace(a, named=True) if not a.named and not a.vehicle
                                    and written_name(sws, a.phrase, turns) else a
                                    for a in parse.anchors])
    # "the pier on the river": where every object of the kind stands tells none apart
    parse = replace(parse, anchors=[a for a in parse.anchors if a.named or a.second is not None
                                    or is_direction(a.relation)
                                    or not where_it_stands(interp.target_subtype, a.head_class)])
    named = [a for a in parse.anchors if a.named]
    generic = [a for a in parse.anchors if not a.named]
    resolved: list[WorldObject] = []
    for a in named:
        if turns[0] >= max_turns:
            g.unresolved.append(a.phrase)
            continue
        objs = street_by_the_places(sws, a, resolve_named(sws, a, rng, turns, keep=None), parse,
                                    radius_m, turns)
        if objs and objs[0].cls in LINE_CLASSES:
            # every segment of a street, the part nearest the other places named
            objs = street_part(objs, other_places(sws, a, parse, turns))
            if a.relation == "at_corner_of" and a.second is not None and a.second.named:
                # "the corner of A and B" is where they meet: the part of A at B leads
                b = resolve_named(sws, replace(a.second, relation=a.relation),
                                  random.Random(0), turns, keep=None, corner_second=True)
                if b:
                    objs = sorted(objs, key=lambda o: gap_to(o, b))
        elif objs and any(b.named and b.phrase != a.phrase for b in parse.anchors):
            objs = [by_the_other_places(sws, a, objs[0], places_else_streets(sws, a, parse, turns),
                                        radius_m, turns)]
        elif objs and a.phrase != parse.target_name:
            # nothing else named to choose by: a place in a few pieces is every piece
            objs = pieces_of(sws, a, objs[0], turns)
        if objs:
            g.anchor_objects[a.phrase] = objs
            # generic anchors are sought around it: every segment of a street or piece of a
            # place (`pieces_of`), else its lead
            resolved.extend(objs)
            pair = second_objects(sws, a, objs[0], rng, turns, radius_m)
            if pair:  # "between A and B" / "across X from Y": [A, B] / [Y, X's segments]
                g.anchor_objects[a.phrase] = [objs[0], *pair]
        else:
            g.unresolved.append(a.phrase)
    for a, b in zip(named, named[1:], strict=False):
        joined = joined_name(sws, a, b, instruction, rng, turns) if instruction else []
        if joined:  # one name split at its "and": both halves are that object
            g.anchor_objects[a.phrase] = g.anchor_objects[b.phrase] = joined
            g.unresolved = [p for p in g.unresolved if p not in (a.phrase, b.phrase)]
    bracketed_aliases(sws, named, g.anchor_objects, instruction, turns)
    g.unresolved = [p for p in g.unresolved if p not in g.anchor_objects]
    leads = [(a, g.anchor_objects[a.phrase][0]) for a in named if a.phrase in g.anchor_objects]
    # Nothing named to seek the generic anchors around: they are sought by the objects sought
    unnamed = unnamed_anchors(sws, interp, generic, turns, radius_m) \
        if generic and not named and turns[0] < max_turns else {}
    low = instruction.lower()
    for a in generic:
        again = said_again(a, leads, instruction) if instruction else None
        if again is not None:  # "X; ... against the church": the church is X
            g.anchor_objects[a.phrase] = [again]
            continue
        # "across Elm Street from the church": the church is sought around the street
        pair = (second_objects(sws, a, None, rng, turns, radius_m)
                if a.second is not None and a.second.named else [])
        # (Not the name it is said with: "the Wittelsbacherbrunnen fountain" is one object.)
        said_with = {b.phrase for b in named if f"{b.phrase} {a.phrase}".lower() in low}
        # (Nor what that name stands for when another name stands for it too: "On X, the Y
        # walking street": X and Y name one street, whose pedestrian piece the kind is.)
        own = {o.id for p in said_with for o in g.anchor_objects.get(p, ())}
        taken = [o.id for p, objs in g.anchor_objects.items() for o in objs
                 if p != a.phrase and p not in said_with and o.id not in own]
        objs = (_capitalised(sws, a, instruction, rng, turns)
                or address_anchor(sws, a.phrase, [(b, g.anchor_objects[b.phrase]) for b in named
                                                  if b.phrase in g.anchor_objects], turns)
                or resolve_generic(sws, a, [*resolved, *pair], turns, radius_m, taken,
                                   interp)
                or distinct(unnamed.get(a.phrase, []), taken)
                if turns[0] < max_turns else [])
        if objs and not pair:
            objs = holding_as_many(sws, a, objs, interp)  # "Four ponds sit in the park"
            objs = of_the_size_said(a, objs, instruction)  # "the large tennis court"
        if objs:
            g.anchor_objects[a.phrase] = [objs[0], *pair] if pair else objs
        else:
            g.unresolved.append(a.phrase)
    if g.area is None and (shared := area_by_anchor(interp, g.anchor_objects)) is not None:
        g.area = shared  # "about a third of its size": the anchor's area, shared
        interp = interp.model_copy(update={"attributes": {**interp.attributes, "area": shared}})
    grounded: list[tuple[ParsedAnchor, list[WorldObject]]] = []
    for a in parse.anchors:
        read = replace(a, relation=relation_for(a, rng))  # the reading this Reasoner checks
        ids = tuple(o.id for o in g.anchor_objects.get(a.phrase, ()))
        second = None
        if a.second is not None:  # the second object's own record (B of between, X of across)
            second = Anchor(phrase=a.second.phrase, relation=a.relation, object_ids=ids[1:],
                            named=a.second.named, cls=a.second.head_class)
        g.anchors.append(Anchor(phrase=a.phrase, relation=read.relation, object_ids=ids,
                                named=a.named, cls=a.head_class, subtype=a.head_subtype,
                                second=second, within_m=a.within_m))
        if a.phrase in g.anchor_objects:
            grounded.append((read, g.anchor_objects[a.phrase]))
    unmapped = False
    own, own_objs, at_place = own_name(sws, interp, parse, instruction, g.anchor_objects, rng,
                                       turns)
    own_obj = None
    own_set: list[WorldObject] = []  # every object that carries the target's own name
    if own is not None and own_objs:
        lead = own_objs[0]
        if lead.cls not in ("road", "railway", "waterway") and (
                interp.target_class is None
                or of_kind(lead, interp.target_class, interp.target_subtype)
                or same_kind(interp, lead)
                or use_of_named(interp, lead)
                or class_from_name(interp, own, lead)
                or kin_named(interp, own, lead, instruction)
                or mapped_otherwise(interp, lead)
                or led_by_its_class(interp, own) and carries_the_name(lead, own)):
            own_obj = lead
            if interp.target_class is None or not lead.is_a(interp.target_class):
                # No class read, or the class word names what the named object houses (the
                # museum mapped on its building): the class sought is the named object's own.
                g.class_from_name = interp.target_class is not None and \
                    class_from_name(interp, own, lead)
                kind = lead.subtype if lead.subtype == interp.target_class or \
                    use_of_named(interp, lead) or g.class_from_name else \
                    interp.target_subtype  # amenity=swimming_pool for "the swimming pool"
                interp = interp.model_copy(update={"target_class": lead.cls, "in_prior": True,
                                                   "target_subtype": kind})
                g.target_class = lead.cls
                g.target_subtype = kind if g.class_from_name else None
            own_set = by_the_places(
                with_name_led(same_named(sws, own, lead, interp.target_class or lead.cls, turns),
                              sws, interp, own),
                [objs for a, objs in grounded if a.named and a.phrase != own.phrase])
            own_obj = lead = own_set[0]
            if interp.target_class is not None and not lead.is_a(interp.target_class):
                # a namesake of another class by the places (`name_led`): its class is sought
                interp = as_its_kind(interp, lead)
                g.target_class, g.target_subtype = lead.cls, None
            if own.phrase in g.anchor_objects and g.anchor_objects[own.phrase][0] is not lead \
                    and not at_place:  # (the place it is at stays where the others are sought)
                # The name's anchor is the target itself, not another object of that name
                # (the grass patch inside the garden): no relation is checked against it.
                _own_anchor(g, grounded, own.phrase, lead)
    if interp.target_class is None and not grounded:
        # Nothing says what is sought nor where: no candidate, no request (no commitment either,
        # through the Judge or any fallback), instead of guessing the parking lots of the map.
        g.unresolved.append("no readable target class and no anchor")
        return g
    if interp.in_prior and interp.target_class is not None:
        pool = [o for o in target_pool(sws, interp, grounded, turns, radius_m, max_candidates)
                if o.id not in yardstick]
        basins = [o for o in basins_pool(sws, interp, grounded, turns, radius_m, max_candidates)
                  if o.id not in yardstick] \
            if grounded and not near_any(pool, grounded, radius_m) else []
        if basins:
            # "the two pools next to X" with no swimming pool mapped there: the map holds an
            # ornamental pool as still water (natural=water), and those are sought
            interp = interp.model_copy(update={"target_class": "water", "target_subtype": None})
            g.target_class, pool = "water", basins
        if grounded and interp.target_class in DETECTABLE and not near_any(
                pool, grounded, radius_m) and not ranks_the_class(interp, pool):
            # Pools, trees and courts are often unmapped (a pool in a back yard): with none
            # mapped near the anchors, look for it at the places it would be in or beside.
            unmapped = True
            pool = places_pool(sws, grounded, turns, radius_m, max_candidates)
            scored = [score_context(o, grounded, sws) for o in pool]
        else:
            in_pool = {o.id for o in pool}
            pool.extend(o for o in own_set if o.id not in in_pool)
            # The target's own name is not a relation the candidates must satisfy.
            # Nor is the anchor an ordinal counts from ("the third house from the hotel" is
            # not next to it): the count is its relation (`grounding.predicates.apply_ordinal`).
            # Nor is the anchor a distance superlative ranks by (`ranked_from`).
            counted = {counted_from(interp), ranked_from(interp)}
            # (A direction from the ranked anchor stays: "the first marina west of X"; so does
            # "between" it and a second place: "between X and Y, the closer of the two to X".)
            facts = [(a, objs) for a, objs in grounded
                     if (own_obj is None or objs[0] is not own_obj) and (
                         a.phrase not in counted or is_direction(a.relation)
                         or a.relation == "between" and a.phrase == ranked_from(interp))]
            own_ids = frozenset(o.id for o in own_set)
            stated = {o.id: stated_facts(o, interp, facts, sws, pool, measured_from(interp))
                      for o in pool}
            stated = nearest_on_the_side(stated, pool, facts, sws, measured_from(interp))
            scored = [score_candidate(o, interp, facts, sws, pool, own_ids, stated[o.id])
                      for o in pool]
            scored = apply_region(scored, interp)
            if interp.superlative is not None:
                scored = apply_superlative(scored, interp, grounded, own_ids, stated)
            if interp.ordinals:
                scored = apply_ordinal(scored, interp, grounded, own_ids, stated)
    else:
        pool = context_pool(sws, grounded, turns, radius_m, max_candidates)
        scored = [score_context(o, grounded, sws) for o in pool]
        g.context_ids = [o.id for o in pool]
    # Seeded jitter breaks ties differently per Reasoner, deterministically. Context objects of
    # a target the map cannot hold are near-equal guesses (any street or lot around the anchor
    # may hold the vehicle): a wider jitter makes each Reasoner lead with a different subset, so
    # K Reasoners cover more of the surroundings.
    spread = CONTEXT_JITTER if not interp.in_prior or unmapped else 0.02
    scored = [(s + rng.uniform(0.0, spread), o, why) for s, o, why in scored]
    scored.sort(key=lambda t: (-t[0], t[1].id))
    scored = separate_own(shuffle_ties(scored, rng), frozenset(o.id for o in own_set))
    for s, o, why in scored[:max_candidates]:
        g.candidates.append(Candidate(object_id=o.id, score=round(max(0.0, min(1.0, s)), 4),
                                      justification=why))
    if interp.in_prior and not unmapped:
        g.context_ids = []
    else:
        g.context_ids = [c.object_id for c in g.candidates]
    return g




def _capitalised(sws: StructuredWorldState, a: ParsedAnchor, instruction: str,
                 rng: random.Random, turns: list[int]) -> list[WorldObject]:
    """A class word written as a name inside a sentence ("close to London Place and the
    Parkade") names the object the map gives exactly that name, when there is one."""
    if not a.phrase[:1].isupper() or not re.search(r"[a-z,]\s+(?:the\s+)?" + re.escape(a.phrase)
                                                   + r"\b", instruction):
        return []
    objs = resolve_named(sws, replace(a, named=True), rng, turns, keep=None)
    return [o for o in objs if o.name and normalize_name(o.name) == normalize_name(a.phrase)]


def _own_anchor(g: Grounding, grounded: list[tuple[ParsedAnchor, list[WorldObject]]],
                phrase: str, own: WorldObject) -> None:
    """Re-point the anchor of the target's own name at the object grounding took as the target."""
    g.anchor_objects[phrase] = [own]
    g.anchors = [x.model_copy(update={"object_ids": (own.id,)}) if x.phrase == phrase else x
                 for x in g.anchors]
    grounded[:] = [(a, [own]) if a.phrase == phrase else (a, objs) for a, objs in grounded]


def shuffle_ties(scored: list[tuple[float, WorldObject, str]],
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

