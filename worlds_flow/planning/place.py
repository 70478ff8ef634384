"""View placement (paper §III-C, "Tour synthesis"; SPL): slide each stop of an ordered tour, at its
altitude, to where the route through it is shortest while it still covers what it covers.

A view's targets (`views`, rule 3) fix only a box of centres: at altitude a, the footprint shrunk
by the margin has half-side a - margin, so the centre may lie anywhere within that distance of
every covered target's far edges. The cover picks the lowest view centred on its targets; a view
over a representative point (rule 4) or one higher than its targets need may move metres to tens
of metres inside that box. Placement moves it toward the route: start → stops in order → goal
(the commitment leg's expected end, when the caller knows it; else the route ends at the last
stop). Per stop, with its neighbours fixed, the centre minimising |v - prev| + |next - v| is any
point of the segment prev–next inside the box (the one nearest the current centre), else a point
on the box's boundary (each edge is a convex 1-D problem: golden-section search). Two forward
sweeps. Distances are planar, as SPL measures them; altitudes do not change, so neither does
what a view resolves, and a moved view never loses a target.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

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


def covered_bounds(
    x: float, y: float, alt: float, targets: Targets, owners: set[str], contract: Contract
) -> np.ndarray:
    """Bboxes of the targets of ``owners`` that the view at (x, y, alt) covers (rule 3)."""
    if len(targets) == 0:
        return np.zeros((0, 4))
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
    return b[mine & inside]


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


def place_stops(
    stops: Sequence[Stop],
    boxes: Sequence[Box],
    start: tuple[float, float],
    goal: tuple[float, float] | None = None,
) -> tuple[Stop, ...]:
    """The stops, in their order, each moved inside its box to shorten the planar route
    start → stops → goal (module docstring). Coordinates are rounded to mm like the plan's."""
    xy = [(s.view.x, s.view.y) for s in stops]
    for _ in range(SWEEPS):
        for i in range(len(xy)):
            prev = start if i == 0 else xy[i - 1]
            nxt = xy[i + 1] if i + 1 < len(xy) else (goal if goal is not None else prev)
            xy[i] = _best_in_box(prev, nxt, boxes[i], xy[i])
    out = []
    for s, (x, y) in zip(stops, xy, strict=True):
        view = s.view.model_copy(update={"x": round(float(x), 3), "y": round(float(y), 3)})
        out.append(s.model_copy(update={"view": view}))
    return tuple(out)


def stop_boxes(
    stops: Sequence[Stop],
    targets: Targets,
    request_object: dict[str, str],
    contract: Contract,
) -> list[Box]:
    """Each stop's box of allowed centres: it keeps every target of the objects it serves that
    it covers where it stands now."""
    out = []
    for s in stops:
        owners = {request_object[r] for r in s.request_ids if r in request_object}
        v = s.view
        b = covered_bounds(v.x, v.y, v.alt, targets, owners, contract)
        out.append(centre_box(v.x, v.y, v.alt, b, contract))
    return out

