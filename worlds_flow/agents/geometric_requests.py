"""The predicate tag of a geometric request (paper §III-B): what a Reasoner asks of the
graph, in words the deterministic checks (`geometry.check_relation`) read.

A geometric request carries its predicate in a machine-readable tag at the end of its question,
e.g. ``"Is the building adjacent to Priory Road? [geo:adjacent osm:way/7]"`` or
``"... [geo:within=50 osm:way/7]"``; `geo_tag` writes it, `parse_geo` reads it, so both backends
(rules and an LLM whose structured reply names the relation and anchor ids) produce the same thing.
"""

from __future__ import annotations

import re
from collections.abc import Sequence

DIRS = {
    "north": 0.0,
    "northeast": 45.0,
    "east": 90.0,
    "southeast": 135.0,
    "south": 180.0,
    "southwest": 225.0,
    "west": 270.0,
    "northwest": 315.0,
}
GEOMETRIC_RELATIONS = (
    "adjacent",
    "next_to",
    "inside",
    "on_top_of",
    "in_parking_of",
    "contains",
    "overlaps",
    "within",
    "near",
    "along",
    "between",
    "across_from",
    "at_end_of",
    "at_corner_of",
    *(f"{d}_of" for d in DIRS),
    *(f"{k}_of" for k in ("largest", "smallest", "tallest", "lowest", "longest", "shortest",
                          "widest", "narrowest")),
    "closest_to",
    "farthest_from",
    "levels",
    "area",
)
_TAG_RE = re.compile(r"\[geo:([a-z_]+)(?:=([0-9.]+))?((?:\s+[^\s\]]+)*)\]\s*$")


def geo_tag(relation: str, anchor_ids: Sequence[str], param: float | None = None) -> str:
    """The machine-readable predicate tag appended to a geometric request's question."""
    if relation not in GEOMETRIC_RELATIONS:
        raise ValueError(f"no geometric check for relation {relation!r}")
    p = "" if param is None else f"={param:g}"
    return f"[geo:{relation}{p}{''.join(' ' + i for i in anchor_ids)}]"


def parse_geo(question: str) -> tuple[str, tuple[str, ...], float | None] | None:
    """(relation, anchor ids, parameter) from a question's tag, or None if it has none. An
    area's parameter is its bounds (`area_asked`), no number."""
    m = _TAG_RE.search(question)
    if m is None or m.group(1) not in GEOMETRIC_RELATIONS:
        return None
    param = None if m.group(2) is None or m.group(1) == "area" else float(m.group(2))
    return m.group(1), tuple(m.group(3).split()), param


def area_tag(bounds: str) -> str:
    """The tag of a stated area ("140..260", "3000..", "..400": m², either end open), a map fact
    of the object's own like its storeys."""
    return f"[geo:area={bounds}]"


def area_asked(question: str) -> tuple[float | None, float | None] | None:
    """The (low, high) bounds of an area tag, None when the question carries none."""
    m = _TAG_RE.search(question)
    if m is None or m.group(1) != "area" or m.group(2) is None or ".." not in m.group(2):
        return None
    lo, hi = m.group(2).split("..", 1)
    try:
        return (float(lo) if lo else None), (float(hi) if hi else None)
    except ValueError:
        return None


def has_geometric_check(relation: str | None) -> bool:
    return relation in GEOMETRIC_RELATIONS


def is_direction(relation: str | None) -> bool:
    """A compass relation ("west of X", "northeast of X")."""
    return relation is not None and relation.endswith("_of") and relation[:-3] in DIRS
