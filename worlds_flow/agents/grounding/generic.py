"""Generic anchors ("the parking lot", "the bank"): the nearest objects of the anchor's class
around the named ones, the relation a Reasoner checks for an anchor, and the footprint measures
named anchors use as well (`gap_to`, `extent_rank`)."""

from __future__ import annotations

import random
from collections.abc import Callable, Iterable, Sequence

from worlds_flow.agents.geometry import place_reach
from worlds_flow.agents.grounding.kinds import (
    UMBRELLA_CLASSES,
    drawn_as,
    kin_of,
    of_kind,
    structure_noun,
    use_tags,
    uses_of,
)
from worlds_flow.agents.grounding.storeyed import of_the_storeys
from worlds_flow.agents.grounding.structure_names import named_as, structure_heads
from worlds_flow.agents.heuristic_interpret import ParsedAnchor
from worlds_flow.records import Interpretation
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.names import normalize_name
from worlds_flow.sws.state import StructuredWorldState
from worlds_flow.tools.sws import find_objects


def gap_to(o: WorldObject, refs: Iterable[WorldObject]) -> float:
    """Metres from ``o``'s footprint to the nearest of ``refs`` (footprint to footprint)."""
    return min(float(o.footprint.distance(r.footprint)) for r in refs)


def extent_rank(o: WorldObject) -> int:
    """0 areas, 1 lines, 2 points (and transit stops / stands named after a place)."""
    t = o.footprint.geom_type
    if t in ("Polygon", "MultiPolygon") and o.area > 0:
        return 0
    if t in ("LineString", "MultiLineString"):
        return 1
    return 2


# Classes whose kind the map always tags (a pitch's sport): "the basketball court" beside a
# tennis court is the court tagged basketball, not the nearest pitch (the tennis court itself);
# a land cover's kind is what it is ("the beach" is natural=beach, not the peak nearer by).
SPORT_CLASSES = ("pitch", "landuse")


def distinct(objs: Sequence[WorldObject], taken: Iterable[str]) -> list[WorldObject]:
    """``objs`` less those another anchor of the description stands for (``taken`` ids): two
    anchors said apart ("inside kaisaniemi park ... west of the botanical garden") are two
    objects, unless no other object fits."""
    ids = set(taken)
    return [o for o in objs if o.id not in ids] or list(objs)


def not_the_kind_sought(a: ParsedAnchor, o: WorldObject, interp: Interpretation | None) -> bool:
    """An anchor of the class sought with no kind stated or another one ("the pitch" by tennis
    courts, "the garden" by a playground) is of another kind than the one sought: ``o`` is not
    of the kind sought, when a kind is."""
    return interp is None or not (
        a.head_class == interp.target_class and a.head_subtype != interp.target_subtype
        and interp.target_subtype is not None and o.subtype == interp.target_subtype)


def resolve_generic(sws: StructuredWorldState, a: ParsedAnchor,
                    around: Sequence[WorldObject], turns: list[int],
                    radius: float, taken: Iterable[str] = (),
                    interp: Interpretation | None = None) -> list[WorldObject]:
    """The nearest few objects of the anchor's class (of its kind, for an umbrella class: "the
    bank" is amenity=bank, not the nearest amenity; for a pitch, its sport) around the named
    anchors (as far as a place mapped as a point reaches: `place_reach`), every segment of a named
    street included, those of the storey count said first (`of_the_storeys`); none another
    anchor stands for
    (``taken``: `distinct`), none of the kind sought (`not_the_kind_sought`)."""
    if a.head_class is None or not around:
        return []
    storeyed = distinct(of_the_storeys(sws, a, around, turns, radius), taken)
    if storeyed:  # "the eighteen-storey block on X": the one mapped with that count
        return storeyed[:3]
    if a.head_subtype is None:
        built = _of_structure(sws, a, around, turns, radius, interp)
        if built:
            return distinct(built, taken)[:3]
    if a.head_class == "building" and a.head_subtype:
        used = _of_use(sws, a, around, turns, radius, interp)
        if used:
            return distinct(used, taken)[:3]
    kinds: list[str | None] = [None]
    if a.head_class in (*UMBRELLA_CLASSES, *SPORT_CLASSES) and a.head_subtype:
        kinds = [a.head_subtype, None]  # of its kind; any of the class when none is mapped
    for kind in kinds:
        out: dict[str, tuple[float, WorldObject]] = {}
        for anchor in around[:12]:
            # (and the river's surface, for "the river": `drawn_as`)
            for cls, sub in [(a.head_class, kind), *drawn_as(a.head_class, a.head_subtype)]:
                turns[0] += 1
                for o, s in find_objects(sws, cls=cls, subtype=sub, near=anchor.id,
                                         within_m=max(radius, place_reach(anchor) or 0.0),
                                         limit=10):
                    d = s.distance_m or 0.0
                    if o.subtype == "underground" or not not_the_kind_sought(a, o, interp):
                        continue  # (not visible from above)
                    if o.id not in out or d < out[o.id][0]:
                        out[o.id] = (d, o)
        if out:
            near = [o for _d, o in sorted(out.values(), key=lambda t: (t[0], t[1].id))]
            return distinct(_named_after(near, around), taken)[:3]
        if kind is not None and a.head_class in UMBRELLA_CLASSES:
            # "the public market": none of the class is of that kind, but a building whose tags
            # say the use (building=yes + amenity=marketplace) is the market, before the
            # nearest amenity of any kind
            used = _of_use(sws, a, around, turns, radius, interp) or _tagged_for_use(
                sws, a, around, turns, radius, interp)
            if used:
                return distinct(used, taken)[:3]
    return []


