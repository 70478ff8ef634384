"""Map facts of a candidate: each stated relation, storeys, the implied subtype, size and a
stated area as a value in [0, 1]; a candidate that satisfies every fact stands clear of those
that miss one."""

from __future__ import annotations

import math
from collections.abc import Sequence

from worlds_flow.agents.geometric_requests import has_geometric_check, is_direction
from worlds_flow.agents.geometry import (
    AREA_SLACK,
    NEAR_M,
    REACHED,
    buildings_on,
    check_relation,
)
from worlds_flow.agents.grounding.addresses import (
    address_fact,
    stated_streets,
    street_address_fact,
)
from worlds_flow.agents.grounding.heights import height_fact
from worlds_flow.agents.grounding.kinds import (
    SUBTYPE_OPEN,
    of_kind,
    states_another_kind,
    subtype_fact,
)
from worlds_flow.agents.reading.measures import area_bounds
from worlds_flow.records import Interpretation, Outcome
from worlds_flow.sws.model import WorldObject, building_levels

# The justification of a candidate that is the object the instruction names (the target itself,
# not an anchor): the Judge may commit to such an object even though it is also an anchor.
NAMED_TARGET_NOTE = "named in the instruction"
# ... and the one whose own name the description gives as the target's ("Lasipalatsi on ...").
OWN_NAME_NOTE = f"{NAMED_TARGET_NOTE} as the target"
TIE_BAND = 0.08


def relation_score(o: WorldObject, grounded, sws, *,
                    skip_context_class: bool = False) -> tuple[float, list[str]]:
    vals, why = relation_values(o, grounded, sws, skip_context_class=skip_context_class)
    return (sum(vals) / len(vals) if vals else 0.0), why


def relation_values(o: WorldObject, grounded, sws, *,
                     skip_context_class: bool = False) -> tuple[list[float], list[str]]:
    """One value in [0, 1] per stated relation (PASS confidence, 0.35 UNKNOWN, 0 FAIL, with a
    closeness floor), and its reason."""
    facts = relation_facts(o, grounded, sws, skip_context_class=skip_context_class)
    return [v for _k, v, _w in facts], [w for _k, _v, w in facts]


def relation_facts(o: WorldObject, grounded, sws, *, skip_context_class: bool = False,
                   ranked: str | None = None) -> list[tuple[str, float, str]]:
    """`relation_values` as (fact key, value, reason): the key names the anchor, so the same
    fact can be compared across candidates (`stated_facts`). ``ranked``: the anchor the
    superlative's set is measured out from (`predicates.measured_from`); a compass relation to
    it does not fade with distance ("the first marina west of X", "the biggest lawn north of
    X": the ranking says how far)."""
    facts: list[tuple[str, float, str]] = []
    for a, objs in grounded:
        rel = a.relation
        if o.id in {x.id for x in objs}:
            if apart(rel, o, sws, named=a.named, holds=stated_contents(grounded)):
                # "In New Square in Lincoln's Inn ...":
                # what the target lies in, or west of, is not the target (a garden so named is a
                # sibling)
                facts.append((f"{a.relation} {a.phrase}", 0.0,
                              f"{rel.replace('_', ' ')} {a.phrase}: it is that anchor itself"))
            continue
        if skip_context_class and not a.named and a.head_class == o.cls:
            continue  # "the parking lot": it defines the context pool, not a relation to check
        if not has_geometric_check(rel):
            rel = "near"
        across = rel in ("across_from", "at_corner_of") and a.second is not None and \
            len(objs) > 1
        best = None
        # A street is all its segments (`street_part` keeps them): "on X Street" holds
        # along any of them. A two-place relation is one check: [A, B] of "between A and B",
        # [Y, X's segments] of "across X from Y", [A, B's segments] of "the corner of A and B".
        for anchor in ([objs[0]] if across or rel == "between" else objs):
            use = objs[:2] if rel == "between" else (objs if across else [anchor])
            reach = a.within_m if rel in REACHED else None  # "within about 30 m of X"
            out, conf, text = check_relation(o, use, rel, reach, sws)
            val = conf if out is Outcome.PASS else (UNKNOWN_FACT if out is Outcome.UNKNOWN
                                                    else 0.0)
            # People say "next to" of things tens of metres apart: closeness still ranks.
            gap = float(o.footprint.distance(anchor.footprint))
            if is_direction(rel) and a.phrase != ranked:
                # "west of X" locates by X: the side of X it names, near X ("just west of"), not
                # anything in that compass sector however far; the bearing alone cannot say so.
                val *= direction_reach(gap, anchor)
            val = max(val, 0.3 * math.exp(-gap / 80.0))
            if best is None or val > best[0]:
                best = (val, f"{rel.replace('_', ' ')} {a.phrase}: {out.value.lower()} ({text})")
        if best is not None:
            facts.append((f"{a.relation} {a.phrase}", best[0], best[1]))
    return facts



