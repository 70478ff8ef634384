"""The scene truth layer: what a camera sees that the map does not hold.

`generate_scene(prior, seed)` adds to a real OSM prior, deterministically for a seed:

- vehicles (car, suv, van, truck, bus; colour; compass heading) parked in the stalls of parking lots
  (rows of 2.9 x 6 m stalls with 6.5 m aisles, aligned with the lot's long axis; multi-storey
  parkings get them on their top deck) and along the kerbs of streets (bumper gaps of 0.8-3 m, never
  on another road's carriageway, a building, water or a parking lot), with no two overlapping;
- swimming pools in the yards of houses (plus every pool the map has), trees in parks, woods and
  along streets (plus every mapped tree), courts on mapped pitches and a few in large parks;
- a roof colour and shape (flat, gable, hip) per building, keyed by the building's id, and a surface
  colour per landuse area.

The truth layer is the ground truth of the simulation: the renderer draws it and the benchmark
scores against it. Agents never get a Scene; they only see observations.
Saved as a WGS84 GeoJSON FeatureCollection (inspectable in QGIS) carrying the seed and the map's
content hash, so an episode is reproducible.
"""

from __future__ import annotations

import json
import math
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np
import shapely
from shapely.geometry import Polygon, mapping, shape
from shapely.geometry.base import BaseGeometry
from shapely.strtree import STRtree

from worlds_flow.errors import MapError, UnknownIdError
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer

SCENE_VERSION = 1
ITEM_KINDS = ("vehicle", "pool", "tree", "court")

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
# Carriageway widths (m) by highway kind: the renderer draws them, the generator parks along them.
ROAD_WIDTHS: dict[str, float] = {
    "motorway": 14.0, "trunk": 12.0, "primary": 11.0, "secondary": 10.0, "tertiary": 9.0,
    "residential": 7.5, "unclassified": 7.0, "living_street": 6.0, "service": 4.5,
    "pedestrian": 5.0, "track": 3.5, "footway": 2.5, "path": 2.0, "cycleway": 2.2, "steps": 2.0,
    "bridleway": 2.0, "corridor": 2.0, "motorway_link": 7.0, "trunk_link": 7.0,
    "primary_link": 7.0, "secondary_link": 7.0, "tertiary_link": 6.0,
}
DEFAULT_ROAD_WIDTH = 5.0
KERB_PARKING = {"residential": 0.45, "unclassified": 0.4, "living_street": 0.4, "tertiary": 0.3,
                "secondary": 0.2, "primary": 0.12, "service": 0.15}
HOUSE_TYPES = {"house", "detached", "semidetached_house", "bungalow", "villa", "terrace",
               "residential", "farm"}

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


def road_width(highway: str | None) -> float:
    return ROAD_WIDTHS.get(highway or "", DEFAULT_ROAD_WIDTH)


def is_building(o: WorldObject) -> bool:
    """A footprint with a roof to draw (multi-storey parkings are decks, not roofs)."""
    if o.cls == "parking":
        return False
    b = o.tags.get("building")
    return o.cls == "building" or (b is not None and b != "no")


@dataclass(frozen=True, eq=False)
class SceneItem:
    """One object of the truth layer. ``heading_deg`` is a compass heading (vehicles, courts);
    ``on`` the prior id it stands on or stems from (a parking lot, a road, a mapped pool)."""

    id: str
    kind: str
    subtype: str | None
    colour: str | None
    footprint: Polygon
    heading_deg: float | None = None
    on: str | None = None
    attributes: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))

    @property
    def centroid(self) -> tuple[float, float]:
        c = self.footprint.centroid
        return (float(c.x), float(c.y))


@dataclass(frozen=True)
class Roof:
    colour: str
    shape: str  # flat | gable | hip
    footprint: BaseGeometry | None = None  # the building's, kept for the GeoJSON export


