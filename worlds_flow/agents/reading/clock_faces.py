"""Clock directions from a place ("at 4 o'clock from the bandstand", "2 o'clock from X, if you
take north as 12 o'clock"): the hour is a bearing from the place. A drone has no agreed 12
o'clock, so in the viewer's frame ("when you face the house") the hour says only that the target
is near the place; where the sentence takes north as 12 (the map frame) the hour is the compass
side of the place the target is on, to the nearest of the eight."""

from __future__ import annotations

import re

from worlds_flow.agents.reading import vocab as V

_HOURS = {**{str(h): h for h in range(1, 13)},
          **{w: n for w, n in V.NUMBER_WORDS.items() if 1 <= n <= 12 and w not in (
              "a", "an", "single")}}
_O_CLOCK = {"o'clock", "oclock"}
_FROM = {"from", "of", "to"}
_HEDGES = {"about", "around", "roughly", "approximately", "approx", "say"}
_TWELVE = r"(?:12|twelve)(?:\s+o'?clock)?"
# "if you take north as 12 o'clock", "north is 12", "with 12 o'clock as north", "12 being north"
_NORTH_UP = re.compile(
    rf"\bnorth\s+(?:as|is|at|being|=)\s+(?:the\s+)?{_TWELVE}|"
    rf"\b{_TWELVE}\s+(?:as|is|at|being|=|pointing)\s+(?:due\s+)?north\b")
# The compass sides clockwise from north, 45 degrees apart
_EIGHT = ("north", "northeast", "east", "southeast", "south", "southwest", "west", "northwest")


def clock_direction(lows: list[str], i: int) -> tuple[int, str] | None:
    """(end, relation) of a clock direction that starts at token ``i`` ("at 3 o'clock from",
    "at about 10 o'clock of", "2 o'clock from"); its object, the place, follows ``end``."""
    k = i + (lows[i] == "at") if i < len(lows) else i
    k += k < len(lows) and lows[k] in _HEDGES
    if k + 2 >= len(lows) or lows[k] not in _HOURS or lows[k + 1] not in _O_CLOCK or \
            lows[k + 2] not in _FROM:
        return None
    if not _NORTH_UP.search(" ".join(lows)):
        return k + 3, "near"
    side = _EIGHT[round(_HOURS[lows[k]] % 12 * 30 / 45) % 8]
    return k + 3, f"{side}_of"