# Relations said of two objects side by side: "the small hall beside the much bigger X Hall"
# is never X Hall, whatever noun their names share.
BESIDE_RELATIONS = ("next_to", "behind", "in_front_of", "across_from", "attached_to", "left_of",
                    "right_of", "between")


def stated_contents(grounded) -> frozenset[str]:
    """The classes of what the target is said to hold ("it has four garden beds ... inside
    it"): such things lying in its anchor are the target's own, no sibling beside it."""
    return frozenset(a.head_class for a, _objs in grounded
                     if a.relation == "contains" and a.head_class)


def apart(relation: str | None, anchor: WorldObject | None = None, sws=None, *,
          named: bool = True, holds: frozenset[str] = frozenset()) -> bool:
    """The relation sets the target apart from its anchor (inside it, west of it, beside a
    named one): the anchor's object is never the target itself. Inside: unless nothing of the
    anchor's own class lies in it; then the map names the target after the place it lies in
    (the garden of Charterhouse Square carries the square's name: "the garden in the middle of
    Charterhouse Square"), or of the kinds the target is said to hold (``holds``: "the little
    open space in the middle of Salisbury Square; it has four tiny garden beds"). Beside a
    generic anchor of its own kind ("next to the two soccer pitches"), the objects found for it
    may hold the target: no fact either way."""
    if is_direction(relation) or relation == "contains" or named and relation in \
            BESIDE_RELATIONS:
        return True  # (nor is it one of the things it holds: "four tiny garden beds")
    if relation != "inside":
        return False
    if anchor is None or sws is None or sws.prior.index_of(anchor.id) is None:
        return True
    return any(i != anchor.id and (x := sws.prior.get(i)) is not None and x.is_a(anchor.cls)
               and not any(x.is_a(c) for c in holds)
               for i in sws.prior.related(anchor.id, "contains"))


DIRECTION_REACH_M = NEAR_M  # how fast a compass relation fades beyond NEAR_M of its anchor


def direction_reach(gap: float, anchor: WorldObject | None = None) -> float:
    """1 within NEAR_M of the anchor (or half its longer side, for an anchor larger than that),
    fading beyond: a compass relation is said of an object beside the anchor on that side, so of
    two objects in the sector the nearer fits it better; beside a 180 m station, 80 m away is
    still beside it."""
    reach = NEAR_M
    if anchor is not None:
        x0, y0, x1, y1 = anchor.footprint.bounds
        reach = max(reach, 0.5 * max(x1 - x0, y1 - y0))
    return math.exp(-max(0.0, gap - reach) / DIRECTION_REACH_M)


