"""Ordinals of a description: "the 3rd house from the left", "the second row", "2 houses to the
right of X", "the western one" (a count, its unit, the side it runs from, and where the anchor it
counts from starts). Apart from `relations` because a count is no relation to an object."""

from __future__ import annotations

import re
from dataclasses import dataclass

from worlds_flow.agents.reading import vocab as V
from worlds_flow.agents.reading.nouns import TREE_WORDS, VEHICLE_FURNITURE
from worlds_flow.agents.reading.side_picks import side_pick
from worlds_flow.agents.reading.tokens import Tok
from worlds_flow.agents.reading.words import object_word


@dataclass
class OrdOcc:
    n: int
    unit: str | None
    side: str | None
    start: int
    end: int
    anchor_tok: int | None = None  # token index where the anchor mention starts ("... of X")
    rank: bool = False  # said with an ordinal word ("the 2nd of the three"): one member


def _num(low: str) -> int | None:
    if low in V.ORDINAL_WORDS:
        return V.ORDINAL_WORDS[low]
    m = re.fullmatch(r"(\d+)(st|nd|rd|th)", low)
    return int(m.group(1)) if m else None


def _card(low: str) -> int | None:
    if low.isdigit():
        return int(low)
    return V.NUMBER_WORDS.get(low) if low not in ("a", "an") else None


# Units of a count of groups ("the 3rd row"), not of the target's own kind
GROUP_UNITS = ("row", "column", "lane", "parking")
# A count of the places one passes starts at what follows these ("the 2nd left after the pub")
_COUNTED_ON_FROM = ("after", "past")


# Words between a count and where it runs from: "third along in the row", "the second one
# parked on your right", "the 2nd car down from the pub"
_ALONG = ("along", "down", "up", "back", "over", "away")


def _furniture_counted_from(low: list[str], k: int, unit: str | None) -> bool:
    """"the third car from the barrier", "2nd van from the bus shelter": vehicles counted from
    street furniture at their own scale, which the golds read as context (as beside a vehicle),
    so the count has no anchor."""
    if unit != "car":
        return False
    k += 1 if low[k:k + 1] in (["the"], ["a"]) else 0
    return any(w in VEHICLE_FURNITURE for w in low[k:k + 2])


def _counted_noun(tok: Tok) -> str | None:
    """A lower-case object noun after an ordinal ("second tree", "3rd back garden"): a count of
    those, when a side or a place it runs from follows (alone, "the first church" may be
    none). A tree by its kind is counted as a tree ("the third of the five maples")."""
    if not tok.cap and tok.low in TREE_WORDS:
        return "tree"
    if tok.cap or object_word(tok.low) is None:
        return None
    low = tok.low
    return low[:-1] if low.endswith("s") and object_word(low[:-1]) is not None else low


def _counted_object(low: list[str], j: int, unit: str | None, placed: bool) -> bool:
    """The count's noun is an object's, not a unit word, said before a place it runs from: an
    object noun ("tree", "bench", "lamp post") or "one" right after the ordinal. A word that
    is no object ("the first thing you see from X") makes no count."""
    if not placed:
        return False
    if unit is None:
        return low[j:j + 1] in (["one"], ["ones"])
    return unit == "tree" or object_word(unit) is not None


def _past_a_verb(low: list[str], k: int) -> int:
    """Past a participle or an adverb of place between a count and its row or side ("the
    fourth one in from the corner": "in" counts inwards from the corner)."""
    if low[k:k + 2] == ["in", "from"]:
        return k + 1
    if k < len(low) and (low[k] in _ALONG or (low[k].endswith("ed") and len(low[k]) > 3)) and \
            k + 1 < len(low) and low[k + 1] in ("in", "on", "from", *_ALONG):
        k += 1
        if low[k] in _ALONG and k + 1 < len(low) and low[k + 1] in ("in", "on", "from"):
            k += 1  # "parked along in ..."
    return k


def _past_group_words(toks: list[Tok], m: int) -> int:
    """Past up to two lower-case words said of a counted group before its noun ("the five
    parked cars", "the three red houses"): the noun's index, or m where none is there."""
    for k in range(m, min(m + 3, len(toks))):
        if toks[k].low in V.UNIT_WORDS or _counted_noun(toks[k]) is not None:
            return k  # "the five parked cars", "the four greenhouses"
        if toks[k].punct or toks[k].cap or toks[k].low in ("from", "of", "on", "in", "and"):
            break
    return m


def _named_end(toks: list[Tok], m: int) -> int | None:
    """"from the X end (of ...)": the index of "from" when a place names the end a count runs
    from, with the article after "from" (so the anchor after "from" is that place)."""
    low = [t.low for t in toks]
    if m + 3 >= len(low) or low[m] != "from" or low[m + 1] != "the":
        return None
    for e in range(m + 3, min(m + 6, len(low))):
        if low[e] == "end":
            return m if all(not toks[x].punct for x in range(m + 2, e)) else None
    return None


def _side_said_before(low: list[str], i: int) -> str | None:
    """The side of the last "on your / the left / right" before token i."""
    for k in range(i - 3, -1, -1):
        if low[k] == "on" and low[k + 1] in ("your", "the") and low[k + 2] in ("left", "right"):
            return low[k + 2]
    return None


