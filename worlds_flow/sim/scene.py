"""The scene truth layer: what a camera sees that the map does not hold.

`worlds_flow.sim.scenegen.generate.generate_scene(prior, seed)` adds to a real OSM prior,
deterministically for a seed:

- vehicles (car, suv, van, truck, bus; colour; compass heading) parked in the stalls of parking lots
  (rows of 2.9 x 6 m stalls with 6.5 m aisles, aligned with the lot's long axis; multi-storey
  parkings get them on their top deck) and along the kerbs of streets (bumper gaps of 0.8-3 m, never
  on another road's carriageway, a building, water or a parking lot), with no two overlapping;
- swimming pools in the yards of houses (plus every pool the map has), trees in parks, woods and
  along streets (plus every mapped tree: its canopy shrunk to clear buildings, pools, placed items
  and its mapped neighbours, down to a 1 m crown that overhangs them), courts on mapped pitches
  and a few in large parks;
- a roof colour and shape (flat, gable, hip) per building, keyed by the building's id, and a surface
  colour per landuse area.

The truth layer is the ground truth of the simulation: the renderer draws it and the benchmark
scores against it. Agents never get a Scene; they only see observations.
Saved as a WGS84 GeoJSON FeatureCollection (inspectable in QGIS) carrying the seed and the map's
content hash, so an episode is reproducible.

This module is the layer itself (items, roofs, surfaces, markings; lookups; the GeoJSON file); the
generators that fill it are `worlds_flow.sim.scenegen` (site, vehicles, landscape, surfaces).
"""

from __future__ import annotations

import json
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
from worlds_flow.geo import LocalFrame, commitment_point

SCENE_VERSION = 1
ITEM_KINDS = ("vehicle", "pool", "tree", "court")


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

    @property
    def scoring_point(self) -> tuple[float, float]:
        """Where success for this item is measured: `geo.commitment_point`, as for a map object
        (`WorldObject.scoring_point`)."""
        return commitment_point(self.footprint)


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
    # The local-frame box the scene was generated over (`sim.window`); None = the whole map.
    window: tuple[float, float, float, float] | None = None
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
                "window": self.window,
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
                   map_bbox=tuple(head["map_bbox"]) if head.get("map_bbox") else None,
                   window=tuple(head["window"]) if head.get("window") else None)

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
