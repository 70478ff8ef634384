"""Relation facts of a candidate: each stated relation to an anchor as a value in [0, 1] with
its reason, and what sets a target apart from its anchor (inside it, beside a named one)."""

from __future__ import annotations

import math

from worlds_flow.agents.geometric_requests import has_geometric_check, is_direction
from worlds_flow.agents.geometry import NEAR_M, REACHED, check_relation
from worlds_flow.records import Outcome
from worlds_flow.sws.model import WorldObject

UNKNOWN_FACT = 0.35  # a relation the map cannot settle (just over a limit): neither met nor failed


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
