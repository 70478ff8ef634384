"""Checking a hand-written mission against the map: every fact its description states holds for its
target, and no other object of the target's class satisfies them all (the description is unique).

A mission states its map facts in ``meta.facts`` (the description says them in words; the facts
are what a reader can verify on OpenStreetMap)::

    facts:
      - {kind: class, cls: building, subtype: church}     # what is sought (subtype optional)
      - {kind: name, value: "Frauenkirche"}               # the target's own name (exact, folded)
      - {kind: levels, value: 6}                          # building:levels
      - {kind: levels_min, value: 8}                      # building:levels >= value
      - {kind: tag, key: amenity, value: cafe}            # any tag (value "*" = present)
      - {kind: area, min: 500, max: 2000}                 # footprint area, m²
      - {kind: relation, relation: next_to, anchors: [osm:way/1]}   # agents.geometry relations
      - {kind: superlative, measure: area, order: max}    # among those passing the facts above
      - {kind: superlative, measure: distance, order: min, anchors: [osm:node/2]}

Relations are checked with `agents.geometry.check_relation` and must PASS; a superlative is
applied last, over the objects that pass every other fact (so "the larger of the two buildings
next to X" reads: next_to X, then superlative area max). The check also validates the pose
contract of the suite (start 150-500 m from the target at 50 m above ground) and that a recorded
``target_xy`` is the target's scoring point (`WorldObject.scoring_point`, within
``TARGET_XY_TOLERANCE_M``): success is measured at target_xy, so a point elsewhere on the
footprint (say, the loader's view point ``centroid``) scores a commitment against the wrong spot.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field
from typing import Any

from worlds_flow.agents.geometry import check_relation
from worlds_flow.eval.episodes import Episode
from worlds_flow.records import Outcome
from worlds_flow.sws.model import WorldObject, building_levels
from worlds_flow.sws.names import normalize_name
from worlds_flow.sws.state import StructuredWorldState

START_MIN_M = 150.0
START_MAX_M = 500.0
START_AGL_M = 50.0
_UNIVERSE_M = 2500.0  # look-alikes are searched this far around the target
TARGET_XY_TOLERANCE_M = 1.0  # recorded target_xy vs the target's scoring point (rounding slack)


@dataclass
class CheckResult:
    episode_id: str
    ok: bool
    problems: list[str] = field(default_factory=list)
    satisfying: list[str] = field(default_factory=list)  # objects passing every fact




def same_line(a: WorldObject, sws: StructuredWorldState) -> list[WorldObject]:
    """A named road, railway or waterway with all its segments of the same name within 1 km."""
    if a.cls not in ("road", "railway", "waterway") or not a.name:
        return [a]
    near = sws.prior.query_geometry(a.footprint.buffer(1000.0))
    return [a, *(o for o in near if o.id != a.id and o.cls == a.cls and o.name == a.name)]


def _measure(o: WorldObject, f: dict[str, Any], sws: StructuredWorldState) -> float | None:
    m = f.get("measure", "area")
    if m == "area":
        return o.area
    if m == "levels":
        return building_levels(o)
    if m == "distance":
        a = sws.get(f["anchors"][0])
        return float(o.footprint.distance(a.footprint))
    raise ValueError(f"unknown superlative measure {m!r}")


def fact_holds(o: WorldObject, f: dict[str, Any], sws: StructuredWorldState) -> bool:
    """Whether one non-superlative fact holds for ``o``."""
    k = f["kind"]
    if k == "class":
        if not o.is_a(f["cls"]):
            return False
        sub = f.get("subtype")
        return sub is None or sub in (o.subtype, o.tags.get("building"))
    if k == "name":
        return any(normalize_name(v) == normalize_name(f["value"]) for v in o.names.values())
    if k in ("levels", "levels_min", "levels_max"):
        lv = building_levels(o)
        if lv is None:
            return False
        v = float(f["value"])
        return lv == v if k == "levels" else (lv >= v if k == "levels_min" else lv <= v)
    if k == "tag":
        got = o.tags.get(f["key"])
        return got is not None and (f.get("value", "*") == "*" or got == f["value"])
    if k == "area":
        return float(f.get("min", 0.0)) <= o.area <= float(f.get("max", math.inf))
    if k == "relation":
        anchors = [sws.get(i) for i in f["anchors"]]
        if o.id in {a.id for a in anchors}:
            return False
        if len(anchors) == 1 and f["relation"] != "between":
            # A named street is every segment of that name: "on Weinstraße" holds along any.
            return any(check_relation(o, [a], f["relation"], f.get("param"), sws)[0]
                       is Outcome.PASS for a in same_line(anchors[0], sws))
        out, _c, _w = check_relation(o, anchors, f["relation"], f.get("param"), sws)
        return out is Outcome.PASS
    raise ValueError(f"unknown fact kind {k!r}")


def satisfying(facts: Sequence[dict[str, Any]], sws: StructuredWorldState,
               around: WorldObject) -> list[str]:
    """Ids of the prior objects that satisfy every fact (superlatives last), near ``around``."""
    cls = next((f["cls"] for f in facts if f["kind"] == "class"), around.cls)
    pool = [o for o in sws.prior.query_geometry(around.footprint.buffer(_UNIVERSE_M))
            if o.is_a(cls)]
    plain = [f for f in facts if f["kind"] != "superlative"]
    keep = [o for o in pool if all(fact_holds(o, f, sws) for f in plain)]
    for f in (f for f in facts if f["kind"] == "superlative"):
        vals = [(v, o) for o in keep if (v := _measure(o, f, sws)) is not None]
        if not vals:
            return []
        best = (max if f.get("order", "max") == "max" else min)(v for v, _o in vals)
        keep = [o for v, o in vals if v == best]
    return sorted(o.id for o in keep)


def target_xy_problem(ep: Episode, target: WorldObject) -> str | None:
    """What is wrong with the episode's recorded target_xy (None: it is the target's scoring
    point, or none is recorded)."""
    if ep.target_xy is None:
        return None
    sp = target.scoring_point
    if sp is None:
        return f"target {target.id} has no scoring point (empty footprint)"
    off = math.dist(ep.target_xy, sp)
    if off <= TARGET_XY_TOLERANCE_M:
        return None
    return (f"target_xy {list(ep.target_xy)} is {off:.1f} m from the scoring point of "
            f"{target.id}; set target_xy to [{sp[0]:.2f}, {sp[1]:.2f}] "
            "(WorldObject.scoring_point, where success is measured)")


def check_episode(ep: Episode, sws: StructuredWorldState) -> CheckResult:
    """Verify one mission: target exists, facts hold, facts are unique, start pose contract."""
    res = CheckResult(episode_id=ep.episode_id, ok=False)
    facts = ep.meta.get("facts")
    if not facts:
        res.problems.append("no meta.facts: nothing to check")
        return res
    if ep.target_id is None or not sws.exists(ep.target_id):
        res.problems.append(f"target {ep.target_id!r} is not in the map")
        return res
    target = sws.get(ep.target_id)
    if (p := target_xy_problem(ep, target)) is not None:
        res.problems.append(p)
    for f in facts:
        try:
            if f["kind"] != "superlative" and not fact_holds(target, f, sws):
                res.problems.append(f"the target fails {f}")
            for a in f.get("anchors", ()):
                if not sws.exists(a):
                    res.problems.append(f"anchor {a} is not in the map")
        except (KeyError, ValueError) as e:
            res.problems.append(f"bad fact {f}: {e}")
    if res.problems:
        return res
    res.satisfying = satisfying(facts, sws, target)
    if res.satisfying != [target.id]:
        others = [i for i in res.satisfying if i != target.id]
        res.problems.append(
            f"not unique: {len(others)} other object(s) satisfy every fact: {others[:5]}"
            if others else "the target does not survive its superlative")
    tx, ty = ep.target_position()
    d = math.hypot(ep.start.x - tx, ep.start.y - ty)
    if not START_MIN_M <= d <= START_MAX_M:
        res.problems.append(f"start is {d:.0f} m from the target (want 150-500 m)")
    if abs(ep.start.z - START_AGL_M) > 1e-6:
        res.problems.append(f"start altitude {ep.start.z} m AGL (want 50 m)")
    res.ok = not res.problems
    return res


def check_episode_set(episodes: Sequence[Episode]) -> list[CheckResult]:
    """Check every mission of a set, loading each map once (prior cache)."""
    from worlds_flow.paths import resolve_map
    from worlds_flow.sws.osm import load_prior

    by_map: dict[str, StructuredWorldState] = {}
    out = []
    for ep in episodes:
        if ep.map not in by_map:
            by_map[ep.map] = StructuredWorldState(load_prior(resolve_map(ep.map)))
        out.append(check_episode(ep, by_map[ep.map]))
    return out
