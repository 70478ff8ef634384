"""View placement (paper §III-C, "Tour synthesis"; SPL): slide each stop of an ordered tour to where
the route through it is shortest while it still covers what it covers; a view only the map's
questions need is taken at the altitude flown when that is above its own.

A view's targets (`views`, rule 3) fix only a box of centres: at altitude a, the footprint shrunk
by the margin has half-side a - margin, so the centre may lie anywhere within that distance of
every covered target's far edges. The cover picks the lowest view centred on its targets; a view
over a representative point (rule 4) or one higher than its targets need may move metres to tens
of metres inside that box. Placement moves it toward the route: start → stops in order → goal
(the commitment leg's expected end, when the caller knows it; else the route ends at the last
stop). Per stop, with its neighbours fixed, the centre minimising |v - prev| + |next - v| is any
point of the segment prev–next inside the box (the one nearest the current centre), else a point
on the box's boundary (each edge is a convex 1-D problem: golden-section search). Two forward
sweeps. Distances are planar, as SPL measures them.

Altitude: a view only for questions the map answers (rule 4: the object need only be seen) has
no use for pixels, yet the cover takes the lowest view that holds its point, often below the
altitude the vehicle flies at (alt_min 10 m; CityNav starts at 50 m): descending to it and
climbing back costs vertical actions, and its small footprint leaves the centre little room.
Between the altitudes it is flown from and to (the commitment leg keeps the altitude reached),
the vertical actions do not change with the stop's altitude and its box only grows, so such a
stop takes the highest of them, within [its cover altitude, its cap] (alt_max and every kept
target's resolvability bound, rule 3). Above them a metre of climb costs half a CityNav action
and buys at most 2 m of planar route (the box grows a metre each side), less than the 2.5 m
forward a half action is worth, so no stop climbs above them; none is lowered below the cover's
altitude. A view that serves a visual question stays at the cover's altitude: the Examiner
reads its image, and what perception measures changes with the view (the low-ceiling demo's SUV
was found from a 15.9 m tile and missed from the same tile raised to 20 m). A moved or raised
view never loses a target. The budget trim (nodes/tour.py) still judges the placed pass.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence
from dataclasses import dataclass

import numpy as np
from shapely.geometry import LineString, Point, box
from shapely.ops import nearest_points

from worlds_flow.planning.contract import Contract
from worlds_flow.planning.views import EPS, Targets
from worlds_flow.records import Stop

Box = tuple[float, float, float, float]  # minx miny maxx maxy of the allowed centres
SWEEPS = 2
_GOLDEN_STEPS = 40
_INSET_M = 1e-3
ROUND_M = 5e-3


def centre_box(x: float, y: float, alt: float, bounds: np.ndarray, contract: Contract) -> Box:
    """Centres at which a view of altitude ``alt`` still holds every target bbox in ``bounds``
    (rows minx miny maxx maxy) ``margin`` inside its footprint; always holds (x, y) itself."""
    if len(bounds) == 0:
        return (x, y, x, y)
    half = contract.observation.footprint_width(alt) / 2.0 - contract.coverage.margin_m
    lo_x = float(bounds[:, 2].max()) - half
    hi_x = float(bounds[:, 0].min()) + half
    lo_y = float(bounds[:, 3].max()) - half
    hi_y = float(bounds[:, 1].min()) + half
    # Rounding can leave the current centre a hair outside: never exclude it.
    return (min(lo_x, x), min(lo_y, y), max(hi_x, x), max(hi_y, y))


def _covered(
    x: float, y: float, alt: float, targets: Targets, owners: set[str], contract: Contract
) -> np.ndarray:
    """Mask of the targets of ``owners`` that the view at (x, y, alt) covers (rule 3)."""
    if len(targets) == 0:
        return np.zeros(0, dtype=bool)
    b = targets.bounds
    # Views are recorded to the mm: a target the cover placed exactly at the margin may sit a
    # fraction of a mm outside the recorded view, and still is this view's.
    half = contract.observation.footprint_width(alt) / 2.0 - contract.coverage.margin_m + ROUND_M
    mine = np.array([o in owners for o in targets.owner], dtype=bool)
    inside = (
        (b[:, 0] >= x - half)
        & (b[:, 1] >= y - half)
        & (b[:, 2] <= x + half)
        & (b[:, 3] <= y + half)
        & (alt <= targets.alt_res + ROUND_M)
    )
    return mine & inside


@dataclass(frozen=True)
class Slack:
    """What one stop keeps in view wherever it moves: the bboxes of the targets it covers for the
    objects it serves, from its recorded centre and altitude (the lowest it may take) up to
    ``cap``, the highest altitude at which all of them stay resolvable (rule 3)."""

    x: float
    y: float
    alt: float
    bounds: np.ndarray
    cap: float

    def box(self, alt: float, contract: Contract) -> Box:
        return centre_box(self.x, self.y, alt, self.bounds, contract)


def _shrunk(bx: Box, cur: tuple[float, float]) -> Box:
    minx, miny, maxx, maxy = bx
    if maxx - minx > 2 * _INSET_M:
        minx, maxx = minx + _INSET_M, maxx - _INSET_M
    else:
        minx = maxx = cur[0]
    if maxy - miny > 2 * _INSET_M:
        miny, maxy = miny + _INSET_M, maxy - _INSET_M
    else:
        miny = maxy = cur[1]
    return (minx, miny, maxx, maxy)


def _best_in_box(
    p: tuple[float, float], q: tuple[float, float], bx: Box, cur: tuple[float, float]
) -> tuple[float, float]:
    """argmin over the box of |v - p| + |q - v| (ties: nearest the current centre)."""
    # 1 mm inside the box, so the mm rounding of the recorded view cannot push a target out.
    minx, miny, maxx, maxy = _shrunk(bx, cur)
    if maxx - minx <= EPS and maxy - miny <= EPS:
        return cur
    region = box(minx, miny, maxx, maxy) if (maxx > minx and maxy > miny) else LineString(
        [(minx, miny), (maxx, maxy)]
    )
    seg = LineString([p, q]) if math.dist(p, q) > EPS else Point(p)
    hit = seg.intersection(region)
    if not hit.is_empty:
        v = nearest_points(hit, Point(cur))[0]
        return (float(v.x), float(v.y))

    def cost(v: tuple[float, float]) -> float:
        return math.dist(v, p) + math.dist(q, v)

    corners = [(minx, miny), (maxx, miny), (maxx, maxy), (minx, maxy)]
    best, best_cost = cur, cost(cur)
    for a, b in zip(corners, corners[1:] + corners[:1], strict=True):
        lo, hi = 0.0, 1.0
        for _ in range(_GOLDEN_STEPS):
            m1, m2 = lo + (hi - lo) * 0.382, lo + (hi - lo) * 0.618
            c1 = cost((a[0] + m1 * (b[0] - a[0]), a[1] + m1 * (b[1] - a[1])))
            c2 = cost((a[0] + m2 * (b[0] - a[0]), a[1] + m2 * (b[1] - a[1])))
            if c1 <= c2:
                hi = m2
            else:
                lo = m1
        t = (lo + hi) / 2.0
        v = (a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]))
        if cost(v) < best_cost - 1e-9:
            best, best_cost = v, cost(v)
    return best


def _flown_alt(slack: Slack, flown: Sequence[float]) -> float:
    """The stop's altitude given the altitudes it is flown from and to (module docstring): the
    highest of them, within [its cover altitude, its cap]."""
    return max(slack.alt, min(max(flown), slack.cap))


def place_stops(
    stops: Sequence[Stop],
    slack: Sequence[Slack],
    start: tuple[float, float, float],
    goal: tuple[float, float] | None,
    contract: Contract,
) -> tuple[Stop, ...]:
    """The stops, in their order, each raised within its slack toward the altitude flown and
    moved inside its box to shorten the planar route start → stops → goal (module docstring).
    Coordinates are rounded to mm like the plan's; a raised altitude is floored to the mm, so it
    never passes its cap."""
    xy = [(s.view.x, s.view.y) for s in stops]
    alt = [s.view.alt for s in stops]
    home = (start[0], start[1])
    for _ in range(SWEEPS):
        for i in range(len(xy)):
            prev = home if i == 0 else xy[i - 1]
            nxt = xy[i + 1] if i + 1 < len(xy) else (goal if goal is not None else prev)
            flown = [start[2] if i == 0 else alt[i - 1]]
            if i + 1 < len(alt):  # the commitment leg keeps the altitude reached
                flown.append(alt[i + 1])
            a = _flown_alt(slack[i], flown)
            alt[i] = max(slack[i].alt, math.floor(a * 1000.0) / 1000.0)
            xy[i] = _best_in_box(prev, nxt, slack[i].box(alt[i], contract), xy[i])
    out = []
    for s, (x, y), a in zip(stops, xy, alt, strict=True):
        view = s.view.model_copy(
            update={"x": round(float(x), 3), "y": round(float(y), 3), "alt": float(a)}
        )
        out.append(s.model_copy(update={"view": view}))
    return tuple(out)


def stop_slack(
    stops: Sequence[Stop],
    targets: Targets,
    request_object: dict[str, str],
    contract: Contract,
    seen: Collection[str] = (),
) -> list[Slack]:
    """Each stop's slack: it keeps every target of the objects it serves that it covers where it
    stands now. Only a stop whose objects all need just to be seen (``seen``, rule 4) may rise:
    a visual question is answered from the image, and what the eye finds changes with the view."""
    out = []
    for s in stops:
        owners = {request_object[r] for r in s.request_ids if r in request_object}
        v = s.view
        mask = _covered(v.x, v.y, v.alt, targets, owners, contract)
        cap = v.alt
        if mask.any() and owners <= set(seen):
            cap = min(contract.observation.alt_max_m, float(targets.alt_res[mask].min()))
        out.append(Slack(v.x, v.y, v.alt, targets.bounds[mask], max(v.alt, cap)))
    return out
