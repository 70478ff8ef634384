"""A distance said as a walking time ("a minute's walk from X", "two minutes' walk from X", "a
5-minute walk from X", "within a minute's walk of X", "a couple of minutes' walk down from X"):
the target is near X, within the walk. The time is written as that reach before reading
("within 160 m of X", `reach`: a minute's walk is about 80 m, more than the usual near reach):
as written, the possessive before "walk" read as a way's name (a "walk" is a street word:
"Cheyne Walk"), which became the target or an anchor of its own. A walk with no time ("a short
walk from X") is near X with the usual reach."""

from __future__ import annotations

import re

_MINUTE_M = 80  # what a minute's walk covers, at a stroll
# How many minutes a word says ("a few": three; "a minute or two", "a couple": two)
_MINUTES = {"a": 1, "an": 1, "one": 1, "two": 2, "three": 3, "four": 4, "five": 5, "ten": 10,
            "few": 3, "couple": 2, "or": 2}
_HOW_MANY = (r"(?:a|an|one|two|three|four|five|ten|\d{1,2}|(?:a\s+)?few|(?:a\s+)?couple(?:\s+of)?"
             r"|(?:a\s+)?minute\s+or\s+two(?:'s)?)")
_UNITS = r"(?:minute's|minutes'|minute|minutes|mins?)"
# "a 5-minute walk", "a two-minute walk"
_HYPHENED = r"(?:a\s+)?(?:one|two|three|four|five|ten|\d{1,2})-minute"
_WALKING_TIME = re.compile(
    r"\b(?:within\s+)?(?P<time>" + _HOW_MANY + r"(?:\s+" + _UNITS + r")?|" + _HYPHENED + r")\s+"
    r"(?:walk|stroll)\s+(?:away\s+|down\s+|up\s+|along\s+|over\s+)?(?:from|of)\b", re.I)


def _minutes(time: str) -> int:
    """The minutes of the time said ("two minutes'", "a 5-minute", "a minute or two")."""
    words = re.findall(r"[a-z]+|\d+", time.lower())
    for w in reversed(words) if "or" in words else words:
        if w.isdigit():
            return int(w)
        if w in _MINUTES and not (w in ("a", "an") and len(words) > 2):
            return _MINUTES[w]
    return 1


def _said_as_reach(m: re.Match[str]) -> str:
    said = m.group(0)
    if not re.search(r"minute|min\b|mins\b", said, re.I):
        return said  # "a short walk from", "the walk from": no time said
    return f"within {_minutes(m.group('time')) * _MINUTE_M} m of"


def walks_as_reach(text: str) -> str:
    """The text with each walking time from a place written as the reach of the walk."""
    return _WALKING_TIME.sub(_said_as_reach, text)