@dataclass(frozen=True, eq=False)
class Scene:
    """The seeded truth layer over one prior (see module doc)."""

    seed: int
    map_hash: str
    map_source: str
    items: tuple[SceneItem, ...]
    roofs: Mapping[str, Roof]
    surfaces: Mapping[str, str]
    markings: Mapping[str, BaseGeometry] = field(default_factory=dict)  # parking lot id -> lines
    density: Mapping[str, float] = field(default_factory=dict)
    map_bbox: tuple[float, float, float, float] | None = None  # the loader's bbox option, if any
    _index: dict[str, int] = field(init=False, repr=False)
    _tree: STRtree = field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_index", {it.id: i for i, it in enumerate(self.items)})
        object.__setattr__(self, "_tree", STRtree([it.footprint for it in self.items]))

    def __len__(self) -> int:
        return len(self.items)

    def get(self, item_id: str) -> SceneItem:
        i = self._index.get(item_id)
        if i is None:
            import difflib

            raise UnknownIdError(item_id, difflib.get_close_matches(item_id, list(self._index), 5))
        return self.items[i]

    def of_kind(self, kind: str) -> list[SceneItem]:
        return [it for it in self.items if it.kind == kind]

    def items_in(self, geom: BaseGeometry, kind: str | None = None) -> list[SceneItem]:
        """Items whose footprint intersects ``geom`` (local frame), in id order."""
        idx = np.sort(self._tree.query(geom, predicate="intersects"))
        out = [self.items[i] for i in idx]
        return [it for it in out if kind is None or it.kind == kind]

    @property
    def tree(self) -> STRtree:
        return self._tree

    def counts(self) -> dict[str, int]:
        c: dict[str, int] = {}
        for it in self.items:
            c[it.kind] = c.get(it.kind, 0) + 1
        c["roof"] = len(self.roofs)
        return c

    # --- GeoJSON ---------------------------------------------------------------------------------
    def save_geojson(self, path: str | Path, frame: LocalFrame) -> Path:
        """Write a WGS84 FeatureCollection: items, roofs, surfaces and markings as features, and a
        ``worlds_scene`` header with seed, map hash, map source, frame and density."""
        feats: list[dict[str, Any]] = []
        for it in self.items:
            props: dict[str, Any] = {"id": it.id, "kind": it.kind, "subtype": it.subtype,
                                     "colour": it.colour, "heading_deg": it.heading_deg,
                                     "on": it.on, **dict(it.attributes)}
            feats.append(_feature(it.footprint, frame, props))
        for bid, roof in self.roofs.items():
            feats.append(_feature(roof.footprint, frame, {"id": bid, "kind": "roof",
                                                          "colour": roof.colour,
                                                          "shape": roof.shape}))
        for oid, colour in self.surfaces.items():
            feats.append(_feature(None, frame, {"id": oid, "kind": "surface", "colour": colour}))
        for oid, lines in self.markings.items():
            feats.append(_feature(lines, frame, {"id": oid, "kind": "marking"}))
        doc = {
            "type": "FeatureCollection",
            "worlds_scene": {
                "version": SCENE_VERSION, "seed": self.seed, "map_hash": self.map_hash,
                "map_source": self.map_source, "map_bbox": self.map_bbox,
                "frame": frame.as_dict(),
                "density": dict(self.density), "counts": self.counts(),
                "attribution": "map data (c) OpenStreetMap contributors, ODbL",
            },
            "features": feats,
        }
        from worlds_flow.fileio import write_json

        return write_json(path, doc, indent=None, separators=(",", ":"))

    @classmethod
    def load_geojson(cls, path: str | Path, frame: LocalFrame | None = None) -> Scene:
        """Read a scene file; ``frame`` defaults to the one recorded in it."""
        p = Path(path)
        try:
            doc = json.loads(p.read_text())
            head = doc["worlds_scene"]
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise MapError(f"not a worlds scene file ({e.__class__.__name__}: {e})", where=str(p),
                           fix="make one with `worlds scene make MAP --seed N OUT.geojson`") from e
        if frame is None:
            frame = LocalFrame(**head["frame"])
        items: list[SceneItem] = []
        roofs: dict[str, Roof] = {}
        surfaces: dict[str, str] = {}
        markings: dict[str, BaseGeometry] = {}
        std = {"id", "kind", "subtype", "colour", "heading_deg", "on", "shape"}
        for f in doc["features"]:
            pr = f["properties"]
            kind = pr["kind"]
            geom = _to_local(shape(f["geometry"]), frame) if f.get("geometry") else None
            if kind == "roof":
                roofs[pr["id"]] = Roof(pr["colour"], pr["shape"], geom)
            elif kind == "surface":
                surfaces[pr["id"]] = pr["colour"]
            elif kind == "marking":
                markings[pr["id"]] = geom
            else:
                attrs = {k: str(v) for k, v in pr.items() if k not in std and v is not None}
                items.append(SceneItem(pr["id"], kind, pr.get("subtype"), pr.get("colour"), geom,
                                       pr.get("heading_deg"), pr.get("on"),
                                       MappingProxyType(attrs)))
        return cls(seed=int(head["seed"]), map_hash=head["map_hash"], map_source=head["map_source"],
                   items=tuple(items), roofs=MappingProxyType(roofs),
                   surfaces=MappingProxyType(surfaces), markings=MappingProxyType(markings),
                   density=MappingProxyType(dict(head.get("density", {}))),
                   map_bbox=tuple(head["map_bbox"]) if head.get("map_bbox") else None)

    @staticmethod
    def header(path: str | Path) -> dict[str, Any]:
        """The ``worlds_scene`` header of a scene file (seed, map hash, map source, frame)."""
        try:
            return dict(json.loads(Path(path).read_text())["worlds_scene"])
        except (OSError, ValueError, KeyError, TypeError) as e:
            raise MapError(f"not a worlds scene file ({e})", where=str(path),
                           fix="make one with `worlds scene make MAP --seed N OUT.geojson`") from e


