"""A stated height as a map fact (issue 11): "a hundred-foot totem pole" is the object whose
height (or est_height) tag is about 30 m. Few objects carry one, so where the map gives none
there is no fact at all (no penalty); a building's storey count (building:levels x
`STOREY_M`) is only a weak check: it can keep the fact open, never fail it."""

from __future__ import annotations

import re

from worlds_flow.sws.model import WorldObject

STOREY_M = 3.0  # metres a storey stands, roughly
WEAK_SLACK = 0.4  # a storey count's height may miss the stated band by this share and pass
WEAK_MET = 0.75  # a storey count within the band: met, but no more than just (`facts.FACT_OK`)
WEAK_OPEN = 0.35  # a storey count outside it: left open (`facts.UNKNOWN_FACT`), never failed
_TAG = re.compile(r"\s*(\d+(?:\.\d+)?)\s*(m|metres?|meters?|ft|feet|'|)\s*$", re.IGNORECASE)


def mapped_height(o: WorldObject) -> float | None:
    """The object's height in metres from its height / est_height tag ("30", "30 m", "100 ft",
    "100'"), or None where it has none or none readable."""
    for key in ("height", "est_height"):
        m = _TAG.match(o.tags.get(key, ""))
        if m is not None:
            feet = m.group(2).lower() in ("ft", "feet", "'")
            return float(m.group(1)) * (0.3048 if feet else 1.0)
    return None


def _bounds(value: str) -> tuple[float, float] | None:
    lo, sep, hi = value.partition("..")
    try:
        return (float(lo), float(hi)) if sep else None
    except ValueError:
        return None


def height_fact(o: WorldObject, value: str) -> tuple[float, str] | None:
    """1 when the mapped height lies within the stated ``"LO..HI"`` metres, 0 when outside;
    from building:levels only `WEAK_MET` / `WEAK_OPEN`; None where the map gives neither."""
    bounds = _bounds(value)
    if bounds is None:
        return None
    lo, hi = bounds
    have = mapped_height(o)
    if have is not None:
        if lo <= have <= hi:
            return 1.0, f"height {have:.0f} m ({value} m asked)"
        return 0.0, f"height {have:.0f} m, not {value} m"
    levels = o.tags.get("building:levels", "")
    if not levels.isdigit():
        return None
    est = int(levels) * STOREY_M
    if lo * (1 - WEAK_SLACK) <= est <= hi * (1 + WEAK_SLACK):
        return WEAK_MET, f"{levels} storeys, about {est:.0f} m ({value} m asked)"
    return WEAK_OPEN, f"{levels} storeys, about {est:.0f} m ({value} m asked; storeys only)"
