"""A distance bound said of an anchor ("within about 30 m of Beech Gardens", "within 25 metres
of the church"): the target is near the anchor with that reach instead of the usual one
(`geometry.NEAR_M`). `relations.find_relations` reads the phrase as a "near" relation;
`stated_reach` gives the anchor its metres.

A thing "off X" (a street) is reached from X, not on its kerb: the golds read it as along X, but
with a building plot's depth between (`OFF_REACH_M`, `anchor_reach`), where along alone keeps the
kerb's few metres."""

from __future__ import annotations

import re
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from worlds_flow.agents.reading.generics import Mention
    from worlds_flow.agents.reading.sentence import SentenceParse

_METRES = {"m", "metre", "metres", "meter", "meters"}
_HEDGES = {"about", "around", "roughly", "some", "approximately", "approx", "approx.", "circa",
           "only", "just"}
_GLUED = re.compile(r"(\d+(?:\.\d+)?)m")  # "30m"
# "the yews off Rua X", "the car park off Y Road": a yard, a plot or a short drive back from the
# street's kerb, where along it is a few metres (`geometry.ALONG_M`) and "just off" is near it
OFF_REACH_M = 40.0


def _number(word: str) -> float | None:
    try:
        return float(word.replace(",", ""))
    except ValueError:
        return None


def within_distance(lows: list[str], i: int) -> tuple[float, int] | None:
    """The metres of "within [about] N m of|from" starting at word ``i``, and where the phrase
    ends (its object's first word); None when no such phrase starts there."""
    if lows[i] != "within":
        return None
    k = i + 1
    while k < len(lows) and lows[k] in _HEDGES:
        k += 1
    glued = _GLUED.fullmatch(lows[k]) if k < len(lows) else None
    if glued is not None:
        d, k = float(glued.group(1)), k + 1
    elif k + 1 < len(lows) and lows[k + 1] in _METRES and (n := _number(lows[k])) is not None:
        d, k = n, k + 2
    else:
        return None
    if k >= len(lows) or lows[k] not in ("of", "from") or d <= 0:
        return None
    return d, k + 1


def stated_reach(sentences: list[SentenceParse], m: Mention) -> float | None:
    """The metres of "within [about] N m of" right before the mention ``m`` (an article
    between), or None."""
    sp = next((sp for sp in sentences if any(x is m for x in sp.mentions)), None)
    if sp is None:
        return None
    lows = [t.low for t in sp.toks]
    start = m.start - (1 if m.start and lows[m.start - 1] in ("the", "a", "an") else 0)
    for i in range(max(0, start - 6), start):
        said = within_distance(lows, i)
        if said is not None and said[1] in (start, m.start):
            return said[0]
    return None


def _said_off(sp: SentenceParse, m: Mention) -> bool:
    """"off [the] X" / "off of X" right before the mention ``m``."""
    lows = [t.low for t in sp.toks]
    k = m.start - (1 if m.start and lows[m.start - 1] in ("the", "a", "an") else 0)
    if k >= 2 and lows[k - 2:k] == ["off", "of"]:
        return True
    return k >= 1 and lows[k - 1] == "off"


def anchor_reach(sentences: list[SentenceParse], m: Mention, relation: str) -> float | None:
    """The reach of the anchor ``m`` said by the words: the metres of "within N m of X" for
    near, `OFF_REACH_M` for along a way the target is "off"; None when they say none."""
    if relation == "near":
        return stated_reach(sentences, m)
    if relation != "along":
        return None
    sp = next((sp for sp in sentences if any(x is m for x in sp.mentions)), None)
    return OFF_REACH_M if sp is not None and _said_off(sp, m) else None
