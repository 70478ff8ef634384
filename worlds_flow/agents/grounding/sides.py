"""A compass relation as a map fact over the candidate set: "the greek orthodox church north of
the Frauenkirche" names the side of the anchor, and the map's own facts (the denomination, the
storeys, a kind) single the target out on it. The relation's value fades with the distance from
the anchor (`relation_facts.direction_reach`: of two objects on that side the nearer fits
better), which beyond a few dozen metres leaves no candidate meeting it, so the one that meets
every other fact never stands clear of those that meet none, and the tour is spent telling them
apart. Of the candidates that confirm every other stated fact, the nearest on that side meets the
relation as the geometry checks it, unfaded; the others still fade behind it."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import shapely

from worlds_flow.agents.geometric_requests import is_direction
from worlds_flow.agents.geometry import check_relation
from worlds_flow.agents.grounding.facts import FACT_OK
from worlds_flow.agents.grounding.object_facts import TAG_KEYS
from worlds_flow.records import Outcome
from worlds_flow.sws.model import WorldObject

# The facts that are the candidate's own (not a placement): one of these confirmed is what
# singles it out on the side the relation names.
OWN_KEYS = ("levels", "subtype", "size", "area", *TAG_KEYS)
SIDE_NOTE = "the nearest on that side of those meeting the other facts"

Facts = list[tuple[str, float, str]]


def nearest_on_the_side(stated: Mapping[str, Facts], pool: Sequence[WorldObject], grounded,
                        sws, ranked: str | None = None) -> dict[str, Facts]:
    """``stated`` (each candidate's `facts.stated_facts`) with the compass facts of the nearest
    candidate on each side lifted to the relation check's own confidence, when that candidate
    confirms every other stated fact, one of its own among them (``OWN_KEYS``: a fact that is
    only open, a subtype the map leaves unsaid, confirms nothing). ``ranked``: the anchor a
    superlative measures from, whose compass fact does not fade (nothing to lift)."""
    out = {k: list(v) for k, v in stated.items()}
    by_id = {o.id: o for o in pool}
    for a, objs in grounded:
        if not is_direction(a.relation) or a.phrase == ranked:
            continue
        key = f"{a.relation} {a.phrase}"
        anchor_ids = {x.id for x in objs}
        best: tuple[float, str, float, int] | None = None  # (gap, id, conf, index of the fact)
        for oid, facts in out.items():
            o = by_id.get(oid)
            at = next((i for i, f in enumerate(facts) if f[0] == key), None)
            if o is None or at is None or oid in anchor_ids:
                continue
            others = [f for i, f in enumerate(facts) if i != at]
            if not any(k in OWN_KEYS and v >= FACT_OK for k, v, _w in others) or \
                    any(v < FACT_OK for _k, v, _w in others):
                continue
            checks = [check_relation(o, [x], a.relation, None, sws) for x in objs]
            confs = [c for out_, c, _t in checks if out_ is Outcome.PASS]
            if not confs or max(confs) < FACT_OK:
                continue
            gap = float(min(shapely.distance(o.footprint, x.footprint) for x in objs))
            if best is None or (gap, oid) < best[:2]:
                best = (gap, oid, max(confs), at)
        if best is not None:
            _gap, oid, conf, at = best
            k, v, why = out[oid][at]
            if conf > v:
                out[oid][at] = (k, conf, f"{why}; {SIDE_NOTE}")
    return out