def _named_after(near: list[WorldObject], around: Sequence[WorldObject]) -> list[WorldObject]:
    """"the garden on Largo de Soares dos Reis": of the gardens around the named place, the one
    the map names after it ("Jardim do Largo de Soares dos Reis") is the one said, before the
    nearer nameless ones; the rest keep their order (nearest first)."""
    names = {n for o in around if o.name and len((n := normalize_name(o.name)).split()) > 1}
    if not names:
        return near

    def after(o: WorldObject) -> bool:
        own = f" {normalize_name(o.name)} " if o.name else ""
        return any(f" {n} " in own for n in names) and o.id not in {x.id for x in around}
    return sorted(near, key=lambda o: not after(o))


def stated_group(interp: Interpretation) -> int | None:
    """How many objects of the kind sought the words say there are ("Four ponds ...", "the
    biggest of the four"), if more than one."""
    n = interp.count if interp.count > 1 else (
        interp.superlative.among if interp.superlative is not None else None)
    return n if n is not None and n > 1 else None


def holding_as_many(sws: StructuredWorldState, a: ParsedAnchor, objs: list[WorldObject],
                    interp: Interpretation) -> list[WorldObject]:
    """"Four ponds sit in the small park off X": of a generic place's members, the ones that
    hold as many objects of the kind sought as the words say sit in it (from the prior's
    containment); all of them when none does, or the words state no group."""
    n = stated_group(interp)
    if n is None or a.relation != "inside" or len(objs) < 2 or interp.target_class is None:
        return objs
    cls, subtype = interp.target_class, interp.target_subtype
    held = [o for o in objs if sum(1 for i in sws.prior.related(o.id, "contains")
                                   if of_kind(sws.get(i), cls, subtype)) == n]
    return held or objs


def _of_structure(sws: StructuredWorldState, a: ParsedAnchor, around: Sequence[WorldObject],
                  turns: list[int], radius: float,
                  interp: Interpretation | None) -> list[WorldObject]:
    """"the clock tower", "the tower": the structures of the anchor's noun around the named
    anchors (`of_structure`), none of the kind sought (`not_the_kind_sought`)."""
    return of_structure(sws, a.phrase, around, turns, radius,
                        keep=lambda o: not_the_kind_sought(a, o, interp))


def of_structure(sws: StructuredWorldState, phrase: str, around: Sequence[WorldObject],
                 turns: list[int], radius: float,
                 keep: Callable[[WorldObject], bool] = lambda _o: True) -> list[WorldObject]:
    """A structure the map tags man_made=<noun> is that structure whatever else the map says of
    it (a building part, so no building; a building=tower; a bare man_made=tower): the
    nearest objects around ``around`` tagged so, or building=<noun>, or with a <noun>:type,
    of any class, those whose type the phrase says first (tower:type=clock for "the clock
    tower"). None when the map tags no man_made=<noun> there (a house is never
    man_made: "the house" stays any building). One mechanism for an anchor of the word and for
    a target of it (`pools.target_pool`)."""
    w = structure_noun(phrase)
    if not w.isalpha() or not around:
        return []
    turns[0] += 1  # (one look whether the map tags the structure at all, before any near it)
    if not find_objects(sws, tags={"man_made": w}, limit=1):
        return []
    said = set(phrase.lower().split())
    out: dict[str, tuple[int, float, WorldObject]] = {}
    made = False
    for anchor in around[:12]:
        reach = max(radius, place_reach(anchor) or 0.0)
        for tags in ({"man_made": w}, {"building": w}, [f"{w}:type"]):
            turns[0] += 1
            for o, s in find_objects(sws, near=anchor.id, within_m=reach, tags=tags,
                                     limit=10):
                if o.id == anchor.id or not keep(o):
                    continue
                made = made or o.tags.get("man_made") == w
                kinds = (o.tags.get(f"{w}:type") or "").split(";")
                typed = 0 if any(k and set(k.split("_")) <= said for k in kinds) else 1
                d = s.distance_m or 0.0
                if o.id not in out or (typed, d) < out[o.id][:2]:
                    out[o.id] = (typed, d, o)
    if not made:
        return []
    # (and those the map names with its tagged ones' word, untagged: `structure_names`)
    heads = structure_heads(sws, w)
    for anchor in around[:12] if heads else ():
        turns[0] += 1
        for o, s in find_objects(sws, cls="poi", near=anchor.id,
                                 within_m=max(radius, place_reach(anchor) or 0.0), limit=40):
            if o.id != anchor.id and o.id not in out and keep(o) and named_as(o, heads):
                out[o.id] = (1, s.distance_m or 0.0, o)
    return [o for _t, _d, o in sorted(out.values(), key=lambda t: (t[0], t[1], t[2].id))]


