"""Candidate pools: the objects of the class sought near the anchors (every house along a
street), the places an unmapped pool or tree would be in, the context of a vehicle."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import shapely

from worlds_flow.agents.geometric_requests import is_direction
from worlds_flow.agents.geometry import NEAR_M, fraction_inside
from worlds_flow.agents.grounding.addresses import addressed
from worlds_flow.agents.grounding.generic import of_structure
from worlds_flow.agents.grounding.kinds import (
    ALSO_MAPPED_AS,
    UMBRELLA_CLASSES,
    drawn_as,
    mapped_as_kind,
    of_kind,
    states_another_kind,
    subtype_fact,
)
from worlds_flow.agents.grounding.object_facts import levels_wanted
from worlds_flow.agents.grounding.predicates import measured_from, ranked_from
from worlds_flow.agents.grounding.relation_facts import apart, stated_contents
from worlds_flow.agents.grounding.tree_names import KIND_TAGS
from worlds_flow.agents.heuristic_interpret import ParsedAnchor
from worlds_flow.records import Interpretation
from worlds_flow.sws.model import WorldObject, building_levels
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import find_objects

CONTEXT_CLASSES = ("parking", "road")
LOT_RELATIONS = ("in_parking_of", "inside", "on_top_of")
PLACE_CLASSES = ("building", "park", "grass")
# Streets where cars stand at the kerb (not footways, paths, motorways or steps).
PARKABLE_ROADS = ("primary", "secondary", "tertiary", "residential", "unclassified",
                   "living_street", "service")

STREET_POOL = 300  # candidates kept per street segment anchor
STOREY_REACH = 4  # x the radius: how far out objects of a stated storey count are sought
STOREY_POOL = 5000  # objects with a storey count scanned when nothing else places the target
WAY_REACH = 8  # x the radius: how far out "the first marina west of X" is sought


def near_any(pool: Sequence[WorldObject], grounded, radius: float) -> bool:
    """Some object of the pool lies within the radius of an anchor: of any of its objects, as
    the pool is sought around each (every stop of a named stop, `parts.stops_of`;
    any of the beaches "the beach at Cap d'Ail" may be)."""
    return any(o.footprint.distance(x.footprint) <= radius
               for o in pool for _a, objs in grounded for x in objs)


def places_pool(sws: StructuredWorldState,
                 grounded: list[tuple[ParsedAnchor, list[WorldObject]]], turns: list[int],
                 radius: float, cap: int) -> list[WorldObject]:
    """Houses, gardens and grounds near the anchors: where an unmapped pool, tree or court is."""
    pool: dict[str, WorldObject] = {}
    for _a, objs in grounded:
        for cls in PLACE_CLASSES:
            turns[0] += 1
            for hit, _d in find_objects(sws, cls=cls, near=objs[0].id, within_m=radius,
                                        limit=3 * cap):
                if hit.id != objs[0].id:
                    pool.setdefault(hit.id, hit)
    return list(pool.values())


def target_pool(sws: StructuredWorldState, interp: Interpretation,
                 grounded: list[tuple[ParsedAnchor, list[WorldObject]]], turns: list[int],
                 radius: float, cap: int) -> list[WorldObject]:
    cls = interp.target_class
    assert cls is not None
    pool: dict[str, WorldObject] = {}
    noun = interp.target.split()[-1].lower() if interp.target else ""
    # Parts of an anchor building (building:part pieces of the cathedral) are not beside it; a
    # building standing in an anchor park or square is. Only a building is such a part: a tree
    # or a fountain the map puts within the outline (a churchyard tree drawn under the eaves)
    # stands by the building, and may be the one closest to it.
    anchor_geoms = [objs[0].footprint for _a, objs in grounded if objs[0].is_a("building")]
    for a, objs in grounded:
        # A named anchor that carries the target's noun may be the target itself
        # ("Peterhouse Chapel" for "the chapel ...").
        lead = objs[0]
        # (Not one the target lies in, when its kind lies in it too, or west of: `apart`.)
        if a.named and noun and noun in a.phrase.lower() and lead.is_a(cls) and \
                not apart(a.relation, lead, sws, holds=stated_contents(grounded)):
            pool[lead.id] = lead
        for o in objs:
            turns[0] += 1
            # Along a street every house is about as near: keep them all (bounded), the stated
            # facts rank them; around a place, the nearest few.
            k = STREET_POOL if o.cls in ("road", "railway", "waterway") else 4 * cap
            for hit in nearest(sws, cls, o, radius, k):
                if hit.id in {x.id for x in objs}:
                    continue
                if a.relation not in ("inside", "on_top_of") and hit.is_a("building") and any(
                        fraction_inside(hit.footprint, ag) >= 0.5 for ag in anchor_geoms):
                    continue
                pool[hit.id] = hit
    for hit in surfaces_sought(sws, interp, grounded, turns, radius, cap):
        pool.setdefault(hit.id, hit)
    anchor_ids = {x.id for _a, objs in grounded for x in objs}
    # "The X has two towers. Go to the north one.": the towers are man_made=tower building
    # parts (no building of the SWS); a structure the map tags so is what the word names,
    # whatever its class, as for an anchor of the word (`of_structure`)
    for hit in of_structure(sws, interp.target, [x for _a, objs in grounded for x in objs],
                            turns, radius):
        if hit.id not in anchor_ids:
            pool.setdefault(hit.id, hit)
    if cls in UMBRELLA_CLASSES and interp.target_subtype:
        # "the museum on X": a museum is often mapped on its building (building=yes +
        # tourism=museum), not as a point of its umbrella class: those buildings join.
        for _a, objs in grounded:
            for o in objs:
                turns[0] += 1
                for hit in nearest(sws, "building", o, radius, 4 * cap):
                    if of_kind(hit, cls, interp.target_subtype) and hit.id not in {
                            x.id for x in objs}:
                        pool.setdefault(hit.id, hit)
                # and a kind drawn under another class (a shrine as a small place of worship)
                also = ALSO_MAPPED_AS.get(interp.target_subtype)
                if also is not None:
                    turns[0] += 1
                    for hit in nearest(sws, also[0], o, radius, 4 * cap):
                        if mapped_as_kind(hit, interp.target_subtype) and hit.id not in {
                                x.id for x in objs}:
                            pool.setdefault(hit.id, hit)
    if cls not in UMBRELLA_CLASSES and interp.target_subtype:
        # "the beer garden by X": a garden of a kind the map tags as its use (amenity=biergarten)
        # is an object of the umbrella class, not of the class the noun names: those join.
        for _a, objs in grounded:
            for o in objs:
                turns[0] += 1
                for hit in nearest(sws, "amenity", o, radius, 4 * cap):
                    if hit.subtype == interp.target_subtype and hit.id not in {
                            x.id for x in objs}:
                        pool.setdefault(hit.id, hit)
    if cls == "tree" and interp.target_subtype:
        # "the ginkgo in X Park": among hundreds of trees the map leaves untagged, those it tags
        # with the stated kind (species=ginkgo_biloba, genus=Acer) join, however many stand nearer
        for _a, objs in grounded:
            for key in KIND_TAGS:
                turns[0] += 1
                for hit, _s in find_objects(sws, cls=cls, tags=[key], near=objs[0].id,
                                            within_m=radius, limit=STREET_POOL):
                    if subtype_fact(hit, interp.target_subtype) >= 1.0:
                        pool.setdefault(hit.id, hit)
    if len(grounded) >= 2:
        # Objects near every anchor ("on X Street, close to Y") are kept whatever their rank
        # by distance to any one of them.
        near_all: set[str] | None = None
        objs_by: dict[str, WorldObject] = {}
        for _a, objs in grounded:
            ids: set[str] = set()
            for o in objs:
                turns[0] += 1
                for hit in nearest(sws, cls, o, radius, 300):
                    ids.add(hit.id)
                    objs_by[hit.id] = hit
            near_all = ids if near_all is None else near_all & ids
        anchor_ids = {x.id for _a, objs in grounded for x in objs}
        for i in sorted(near_all or ()):
            if i not in anchor_ids:
                pool.setdefault(i, objs_by[i])
    storeys = levels_wanted(interp)
    if storeys is not None and grounded:
        # "From Midtown 322 go west, the 9-storey building there": among the City's blocks the
        # nearest few (`nearest`) may all stand closer than the one of the stated storey count
        # 81 m off; every one of that count within the radius joins (the relations rank them)
        for _a, objs in grounded:
            turns[0] += 1
            for hit in nearest(sws, cls, objs[0], radius, 300):
                if building_levels(hit) == storeys and hit.id not in {x.id for x in objs}:
                    pool.setdefault(hit.id, hit)
    if storeys is not None and grounded and ranked_from(interp) is not None:
        # The set a distance superlative ranks is every object of a stated storey count ("the
        # one of the two 42-storey towers farther from the church", "of the 11-storey blocks,
        # the one closest to X"), not only those within the radius: those further out join.
        # (Without a superlative the anchors' relations place the target: no far look-alike.)
        for _a, objs in grounded:
            turns[0] += 1
            for hit in nearest(sws, cls, objs[0], STOREY_REACH * radius, 300):
                if building_levels(hit) == storeys and hit.id not in {x.id for x in objs}:
                    pool.setdefault(hit.id, hit)
    # "the surface parking lot closest to X": the closest of the kind sought, however far it
    # is, when none of that kind stands within the radius (the nearest few join)
    closest = ranked_from(interp) if interp.superlative is not None and \
        interp.superlative.kind == "closest_to" and not any(
            _of_kind_sought(o, cls, interp.target_subtype) for o in pool.values()) else None
    ranked = measured_from(interp)
    for a, objs in grounded:
        if a.phrase == closest:
            # (over every member of the kind the map holds, however far: `closest_of_class`)
            turns[0] += 1
            for hit in closest_of_class(sws, cls, interp.target_subtype, objs[0], cap):
                if hit.id not in {x.id for x in objs}:
                    pool.setdefault(hit.id, hit)
        if a.phrase == ranked and is_direction(a.relation):
            # "Start from X and go west. The first marina you come to ...": the nearest one in
            # that direction, however far the way goes (the direction and the ranking decide);
            # "the biggest lawn north of X": every lawn on that side (`measured_from`)
            turns[0] += 1
            hits = find_objects(sws, cls=cls, subtype=interp.target_subtype, near=objs[0].id,
                                within_m=WAY_REACH * radius, limit=4 * cap)
            for hit, _s in hits:
                if hit.id not in {x.id for x in objs}:
                    pool.setdefault(hit.id, hit)
    for hit in addressed(sws, interp, grounded, turns):  # "Number 9 on X", whatever its class
        pool.setdefault(hit.id, hit)
    if not pool and storeys is not None:
        # "The 13-storey tower in the centre": with nothing placing it, the storey count is the
        # fact that finds it; every object of the class with that count, wherever it stands
        turns[0] += 1
        pool = {o.id: o for o, _ in find_objects(sws, cls=cls, tags=["building:levels"],
                                                 limit=STOREY_POOL)
                if building_levels(o) == storeys}
    if not pool:
        turns[0] += 1
        hits = find_objects(sws, cls=cls, subtype=interp.target_subtype, limit=4 * cap)
        if not hits and interp.target_subtype:
            hits = find_objects(sws, cls=cls, limit=4 * cap)
        pool = {o.id: o for o, _ in hits}
        pool.update((o.id, o) for o in surfaces_sought(sws, interp, [], turns, radius, cap))
    return list(pool.values())


def surfaces_sought(sws: StructuredWorldState, interp: Interpretation,
                    grounded: list[tuple[ParsedAnchor, list[WorldObject]]], turns: list[int],
                    radius: float, cap: int) -> list[WorldObject]:
    """"the stretch of the river between A Bridge and B Bridge": a river sought is also the
    surface the map may hold it as (water=river, waterway=riverbank: `kinds.drawn_as`), as an
    anchor "the river" is; near the anchors, or anywhere when none is grounded."""
    assert interp.target_class is not None
    out: list[WorldObject] = []
    for c, kind in drawn_as(interp.target_class, interp.target_subtype):
        if not grounded:
            turns[0] += 1
            out += [o for o, _s in find_objects(sws, cls=c, subtype=kind, limit=4 * cap)]
        for _a, objs in grounded:
            for o in objs:
                turns[0] += 1
                out += [h for h, _s in find_objects(sws, cls=c, subtype=kind, near=o.id,
                                                    within_m=radius, limit=4 * cap)
                        if h.id not in {x.id for x in objs}]
    return out


def closest_of_class(sws: StructuredWorldState, cls: str, subtype: str | None,
                     anchor: WorldObject, k: int) -> list[WorldObject]:
    """The ``k`` prior objects of ``cls`` (and ``subtype``, as Find filters it) whose footprints
    come closest to the anchor's, over every member of the kind wherever it stands (one
    vectorised GEOS distance over the class mask): "the tree closest to X" over a class with
    many members (the city's trees, the closest 1.7 km off) is no superlative over the few a
    radius or a find limit kept."""
    prior = sws.prior
    if not len(prior):
        return []
    mask = prior.class_mask(cls)
    if subtype is not None:
        mask = mask & prior.subtype_mask(subtype)
    idx = np.flatnonzero(mask)
    if cls in AREA_CLASSES:  # (a lone point of a footprint class is a part or a marker)
        idx = idx[shapely.get_type_id(prior.footprints[idx]) != 0]
    if not len(idx):
        return []
    gaps = shapely.distance(prior.footprints[idx], anchor.footprint)
    if len(idx) > k:  # the k nearest (and any tied with the k-th), then by (gap, id)
        keep = gaps <= np.partition(gaps, k - 1)[k - 1]
        idx, gaps = idx[keep], gaps[keep]
    ids = prior.ids
    order = sorted(range(len(idx)), key=lambda i: (gaps[i], ids[idx[i]]))
    return [prior.objects[idx[i]] for i in order[:k]]


def ranks_the_class(interp: Interpretation, pool: Sequence[WorldObject]) -> bool:
    """A closest-to superlative ranks members of the class the map holds (`closest_of_class`):
    the map answers it, however far the closest stands, so it is no unmapped pool or tree
    to look for at the places around the anchor."""
    sup = interp.superlative
    cls = interp.target_class
    return sup is not None and sup.kind == "closest_to" and ranked_from(interp) is not None \
        and cls is not None and any(o.is_a(cls) for o in pool)


def _of_kind_sought(o: WorldObject, cls: str, subtype: str | None) -> bool:
    """Of the class sought, and of the kind stated or one the map leaves unsaid (not a park
    for "the garden nearest to X": the nearest leisure=garden is sought, however far)."""
    return of_kind(o, cls, subtype) and (subtype is None or subtype_fact(o, subtype) >= 0.5
                                         and not states_another_kind(o, subtype))


# A pool the map holds as still water (an ornamental or reflecting pool: natural=water with no
# water=* or a pond / basin / pool kind), at most this big: a lake or a harbour basin is no pool
BASIN_KINDS = (None, "water", "pond", "basin", "pool", "reflecting_pool", "fountain")
BASIN_MAX_M2 = 2500.0


def basins_pool(sws: StructuredWorldState, interp: Interpretation,
                grounded: list[tuple[ParsedAnchor, list[WorldObject]]], turns: list[int],
                radius: float, cap: int) -> list[WorldObject]:
    """The pool-sized still water near the anchors, for a swimming pool sought where the map
    has none mapped (the caller asks only then)."""
    if interp.target_class != "swimming_pool":
        return []
    found: dict[str, WorldObject] = {}
    for _a, objs in grounded:
        turns[0] += 1
        for hit in nearest(sws, "water", objs[0], radius, 4 * cap):
            if hit.subtype in BASIN_KINDS and hit.footprint.geom_type != "Point" and \
                    hit.footprint.area <= BASIN_MAX_M2 and hit.id not in {x.id for x in objs}:
                found.setdefault(hit.id, hit)
    return list(found.values())


# Classes whose objects are footprints: one mapped as a lone point is a part or a marker of one
# (an entrance node tagged building=entrance), not a whole object to find. (Schools, car parks
# and shops are often mapped as points only: they stay.)
AREA_CLASSES = ("building",)


def nearest(sws: StructuredWorldState, cls: str, anchor: WorldObject, radius: float,
            k: int) -> list[WorldObject]:
    """The ``k`` objects of ``cls`` whose footprints come closest to the anchor's footprint.
    Find orders by distance to the anchor's centroid, which for a long street keeps the houses
    around its middle and drops those along the rest: ask for more and re-rank by footprint gap."""
    hits = [o for o, _s in find_objects(sws, cls=cls, near=anchor.id, within_m=radius,
                                        limit=max(k, 200))
            if not (cls in AREA_CLASSES and o.footprint.geom_type == "Point")]
    if not hits:
        return []
    gaps = shapely.distance([o.footprint for o in hits], anchor.footprint).tolist()  # one GEOS call
    order = sorted(range(len(hits)), key=lambda i: (gaps[i], hits[i].id))
    return [hits[i] for i in order[:k]]


def context_pool(sws: StructuredWorldState,
                  grounded: list[tuple[ParsedAnchor, list[WorldObject]]], turns: list[int],
                  radius: float, cap: int) -> list[WorldObject]:
    pool: dict[str, WorldObject] = {}
    # "in the parking lot next to X": the instruction puts the vehicle in a lot, not at a kerb.
    in_lot = any(a.relation in LOT_RELATIONS or (not a.named and a.head_class == "parking")
                 for a, _objs in grounded)
    for a, objs in grounded:
        lead = objs[0]
        if lead.cls in CONTEXT_CLASSES or a.relation in ("along", "at_end_of", "at_corner_of"):
            for o in objs[:3]:
                pool[o.id] = o
        # Parking areas near the anchor: "in the parking lot of X", "next to X", "on the top deck".
        limit = NEAR_M if a.relation in LOT_RELATIONS else radius
        turns[0] += 1
        for hit, _d in find_objects(sws, cls="parking", near=lead.id, within_m=limit, limit=cap):
            if hit.subtype != "underground":  # not visible from above
                pool[hit.id] = hit
        if lead.cls not in CONTEXT_CLASSES and not in_lot:
            # "parked near X": most vehicles stand at the kerb of a street around X, not only
            # in a lot; the drivable streets within reach are context too (closest first).
            turns[0] += 1
            streets = [hit for hit, _d in find_objects(sws, cls="road", near=lead.id,
                                                       within_m=limit, limit=50)
                       if hit.subtype in PARKABLE_ROADS and hit.tags.get("tunnel") in
                       (None, "no")]
            for hit in streets[:cap]:
                pool.setdefault(hit.id, hit)
        if lead.cls not in CONTEXT_CLASSES and lead.id not in pool and len(pool) < 2:
            pool[lead.id] = lead  # nothing around it: look at the anchor itself
    if not pool:
        turns[0] += 1
        pool = {o.id: o for o, _ in find_objects(sws, cls="parking", limit=2 * cap)
                if o.subtype != "underground"}
    return list(pool.values())

