"""Predicates over the candidate set (not over one candidate): superlatives ("the larger of the
two", "the one closest to A") and ordinals ("the second building from the corner", "the third
house from the hotel on Elm Street"), both ranking the members that satisfy every stated fact."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import shapely
from shapely.geometry.base import BaseGeometry

from worlds_flow.agents.geometric_requests import is_direction
from worlds_flow.agents.grounding.facts import FULL_MATCH_NOTE, TIE_BAND, facts_met
from worlds_flow.agents.grounding.object_facts import leaves_tags_open
from worlds_flow.agents.grounding.relation_facts import UNKNOWN_FACT
from worlds_flow.agents.place_pieces import street_crossing
from worlds_flow.agents.reading.words import object_word
from worlds_flow.agents.superlatives import SET_MEASURES, superlative_rank
from worlds_flow.records import Interpretation, Ordinal
from worlds_flow.sws.model import WorldObject

SUPERLATIVE_BONUS = 0.25
# Superlatives by the object's own size (area, storeys, extent), not by a distance
SIZE_KINDS = frozenset(k for k, (m, _h) in SET_MEASURES.items() if m != "distance")
# The note on a candidate that made up a group of a stated size (`filled_group`): the Reasoner
# asks the superlative of it as of a full match.
GROUP_NOTE = "one of the group said"
# Facts that are no placement: a candidate that misses one of these is not of the group said.
_OWN_FACTS = ("levels", "subtype", "size", "area")


def filled_group(members: list[WorldObject], scored: list[tuple[float, WorldObject, str]],
                 stated: Mapping[str, Sequence[tuple[str, float, str]]] | None,
                 among: int | None) -> list[WorldObject]:
    """A group the words give a size ("the larger of the two pools next to X") has more than one
    member: when only one meets every fact, a superlative over it says nothing, and the strict
    check lost the others; the best-scored candidates whose placement the map only cannot settle
    make the group up (one pool 5 m from X: a borderline "next to"; the count is what the
    writer saw). One that misses its own facts (no 10 storeys mapped) or fails a placement (a car
    park 68 m from what the target touches) is no member. A set of two or more that meet every
    fact is ranked as it is: the facts may pick within the group ("Four gardens line X. The one
    I mean is the smallest of the four, ... at the Y end": not every one is at the Y end)."""
    if among is None or stated is None or len(members) != 1:
        return members
    have = {m.id for m in members}
    # "two private car parks with asphalt surface ... the larger of the two": the member's map
    # says its stated tags, so the other one of the group carries them too
    tagged = not leaves_tags_open(stated.get(members[0].id, ()))

    def borderline(facts: Sequence[tuple[str, float, str]]) -> bool:
        met = facts_met(facts)
        return all(k in met if k in _OWN_FACTS else v >= UNKNOWN_FACT for k, v, _r in facts) \
            and not (tagged and leaves_tags_open(facts))

    rest = [o for _s, o, _w in sorted(scored, key=lambda t: (-t[0], t[1].id))
            if o.id not in have and borderline(stated.get(o.id, ()))]
    return members + rest[:among - len(members)]


def superlative_set(scored: list[tuple[float, WorldObject, str]],
                    own: frozenset[str] = frozenset(),
                    stated: Mapping[str, Sequence[tuple[str, float, str]]] | None = None,
                    among: int | None = None) -> list[WorldObject]:
    """`superlative_members`, made up to a stated group size (`filled_group`)."""
    return filled_group(superlative_members(scored, own, stated), scored, stated, among)


def _says_kind(facts: Sequence[tuple[str, float, str]]) -> bool:
    """The candidate's map confirms the stated kind (its subtype fact is met in full)."""
    return any(k == "subtype" and v >= 1.0 for k, v, _w in facts)


def superlative_members(scored: list[tuple[float, WorldObject, str]],
                        own: frozenset[str] = frozenset(),
                        stated: Mapping[str, Sequence[tuple[str, float, str]]] | None = None,
                        ) -> list[WorldObject]:
    """The objects a superlative ranks ("the larger of the two next to X"): those satisfying every
    stated map fact; when none does, those satisfying every fact that some candidate satisfies
    (``stated``: each one's `stated_facts`; a fact no candidate meets ranks none of them, and
    the leading band would let one that misses the stated size be "the biggest"); else the
    leading band (within 2 x TIE_BAND of the best). When several objects carry the target's
    own name, the set is theirs: the name is a stated fact too ("the smaller of its two parts"
    ranks the parts named so, not every building near)."""
    named = [t for t in scored if t[1].id in own]
    if len(named) >= 2:
        scored = named
    full = [o for _s, o, why in scored if FULL_MATCH_NOTE in why]
    # Of the full matches, those whose map says every stated tag (surface=asphalt of "the larger
    # of the two asphalt car parks") are the group: one whose surface is unmapped may be
    # asphalt, but ranked beside them it makes "the largest" of a thing the words do not say.
    tagged = [o for o in full if stated is not None and not leaves_tags_open(stated.get(o.id, ()))]
    # So too a tree's stated kind: of "the five maples along X", the trees the map tags
    # genus=Acer are the group, not the untagged ones that only may be maples (a building=yes
    # is as much a house as one tagged building=house: people call any such block a house)
    kinded = [o for o in tagged or full if o.is_a("tree") and stated is not None
              and _says_kind(stated.get(o.id, ()))]
    if kinded:
        return kinded
    if tagged:
        return tagged
    if full:
        return full
    if not scored:
        return []
    partial = meeting_what_some_meet(scored, stated)
    if partial:
        return partial
    top = max(t[0] for t in scored)
    return [o for s, o, _w in scored if s >= top - 2 * TIE_BAND]


def meeting_what_some_meet(scored: list[tuple[float, WorldObject, str]],
                           stated: Mapping[str, Sequence[tuple[str, float, str]]] | None,
                           ) -> list[WorldObject]:
    """The candidates that satisfy every stated fact some candidate satisfies, when a fact is
    met by none (an anchor read wrong, a thing the map does not hold); [] otherwise."""
    if stated is None:
        return []
    met = {o.id: facts_met(stated.get(o.id, ())) for _s, o, _w in scored}
    some = set().union(*met.values())
    keys = {k for _s, o, _w in scored for k, _v, _r in stated.get(o.id, ())}
    if not some or some == keys:
        return []
    return [o for _s, o, _w in scored if some <= met[o.id]]


def set_top(scored: list[tuple[float, WorldObject, str]], members: Sequence[WorldObject]) -> float:
    """The best score among the members of the set a predicate ranks."""
    ids = {m.id for m in members}
    return max((s for s, o, _w in scored if o.id in ids), default=0.0)


def apply_superlative(scored: list[tuple[float, WorldObject, str]], interp: Interpretation,
                       grounded, own: frozenset[str] = frozenset(),
                       stated: Mapping[str, Sequence[tuple[str, float, str]]] | None = None,
                       ) -> list[tuple[float, WorldObject, str]]:
    """The superlative as a predicate over the candidate set (`superlatives.superlative_rank`): the
    extreme member of the set is the answer, so it stands SUPERLATIVE_BONUS above the best
    member of the set (one whose tags confirm more may score higher on its own); the rest of
    the set keeps its score. A set of one that no full match gave (`superlative_set` with
    ``stated``) is the answer too: nothing else meets what the candidates can meet."""
    sup = interp.superlative
    assert sup is not None
    # A stated area says how large the target is: a size superlative beside it ("the smallest
    # of the four, a bit under 600 m2") ranks the full matches only; a group made up of
    # look-alikes of that size that only borderline-meet the places would out-rank the one
    # that meets them all.
    sized = sup.kind in SIZE_KINDS and bool(interp.attributes.get("area"))
    members = superlative_set(scored, own, stated, None if sized else sup.among)
    alone = len(members) == 1 and not any(FULL_MATCH_NOTE in why for _s, _o, why in scored) \
        and members == meeting_what_some_meet(scored, stated)
    ref = None
    if sup.kind in ("closest_to", "farthest_from") and grounded:
        k = sup.anchor if sup.anchor is not None else 0
        phrases = [a.phrase for a in interp.anchors]
        want = phrases[k] if 0 <= k < len(phrases) else None
        ref = next((objs[0] for a, objs in grounded if a.phrase == want), grounded[0][1][0])
        # "the one nearest X" where X is one of the kind sought: X is never its own nearest
        # (0 m), the set ranked is the others ("not that one itself, the one beside it")
        members = [m for m in members if m.id != ref.id]
    ranked = superlative_rank(members, sup.kind, ref)
    if not ranked or len(members) < 2 and not alone:
        return scored
    win = ranked[0].id
    top = set_top(scored, members)
    filled = {m.id for m in members} - {o.id for _s, o, w in scored if FULL_MATCH_NOTE in w}
    out = []
    for s, o, why in scored:
        if o.id == win:
            s = max(s, top) + SUPERLATIVE_BONUS
            why = f"{why}; {sup.kind.replace('_', ' ')} of the {len(members)} matching"
        if o.id in filled and sup.among is not None:
            why = f"{why}; {GROUP_NOTE}"
        out.append((s, o, why))
    return out


ORDINAL_BONUS = 0.25
# Units an ordinal counts that are objects of the class sought (not rows, floors or spaces).
_COUNTED_UNITS = frozenset({"house", "houses", "building", "buildings", "one", "ones", "home",
                            "homes", "shop", "shops", "door", "doors", "block", "blocks",
                            "cottage", "cottages", "property", "properties"})
# "the 3rd building from the west": counted from that side (unit vector pointing away from it).
_FROM_SIDE = {"west": (1.0, 0.0), "east": (-1.0, 0.0), "south": (0.0, 1.0), "north": (0.0, -1.0),
              "southwest": (0.7071, 0.7071), "northeast": (-0.7071, -0.7071),
              "northwest": (0.7071, -0.7071), "southeast": (-0.7071, 0.7071)}
_LINES = ("road", "railway", "waterway")


def _street_line(grounded) -> BaseGeometry | None:
    """The street the members stand along ("the third house on Elm Street"): its segments."""
    for a, objs in grounded:
        if a.relation == "along" and objs and objs[0].cls in _LINES:
            return shapely.line_merge(shapely.union_all([o.footprint for o in objs
                                                         if o.cls in _LINES]))
    return None


def _reference(ordinal: Ordinal, interp: Interpretation, grounded) -> BaseGeometry | None:
    """What the count starts from: the ordinal's anchor; "the corner of A and B" is the point
    where the two streets meet."""
    if ordinal.anchor is None or not 0 <= ordinal.anchor < len(interp.anchors):
        return None
    want = interp.anchors[ordinal.anchor].phrase
    hit = next(((a, objs) for a, objs in grounded if a.phrase == want and objs), None)
    if hit is None:
        return None
    a, objs = hit
    if a.relation == "at_corner_of" and a.second is not None and len(objs) > 1:
        meet = street_crossing(objs)
        if not meet.is_empty:
            return meet.centroid
    return objs[0].footprint


def ordinal_orders(members: Sequence[WorldObject], ordinal: Ordinal, interp: Interpretation,
                   grounded) -> list[list[WorldObject]]:
    """The orders an ordinal counts in, nearest first: from its anchor along the street (both
    directions: left and right are not known from above), else by distance from the anchor; from
    a compass side ("from the west"); from either end of the street. [] when nothing says."""
    line = _street_line(grounded)
    ref = _reference(ordinal, interp, grounded)
    side = _FROM_SIDE.get(ordinal.side or "")
    if side is not None:
        return [sorted(members, key=lambda o: (side[0] * o.centroid[0] + side[1] * o.centroid[1],
                                               o.id))]
    if ref is not None and line is not None and not line.is_empty:
        t0 = float(line.project(ref.centroid))
        ts = [(float(line.project(shapely.Point(o.centroid))) - t0, o) for o in members]
        ahead = [o for t, o in sorted(ts, key=lambda x: (x[0], x[1].id)) if t > 0]
        behind = [o for t, o in sorted(ts, key=lambda x: (-x[0], x[1].id)) if t < 0]
        return [x for x in (ahead, behind) if x]
    if ref is not None:
        return [sorted(members, key=lambda o: (float(o.footprint.distance(ref)), o.id))]
    if line is not None and not line.is_empty:
        ts = sorted(((float(line.project(shapely.Point(o.centroid))), o) for o in members),
                    key=lambda x: (x[0], x[1].id))
        return [[o for _t, o in ts], [o for _t, o in reversed(ts)]]
    return []


def _names_the_class(unit: str, interp: Interpretation) -> bool:
    """The unit is a noun of the class sought ("the third of the five maples": tree; "the
    second of the three benches": amenity): a count of point objects as much as of houses."""
    said = object_word(unit)
    return said is not None and interp.target_class is not None and \
        said[0] == interp.target_class


def counted_ordinal(interp: Interpretation) -> Ordinal | None:
    """The first ordinal that counts objects of the class sought (not rows or floors)."""
    return next((o for o in interp.ordinals if o.unit is None or o.unit in _COUNTED_UNITS
                 or _names_the_class(o.unit, interp)), None)


def counted_from(interp: Interpretation) -> str | None:
    """The phrase of the anchor the ordinal counts from, if any."""
    o = counted_ordinal(interp)
    if o is None or o.anchor is None or not 0 <= o.anchor < len(interp.anchors):
        return None
    return interp.anchors[o.anchor].phrase


def ranked_from(interp: Interpretation) -> str | None:
    """The phrase of the anchor a distance superlative ranks by ("the one farther from the
    church", "the one closest to the pool"): the ranking is its relation, so no candidate must
    also be near it (the farther of two towers is not near the church)."""
    sup = interp.superlative
    if sup is None or sup.kind not in ("closest_to", "farthest_from"):
        return None
    k = sup.anchor if sup.anchor is not None else 0
    return interp.anchors[k].phrase if 0 <= k < len(interp.anchors) else None


def measured_from(interp: Interpretation) -> str | None:
    """The anchor the superlative's set is measured out from: a distance superlative's own
    (`ranked_from`), or the one compass anchor of a size superlative ("the biggest lawn north
    of Karlsplatz": every lawn on that side, however far; the measure picks among them, so the
    side is no nearness that fades). None when another anchor places the target too."""
    ranked = ranked_from(interp)
    sup = interp.superlative
    if ranked is not None or sup is None or sup.kind not in SIZE_KINDS:
        return ranked
    if len(interp.anchors) != 1 or not is_direction(interp.anchors[0].relation):
        return None
    return interp.anchors[0].phrase


def apply_ordinal(scored: list[tuple[float, WorldObject, str]], interp: Interpretation,
                  grounded, own: frozenset[str] = frozenset(),
                  stated: Mapping[str, Sequence[tuple[str, float, str]]] | None = None,
                  ) -> list[tuple[float, WorldObject, str]]:
    """An ordinal as a predicate over the candidate set ("the second building from the corner",
    "the third house from the hotel on Elm Street"): the n-th member of the matching set in each
    order it may count in (`ordinal_orders`) stands ORDINAL_BONUS above the set's best. A count
    among trees of a kind ranks the trees whose map says that kind (`superlative_members`):
    the untagged ones between them only may be of it, and the count is of those the writer saw."""
    ordinal = counted_ordinal(interp)
    if ordinal is None:
        return scored
    members = superlative_set(scored, own, stated if interp.target_class == "tree" else None)
    winners: dict[str, str] = {}
    for order in ordinal_orders(members, ordinal, interp, grounded):
        if len(order) >= ordinal.n:
            winners.setdefault(order[ordinal.n - 1].id, f"number {ordinal.n} of the "
                               f"{len(members)} matching, counted as stated")
    if not winners or len(winners) == len(members):
        return scored  # every member could be it: the count separates nothing
    sup = interp.superlative
    if sup is not None:
        # "the second of the five maples, the one nearest the bank": the superlative measures
        # what the count (from either end) only may say; the count lifts the member it picked
        # too, and none where the two part (a writer's count off by one)
        picked = f"{sup.kind.replace('_', ' ')} of the "
        winners = {k: v for k, v in winners.items()
                   if any(o.id == k and picked in why for _s, o, why in scored)}
        if not winners:
            return scored
    top = set_top(scored, members)
    return [(max(s, top) + ORDINAL_BONUS, o, f"{why}; {winners[o.id]}") if o.id in winners
            else (s, o, why) for s, o, why in scored]


# How far the part of the area said ("up in the north-west") lowers the candidate lying farthest
# the other way below the one lying farthest that way: half the full-match bonus, a soft rank that
# no stated fact, superlative or ordinal gives way to (the words place the group, not its member)
REGION_WEIGHT = 0.1


def apply_region(scored: list[tuple[float, WorldObject, str]], interp: Interpretation
                 ) -> list[tuple[float, WorldObject, str]]:
    """The compass part of the mission area the words place the target in (the attribute
    ``region``, `reading.region`) as a soft rank over the candidates' own spread: each is lowered
    by REGION_WEIGHT times how far it lies from that side, from the candidate farthest that way
    (0) to the one farthest the other way (1). Lowered, not lifted: a lift would bring the
    look-alikes beside the target up to a leader already at the top of the scale (scores are
    capped at 1), and close the gaps the stated facts made. Never a filter: a lone candidate or
    a pool with no spread that way is left as it is."""
    side = _FROM_SIDE.get(interp.attributes.get("region") or "")
    if side is None or len(scored) < 2:
        return scored
    # _FROM_SIDE's measure grows away from its side (a count from it): its negation grows toward it
    at = {o.id: -(side[0] * o.centroid[0] + side[1] * o.centroid[1]) for _s, o, _w in scored}
    lo, hi = min(at.values()), max(at.values())
    if hi - lo <= 0.0:
        return scored
    region = interp.attributes["region"]
    out = []
    for s, o, why in scored:
        t = (at[o.id] - lo) / (hi - lo)
        out.append((s - REGION_WEIGHT * (1.0 - t), o, f"{why}; {100 * t:.0f} % of the way to "
                    f"the {region} of the {len(scored)} candidates"))
    return out