def find_ordinals(toks: list[Tok]) -> list[OrdOcc]:
    low = [t.low for t in toks]
    out: list[OrdOcc] = []
    n_t = len(toks)
    ruled = False  # a count ruled out before ("not the first one")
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
            placed = False  # a unit that alone makes no count: a noun of any kind, or "one"
            in_row = False
            k = j
            while k < n_t and k - j <= 3 and not toks[k].punct:
                if low[k] in V.UNIT_WORDS:
                    unit = V.UNIT_WORDS[low[k]]
                    k += 1
                    break
                if low[k] == "from" and k > j and low[k - 1] not in (*_ALONG, *V.SIDE_WORDS) and \
                        not any(t.cap for t in toks[j:k]):
                    unit, placed = low[k - 1], True  # "the 2nd lamp post from the right"
                    break
                if low[k] in ("from", "of", "in", "on", "to", "and", "that", "is"):
                    break
                if (noun := _counted_noun(toks[k])) is not None:
                    unit, placed = noun, True  # "the second tree from the right"
                    k += 1
                    break
                if k == j and low[k] in ("one", "ones"):
                    placed = True  # "the second one parked on your right": the thing sought
                    k += 1
                    break
                k += 1
            if unit is None and not placed:
                k = j
            # "the third cottage along Elm Row", "the second tree down the path": a count of
            # those nouns along a way, as "the fifth house along X" is
            along_a_way = unit is not None and k < n_t and low[k] in ("along", "down", "up")
            k = _past_a_verb(low, k)
            if unit is None and low[k:k + 2] == ["in", "the"] and k + 4 < n_t and low[k + 2] in (
                    "row", "line", "queue", "column") and low[k + 3] == "of" and \
                    low[k + 4] in V.UNIT_WORDS:
                unit = V.UNIT_WORDS[low[k + 4]]  # "3rd (along) in the row of cars": the 3rd car
                placed = False
                k += 5
            elif unit is None and low[k:k + 2] == ["in", "the"] and k + 2 < n_t and \
                    low[k + 2] in ("row", "line", "queue"):
                in_row = True  # "third in the row on Mill Lane": of the thing sought
            elif unit is None and low[k:k + 3] in (["in", "line", "from"], ["in", "queue", "from"]):
                in_row = True  # "The van fourth in line from the X junction": counted from X
                k += 2
            side = None
            m = k
            # "3rd column of cars from the left", "the first of three spots", "the second of
            # the three houses", "the third of the five parked cars"
            q = m + 2 if low[m:m + 1] == ["of"] and low[m + 1:m + 2] in (
                ["the"], ["these"], ["those"]) and unit is None else m + 1
            if m + 1 < n_t and low[m] == "of" and q + 1 < n_t and (
                    low[q] in V.UNIT_WORDS or _card(low[q]) is not None):
                m = q + 1
                if unit is None and low[m - 1] in V.UNIT_WORDS:
                    unit = V.UNIT_WORDS[low[m - 1]]
                elif unit is None:
                    m = _past_group_words(toks, m)
                    if m < n_t and (low[m] in V.UNIT_WORDS or _counted_noun(toks[m])):
                        unit = V.UNIT_WORDS.get(low[m]) or _counted_noun(toks[m])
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
            end = _named_end(toks, m) if side is None else None
            if end is not None:
                m = end  # "5th from the Barclays end of the row": counted from the Barclays
            elif side is None and m < n_t and low[m] == "from" and low[m - 1] in (*_ALONG, "in"):
                end = m  # "the house second along from the corner": counted from the corner;
                # "third tree in from X", "the fourth one in from the corner": counted from X
            elif side is None and m == k and low[m:m + 1] == ["from"] and \
                    _counted_object(low, j, unit, placed):
                end = m  # "the second tree from the fountain": counted from the fountain, as
                # "the second house from the fountain" is by its unit word
            if placed and unit is None and side is None and end is None and \
                    low[j:j + 1] == ["one"]:
                if low[max(0, i - 2):i] == ["not", "the"]:
                    ruled = True  # "not the first one, ...": a count ruled out
                elif ruled:
                    # "..., not the first one, the second one": the count meant, along the
                    # side the sought one was said to be on ("the blue car on your left")
                    side = _side_said_before(low, i)
                    out.append(OrdOcc(n, None, side, i, j + 1))
                    i = j + 1
                    continue
            if (unit is not None and (not placed or along_a_way)) or side is not None or \
                    end is not None or in_row:
                anchor = m + 1 if m < n_t and low[m] in ("from", *_COUNTED_ON_FROM) and \
                    not _furniture_counted_from(low, m + 1, unit) else None
                for x in nums:
                    out.append(OrdOcc(x, unit, side, i, m, anchor, rank=True))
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
    return _counted_later(toks, out)


def _counted_later(toks: list[Tok], out: list[OrdOcc]) -> list[OrdOcc]:
    """A count said before where it runs from: "third along in the row ..., counting from the
    corner with X" runs from X, "..., counting from the left" from the left; or after it:
    "Counting from the left it's the sixth car along" (the first count that follows)."""
    low = [t.low for t in toks]
    for c in range(len(low) - 2):
        if low[c] not in ("counting", "counted") or low[c + 1] != "from":
            continue
        later = next((o for o in out if o.start > c), None)
        for o in out:
            if o.end > c and o is not later or o.side is not None or o.anchor_tok is not None:
                continue
            if low[c + 2] == "the" and c + 3 < len(low) and low[c + 3] in V.SIDE_WORDS and \
                    not toks[c + 3].cap:
                o.side = low[c + 3]
            elif low[c + 2] in ("left", "right"):
                o.side = low[c + 2]
            else:
                o.anchor_tok = c + 2
    return out