USE_LIMIT = 40  # objects of any class looked at around each named anchor for a use


def _of_use(sws: StructuredWorldState, a: ParsedAnchor, around: Sequence[WorldObject],
            turns: list[int], radius: float, interp: Interpretation | None) -> list[WorldObject]:
    """"the car park next to a gym near X": a building word of a use is the nearest objects
    whose use tags say it (`kin_of`: a building with leisure=fitness_centre, a sports centre
    drawn as a pitch), not the nearest building of any use; none when none is mapped there
    (then any building, as before). A building's form ("house") is no use and keeps that."""
    kinds = kin_of(a.head_subtype or "")
    out: dict[str, tuple[float, WorldObject]] = {}
    for anchor in around[:12]:
        turns[0] += 1
        for o, s in find_objects(sws, near=anchor.id, limit=USE_LIMIT,
                                 within_m=max(radius, place_reach(anchor) or 0.0)):
            d = s.distance_m or 0.0
            if o.id == anchor.id or not kinds & uses_of(o) or not not_the_kind_sought(a, o, interp):
                continue
            if o.id not in out or d < out[o.id][0]:
                out[o.id] = (d, o)
    return [o for _d, o in sorted(out.values(), key=lambda t: (t[0], t[1].id))]


def _tagged_for_use(sws: StructuredWorldState, a: ParsedAnchor, around: Sequence[WorldObject],
                    turns: list[int], radius: float,
                    interp: Interpretation | None) -> list[WorldObject]:
    """"between the pharmacy and the X bakery": in a dense block the nearest USE_LIMIT objects
    around the named anchors may all stand closer than the building whose tags say the use
    (amenity=pharmacy on a building=yes 53 m off), so `_of_use` finds none and the nearest
    amenity of any use (a restaurant) would stand for it; the objects tagged for the use, sought
    by their tags within the same reach, are it."""
    anchors = list(around[:12])
    if not anchors or not a.head_subtype:
        return []
    reach = max(max(radius, place_reach(o) or 0.0) for o in anchors)
    out: dict[str, tuple[float, WorldObject]] = {}
    for tags in use_tags(a.head_subtype):
        turns[0] += 1
        for o, s in find_objects(sws, near=[o.id for o in anchors], tags=tags, within_m=reach,
                                 limit=10):
            d = s.distance_m or 0.0
            if o.id in {x.id for x in anchors} or not not_the_kind_sought(a, o, interp):
                continue
            if o.id not in out or d < out[o.id][0]:
                out[o.id] = (d, o)
    return [o for _d, o in sorted(out.values(), key=lambda t: (t[0], t[1].id))]


def relation_for(a: ParsedAnchor, rng: random.Random) -> str:
    """The relation to check; viewpoint relations (behind, in front of) have two readings (next
    to / near) and the seed picks one. A thing facing or overlooking X looks onto it across some
    space (a street, a slope: "the lookout overlooking the rock" 30 m off it): near, never
    touching (the seed's pick is still drawn, so each Reasoner's later draws stay its own)."""
    if a.relation in ("behind", "in_front_of", "facing"):
        pick = rng.choice(("next_to", "near"))
        return "near" if a.relation == "facing" else pick
    if a.relation in ("under", "on", "at"):
        return "near"
    # Neighbour relations of the reading's vocabulary (records.RELATIONS) without a check of
    # their own: the next house, a building attached to X, the side of X, left / right of X (no
    # viewer frame from above) are all "next to" on the map.
    if a.relation in ("next_door", "attached_to", "on_side_of", "left_of", "right_of"):
        return "next_to"
    return a.relation