def grounds_storeys(on: Sequence[WorldObject], want: float,
                    interp: Interpretation) -> tuple[float, str]:
    """A storey count said of grounds (a school's campus, an open-air market), read through the
    buildings standing on them (`geometry.buildings_on`): 1 when one has the count, 0 when all
    have other counts, 0.1 when none stands there (a count is said of a building); a building
    there of the kind sought is a candidate of its own and keeps its count (the market hall on
    the market area), so it says nothing of the grounds (0.4, as when unmapped)."""
    if not on:
        return 0.1, f"no building stands on it ({want:g} storeys asked)"
    kind = interp.target_class
    others = [b for b in on if kind is None or not of_kind(b, kind, interp.target_subtype)]
    counts = [c for b in others if (c := building_levels(b)) is not None]
    if want in counts:
        return 1.0, f"a {want:g}-storey building stands on it"
    if others and len(counts) == len(others):
        return 0.0, f"its buildings have {'/'.join(f'{c:g}' for c in counts)} storeys " \
            f"({want:g} asked)"
    return 0.4, f"storeys of its buildings not mapped ({want:g} asked)"


def levels_wanted(interp: Interpretation) -> float | None:
    raw = interp.attributes.get("levels")
    if not raw:
        return None
    digits = "".join(c for c in str(raw) if c.isdigit() or c == ".")
    try:
        return float(digits) if digits else None
    except ValueError:
        return None


# Facts the map may leave open (a subtype building=yes; an access or a surface it does not tag):
# open, they contradict nothing and count as met, for half the bonus of a full match
OPEN_KEYS = ("subtype", "access", "surface")
# The stated facts that are tags of the object itself (`tag_facts`)
TAG_KEYS = ("access", "surface")


def size_fact(o: WorldObject, pool: Sequence[WorldObject], size: str) -> float:
    """How well "large" / "small" fits, against the others of its kind around: its area as a
    share of the biggest one's, or its rank among them, whichever fits better. The share alone
    lets one outsized garden make every other "not large" (a 3300 m² garden beside a 7000 m²
    one); the rank alone calls the middle of a pool of equals small."""
    biggest = max(p.area for p in pool) or 1.0
    frac = o.area / biggest
    others = [p for p in pool if p.id != o.id]
    rank = sum(p.area < o.area for p in others) / len(others) if others else 1.0
    return max(frac, rank) if size == "large" else max(1.0 - frac, 1.0 - rank)


# A mapped area just outside the stated bounds: below FACT_OK, so not met (the Examiner's
# UNKNOWN, `geometry.area_check`), fading to 0 at AREA_SLACK x beyond the nearer end.
AREA_OUTSIDE = 0.7


def area_fact(o: WorldObject, bounds: str) -> tuple[float, str]:
    """A stated area ("about 700 square metres", "more than a hectare": `reading.measures`)
    against the mapped one: 1 or more within the bounds (more towards their middle), below
    FACT_OK outside them, falling to 0 at AREA_SLACK x beyond the nearer end; 0.4 for a point
    or a line, which maps no area. The bounds already hold the hedge ("roughly 1,100 m2": 30 %
    either way): a 726 m2 garden is no match for it, beside one of 1111 m2."""
    lo, hi = area_bounds(bounds)
    have = o.area
    asked = f"{bounds} m² asked"
    if have <= 0.0:
        return 0.4, f"no area mapped ({asked})"
    over = max(lo / have if lo else 1.0, have / hi if hi else 1.0)
    if over <= 1.0:
        return 1.0 + 1.5 * (1.0 - over), f"{have:.0f} m² ({asked})"
    fade = max(0.0, (AREA_SLACK - over) / (AREA_SLACK - 1.0))
    return AREA_OUTSIDE * fade, f"{have:.0f} m², outside ({asked})"


# The justification of a candidate that satisfies every stated map fact (the superlative set).
FULL_MATCH_NOTE = "stated map fact(s)"
FACT_OK = 0.75  # a stated fact counts as satisfied at or above this value
UNKNOWN_FACT = 0.35  # a relation the map cannot settle (just over a limit): neither met nor failed
ALL_FACTS_BONUS = 0.2  # candidates satisfying every stated map fact stand clear of the rest


