"""A vague count of doors from a place ("a few doors down from X", "a couple of doors along
from X", "several doors up from X"): the target is near X, a few plots along the street, so
within that many plots' frontage (about 20 m a door) of X. Written as that reach before reading
("within 60 m of X", `reach`). A counted one ("two doors down from X") is an ordinal, the
second building from X (`anchors`), and is left as written."""

from __future__ import annotations

import re

_DOOR_M = 20  # a plot's frontage along a street, about
_HOW_MANY = {"couple": 2, "few": 3, "several": 5}
_VAGUE_DOORS = re.compile(
    r"\b(?:a\s+)?(?P<many>couple(?:\s+of)?|few|several)\s+doors?\s+"
    r"(?:down|up|along|away)\s+(?:from|of)\b", re.I)


def doors_as_reach(text: str) -> str:
    """The text with each vague count of doors from a place written as its reach."""
    return _VAGUE_DOORS.sub(
        lambda m: f"within {_HOW_MANY[m.group('many').split()[0].lower()] * _DOOR_M} m of", text)
