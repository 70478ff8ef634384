"""The target's own facts beside its relations: storeys, size, a stated area, the tags the
description states (access, surface) and the implied subtype, each as a value in [0, 1]."""

from __future__ import annotations

from collections.abc import Sequence

from worlds_flow.agents.geometry import AREA_SLACK, buildings_on
from worlds_flow.agents.grounding.kinds import (
    SUBTYPE_OPEN,
    of_kind,
    states_another_kind,
    subtype_fact,
)
from worlds_flow.agents.reading.measures import area_bounds
from worlds_flow.records import Interpretation
from worlds_flow.sws.model import WorldObject, building_levels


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


def _kind_of_every_one(pool: Sequence[WorldObject], sub: str) -> bool:
    """Every candidate's map confirms the stated kind (the pool of "the garden" once the map has
    gardens): the kind tells none apart, and as a fact at 1.0 in each mean it would only flatten
    the gaps the other facts make (as a tag no candidate carries, `tag_facts`), so it is left
    out."""
    return bool(pool) and all(subtype_fact(p, sub) >= 1.0 for p in pool)


def more_facts(o: WorldObject, interp: Interpretation, sws, pool: Sequence[WorldObject],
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