def stated_facts(o: WorldObject, interp: Interpretation, grounded, sws,
                 pool: Sequence[WorldObject],
                 ranked: str | None = None) -> list[tuple[str, float, str]]:
    """Each stated map fact of a candidate as (key, value in [0, 1], reason): relations to
    anchors, storeys, subtype, size, area. A fact met counts as ``value >= FACT_OK``; a subtype
    the map leaves open is SUBTYPE_OPEN (`facts_met`). ``ranked``: as for `relation_facts`."""
    facts = relation_facts(o, grounded, sws, ranked=ranked)
    number = interp.attributes.get("address")
    if number:  # "Number 9 on X": its addr:housenumber (and addr:street)
        facts.append(("address", *address_fact(o, number, stated_streets(grounded))))
    height = interp.attributes.get("height")
    if height and (said := height_fact(o, height)) is not None:  # "a hundred-foot totem pole"
        facts.append(("height", *said))
    street = interp.attributes.get("address_street")
    if street:  # "with a Max-Joseph-Str. address": its addr:street
        facts.append(("address_street", *street_address_fact(o, street, grounded)))
    vals = [v for _k, v, _w in facts]
    why = [w for _k, _v, w in facts]
    keys = [k for k, _v, _w in facts]
    _more_facts(o, interp, sws, pool, keys, vals, why)
    return list(zip(keys, vals, why, strict=True))


# What the map's access=* says of a place only some may enter
_CLOSED = {"private", "no", "customers", "members", "permit"}


def access_fact(o: WorldObject, want: str) -> float:
    """A stated access ("a private garden"): 1 when the map's access tag says it, 0 when it
    says the place is open to all, 0.5 when the map leaves it unsaid (most private pools carry
    no tag)."""
    have = o.tags.get("access")
    if have is None:
        return SUBTYPE_OPEN
    closed = have in _CLOSED
    return 1.0 if closed == (want in _CLOSED) else 0.0


# surface=* values of each family a writer names by its look ("an unpaved pitch")
_SURFACE_KINDS = {"unpaved": {"unpaved", "gravel", "fine_gravel", "compacted", "dirt", "ground",
                              "grass", "earth", "pebblestone"},
                  "sett": {"sett", "cobblestone", "unhewn_cobblestone"}}


def surface_fact(o: WorldObject, want: str) -> float:
    """A stated surface ("car parks with asphalt surface"): 1 when the map's surface tag says it
    (or one of the family the word names: "unpaved" of gravel), 0 when it says another, open when
    the map leaves it unsaid."""
    have = o.tags.get("surface")
    if have is None:
        return SUBTYPE_OPEN
    return 1.0 if have == want or have in _SURFACE_KINDS.get(want, ()) else 0.0


UNTAGGED = "not mapped"  # the reason's word for a stated tag the map leaves unsaid
# The reason of a stated kind the map leaves open by tagging another one the word also covers
# (leisure=park for "the garden": `kinds.states_another_kind`)
KIND_OPEN_NOTE = "its map kind is"


def tag_left_open(why: str) -> bool:
    """A candidate's reason says the map leaves one of its stated tags unsaid (`tag_facts`), or
    tags another kind than the one stated that the word leaves open (`KIND_OPEN_NOTE`)."""
    return any(f"{key} {UNTAGGED} (" in why for key in TAG_KEYS) or KIND_OPEN_NOTE in why


def tag_facts(o: WorldObject, interp: Interpretation,
              pool: Sequence[WorldObject]) -> list[tuple[str, float, str]]:
    """The stated tags of the object itself (access, surface) as (key, value, reason). A tag no
    candidate's map carries (most pools carry no access) tells none apart: asked at the open
    value of every one, it would only halve each full match's bonus and flatten the gaps the
    other facts make, so it is left out."""
    out: list[tuple[str, float, str]] = []
    for key, check in (("access", access_fact), ("surface", surface_fact)):
        want = interp.attributes.get(key)
        if want and any(key in p.tags for p in (pool or (o,))):
            out.append((key, check(o, want),
                        f"{key} {o.tags.get(key) or UNTAGGED} ({want} asked)"))
    return out


