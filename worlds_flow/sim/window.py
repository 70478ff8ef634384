"""The scene window of a mission: the square around its start that the drone can reach and see
within its action budget.

On a city-sized map (vancouver: 18 x 14 km, ~464 k scene items) the truth layer of the whole map
costs minutes and gigabytes per scene seed, yet a drone with a 200-action budget (5 m per forward
step: at most 1 km of flight) can only ever observe a few km² of it. Generating the scene (and
rasterising the renderer's primitives) over this window instead is exact for the mission: nothing
outside it can enter a view.
"""

from __future__ import annotations

import math

from worlds_flow.planning.contract import Contract

Box = tuple[float, float, float, float]
# Beyond the farthest view footprint: room for the generator's local interactions (vehicles clear
# of each other, trees clear of vehicles and pools) to play out as they would on the whole map.
EDGE_M = 50.0
SNAP_M = 50.0  # the box is snapped outward, so nearby starts share cache entries


def reach_half_m(contract: Contract) -> float | None:
    """Half the side of the window: the farthest flight under the budget (every action a forward
    step) plus the half-diagonal of the widest view footprint (at the ceiling) and an edge margin;
    None when the budget is unbounded."""
    if contract.action_budget is None:
        return None
    ob = contract.observation
    sight = ob.footprint_width(ob.alt_max_m) * math.sqrt(0.5)
    return contract.action_budget * contract.motion.forward_m + sight + EDGE_M


def reach_window(start_xy: tuple[float, float], contract: Contract, extent: Box) -> Box | None:
    """The scene window (local frame, snapped outward to SNAP_M) of a mission starting at
    ``start_xy``, or None when it would cover the map's ``extent`` anyway (the whole-map scene, the
    same cache entry as `scene_extent: map`) or the budget is unbounded."""
    half = reach_half_m(contract)
    if half is None:
        return None
    x, y = start_xy
    box = (math.floor((x - half) / SNAP_M) * SNAP_M, math.floor((y - half) / SNAP_M) * SNAP_M,
           math.ceil((x + half) / SNAP_M) * SNAP_M, math.ceil((y + half) / SNAP_M) * SNAP_M)
    if box[0] <= extent[0] and box[1] <= extent[1] and box[2] >= extent[2] and box[3] >= extent[3]:
        return None
    return box
