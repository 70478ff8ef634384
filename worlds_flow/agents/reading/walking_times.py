"""A distance said as a walking time ("a minute's walk from X", "two minutes' walk from X", "a
5-minute walk from X", "within a minute's walk of X"): the target is near X, as "a short walk
from X" says. The time is written so before reading: as written, the possessive before "walk"
read as a way's name (a "walk" is a street word: "Cheyne Walk"), which became the target or an
anchor of its own. Near whatever the minutes: the reading has no reach for a walk, and a short
one is what people say of a place beside another."""

from __future__ import annotations

import re

_HOW_MANY = (r"(?:a|an|one|two|three|four|five|ten|\d{1,2}|(?:a\s+)?few|(?:a\s+)?couple(?:\s+of)?"
             r"|(?:a\s+)?minute\s+or\s+two(?:'s)?)")
_UNITS = r"(?:minute's|minutes'|minute|minutes|mins?)"
# "a 5-minute walk", "a two-minute walk"
_HYPHENED = r"(?:a\s+)?(?:one|two|three|four|five|ten|\d{1,2})-minute"
_WALKING_TIME = re.compile(
    r"\b(?:within\s+)?(?:" + _HOW_MANY + r"(?:\s+" + _UNITS + r")?|" + _HYPHENED + r")\s+"
    r"(?:walk|stroll)\s+(?:away\s+)?(?:from|of)\b", re.I)


def _said_short(m: re.Match[str]) -> str:
    said = m.group(0)
    if not re.search(r"minute|min\b|mins\b", said, re.I):
        return said  # "a short walk from", "the walk from": no time said
    return "a short walk from"


def walks_said_short(text: str) -> str:
    """The text with each walking time from a place written "a short walk from"."""
    return _WALKING_TIME.sub(_said_short, text)