def leaves_tags_open(facts: Sequence[tuple[str, float, str]]) -> bool:
    """Some stated tag of the object (access, surface) the map leaves unsaid for it, or a
    stated kind it leaves open by tagging another (a park for "the garden"): beside those whose
    map says them, such a one is no member of the group the words set out."""
    return any(k in TAG_KEYS and v == SUBTYPE_OPEN or k == "subtype" and
               w.startswith(KIND_OPEN_NOTE) for k, v, w in facts)


def facts_met(facts: Sequence[tuple[str, float, str]]) -> set[str]:
    """The keys of the facts a candidate meets (a subtype the map leaves open contradicts
    nothing, so it counts as met)."""
    return {k for k, v, _w in facts if v >= FACT_OK or k in OPEN_KEYS and v == SUBTYPE_OPEN}


def _kind_of_every_one(pool: Sequence[WorldObject], sub: str) -> bool:
    """Every candidate's map confirms the stated kind (the pool of "the garden" once the map has
    gardens): the kind tells none apart, and as a fact at 1.0 in each mean it would only flatten
    the gaps the other facts make (as a tag no candidate carries, `tag_facts`), so it is left
    out."""
    return bool(pool) and all(subtype_fact(p, sub) >= 1.0 for p in pool)


def _more_facts(o: WorldObject, interp: Interpretation, sws, pool: Sequence[WorldObject],
                keys: list[str], vals: list[float], why: list[str]) -> None:
    """The facts beside the relations (storeys, subtype, size, area), appended in place."""
    want_levels = levels_wanted(interp)
    if want_levels is not None:
        have = building_levels(o)
        on = buildings_on(o, sws) if have is None else None
        if on is not None:  # grounds, a market area: the buildings standing on it
            v, text = grounds_storeys(on, want_levels, interp)
            vals.append(v)
            why.append(text)
        elif have is None:
            vals.append(0.4)
            why.append(f"storeys not mapped ({want_levels:g} asked)")
        else:
            vals.append(1.0 if have == want_levels else (0.15 if abs(have - want_levels) <= 1
                                                         else 0.0))
            why.append(f"{have:g} storeys ({want_levels:g} asked)")
        keys.append("levels")
    if interp.target_subtype and not _kind_of_every_one(pool, interp.target_subtype):
        v = subtype_fact(o, interp.target_subtype)
        vals.append(v)
        keys.append("subtype")
        sub = interp.target_subtype
        why.append(f"its map subtype is {sub}" if v >= 1.0 else
                   f"{KIND_OPEN_NOTE} {o.subtype} ({sub} asked)" if states_another_kind(o, sub)
                   else "")
    size = interp.attributes.get("size")
    # A stated area is how large it is: "a small plot of about 700 m²" is small by that figure,
    # not by its rank among the plots around.
    if size in ("large", "small") and pool and interp.superlative is None and \
            not interp.attributes.get("area"):
        vals.append(size_fact(o, pool, size))
        keys.append("size")
        why.append(f"{o.area:.0f} m² ({size} asked)")
    for k, v, w in tag_facts(o, interp, pool):
        keys.append(k)
        vals.append(v)
        why.append(w)
    if interp.attributes.get("area"):
        v, text = area_fact(o, interp.attributes["area"])
        vals.append(v)
        keys.append("area")
        why.append(text)


