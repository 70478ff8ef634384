"""Generic anchors of a description that names no place ("the tennis courts on the school
grounds just south of the soccer pitch"): with nothing named to seek them around, they are the
objects of their class that lie by objects of the class sought, the objects sought by one of
every anchor's class first (bounded: one STRtree query per anchor, caps on objects and pairs).
The final ranking then checks each candidate's stated relations against them as for any anchor
(`grounding.relation_facts.relation_facts`)."""

from __future__ import annotations

from collections.abc import Sequence

import shapely
from shapely.strtree import STRtree

from worlds_flow.agents.grounding.belonging import beside_owner
from worlds_flow.agents.grounding.generic import distinct, not_the_kind_sought
from worlds_flow.agents.grounding.kinds import LOOSE_KINDS, drawn_as, kin_of, uses_of
from worlds_flow.agents.grounding.object_facts import area_fact
from worlds_flow.agents.grounding.relation_facts import relation_facts
from worlds_flow.agents.heuristic_interpret import ParsedAnchor
from worlds_flow.records import Interpretation
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import find_objects

CLASS_CAP = 2000  # objects of one class taken from the map
PAIR_CAP = 4000  # (anchor object, object sought) pairs kept per anchor
RANKED_CAP = 60  # objects sought whose relations are checked to choose the anchor objects
KEEP = 8  # anchor objects kept per anchor


def _of_class(sws: StructuredWorldState, cls: str, subtype: str | None,
              turns: list[int]) -> list[WorldObject]:
    """The objects of the class and kind, of the kinds the word leaves open (the parks a
    "garden" may be: `kinds.LOOSE_KINDS`), and of the classes it is also drawn as (a river's
    surface: `kinds.drawn_as`); of the class when the map tags none of them."""
    hits: list[WorldObject] = []
    # (and a river's surface, for "the river": `drawn_as`)
    for c, kind in [*((cls, k) for k in (subtype, *sorted(LOOSE_KINDS.get(subtype or "", ())))),
                    *drawn_as(cls, subtype)]:
        turns[0] += 1
        hits += [o for o, _s in find_objects(sws, cls=c, subtype=kind, limit=CLASS_CAP)
                 if o.subtype != "underground"]  # not visible from above
    if not hits and subtype is not None:
        return _of_class(sws, cls, None, turns)
    return hits


# The classes a venue of a use is drawn as (a gym: a building with leisure=fitness_centre, a
# sports centre as a pitch, a leisure area)
_USE_CLASSES = ("building", "pitch", "landuse", "amenity", "poi")


def _of_use(sws: StructuredWorldState, kind: str, turns: list[int]) -> list[WorldObject]:
    """"the car park next to a gym": the objects whose use tags say the building word's use
    (`kin_of`), not every building; none when the map tags none (then the class, as before)."""
    kinds = kin_of(kind)
    out: list[WorldObject] = []
    for cls in _USE_CLASSES:
        turns[0] += 1
        out.extend(o for o, _s in find_objects(sws, cls=cls, limit=CLASS_CAP)
                   if kinds & uses_of(o) and o.subtype != "underground")
    return out


def stated_order(sought: Sequence[WorldObject], chosen: Sequence[int],
                 near: dict[str, dict[int, list[WorldObject]]],
                 interp: Interpretation) -> list[int]:
    """The objects sought in the order of what the reading states, before any cap: the stated
    area met first (`area_fact`), then the nearest to the objects of the anchors (the sum over
    the anchors of the gap to the nearest one); never the map's id order, which says nothing
    (helsinki-unseen-v3 001 capped 60 equal parks by id and lost the playground)."""
    area = interp.attributes.get("area")

    def key(j: int) -> tuple[float, float, str]:
        fit = area_fact(sought[j], area)[0] if area else 1.0
        gaps = [min(shapely.distance([o.footprint for o in by[j]], sought[j].footprint).tolist())
                for by in near.values() if by.get(j)]
        return (-fit, sum(gaps), sought[j].id)

    return sorted(chosen, key=key)


