"""The policy's own estimate of CityNav actions (5 m forward, 30° turns, 2 m up/down; see
`worlds_flow.eval.executor`), so the tour and the Judge leave enough of the contract's action budget
for the commitment leg. An estimate, deliberately a little pessimistic; the evaluator still replays
the recorded stops faithfully and never informs the policy."""

from __future__ import annotations

import math
from collections.abc import Callable, Sequence

from worlds_flow.planning.contract import Motion
from worlds_flow.records import Stop

Point3 = tuple[float, float, float]


def leg_actions(a: Point3, b: Point3, yaw: float, motion: Motion) -> tuple[int, float]:
    """Actions of one leg from ``a`` (heading ``yaw`` rad) to ``b``, and the heading after it:
    turns to the bearing, forward steps (plus one correction turn per leg), vertical steps."""
    dx, dy, dz = b[0] - a[0], b[1] - a[1], b[2] - a[2]
    d = math.hypot(dx, dy)
    n = math.ceil(abs(dz) / motion.vertical_m - 1e-9)
    if d <= motion.forward_m / 2.0:
        return n, yaw
    bearing = math.atan2(dy, dx)
    err = abs((bearing - yaw + math.pi) % (2 * math.pi) - math.pi)
    turns = round(math.degrees(err) / motion.turn_deg) + 1
    # Two bracketing lattice headings fly up to 1/cos(15°) ≈ 1.035 of the straight distance.
    return n + turns + math.ceil(1.035 * d / motion.forward_m), bearing


def path_actions(start: Point3, yaw: float, points: Sequence[Point3], motion: Motion) -> int:
    """Estimated actions to visit ``points`` in order from ``start``."""
    total, p = 0, start
    for q in points:
        n, yaw = leg_actions(p, q, yaw, motion)
        total, p = total + n, q
    return total


def stop_point(s: Stop) -> Point3:
    return (s.view.x, s.view.y, s.view.alt)


def fit_stops(
    stops: Sequence[Stop],
    start: Point3,
    yaw: float,
    goal: tuple[float, float] | None,
    motion: Motion,
    allowance: int,
    value: Callable[[Stop], float],
) -> tuple[list[Stop], list[Stop]]:
    """Drop the lowest-value stops (ties: the later one) until the stops in order plus the leg to
    ``goal`` (planar: the commitment leg keeps the altitude reached) fit ``allowance`` actions.
    Returns (kept in order, dropped)."""
    kept, dropped = list(stops), []

    def cost(ss: Sequence[Stop]) -> int:
        pts = [stop_point(s) for s in ss]
        if goal is not None:
            pts.append((goal[0], goal[1], pts[-1][2] if pts else start[2]))
        return path_actions(start, yaw, pts, motion)

    while kept and cost(kept) > allowance:
        worst = min(range(len(kept)), key=lambda i: (value(kept[i]), -i))
        dropped.append(kept.pop(worst))
    return kept, dropped
