"""A distance gone down, up or along a way from a place ("about 200 metres up the road from the
station", "50 yards down Mill Lane from the school", "a short way along the lane from the
chapel"): the measure stands for the verb of going, so the target is along the way, and the
place it is measured from is near it (a short distance from it), not where a walk sets out.
Written out before the reading, as "along the road, a short distance from the station"."""

from __future__ import annotations

import re

_UNITS = r"m|km|metres|meters|metre|meter|yds|yards|yard|ft|feet|foot|mi|miles|mile"
_HEDGES = r"about|around|roughly|some|nearly|almost|just|only|maybe|perhaps"
_DISTANCE = (rf"(?:(?:{_HEDGES})\s+)?(?:\d+(?:[.,]\d+)?\s?(?:{_UNITS})|"
             r"a\s+(?:short|little|long)\s+way|a\s+(?:little\s+)?bit|"
             r"(?:a\s+(?:little|bit)\s+)?(?:further|farther))")
# the way: "the lane", "the main road", a name ("Mill Lane"); no clause break inside
_WAY = r"(?i:the|this|that)\s+(?:[\w'-]+\s+){0,2}?[\w'-]+|(?:[A-Z][\w'-]*\s+){0,3}[A-Z][\w'-]*"
_MEASURED = re.compile(rf"\b(?i:{_DISTANCE}\s+(?:up|down|along))\s+(?P<way>{_WAY})\s+"
                       r"(?i:from)\b")


def measured_ways(text: str) -> str:
    """The text with each distance down / up / along a way from a place written as along the
    way, a short distance from the place."""
    return _MEASURED.sub(lambda m: f"along {m.group('way')}, a short distance from", text)
