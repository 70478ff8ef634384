"""`generate_scene(prior, seed)`: the seeded truth layer over a real OSM prior. It composes the
generators in a fixed order (lot and kerb vehicles, courts, pools clear of those, trees clear of
all of them, roofs, surfaces), each on its own seeded stream, and numbers the drafts into
SceneItems, so a seed always gives the same scene (what `sim.setup_cache` relies on).
"""

from __future__ import annotations

from types import MappingProxyType

import shapely
from shapely.geometry.base import BaseGeometry
from shapely.strtree import STRtree

from worlds_flow.sim.scene import Scene, SceneItem
from worlds_flow.sim.scenegen.landscape import place_courts, place_pools, place_trees
from worlds_flow.sim.scenegen.site import DEFAULT_DENSITY, Site
from worlds_flow.sim.scenegen.surfaces import roofs, surfaces
from worlds_flow.sim.scenegen.vehicles import drop_overlaps, parking_vehicles, street_vehicles
from worlds_flow.sws.prior import PriorLayer


def generate_scene(prior: PriorLayer, seed: int, **density: float) -> Scene:
    """The seeded truth layer over ``prior`` (see the module doc). Deterministic for a seed.

    Density knobs (`DEFAULT_DENSITY`): parking_occupancy, street_parking, pool_prob,
    park_trees_per_ha, forest_trees_per_ha, grass_trees_per_ha, street_trees, park_courts."""
    unknown = set(density) - set(DEFAULT_DENSITY)
    if unknown:
        from worlds_flow.errors import ConfigError

        raise ConfigError(f"unknown scene density knob(s) {sorted(unknown)}",
                          where="generate_scene(**density)",
                          fix=f"use some of {sorted(DEFAULT_DENSITY)}")
    site = Site(prior, int(seed), density)
    lot_vehicles, markings = parking_vehicles(site)
    vehicles = drop_overlaps(lot_vehicles + street_vehicles(site))
    courts = place_courts(site)
    taken_geoms = [d.footprint for d in vehicles + courts]
    taken = STRtree(taken_geoms)
    pools = place_pools(site, taken, taken_geoms)
    taken_geoms += [d.footprint for d in pools]
    trees = place_trees(site, STRtree(taken_geoms))
    items: list[SceneItem] = []
    for kind, drafts in (("vehicle", vehicles), ("pool", pools), ("tree", trees),
                         ("court", courts)):
        for n, d in enumerate(drafts, start=1):
            items.append(SceneItem(f"scene:{kind}/{n}", d.kind, d.subtype, d.colour,
                                   _round_geom(d.footprint),
                                   None if d.heading is None else round(d.heading, 2), d.on,
                                   MappingProxyType(dict(d.attrs))))
    return Scene(seed=int(seed), map_hash=prior.content_hash, map_source=prior.source,
                 items=tuple(items), roofs=MappingProxyType(roofs(site)),
                 surfaces=MappingProxyType(surfaces(site)), markings=MappingProxyType(markings),
                 density=MappingProxyType({**DEFAULT_DENSITY, **density}))


def _round_geom(g: BaseGeometry) -> BaseGeometry:
    return shapely.set_precision(g, 0.001) if not g.is_empty else g
