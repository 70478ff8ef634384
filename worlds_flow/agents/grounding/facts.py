"""Map facts of a candidate: each stated relation (`relation_facts`), storeys, the implied
subtype, size and a stated area (`object_facts`) as a value in [0, 1]; a candidate that
satisfies every fact stands clear of those that miss one."""

from __future__ import annotations

from collections.abc import Sequence

from worlds_flow.agents.grounding.addresses import (
    address_fact,
    stated_streets,
    street_address_fact,
)
from worlds_flow.agents.grounding.heights import height_fact
from worlds_flow.agents.grounding.kinds import SUBTYPE_OPEN
from worlds_flow.agents.grounding.object_facts import OPEN_KEYS, more_facts
from worlds_flow.agents.grounding.relation_facts import (
    apart,
    relation_facts,
    relation_score,
    stated_contents,
)
from worlds_flow.records import Interpretation
from worlds_flow.sws.model import WorldObject

# The justification of a candidate that is the object the instruction names (the target itself,
# not an anchor): the Judge may commit to such an object even though it is also an anchor.
NAMED_TARGET_NOTE = "named in the instruction"
# ... and the one whose own name the description gives as the target's ("Lasipalatsi on ...").
OWN_NAME_NOTE = f"{NAMED_TARGET_NOTE} as the target"
TIE_BAND = 0.08

# The justification of a candidate that satisfies every stated map fact (the superlative set).
FULL_MATCH_NOTE = "stated map fact(s)"
FACT_OK = 0.75  # a stated fact counts as satisfied at or above this value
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
    more_facts(o, interp, sws, pool, keys, vals, why)
    return list(zip(keys, vals, why, strict=True))


def facts_met(facts: Sequence[tuple[str, float, str]]) -> set[str]:
    """The keys of the facts a candidate meets (a subtype the map leaves open contradicts
    nothing, so it counts as met)."""
    return {k for k, v, _w in facts if v >= FACT_OK or k in OPEN_KEYS and v == SUBTYPE_OPEN}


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
