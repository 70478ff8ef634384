"""`generate_scene(prior, seed)`: the seeded truth layer over a real OSM prior. It composes the
generators in a fixed order (lot and kerb vehicles, courts, pools clear of those, trees clear of
all of them, roofs, surfaces), each on its own seeded stream, and numbers the drafts into
SceneItems, so a seed always gives the same scene (what `sim.setup_cache` relies on).
"""

from __future__ import annotations

from types import MappingProxyType

import numpy as np
import shapely
from shapely.strtree import STRtree

from worlds_flow.sim.scene import Scene, SceneItem
from worlds_flow.sim.scenegen.landscape import place_courts, place_pools, place_trees
from worlds_flow.sim.scenegen.site import DEFAULT_DENSITY, Site
from worlds_flow.sim.scenegen.surfaces import roofs, surfaces
from worlds_flow.sim.scenegen.vehicles import drop_overlaps, parking_vehicles, street_vehicles
from worlds_flow.sim.window import Box
from worlds_flow.sws.prior import PriorLayer


def generate_scene(prior: PriorLayer, seed: int, *, window: Box | None = None,
                   **density: float) -> Scene:
    """The seeded truth layer over ``prior`` (see the module doc). Deterministic for a seed (and
    window: only the map objects meeting that local-frame box are furnished, `sim.window`).

    Density knobs (`DEFAULT_DENSITY`): parking_occupancy, street_parking, pool_prob,
    park_trees_per_ha, forest_trees_per_ha, grass_trees_per_ha, street_trees, park_courts."""
    unknown = set(density) - set(DEFAULT_DENSITY)
    if unknown:
        from worlds_flow.errors import ConfigError

        raise ConfigError(f"unknown scene density knob(s) {sorted(unknown)}",
                          where="generate_scene(**density)",
                          fix=f"use some of {sorted(DEFAULT_DENSITY)}")
    site = Site(prior, int(seed), density, window)
    lot_vehicles, markings = parking_vehicles(site)
    vehicles = drop_overlaps(lot_vehicles + street_vehicles(site))
    courts = place_courts(site)
    taken_geoms = [d.footprint for d in vehicles + courts]
    taken = STRtree(taken_geoms)
    pools = place_pools(site, taken, taken_geoms)
    taken_geoms += [d.footprint for d in pools]
    trees = place_trees(site, STRtree(taken_geoms))
    groups = (("vehicle", vehicles), ("pool", pools), ("tree", trees), ("court", courts))
    if window is not None:  # a long street meeting the window is lined beyond it: cut those off
        box = shapely.box(*window)
        groups = tuple((kind, [d for d, k in zip(drafts, shapely.intersects(
            np.array([d.footprint for d in drafts], dtype=object), box), strict=True) if k])
            for kind, drafts in groups)
    numbered = [(f"scene:{kind}/{n}", d) for kind, drafts in groups
                for n, d in enumerate(drafts, start=1)]
    # One vectorised call: per item, set_precision was a third of a city's generation time.
    footprints = _round_geoms(np.array([d.footprint for _, d in numbered], dtype=object))
    items = [SceneItem(sid, d.kind, d.subtype, d.colour, fp,
                       None if d.heading is None else round(d.heading, 2), d.on,
                       MappingProxyType(dict(d.attrs)))
             for (sid, d), fp in zip(numbered, footprints, strict=True)]
    return Scene(seed=int(seed), map_hash=prior.content_hash, map_source=prior.source,
                 items=tuple(items), roofs=MappingProxyType(roofs(site)),
                 surfaces=MappingProxyType(surfaces(site)), markings=MappingProxyType(markings),
                 density=MappingProxyType({**DEFAULT_DENSITY, **density}),
                 window=window)


def _round_geoms(g: np.ndarray) -> np.ndarray:
    """Footprints on a 1 mm grid (empty ones kept as they are)."""
    if not len(g):
        return g
    out = g.copy()
    full = ~shapely.is_empty(g)
    out[full] = shapely.set_precision(g[full], 0.001)
    return out