def _feature(geom: BaseGeometry | None, frame: LocalFrame, props: dict[str, Any]) -> dict[str, Any]:
    g = None
    if geom is not None and not geom.is_empty:
        def fwd(c: np.ndarray) -> np.ndarray:
            lon, lat = frame.to_wgs84(c[:, 0], c[:, 1])
            return np.round(np.column_stack([lon, lat]), 8)

        g = mapping(shapely.transform(geom, fwd))
    return {"type": "Feature", "geometry": g, "properties": props}


def _to_local(geom: BaseGeometry, frame: LocalFrame) -> BaseGeometry:
    def inv(c: np.ndarray) -> np.ndarray:
        x, y = frame.to_local(c[:, 0], c[:, 1])
        return np.column_stack([x, y])

    return shapely.transform(geom, inv)


# --- generation ----------------------------------------------------------------------------------


def _choice(rng: np.random.Generator, weights: Mapping[str, float]) -> str:
    keys = list(weights)
    p = np.array([weights[k] for k in keys], dtype=float)
    return keys[int(rng.choice(len(keys), p=p / p.sum()))]


def _rects(cx: np.ndarray, cy: np.ndarray, length: np.ndarray, width: np.ndarray,
           ux: np.ndarray, uy: np.ndarray) -> np.ndarray:
    """Oriented rectangles as polygons: centre, size, unit long-axis vector (vectorised)."""
    hl, hw = length / 2.0, width / 2.0
    vx, vy = -uy, ux
    corners = np.stack([
        np.column_stack([cx + ux * hl + vx * hw, cy + uy * hl + vy * hw]),
        np.column_stack([cx - ux * hl + vx * hw, cy - uy * hl + vy * hw]),
        np.column_stack([cx - ux * hl - vx * hw, cy - uy * hl - vy * hw]),
        np.column_stack([cx + ux * hl - vx * hw, cy + uy * hl - vy * hw]),
    ], axis=1)
    return shapely.polygons(corners)


def _heading(ux: float, uy: float) -> float:
    return math.degrees(math.atan2(ux, uy)) % 360.0


