"""A street written the North-American short way, a compass letter and a short street type
without periods ("W Hastings St", "E 10th Ave", "N Lake Dr"): the map spells the name in full
("West Hastings Street"), so the short form matches it only fuzzily and loses to an object whose
address is written so ("W. Hastings St.") or to another numbered street ("E 8th Avenue"). The
name written out in full is matched first (`names.name_match`); a compass letter is written out
only before a street's name that ends in a street type ("E Street" keeps its letter)."""

from __future__ import annotations

from worlds_flow.sws.names import normalize_name

_COMPASS = {"n": "north", "s": "south", "e": "east", "w": "west", "ne": "northeast",
            "nw": "northwest", "se": "southeast", "sw": "southwest"}
# Short street types and the word each stands for ("st" at the end: a saint opens a name)
_TYPES = {"st": "street", "ave": "avenue", "av": "avenue", "dr": "drive", "rd": "road",
          "blvd": "boulevard", "pl": "place", "cres": "crescent", "ln": "lane",
          "hwy": "highway", "pkwy": "parkway", "sq": "square", "ter": "terrace"}
_FULL_TYPES = frozenset(_TYPES.values()) | {"way", "court", "crescent", "mall", "row"}


def written_in_full(phrase: str) -> str | None:
    """The normalised street name with its short street type and compass letter written out
    ("W Hastings St" -> "west hastings street"); None when nothing is short."""
    words = normalize_name(phrase).split()
    if len(words) < 2:
        return None
    out = [*words]
    if out[-1] in _TYPES:
        out[-1] = _TYPES[out[-1]]
    if len(out) >= 3 and out[0] in _COMPASS and out[-1] in _FULL_TYPES:
        out[0] = _COMPASS[out[0]]
    return " ".join(out) if out != words else None