def score_candidate(o: WorldObject, interp: Interpretation, grounded, sws,
                     pool: Sequence[WorldObject],
                     own: frozenset[str] = frozenset(),
                     stated: Sequence[tuple[str, float, str]] | None = None,
                     ) -> tuple[float, WorldObject, str]:
    """Score = 0.2 + 0.55 x mean over the stated map facts (relations to anchors, storeys,
    subtype, size) + ALL_FACTS_BONUS when every fact is satisfied: a candidate that matches all
    the map says ranks clearly above one that misses a fact, before anything flies. ``own``:
    the objects that carry the target's own name (one bonus each; the facts rank them);
    ``stated``: its `stated_facts`, when already computed."""
    if stated is None:
        stated = stated_facts(o, interp, grounded, sws, pool)
    vals = [v for _k, v, _w in stated]
    why = [w for _k, _v, w in stated if w]
    opened = [v for k, v, _w in stated if k in OPEN_KEYS and v == SUBTYPE_OPEN]
    open_subtype = bool(opened)
    if vals:
        s = 0.2 + 0.55 * sum(vals) / len(vals)
        # A subtype the map leaves open (building=yes for "the houses") contradicts nothing: a
        # candidate that satisfies the other facts is a full match (in the superlative set), with
        # half the bonus, below one whose tags confirm the subtype.
        known = list(vals)
        for v in opened:
            known.remove(v)
        if known and all(v >= FACT_OK for v in known):
            if open_subtype:
                s += ALL_FACTS_BONUS / 2
                why.append(f"satisfies the {len(known)} {FULL_MATCH_NOTE} the map settles")
            else:
                s += ALL_FACTS_BONUS
                why.append(f"satisfies all {len(known)} {FULL_MATCH_NOTE}")
    else:
        s = 0.3
    if o.id in own:
        s += 1.0  # the description opens with its name: the target itself, above any look-alike
        why.append(f"{OWN_NAME_NOTE} ({o.name!r})")
    else:
        for a, objs in grounded:
            if o.id == objs[0].id and a.named and not apart(a.relation, o, sws,
                                                              holds=stated_contents(grounded)):
                s += 0.3  # the instruction names it
                why.append(f"{NAMED_TARGET_NOTE} ({a.phrase!r})")
                break
    if o.subtype == "underground":
        s -= 0.15  # nothing of it can be seen from above
        why.append("underground: not visible from above")
    if not why:
        why.append(f"a {o.label()} (no anchor to rank it by)")
    return s, o, "; ".join(why)


def separate_own(scored: list[tuple[float, WorldObject, str]],
                 own: frozenset[str]) -> list[tuple[float, WorldObject, str]]:
    """The objects that carry the target's own name stand above the look-alikes (their bonus),
    yet a record's score is capped at 1: for the record, the best of them on the stated facts is
    put at 1 and each other one below it by its gap on those facts (the HSBC of the stated
    storeys above the other HSBCs), so the gap survives the cap. The order stays."""
    best = max((s for s, o, _w in scored if o.id in own), default=None)
    if best is None:
        return scored
    return [(1.0 - (best - s), o, why) if o.id in own else (below_own(s), o, why)
            for s, o, why in scored]


# How far below the named target a look-alike stays once scores are capped at 1: the Judge's
# default commit margin, so a look-alike that satisfies every stated fact is no tie for it.
OWN_LEAD = 0.15


def below_own(s: float) -> float:
    """A look-alike's score beside the target's own name: the top of the scale (from
    1 - 2 x OWN_LEAD up) is pressed into the band below 1 - OWN_LEAD, order kept. Without it
    "X, a small square of 500 m2" put every plaza of that size at the capped 1.0 of X itself."""
    knee = 1.0 - 2 * OWN_LEAD
    return s if s <= knee else knee + (s - knee) * OWN_LEAD / (1.0 - knee + 0.05)


def score_context(o: WorldObject, grounded, sws) -> tuple[float, WorldObject, str]:
    rel, why = relation_score(o, grounded, sws, skip_context_class=True)
    s = 0.2 + 0.6 * rel
    if o.cls == "parking":
        s += 0.05  # a lot holds many vehicles, but most stand at the kerb of the streets
        why.insert(0, "parking area: where a vehicle would stand")
    elif o.cls == "road":
        why.insert(0, "road the instruction names: a vehicle may be parked along it")
    if not why:
        why.append(f"context {o.label()} for a target the map does not hold")
    return s, o, "; ".join(why)