def _long_axis(geom: BaseGeometry) -> tuple[float, float, float, float]:
    """(unit x, unit y, length, width) of the minimum rotated rectangle's long axis."""
    r = shapely.oriented_envelope(geom)
    c = np.asarray(r.exterior.coords) if r.geom_type == "Polygon" else np.zeros((5, 2))
    e1, e2 = c[1] - c[0], c[2] - c[1]
    l1, l2 = float(np.hypot(*e1)), float(np.hypot(*e2))
    if l1 < 1e-9 and l2 < 1e-9:
        return 1.0, 0.0, 0.0, 0.0
    e, lo, sh = (e1, l1, l2) if l1 >= l2 else (e2, l2, l1)
    return float(e[0] / lo), float(e[1] / lo), lo, sh


@dataclass
class _Draft:
    kind: str
    subtype: str | None
    colour: str | None
    footprint: Polygon
    heading: float | None = None
    on: str | None = None
    attrs: dict[str, str] = field(default_factory=dict)


class _Generator:
    def __init__(self, prior: PriorLayer, seed: int, density: Mapping[str, float]) -> None:
        self.prior = prior
        self.seed = seed
        self.d = {**DEFAULT_DENSITY, **density}
        objs = prior.objects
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
        return np.random.default_rng([self.seed, stream])

    # vehicles -------------------------------------------------------------------------------
    def _vehicle_type(self, rng: np.random.Generator, big: bool) -> str:
        w = {"car": 0.52, "suv": 0.28, "van": 0.13}
        if big:
            w.update({"truck": 0.05, "bus": 0.04})
        return _choice(rng, w)

    def _size(self, rng: np.random.Generator, vtype: str) -> tuple[float, float]:
        (l0, l1), (w0, w1) = VEHICLE_SIZES[vtype]
        return float(rng.uniform(l0, l1)), float(rng.uniform(w0, w1))

    def parking_vehicles(self) -> tuple[list[_Draft], dict[str, BaseGeometry]]:
        rng = self.rng(1)
        out: list[_Draft] = []
        markings: dict[str, BaseGeometry] = {}
        occ = float(self.d["parking_occupancy"])
        for lot in self.prior.objects:
            if lot.cls != "parking" or lot.subtype in ("underground",):
                continue
            poly = lot.footprint
            if poly.geom_type not in ("Polygon", "MultiPolygon") or poly.area < 40:
                continue
            ux, uy, _, _ = _long_axis(poly)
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
            stalls = _rects(cx, cy, np.full(cx.shape, stall_d), np.full(cx.shape, stall_w),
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
                vtype = self._vehicle_type(rng, big=False)
                length, width = self._size(rng, vtype)
                sgn = facing[k] * (1 if rng.random() < 0.8 else -1)
                ang = math.radians(float(np.clip(rng.normal(0, 1.0), -2.5, 2.5)))
                hx = sgn * (vx * math.cos(ang) - vy * math.sin(ang))
                hy = sgn * (vx * math.sin(ang) + vy * math.cos(ang))
                jx, jy = np.clip(rng.normal(0, 0.08, 2), -0.15, 0.15)
                fp = _rects(np.array([cx[k] + jx]), np.array([cy[k] + jy]), np.array([length]),
                            np.array([width]), np.array([hx]), np.array([hy]))[0]
                out.append(_Draft("vehicle", vtype, _choice(rng, VEHICLE_COLOURS), fp,
                                  _heading(hx, hy), lot.id,
                                  {"level": level, "length_m": f"{length:.2f}",
                                   "width_m": f"{width:.2f}", "placement": "stall"}))
        return out, markings

    def street_vehicles(self) -> list[_Draft]:
        rng = self.rng(2)
        mult = float(self.d["street_parking"])
        drafts: list[_Draft] = []
        for ri, road in enumerate(self.roads):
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
                    vtype = self._vehicle_type(rng, big)
                    length, vw = self._size(rng, vtype)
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
                    fp = _rects(np.array([cx]), np.array([cy]), np.array([length]),
                                np.array([vw]), np.array([hx]), np.array([hy]))[0]
                    colours = BUS_COLOURS if vtype == "bus" else VEHICLE_COLOURS
                    drafts.append(_Draft("vehicle", vtype, _choice(rng, colours), fp,
                                         _heading(hx, hy), road.id,
                                         {"level": "street", "length_m": f"{length:.2f}",
                                          "width_m": f"{vw:.2f}", "placement": "kerb",
                                          "_road": str(ri)}))
                    s += length + float(rng.uniform(0.8, 3.0))
        if not drafts:
            return drafts
        # Drop kerb vehicles on another road's carriageway (junctions), on buildings, water, lots.
        geoms = np.array([d.footprint for d in drafts], dtype=object)
        bad = np.zeros(len(drafts), dtype=bool)
        qi, ti = self.road_tree.query(geoms, predicate="intersects")
        own = np.array([int(d.attrs["_road"]) for d in drafts])
        bad[qi[ti != own[qi]]] = True
        qi, _ = self.blocker_tree.query(geoms, predicate="intersects")
        bad[qi] = True
        out = []
        for d, b in zip(drafts, bad, strict=True):
            d.attrs.pop("_road", None)
            if not b:
                out.append(d)
        return out

    # pools, trees, courts ------------------------------------------------------------------
    def pools(self, taken: STRtree, taken_geoms: list[BaseGeometry]) -> list[_Draft]:
        rng = self.rng(3)
        out: list[_Draft] = []
        for o in self.prior.objects:
            if o.cls == "swimming_pool" and o.footprint.geom_type == "Polygon":
                out.append(_Draft("pool", "mapped", _choice(rng, {"cyan": 1.0}), o.footprint,
                                  None, o.id, {"source": "map"}))
        p_pool = float(self.d["pool_prob"])
        placed: list[BaseGeometry] = []
        for o in self.prior.objects:
            if not (is_building(o) and (o.subtype or "") in HOUSE_TYPES):
                continue
            if rng.random() >= p_pool or o.footprint.area > 600:
                continue
            ux, uy, blen, bwid = _long_axis(o.footprint)
            c = o.footprint.centroid
            length, width = float(rng.uniform(7, 11)), float(rng.uniform(3.5, 5.0))
            for _ in range(4):
                ang = float(rng.uniform(0, 2 * math.pi))
                dist = max(blen, bwid) / 2 + length / 2 + float(rng.uniform(2.5, 5.0))
                cx, cy = c.x + dist * math.cos(ang), c.y + dist * math.sin(ang)
                fp = _rects(np.array([cx]), np.array([cy]), np.array([length]),
                            np.array([width]), np.array([ux]), np.array([uy]))[0]
                clear = fp.buffer(1.0)
                if (len(self.blocker_tree.query(clear, predicate="intersects")) == 0
                        and len(self.road_tree.query(clear, predicate="intersects")) == 0
                        and len(taken.query(clear, predicate="intersects")) == 0
                        and not any(p.intersects(clear) for p in placed)):
                    placed.append(fp)
                    out.append(_Draft("pool", "yard", "cyan", fp, _heading(ux, uy), o.id,
                                      {"source": "scene"}))
                    break
        return out

    def courts(self) -> list[_Draft]:
        rng = self.rng(4)
        out: list[_Draft] = []
        colours = {"tennis": {"green": 0.4, "blue": 0.35, "terracotta": 0.25},
                   "basketball": {"orange": 0.4, "blue": 0.3, "green": 0.3}}
        for o in self.prior.objects:
            if o.cls != "pitch" or o.footprint.geom_type != "Polygon" or o.footprint.area < 150:
                continue
            sport = o.subtype or "pitch"
            col = _choice(rng, colours.get(sport, {"green": 0.7, "terracotta": 0.15,
                                                   "blue": 0.15}))
            ux, uy, _, _ = _long_axis(o.footprint)
            out.append(_Draft("court", sport, col, o.footprint, _heading(ux, uy), o.id,
                              {"source": "map"}))
        p = float(self.d["park_courts"])
        for o in self.prior.objects:
            if o.cls != "park" or o.footprint.area < 3000 or rng.random() >= p:
                continue
            inner = o.footprint.buffer(-3.0)
            if inner.is_empty:
                continue
            ux, uy, _, _ = _long_axis(o.footprint)
            x0, y0, x1, y1 = inner.bounds
            for _ in range(20):
                cx, cy = float(rng.uniform(x0, x1)), float(rng.uniform(y0, y1))
                fp = _rects(np.array([cx]), np.array([cy]), np.array([34.0]), np.array([17.0]),
                            np.array([ux]), np.array([uy]))[0]
                if inner.contains(fp) and len(self.blocker_tree.query(
                        fp, predicate="intersects")) == 0 and len(self.road_tree.query(
                        fp, predicate="intersects")) == 0:
                    sport = "tennis" if rng.random() < 0.7 else "basketball"
                    out.append(_Draft("court", sport, _choice(rng, colours[sport]), fp,
                                      _heading(ux, uy), o.id, {"source": "scene"}))
                    break
        return out

    def trees(self, taken: STRtree) -> list[_Draft]:
        rng = self.rng(5)
        cx: list[float] = []
        cy: list[float] = []
        rr: list[float] = []
        on: list[str] = []
        for o in self.prior.objects:
            if o.cls == "tree" and o.footprint.geom_type == "Point":
                cx.append(o.footprint.x)
                cy.append(o.footprint.y)
                rr.append(float(rng.uniform(2.5, 4.5)))
                on.append(o.id)
        per_ha = {"park": self.d["park_trees_per_ha"], "forest": self.d["forest_trees_per_ha"],
                  "grass": self.d["grass_trees_per_ha"]}
        for o in self.prior.objects:
            dens = per_ha.get(o.cls)
            if not dens or o.footprint.geom_type not in ("Polygon", "MultiPolygon"):
                continue
            n = int(rng.poisson(o.footprint.area / 10000.0 * dens))
            if n == 0:
                continue
            x0, y0, x1, y1 = o.footprint.bounds
            px = rng.uniform(x0, x1, 4 * n + 8)
            py = rng.uniform(y0, y1, 4 * n + 8)
            keep = shapely.contains_xy(o.footprint, px, py)
            px, py = px[keep][:n], py[keep][:n]
            cx += px.tolist()
            cy += py.tolist()
            rr += rng.uniform(2.0, 4.5 if o.cls != "forest" else 5.0, len(px)).tolist()
            on += [o.id] * len(px)
        p_street = float(self.d["street_trees"])
        for road in self.roads:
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
        canopies = shapely.buffer(shapely.points(np.column_stack([cx, cy])), np.array(rr),
                                  quad_segs=4)
        bad = np.zeros(len(canopies), dtype=bool)
        qi, _ = self.blocker_tree.query(canopies, predicate="intersects")
        bad[qi] = True
        qi, _ = self.road_tree.query(canopies, predicate="intersects")
        mapped = np.array([self.prior.get(i) is not None and self.prior.get(i).cls == "tree"
                           for i in on])
        bad[qi[~mapped[qi]]] = True  # generated trees stay off carriageways; mapped ones are kept
        qi, _ = taken.query(canopies, predicate="intersects")
        bad[qi] = True
        # thin overlapping canopies (keep the first)
        ok = np.flatnonzero(~bad)
        kept: list[int] = []
        tree = STRtree(canopies[ok])
        pairs = tree.query(canopies[ok], predicate="intersects")
        drop = set()
        for a_i, b_i in zip(*pairs, strict=True):
            if a_i < b_i and a_i not in drop:
                inter = canopies[ok[a_i]].intersection(canopies[ok[b_i]]).area
                if inter > 0.25 * min(canopies[ok[a_i]].area, canopies[ok[b_i]].area):
                    drop.add(int(b_i))
        kept = [int(ok[i]) for i in range(len(ok)) if i not in drop]
        return [_Draft("tree", "deciduous", "dark green", canopies[k], None, on[k],
                       {"radius_m": f"{rr[k]:.2f}"}) for k in kept]

    # roofs and surfaces -------------------------------------------------------------------
    def roofs(self) -> dict[str, Roof]:
        rng = self.rng(6)
        house_col = {"terracotta": 0.3, "dark gray": 0.3, "red": 0.1, "brown": 0.15, "gray": 0.15}
        other_col = {"gray": 0.3, "light gray": 0.25, "dark gray": 0.2, "white": 0.1,
                     "beige": 0.05, "brown": 0.05, "green": 0.03, "terracotta": 0.02}
        out: dict[str, Roof] = {}
        for o in self.prior.objects:
            if not is_building(o) or o.footprint.geom_type not in ("Polygon", "MultiPolygon"):
                continue
            house = (o.subtype or "") in HOUSE_TYPES
            area = o.footprint.area
            rect = area / max(shapely.oriented_envelope(o.footprint).area, 1e-9)
            if house and area < 300 and rect > 0.75 and o.footprint.geom_type == "Polygon":
                shp = _choice(rng, {"gable": 0.5, "hip": 0.35, "flat": 0.15})
            elif area < 700 and rect > 0.8 and o.footprint.geom_type == "Polygon":
                shp = _choice(rng, {"gable": 0.3, "hip": 0.2, "flat": 0.5})
            else:
                shp = "flat"
            out[o.id] = Roof(_choice(rng, house_col if house else other_col), shp, o.footprint)
        return out

    def surfaces(self) -> dict[str, str]:
        rng = self.rng(7)
        table = {
            "park": {"light green": 1.0}, "grass": {"light green": 1.0},
            "forest": {"dark green": 1.0}, "water": {"dark blue": 1.0},
            "parking": {"dark gray": 1.0}, "plaza": {"light gray": 0.6, "beige": 0.4},
            "school": {"light gray": 1.0}, "pitch": {"light green": 1.0},
        }
        land = {"residential": {"light gray": 1.0}, "commercial": {"light gray": 1.0},
                "construction": {"beige": 0.6, "brown": 0.4}, "cemetery": {"light green": 1.0},
                "allotments": {"light green": 0.6, "brown": 0.4}}
        out: dict[str, str] = {}
        for o in self.prior.objects:
            if is_building(o) or o.footprint.geom_type not in ("Polygon", "MultiPolygon"):
                continue
            w = table.get(o.cls) or (land.get(o.subtype or "") if o.cls == "landuse" else None)
            if w:
                out[o.id] = _choice(rng, w)
        return out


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
    g = _Generator(prior, int(seed), density)
    lot_vehicles, markings = g.parking_vehicles()
    vehicles = _drop_overlaps(lot_vehicles + g.street_vehicles())
    courts = g.courts()
    taken_geoms = [d.footprint for d in vehicles + courts]
    taken = STRtree(taken_geoms)
    pools = g.pools(taken, taken_geoms)
    taken_geoms += [d.footprint for d in pools]
    trees = g.trees(STRtree(taken_geoms))
    items: list[SceneItem] = []
    for kind, drafts in (("vehicle", vehicles), ("pool", pools), ("tree", trees),
                         ("court", courts)):
        for n, d in enumerate(drafts, start=1):
            items.append(SceneItem(f"scene:{kind}/{n}", d.kind, d.subtype, d.colour,
                                   _round_geom(d.footprint),
                                   None if d.heading is None else round(d.heading, 2), d.on,
                                   MappingProxyType(dict(d.attrs))))
    return Scene(seed=int(seed), map_hash=prior.content_hash, map_source=prior.source,
                 items=tuple(items), roofs=MappingProxyType(g.roofs()),
                 surfaces=MappingProxyType(g.surfaces()), markings=MappingProxyType(markings),
                 density=MappingProxyType({**DEFAULT_DENSITY, **density}))


def _round_geom(g: BaseGeometry) -> BaseGeometry:
    return shapely.set_precision(g, 0.001) if not g.is_empty else g


def _drop_overlaps(drafts: list[_Draft]) -> list[_Draft]:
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
