"""The site every scene generator works on: the prior with its roads' carriageways and the
footprints nothing may be placed on, the seeded random streams, the density knobs, and the drafts
generators return before `generate.generate_scene` numbers them into SceneItems.
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.strtree import STRtree

from worlds_flow.sim.footprints import is_building, road_width
from worlds_flow.sws.prior import PriorLayer

DEFAULT_DENSITY: dict[str, float] = {
    "parking_occupancy": 0.55,  # share of stalls with a vehicle
    "street_parking": 1.0,  # multiplier on KERB_PARKING occupancy
    "pool_prob": 0.2,  # per house
    "park_trees_per_ha": 40.0,
    "forest_trees_per_ha": 120.0,
    "grass_trees_per_ha": 8.0,
    "street_trees": 0.35,  # share of streets lined with trees
    "park_courts": 0.15,  # per park larger than 3000 m2
}


def choice(rng: np.random.Generator, weights: Mapping[str, float]) -> str:
    """One key of ``weights``, drawn with probability proportional to its weight."""
    keys = list(weights)
    p = np.array([weights[k] for k in keys], dtype=float)
    return keys[int(rng.choice(len(keys), p=p / p.sum()))]


def heading(ux: float, uy: float) -> float:
    """The compass heading (degrees, 0 = north, clockwise) of the direction (ux, uy)."""
    return math.degrees(math.atan2(ux, uy)) % 360.0


@dataclass
class Draft:
    """An item before `generate_scene` numbers it (ids depend on the final, overlap-free order)."""

    kind: str
    subtype: str | None
    colour: str | None
    footprint: Polygon
    heading: float | None = None
    on: str | None = None
    attrs: dict[str, str] = field(default_factory=dict)


class Site:
    """What every generator reads: the prior and the objects to furnish (the scene window's), the
    seed, the density knobs, the roads' carriageways and the footprints nothing may be placed on
    (each in an STRtree)."""

    def __init__(self, prior: PriorLayer, seed: int, density: Mapping[str, float],
                 window: tuple[float, float, float, float] | None = None) -> None:
        self.prior = prior
        self.seed = seed
        self.d = {**DEFAULT_DENSITY, **density}
        # The map objects the generators furnish, in map order: all of them, or those meeting the
        # scene window (`sim.window`).
        self.objects = prior.objects if window is None else tuple(
            prior.query_geometry(shapely.box(*window)))
        objs = self.objects
        self.roads = [o for o in objs if o.cls == "road" and o.footprint.geom_type
                      in ("LineString", "MultiLineString")]
        widths = np.array([road_width(o.subtype) for o in self.roads])
        road_polys = shapely.buffer(np.array([o.footprint for o in self.roads], dtype=object),
                                    widths / 2.0, cap_style="flat") if self.roads else np.array([])
        self.road_polys = list(road_polys)
        self.road_tree = STRtree(self.road_polys)
        area_cls = ("building", "water", "parking", "swimming_pool")
        self.blockers = [o for o in objs if o.footprint.geom_type in ("Polygon", "MultiPolygon")
                         and (o.cls in area_cls or is_building(o))]
        self.blocker_tree = STRtree([o.footprint for o in self.blockers])

    def rng(self, stream: int) -> np.random.Generator:
        """The seeded stream of one generator (each its own, so one change does not shift the
        others)."""
        return np.random.default_rng([self.seed, stream])
