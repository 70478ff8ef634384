"""Predicates over the candidate set (not over one candidate): superlatives ("the larger of the
two", "the one closest to A")."""

from __future__ import annotations

from worlds_flow.agents.geometry import superlative_rank
from worlds_flow.agents.grounding.facts import FULL_MATCH_NOTE, TIE_BAND
from worlds_flow.records import Interpretation
from worlds_flow.sws.model import WorldObject

SUPERLATIVE_BONUS = 0.25


def superlative_set(scored: list[tuple[float, WorldObject, str]]) -> list[WorldObject]:
    """The objects a superlative ranks ("the larger of the two next to X"): those satisfying every
    stated map fact; when none does, the leading band (within 2 x TIE_BAND of the best)."""
    full = [o for _s, o, why in scored if FULL_MATCH_NOTE in why]
    if full:
        return full
    if not scored:
        return []
    top = max(t[0] for t in scored)
    return [o for s, o, _w in scored if s >= top - 2 * TIE_BAND]


def apply_superlative(scored: list[tuple[float, WorldObject, str]], interp: Interpretation,
                       grounded) -> list[tuple[float, WorldObject, str]]:
    """The superlative as a predicate over the candidate set (`geometry.superlative_rank`): the
    extreme member of the set gets SUPERLATIVE_BONUS, the rest of the set keeps its score."""
    sup = interp.superlative
    assert sup is not None
    members = superlative_set(scored)
    ref = None
    if sup.kind in ("closest_to", "farthest_from") and grounded:
        k = sup.anchor if sup.anchor is not None else 0
        phrases = [a.phrase for a in interp.anchors]
        want = phrases[k] if 0 <= k < len(phrases) else None
        ref = next((objs[0] for a, objs in grounded if a.phrase == want), grounded[0][1][0])
    ranked = superlative_rank(members, sup.kind, ref)
    if not ranked or len(members) < 2:
        return scored
    win = ranked[0].id
    out = []
    for s, o, why in scored:
        if o.id == win:
            s += SUPERLATIVE_BONUS
            why = f"{why}; {sup.kind.replace('_', ' ')} of the {len(members)} matching"
        out.append((s, o, why))
    return out
