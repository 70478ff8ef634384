"""Landscape items of the truth layer: swimming pools (every mapped one, plus some in house yards),
courts (on mapped pitches, plus a few in large parks) and trees (in parks, woods and grass, and
lining streets), kept clear of buildings, roads and what is already placed; every mapped tree is
drawn, its canopy shrunk to fit.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry
from shapely.strtree import STRtree

from worlds_flow.sim.footprints import HOUSE_TYPES, is_building, long_axis, rects, road_width
from worlds_flow.sim.scenegen.site import Draft, Site, choice, heading


def place_pools(site: Site, taken: STRtree, taken_geoms: list[BaseGeometry]) -> list[Draft]:
    rng = site.rng(3)
    out: list[Draft] = []
    for o in site.objects:
        if o.cls == "swimming_pool" and o.footprint.geom_type == "Polygon":
            out.append(Draft("pool", "mapped", choice(rng, {"cyan": 1.0}), o.footprint,
                              None, o.id, {"source": "map"}))
    p_pool = float(site.d["pool_prob"])
    placed: list[BaseGeometry] = []
    for o in site.objects:
        if not (is_building(o) and (o.subtype or "") in HOUSE_TYPES):
            continue
        if rng.random() >= p_pool or o.footprint.area > 600:
            continue
        ux, uy, blen, bwid = long_axis(o.footprint)
        c = o.footprint.centroid
        length, width = float(rng.uniform(7, 11)), float(rng.uniform(3.5, 5.0))
        for _ in range(4):
            ang = float(rng.uniform(0, 2 * math.pi))
            dist = max(blen, bwid) / 2 + length / 2 + float(rng.uniform(2.5, 5.0))
            cx, cy = c.x + dist * math.cos(ang), c.y + dist * math.sin(ang)
            fp = rects(np.array([cx]), np.array([cy]), np.array([length]),
                        np.array([width]), np.array([ux]), np.array([uy]))[0]
            clear = fp.buffer(1.0)
            if (len(site.blocker_tree.query(clear, predicate="intersects")) == 0
                    and len(site.road_tree.query(clear, predicate="intersects")) == 0
                    and len(taken.query(clear, predicate="intersects")) == 0
                    and not any(p.intersects(clear) for p in placed)):
                placed.append(fp)
                out.append(Draft("pool", "yard", "cyan", fp, heading(ux, uy), o.id,
                                  {"source": "scene"}))
                break
    return out


def place_courts(site: Site) -> list[Draft]:
    rng = site.rng(4)
    out: list[Draft] = []
    colours = {"tennis": {"green": 0.4, "blue": 0.35, "terracotta": 0.25},
               "basketball": {"orange": 0.4, "blue": 0.3, "green": 0.3}}
    for o in site.objects:
        if o.cls != "pitch" or o.footprint.geom_type != "Polygon" or o.footprint.area < 150:
            continue
        sport = o.subtype or "pitch"
        col = choice(rng, colours.get(sport, {"green": 0.7, "terracotta": 0.15,
                                               "blue": 0.15}))
        ux, uy, _, _ = long_axis(o.footprint)
        out.append(Draft("court", sport, col, o.footprint, heading(ux, uy), o.id,
                          {"source": "map"}))
    p = float(site.d["park_courts"])
    for o in site.objects:
        if o.cls != "park" or o.footprint.area < 3000 or rng.random() >= p:
            continue
        inner = o.footprint.buffer(-3.0)
        if inner.is_empty:
            continue
        ux, uy, _, _ = long_axis(o.footprint)
        x0, y0, x1, y1 = inner.bounds
        for _ in range(20):
            cx, cy = float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1))
            fp = rects(np.array([cx]), np.array([cy]), np.array([34.0]), np.array([17.0]),
                        np.array([ux]), np.array([uy]))[0]
            if inner.contains(fp) and len(site.blocker_tree.query(
                    fp, predicate="intersects")) == 0 and len(site.road_tree.query(
                    fp, predicate="intersects")) == 0:
                sport = "tennis" if rng.random() < 0.7 else "basketball"
                out.append(Draft("court", sport, choice(rng, colours[sport]), fp,
                                  heading(ux, uy), o.id, {"source": "scene"}))
                break
    return out


def place_trees(site: Site, taken: STRtree) -> list[Draft]:
    rng = site.rng(5)
    cx: list[float] = []
    cy: list[float] = []
    rr: list[float] = []
    on: list[str] = []
    for o in site.objects:
        if o.cls == "tree" and o.footprint.geom_type == "Point":
            cx.append(o.footprint.x)
            cy.append(o.footprint.y)
            rr.append(float(rng.uniform(2.5, 4.5)))
            on.append(o.id)
    per_ha = {"park": site.d["park_trees_per_ha"], "forest": site.d["forest_trees_per_ha"],
              "grass": site.d["grass_trees_per_ha"]}
    for o in site.objects:
        dens = per_ha.get(o.cls)
        if not dens or o.footprint.geom_type not in ("Polygon", "MultiPolygon"):
            continue
        n = int(rng.poisson(o.footprint.area / 10000.0 * dens))
        if n == 0:
            continue
        x0, y0, x1, y1 = o.footprint.bounds
        px = rng.uniform(x0, x1, 4 * n + 8)
        py = rng.uniform(y0, y1, 4 * n + 8)
        # an array, not the footprint itself: shapely.contains_xy prepares a lone geometry in
        # place, and a prepared prior footprint is then shared by the Reasoner threads (GEOS
        # builds a prepared geometry's index lazily, not thread-safe: native crashes)
        keep = shapely.contains_xy(np.array([o.footprint], dtype=object), px, py)
        px, py = px[keep][:n], py[keep][:n]
        cx += px.tolist()
        cy += py.tolist()
        rr += rng.uniform(2.0, 4.5 if o.cls != "forest" else 5.0, len(px)).tolist()
        on += [o.id] * len(px)
    p_street = float(site.d["street_trees"])
    for road in site.roads:
        if road.subtype not in ("residential", "tertiary", "secondary", "primary",
                                "living_street", "unclassified"):
            continue
        if rng.random() >= p_street or road.footprint.geom_type != "LineString":
            continue
        line = road.footprint
        spacing = float(rng.uniform(9, 14))
        s = np.arange(spacing / 2, line.length - spacing / 2, spacing)
        if len(s) == 0:
            continue
        r = float(rng.uniform(2.0, 3.5))
        a = shapely.line_interpolate_point(line, np.maximum(s - 0.5, 0))
        b = shapely.line_interpolate_point(line, s + 0.5)
        m = shapely.line_interpolate_point(line, s)
        d = shapely.get_coordinates(b) - shapely.get_coordinates(a)
        d /= np.maximum(np.hypot(d[:, 0], d[:, 1]), 1e-9)[:, None]
        mc = shapely.get_coordinates(m)
        off = road_width(road.subtype) / 2 + 1.0 + r
        for side in (1, -1):
            cx += (mc[:, 0] - d[:, 1] * off * side).tolist()
            cy += (mc[:, 1] + d[:, 0] * off * side).tolist()
            rr += [r] * len(s)
            on += [road.id] * len(s)
    if not cx:
        return []
    mapped = np.array([site.prior.get(i) is not None and site.prior.get(i).cls == "tree"
                       for i in on])
    centres = shapely.points(np.column_stack([cx, cy]))
    radii = np.array(rr)
    radii[mapped] = _mapped_canopy_radii(site, taken, centres[mapped], radii[mapped])
    canopies = shapely.buffer(centres, radii, quad_segs=4)
    # A mapped tree is ground truth: always rendered (its canopy shrunk above); generated trees
    # stay clear of buildings, water, lots, pools, carriageways and what is placed.
    bad = np.zeros(len(canopies), dtype=bool)
    for index in (site.blocker_tree, site.road_tree, taken):
        qi, _ = index.query(canopies, predicate="intersects")
        bad[qi[~mapped[qi]]] = True
    # thin overlapping canopies (keep the first)
    ok = np.flatnonzero(~bad)
    kept: list[int] = []
    tree = STRtree(canopies[ok])
    pairs = tree.query(canopies[ok], predicate="intersects")
    drop = set()
    for a_i, b_i in zip(*pairs, strict=True):
        if a_i < b_i and a_i not in drop and not mapped[ok[b_i]]:
            inter = canopies[ok[a_i]].intersection(canopies[ok[b_i]]).area
            if inter > 0.25 * min(canopies[ok[a_i]].area, canopies[ok[b_i]].area):
                drop.add(int(b_i))
    kept = [int(ok[i]) for i in range(len(ok)) if i not in drop]
    return [Draft("tree", "deciduous", "dark green", canopies[k], None, on[k],
                   {"radius_m": f"{radii[k]:.2f}"}) for k in kept]


MIN_MAPPED_CANOPY_M = 1.0
"""The smallest canopy radius of a mapped tree: one closer than this to a roof or a neighbour
overlaps it, as real crowns overhang eaves and each other."""


def _mapped_canopy_radii(site: Site, taken: STRtree, centres: np.ndarray,
                         radii: np.ndarray) -> np.ndarray:
    """The canopy radius of each mapped tree: its drawn one, shrunk to the clearance from the
    nearest building, water, lot, pool or placed item and to half the gap to the nearest other
    mapped tree (so a row of street trees stays a row of crowns), never under
    `MIN_MAPPED_CANOPY_M`. The generator used to drop a tree whose crown touched any of them, so
    a mapped target by a church was never seen (porto-unseen-v1 012)."""
    out = radii.copy()
    if not len(centres):
        return out
    for index, halve in ((site.blocker_tree, False), (taken, False), (STRtree(centres), True)):
        if not len(index.geometries):
            continue
        if halve:
            qi, qj = index.query(centres, predicate="dwithin", distance=2 * float(radii.max()))
            keep = qi != qj
            qi, qj = qi[keep], qj[keep]
        else:
            qi, qj = index.query(shapely.buffer(centres, radii, quad_segs=4),
                                 predicate="intersects")
        if not len(qi):
            continue
        # to the outline: a tree inside a lot or a courtyard's outline keeps its room to the edge
        edge = index.geometries[qj] if halve else shapely.boundary(index.geometries[qj])
        gap = shapely.distance(centres[qi], edge) / (2.0 if halve else 1.0)
        np.minimum.at(out, qi, gap)
    return np.maximum(out, MIN_MAPPED_CANOPY_M)
