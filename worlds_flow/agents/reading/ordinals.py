"""Ordinals of a description: "the 3rd house from the left", "the second row", "2 houses to the
right of X", "the western one" (a count, its unit, the side it runs from, and where the anchor it
counts from starts). Apart from `relations` because a count is no relation to an object."""

from __future__ import annotations

import re
from dataclasses import dataclass

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.side_picks import side_pick
from worlds_flow.agents.reading.tokens import Tok


@dataclass
class OrdOcc:
    n: int
    unit: str | None
    side: str | None
    start: int
    end: int
    anchor_tok: int | None = None  # token index where the anchor mention starts ("... of X")


def _num(low: str) -> int | None:
    if low in V.ORDINAL_WORDS:
        return V.ORDINAL_WORDS[low]
    m = re.fullmatch(r"(\d+)(st|nd|rd|th)", low)
    return int(m.group(1)) if m else None


def _card(low: str) -> int | None:
    if low.isdigit():
        return int(low)
    return V.NUMBER_WORDS.get(low) if low not in ("a", "an") else None


# A count of the places one passes starts at what follows these ("the 2nd left after the pub")
_COUNTED_ON_FROM = ("after", "past")


def find_ordinals(toks: list[Tok]) -> list[OrdOcc]:
    low = [t.low for t in toks]
    out: list[OrdOcc] = []
    n_t = len(toks)
    i = 0
    while i < n_t:
        w = low[i]
        n = _num(w)
        if n is not None and n > 0:
            # ORD [and ORD] [mods] [UNIT] [of X] [from the SIDE]
            nums = [n]
            j = i + 1
            while j + 1 < n_t and low[j] == "and" and _num(low[j + 1]):
                nums.append(_num(low[j + 1]) or 0)
                j += 2
            unit = None
            k = j
            while k < n_t and k - j <= 3 and not toks[k].punct:
                if low[k] in V.UNIT_WORDS:
                    unit = V.UNIT_WORDS[low[k]]
                    k += 1
                    break
                if low[k] in ("from", "of", "in", "on", "to", "and", "that", "is"):
                    break
                k += 1
            if unit is None:
                k = j
            if unit is None and low[j:j + 2] == ["in", "the"] and j + 4 < n_t and low[j + 2] in (
                    "row", "line", "queue", "column") and low[j + 3] == "of" and \
                    low[j + 4] in V.UNIT_WORDS:
                unit = V.UNIT_WORDS[low[j + 4]]  # "3rd in the row of cars": the 3rd car
                k = j + 5
            side = None
            m = k
            # "3rd column of cars from the left", "the first of three spots"
            if m + 1 < n_t and low[m] == "of" and m + 2 < n_t and (
                    low[m + 1] in V.UNIT_WORDS or _card(low[m + 1]) is not None):
                m += 2
                if unit is None and low[m - 1] in V.UNIT_WORDS:
                    unit = V.UNIT_WORDS[low[m - 1]]
                elif unit is None and m < n_t and low[m] in V.UNIT_WORDS:
                    unit = V.UNIT_WORDS[low[m]]
                    m += 1
            if m + 2 < n_t and low[m] == "from" and low[m + 1] == "the" and low[m + 2] in \
                    V.SIDE_WORDS and not (toks[m + 2].cap and m + 3 < n_t and toks[m + 3].cap):
                side = low[m + 2]
                m += 3
            elif m + 1 < n_t and low[m] == "from" and low[m + 1] in ("left", "right"):
                side = low[m + 1]  # "4th from left": the article left out
                m += 2
            elif unit is None and m == i + 1 and m < n_t and low[m] in ("left", "right") and (
                    m + 1 >= n_t or low[m + 1] not in ("of", "side", "hand")):
                unit, side = "road", low[m]  # "take the second left": the second road there
                m += 1
            elif m + 2 < n_t and low[m] == "on" and low[m + 1] in ("your", "the") and \
                    low[m + 2] in ("left", "right"):
                side = low[m + 2]
                if m + 3 < n_t and low[m + 3] in _COUNTED_ON_FROM:
                    m += 3  # "the third house on your right after the church": from the church
            if unit is not None or side is not None:
                anchor = m + 1 if m < n_t and low[m] in ("from", *_COUNTED_ON_FROM) else None
                for x in nums:
                    out.append(OrdOcc(x, unit, side, i, m, anchor))
                i = max(m, i + 1)
                continue
        c = _card(w)
        if c is not None and i + 1 < n_t and low[i + 1] in V.UNIT_WORDS and low[i + 1] not in (
                "row", "column", "lane", "aisle", "line"):
            # "2 houses to the right of X", "two buildings down from X"
            k = i + 2
            rest = low[k:k + 5]
            for pre, side in ((("to", "the", "right", "of"), "right"),
                              (("to", "the", "left", "of"), "left"), (("down", "from"), None),
                              (("up", "from"), None), (("away", "from"), None),
                              (("from",), None)):
                if tuple(rest[:len(pre)]) == pre:
                    out.append(OrdOcc(c, V.UNIT_WORDS[low[i + 1]], side, i, k + len(pre),
                                      k + len(pre)))
                    break
        if w in ("top", "bottom", "front", "back", "rear", "last") and i + 1 < n_t and \
                low[i + 1] in ("row", "column", "lane"):
            side = {"rear": "back", "last": "back"}.get(w, w)
            out.append(OrdOcc(1, V.UNIT_WORDS[low[i + 1]], side, i, i + 2))
        if w in V.EXTREME_WORDS:
            unit = next((V.UNIT_WORDS[x] for x in low[i + 1:i + 3] if x in V.UNIT_WORDS), None)
            out.append(OrdOcc(1, unit, V.EXTREME_WORDS[w], i, i + 1))
        elif (pick := side_pick(low, i)) is not None:
            # "the western one", "the one further north", "not the one further south"
            out.append(OrdOcc(1, None, *pick))
        i += 1
    return out
