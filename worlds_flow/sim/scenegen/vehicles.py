"""Vehicles of the truth layer: parked in the stall rows of parking lots (whose stall lines are the
lot's markings) and along the kerbs of streets, none on another road's carriageway, a building,
water or a lot, and no two overlapping (`drop_overlaps`).
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry
from shapely.strtree import STRtree

from worlds_flow.sim.footprints import long_axis, rects, road_width
from worlds_flow.sim.scenegen.site import Draft, Site, choice, heading

# Vehicle body sizes (length, width ranges in metres). The ranges do not overlap in length + 2 x
# width, so a vehicle's type is visible from above, as it is in real imagery.
VEHICLE_SIZES: dict[str, tuple[tuple[float, float], tuple[float, float]]] = {
    "car": ((3.9, 4.5), (1.70, 1.80)),
    "suv": ((4.75, 5.0), (1.92, 2.02)),
    "van": ((5.4, 5.9), (2.1, 2.2)),
    "truck": ((7.0, 9.2), (2.4, 2.5)),
    "bus": ((10.8, 12.3), (2.5, 2.55)),
}
VEHICLE_COLOURS: dict[str, float] = {
    "white": 0.2, "black": 0.14, "silver": 0.14, "gray": 0.12, "red": 0.1, "blue": 0.08,
    "dark red": 0.03, "dark blue": 0.04, "green": 0.03, "yellow": 0.03, "orange": 0.02,
    "beige": 0.03, "brown": 0.04,
}
BUS_COLOURS: dict[str, float] = {"red": 0.6, "white": 0.2, "yellow": 0.1, "blue": 0.1}
KERB_PARKING = {"residential": 0.45, "unclassified": 0.4, "living_street": 0.4, "tertiary": 0.3,
                "secondary": 0.2, "primary": 0.12, "service": 0.15}


def _vehicle_type(rng: np.random.Generator, big: bool) -> str:
    w = {"car": 0.52, "suv": 0.28, "van": 0.13}
    if big:
        w.update({"truck": 0.05, "bus": 0.04})
    return choice(rng, w)


def _size(rng: np.random.Generator, vtype: str) -> tuple[float, float]:
    (l0, l1), (w0, w1) = VEHICLE_SIZES[vtype]
    return float(rng.uniform(l0, l1)), float(rng.uniform(w0, w1))


def parking_vehicles(site: Site) -> tuple[list[Draft], dict[str, BaseGeometry]]:
    rng = site.rng(1)
    out: list[Draft] = []
    markings: dict[str, BaseGeometry] = {}
    occ = float(site.d["parking_occupancy"])
    for lot in site.objects:
        if lot.cls != "parking" or lot.subtype in ("underground",):
            continue
        poly = lot.footprint
        if poly.geom_type not in ("Polygon", "MultiPolygon") or poly.area < 40:
            continue
        ux, uy, _, _ = long_axis(poly)
        vx, vy = -uy, ux
        c = poly.centroid
        pts = np.asarray(shapely.get_coordinates(poly)) - [c.x, c.y]
        u = pts @ [ux, uy]
        v = pts @ [vx, vy]
        stall_w, stall_d, aisle = 2.9, 6.0, 6.5
        us = np.arange(u.min() + 0.6 + stall_w / 2, u.max() - stall_w / 2, stall_w)
        rows: list[tuple[float, int]] = []  # (v centre, facing +1/-1)
        vv = v.min() + 0.5
        while vv + stall_d <= v.max():
            rows.append((vv + stall_d / 2, -1))
            if vv + 2 * stall_d <= v.max():
                rows.append((vv + 1.5 * stall_d, 1))
            vv += 2 * stall_d + aisle
        if not rows or len(us) == 0:
            continue
        uu, vc = np.meshgrid(us, [r[0] for r in rows])
        facing = np.repeat([r[1] for r in rows], len(us))
        uu, vc = uu.ravel(), vc.ravel()
        cx = c.x + uu * ux + vc * vx
        cy = c.y + uu * uy + vc * vy
        stalls = rects(cx, cy, np.full(cx.shape, stall_d), np.full(cx.shape, stall_w),
                        np.full(cx.shape, vx), np.full(cx.shape, vy))
        inside = shapely.contains(shapely.buffer(poly, -0.2), stalls)
        if not inside.any():
            continue
        # Stall markings: the side lines between stalls (along the stall's depth).
        corners = shapely.get_coordinates(shapely.get_exterior_ring(stalls[inside]))
        corners = corners.reshape(-1, 5, 2)
        sides = np.concatenate([corners[:, 0:2], corners[:, 2:4]])
        markings[lot.id] = shapely.union_all(shapely.linestrings(sides))
        level = "top deck" if lot.subtype in ("multi-storey", "rooftop") else "ground"
        for k in np.flatnonzero(inside):
            if rng.random() >= occ:
                continue
            vtype = _vehicle_type(rng, big=False)
            length, width = _size(rng, vtype)
            sgn = facing[k] * (1 if rng.random() < 0.8 else -1)
            ang = math.radians(float(np.clip(rng.normal(0, 1.0), -2.5, 2.5)))
            hx = sgn * (vx * math.cos(ang) - vy * math.sin(ang))
            hy = sgn * (vx * math.sin(ang) + vy * math.cos(ang))
            jx, jy = np.clip(rng.normal(0, 0.08, 2), -0.15, 0.15)
            fp = rects(np.array([cx[k] + jx]), np.array([cy[k] + jy]), np.array([length]),
                        np.array([width]), np.array([hx]), np.array([hy]))[0]
            out.append(Draft("vehicle", vtype, choice(rng, VEHICLE_COLOURS), fp,
                              heading(hx, hy), lot.id,
                              {"level": level, "length_m": f"{length:.2f}",
                               "width_m": f"{width:.2f}", "placement": "stall"}))
    return out, markings


def street_vehicles(site: Site) -> list[Draft]:
    rng = site.rng(2)
    mult = float(site.d["street_parking"])
    drafts: list[Draft] = []
    for ri, road in enumerate(site.roads):
        p_occ = KERB_PARKING.get(road.subtype or "", 0.0) * mult
        if p_occ <= 0:
            continue
        line = road.footprint
        if line.geom_type != "LineString" or line.length < 20:
            continue
        width = road_width(road.subtype)
        big = road.subtype in ("primary", "secondary", "tertiary")
        for side in (1, -1):
            s = 6.0 + float(rng.uniform(0, 3))
            while s < line.length - 12.0:
                if rng.random() >= p_occ:
                    s += float(rng.uniform(5.0, 7.0))
                    continue
                vtype = _vehicle_type(rng, big)
                length, vw = _size(rng, vtype)
                sc = s + length / 2
                if sc + length / 2 > line.length - 6.0:
                    break
                a = line.interpolate(sc - 0.5)
                b = line.interpolate(sc + 0.5)
                dx, dy = b.x - a.x, b.y - a.y
                n = math.hypot(dx, dy) or 1.0
                ux, uy = dx / n, dy / n
                off = side * (width / 2 - vw / 2 - 0.3)
                m = line.interpolate(sc)
                cx, cy = m.x - uy * off, m.y + ux * off
                hx, hy = (ux, uy) if side == 1 else (-ux, -uy)
                fp = rects(np.array([cx]), np.array([cy]), np.array([length]),
                            np.array([vw]), np.array([hx]), np.array([hy]))[0]
                colours = BUS_COLOURS if vtype == "bus" else VEHICLE_COLOURS
                drafts.append(Draft("vehicle", vtype, choice(rng, colours), fp,
                                     heading(hx, hy), road.id,
                                     {"level": "street", "length_m": f"{length:.2f}",
                                      "width_m": f"{vw:.2f}", "placement": "kerb",
                                      "_road": str(ri)}))
                s += length + float(rng.uniform(0.8, 3.0))
    if not drafts:
        return drafts
    # Drop kerb vehicles on another road's carriageway (junctions), on buildings, water, lots.
    geoms = np.array([d.footprint for d in drafts], dtype=object)
    bad = np.zeros(len(drafts), dtype=bool)
    qi, ti = site.road_tree.query(geoms, predicate="intersects")
    own = np.array([int(d.attrs["_road"]) for d in drafts])
    bad[qi[ti != own[qi]]] = True
    qi, _ = site.blocker_tree.query(geoms, predicate="intersects")
    bad[qi] = True
    out = []
    for d, b in zip(drafts, bad, strict=True):
        d.attrs.pop("_road", None)
        if not b:
            out.append(d)
    return out


def drop_overlaps(drafts: list[Draft]) -> list[Draft]:
    """Keep the first of every pair of intersecting footprints (vectorised STRtree query)."""
    if not drafts:
        return drafts
    geoms = np.array([d.footprint for d in drafts], dtype=object)
    a, b = STRtree(geoms).query(geoms, predicate="intersects")
    drop: set[int] = set()
    for i, j in sorted(zip(a.tolist(), b.tolist(), strict=True)):
        if i < j and i not in drop:
            drop.add(j)
    return [d for k, d in enumerate(drafts) if k not in drop]
