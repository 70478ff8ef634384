"""The member of a group of look-alikes picked by where it lies (issue 11): "the western one",
"the north one", "the left one", "the one further north", "the one in the north"; and a
look-alike ruled out that way ("not the one further south", "not the southern one"), which
picks the member that lies farthest the other way, the only other one of the two the words
compare."""

from __future__ import annotations

from worlds_flow.agents.reading import vocab as V

_COMPASS = ("north", "south", "east", "west")
_OPPOSITE = {"north": "south", "south": "north", "east": "west", "west": "east", "left": "right",
             "right": "left"}
_FURTHER = ("further", "farther", "more")
_IN = ("in", "to", "on", "at")
# Bare side words that pick one of a group before "one" ("the north one", "the left one"): the
# compass point or hand is the side it lies on, as "the northern one" says
_BARE_SIDES = {**{c: c for c in _COMPASS}, "left": "left", "right": "right",
               "left-hand": "left", "right-hand": "right"}
# Words that say where the viewer stands ("seen from the road", "looking from the pub"): after
# them "it is the right one" is the side it lies on, not the one meant
_VIEWING = ("seen", "viewed", "looking", "looked", "facing")


def picks_a_side(word: str) -> bool:
    """A word that names the side of a pick before "one" ("western", "north", "left")."""
    return word in V.SIDE_ADJECTIVES or word in _BARE_SIDES


def _viewer_placed(low: list[str], i: int) -> bool:
    """A viewing frame said before token i ("seen from the footbridge it is the right one",
    "from the yard it's the right one"): a frame that gives the right hand a side."""
    return any(w in _VIEWING and low[k + 1:k + 2] == ["from"] or
               w == "from" and (k == 0 or low[k - 1] in (",", ";", ":"))
               for k, w in enumerate(low[:i]))


def side_pick(low: list[str], i: int) -> tuple[str, int, int] | None:
    """(side, start, end) of the pick by side whose key word is at ``i`` ("western" of "the
    western one", "one" of "the one further north"), or None; "not" before its "the" turns
    the side to the opposite one."""
    if not i or low[i - 1] != "the":
        return None
    w = low[i]
    side = end = None
    if w == "right" and i > 1 and low[i - 2] in ("is", "'s", "was", "be") and not \
            _viewer_placed(low, i):
        return None  # "it is the right one": the one meant, no side ("left" is always one)
    if picks_a_side(w) and low[i + 1:i + 2] in (["one"], ["ones"]):
        side, end = V.SIDE_ADJECTIVES.get(w) or _BARE_SIDES[w], i + 2
    elif w in ("one", "ones"):
        nxt = low[i + 1:i + 4]
        if len(nxt) >= 2 and nxt[0] in _FURTHER and nxt[1] in _COMPASS:
            side, end = nxt[1], i + 3
        elif len(nxt) == 3 and nxt[0] in _IN and nxt[1] == "the" and nxt[2] in _COMPASS:
            side, end = nxt[2], i + 4
    if side is None or end is None:
        return None
    if i > 1 and low[i - 2] == "not":
        return _OPPOSITE[side], i - 2, end
    return side, i, end