def unnamed_anchors(sws: StructuredWorldState, interp: Interpretation,
                    generic: Sequence[ParsedAnchor], turns: list[int],
                    radius: float) -> dict[str, list[WorldObject]]:
    """Phrase -> the objects each generic anchor is taken as, when no anchor is named: those by
    the objects sought that have an object of every anchor's class (else of the most classes)
    within ``radius``, ordered by how well those objects meet the stated relations. An anchor of
    the class sought with no kind stated ("the pitch" by tennis courts) is of another kind; one
    of the very class and kind sought places nothing."""
    if interp.target_class is None or not interp.in_prior:
        return {}
    # An anchor of the class and kind sought ("a small park west of the garden", both parks of
    # no kind) is any neighbour of any object sought: nothing to place the target by.
    anchors = [a for a in generic if a.head_class is not None and not (
        a.head_class == interp.target_class and a.head_subtype == interp.target_subtype)]
    if not anchors:
        return {}
    sought = _of_class(sws, interp.target_class, interp.target_subtype, turns)
    if not sought:
        return {}
    tree = STRtree([o.footprint for o in sought])
    near: dict[str, dict[int, list[WorldObject]]] = {}
    for a in anchors:
        assert a.head_class is not None
        objs = (_of_use(sws, a.head_subtype, turns) if a.head_class == "building" and
                a.head_subtype else []) or _of_class(sws, a.head_class, a.head_subtype, turns)
        objs = [o for o in objs if not_the_kind_sought(a, o, interp)]
        objs = beside_owner(sws, a, objs, turns)  # "the cathedral steps": a cathedral's
        if a.head_class == interp.target_class and a.head_subtype is not None:
            # Of the class sought, a kind stated tells it apart by that kind only ("a park west
            # of the garden": a leisure=garden); the kinds its word leaves open, or the whole
            # class where the map tags none of its kind, are any neighbour of any object sought
            objs = [o for o in objs if o.subtype == a.head_subtype]
        if not objs:
            continue
        pairs = tree.query([o.footprint for o in objs], predicate="dwithin", distance=radius)
        by: dict[int, list[WorldObject]] = {}
        for i, j in list(zip(pairs[0].tolist(), pairs[1].tolist(), strict=True))[:PAIR_CAP]:
            if objs[i].id != sought[j].id:
                by.setdefault(j, []).append(objs[i])
        near[a.phrase] = by
    met = {j: sum(j in by for by in near.values()) for j in range(len(sought))}
    most = max(met.values(), default=0)
    if most == 0:
        return {}
    chosen = stated_order(sought, [j for j, n in met.items() if n == most], near, interp)
    chosen = chosen[:RANKED_CAP]
    by_phrase = {a.phrase: a for a in anchors}
    scored: list[tuple[float, int]] = []
    taken: dict[int, dict[str, list[WorldObject]]] = {}
    for j in chosen:
        taken[j] = paired(sought[j], [(by_phrase[p], by[j]) for p, by in near.items() if j in by],
                          sws)
        grounded = [(by_phrase[p], objs) for p, objs in taken[j].items()]
        vals = [v for _k, v, _w in relation_facts(sought[j], grounded, sws)]
        scored.append((sum(vals) / len(vals) if vals else 0.0, j))
    rank = {j: i for i, j in enumerate(chosen)}  # equal relations: the stated order decides
    scored.sort(key=lambda t: (-t[0], rank[t[1]]))
    out: dict[str, list[WorldObject]] = {}
    for p in near:
        # The lead of each of the best objects sought first, then their other objects: a tie of
        # many equally good objects sought must not fill the cap with the first one's neighbours
        kept: dict[str, WorldObject] = {}
        for o in [taken[j][p][0] for _s, j in scored if p in taken[j]] + [
                o for _s, j in scored for o in taken[j].get(p, [])[1:]]:
            kept.setdefault(o.id, o)
        if kept:
            out[p] = list(kept.values())[:KEEP]
    return out


def paired(sought: WorldObject, lists: Sequence[tuple[ParsedAnchor, list[WorldObject]]],
           sws: StructuredWorldState) -> dict[str, list[WorldObject]]:
    """Phrase -> the objects each anchor stands for by one object sought, the nearest first:
    two anchors are two objects ("in the big park ... west of the botanical garden": not the
    park for both), so each anchor's lead is the one that best meets its relation of those no
    other anchor leads with (best value first; an anchor left with none keeps its own best),
    and no anchor holds another's lead while it has objects of its own."""
    best: list[tuple[float, int, str, WorldObject]] = []
    nearest: list[list[WorldObject]] = []
    for k, (a, objs) in enumerate(lists):
        gaps = shapely.distance([o.footprint for o in objs], sought.footprint).tolist()
        nearest.append([o for _g, o in sorted(zip(gaps, objs, strict=True),
                                              key=lambda t: (t[0], t[1].id))])
        for o in nearest[k][:KEEP]:
            facts = relation_facts(sought, [(a, [o])], sws)
            best.append((facts[0][1] if facts else 0.0, k, o.id, o))
    best.sort(key=lambda t: (-t[0], t[1], t[2]))
    lead: dict[int, WorldObject] = {}
    for _v, k, oid, o in best:
        if k not in lead and all(x.id != oid for x in lead.values()):
            lead[k] = o
    for _v, k, _oid, o in best:
        lead.setdefault(k, o)
    out: dict[str, list[WorldObject]] = {}
    for k, (a, _objs) in enumerate(lists):
        others = {x.id for i, x in lead.items() if i != k}
        out[a.phrase] = [lead[k], *distinct([o for o in nearest[k] if o.id != lead[k].id],
                                            others)]
    return out
