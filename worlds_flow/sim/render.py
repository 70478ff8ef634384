"""Synthetic orthographic renderer: the prior map plus the scene truth layer, seen from above.

Everything drawable is turned once into *primitives* (a polygon, a colour, a draw order) held in an
STRtree; a view selects the primitives under its footprint, transforms all their coordinates to
pixels in one vectorised step and fills them with ``cv2.fillPoly`` (sub-pixel, shift 4) in draw
order: ground, landuse, water, courts, paths, roads, parking lots and stall lines, pools, roofs,
parking decks, vehicles, trees. Roofs show their shape: gable roofs as two shaded planes split along
the ridge, hip roofs as four planes (two trapezoids, two end triangles), flat roofs as one plane
inside a darker parapet. Vehicles are oriented rectangles in their colour with dark windows whose
layout differs by type. A seeded, world-anchored luminance noise texture is added last.

The renderer only draws; it does not know what a segmenter will look for (no truth leaks into the
image beyond what a camera would see).
"""

from __future__ import annotations

import math
import zlib
from dataclasses import dataclass

import cv2
import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.base import BaseGeometry
from shapely.strtree import STRtree

from worlds_flow.perception.lexicon import COLOUR_BY_NAME
from worlds_flow.planning.contract import Contract
from worlds_flow.sim import setup_cache
from worlds_flow.sim.footprints import is_building, long_axis, rects, road_width
from worlds_flow.sim.scene import Scene, SceneItem
from worlds_flow.sws.prior import PriorLayer

RGB = tuple[int, int, int]
GROUND: RGB = (172, 166, 154)
PAVING: RGB = (188, 180, 166)
ASPHALT: RGB = (84, 85, 88)
LOT_ASPHALT: RGB = (92, 92, 94)
DECK: RGB = (165, 166, 168)
MARKING: RGB = (236, 236, 230)
WINDOW: RGB = (30, 36, 44)
COPING: RGB = (226, 216, 196)
RAIL: RGB = (110, 100, 92)
SUN_AZ_DEG = 160.0  # compass azimuth the light comes from (roof plane shading)
MOTOR_ROADS = {"motorway", "trunk", "primary", "secondary", "tertiary", "residential",
               "unclassified", "living_street", "service", "motorway_link", "trunk_link",
               "primary_link", "secondary_link", "tertiary_link", "road", "busway"}
_SHIFT = 4
_SCALE = float(1 << _SHIFT)

# Draw orders (lower first).
Z_LANDUSE, Z_WATER, Z_COURT, Z_COURT_LINE, Z_PATH, Z_ROAD = 10, 20, 30, 31, 40, 50
Z_LOT, Z_LOT_LINE, Z_POOL, Z_ROOF, Z_DECK, Z_DECK_LINE = 60, 61, 70, 80, 90, 91
Z_VEHICLE, Z_TREE = 100, 110


def _jitter(key: str, amp: int) -> np.ndarray:
    """A deterministic per-object colour offset (so equal colours are not pixel-identical)."""
    h = zlib.crc32(key.encode())
    return np.array([(h >> s) % (2 * amp + 1) - amp for s in (0, 8, 16)], dtype=float) * 0.5 + (
        ((h >> 24) % (2 * amp + 1)) - amp) * 0.5


def _shade(rgb: RGB | tuple[float, float, float], factor: float,
           jitter: np.ndarray | None = None) -> RGB:
    a = np.asarray(rgb, dtype=float) * factor
    if jitter is not None:
        a = a + jitter
    return tuple(int(v) for v in np.clip(np.round(a), 0, 255))  # type: ignore[return-value]


def colour_rgb(name: str | None, default: RGB = GROUND) -> RGB:
    c = COLOUR_BY_NAME.get(name or "")
    return c.rgb if c else default


@dataclass(frozen=True)
class Primitive:
    geom: Polygon
    rgb: RGB
    z: int


class SceneRenderer:
    """Draws views of (prior, scene). Build once per episode; `render(view)` per stop."""

    def __init__(self, prior: PriorLayer, scene: Scene, contract: Contract | None = None,
                 *, noise_amp: float = 3.0) -> None:
        self.prior = prior
        self.scene = scene
        self.contract = contract or Contract()
        self.noise_amp = noise_amp
        gsd = self.contract.observation.gsd_m
        cached = setup_cache.load_primitives(scene, gsd)
        if cached is None:
            cached = self._primitives(gsd)
            setup_cache.save_primitives(scene, gsd, *cached)
        self._geoms, self._z, self._rgb = cached
        self.tree = STRtree(self._geoms)
        rng = np.random.default_rng([scene.seed, 99])
        tile = rng.normal(0.0, 1.0, (512, 512)).astype(np.float32)
        tile = cv2.GaussianBlur(tile, (0, 0), 1.2) * 2.2 + rng.normal(0, 0.6, (512, 512))
        self._noise = np.clip(tile * noise_amp, -127, 127).astype(np.int16)

    def _primitives(self, gsd_m: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Every drawn polygon in paint order, with its z and colour (what the set-up cache
        stores: `sim.setup_cache`)."""
        prims: list[Primitive] = []
        self._add_prior(prims)
        self._add_scene(prims)
        order = sorted(range(len(prims)), key=lambda i: (prims[i].z, i))
        prims = [prims[i] for i in order]
        geoms = np.array([p.geom for p in prims], dtype=object)
        # cv2.fillPoly fills every pixel whose centre is on or inside the outline, i.e. half a
        # pixel too much all round; shrink by half a source pixel (thin lines excepted) so that
        # drawn objects have their true size.
        half = gsd_m / 2
        thin = np.isin(np.array([p.z for p in prims]), [Z_LOT_LINE, Z_DECK_LINE, Z_COURT_LINE])
        shrunk = shapely.buffer(geoms, -half, join_style="mitre")
        keep = ~thin & ~shapely.is_empty(shrunk)
        geoms[keep] = shrunk[keep]
        polys = np.array([shapely.get_parts(g)[0] if g.geom_type != "Polygon" else g
                          for g in geoms], dtype=object)
        z = np.array([p.z for p in prims], dtype=np.int64)
        rgb = np.array([p.rgb for p in prims], dtype=np.uint8).reshape(-1, 3)
        return polys, z, rgb

    # --- building the primitives ----------------------------------------------------------------
    def _add(self, prims: list[Primitive], geom: BaseGeometry | None, rgb: RGB, z: int) -> None:
        if geom is None or geom.is_empty:
            return
        for part in shapely.get_parts(geom):
            if part.geom_type == "Polygon" and part.area > 1e-4:
                prims.append(Primitive(part, rgb, z))
            elif part.geom_type in ("MultiPolygon", "GeometryCollection"):
                self._add(prims, part, rgb, z)

    def _add_prior(self, prims: list[Primitive]) -> None:
        surf = self.scene.surfaces
        # The map under the scene's window only (`sim.window`): nothing else can enter a view.
        objects = self.prior.objects if self.scene.window is None else \
            self.prior.query_geometry(shapely.box(*self.scene.window))
        roads = [o for o in objects if o.cls in ("road", "railway", "waterway")
                 and o.footprint.geom_type in ("LineString", "MultiLineString")]
        if roads:
            widths = np.array([road_width(o.subtype) if o.cls == "road" else
                               (2.5 if o.cls == "railway" else 4.0) for o in roads])
            polys = shapely.buffer(np.array([o.footprint for o in roads], dtype=object),
                                   widths / 2.0, cap_style="flat", join_style="round")
            for o, poly, _w in sorted(zip(roads, polys, widths, strict=True), key=lambda t: t[2]):
                if o.cls == "railway":
                    self._add(prims, poly, RAIL, Z_PATH)
                elif o.cls == "waterway":
                    self._add(prims, poly, colour_rgb("dark blue"), Z_WATER)
                elif (o.subtype or "") in MOTOR_ROADS:
                    self._add(prims, poly, _shade(ASPHALT, 1.0, _jitter(o.id, 2)), Z_ROAD)
                else:
                    self._add(prims, poly, _shade(PAVING, 1.0, _jitter(o.id, 3)), Z_PATH)
        for o in objects:
            fp = o.footprint
            if fp.geom_type not in ("Polygon", "MultiPolygon"):
                continue
            if is_building(o):
                continue  # roofs come from the scene
            if o.cls == "parking":
                if o.subtype in ("underground",):
                    continue
                deck = o.subtype in ("multi-storey", "rooftop")
                base = DECK if deck else LOT_ASPHALT
                if deck:
                    self._add(prims, fp, _shade(base, 0.72), Z_DECK)
                    self._add(prims, fp.buffer(-0.5), _shade(base, 1.0, _jitter(o.id, 3)), Z_DECK)
                else:
                    self._add(prims, fp, _shade(base, 1.0, _jitter(o.id, 2)), Z_LOT)
                lines = self.scene.markings.get(o.id)
                if lines is not None and not lines.is_empty:
                    self._add(prims, lines.buffer(0.07, cap_style="flat"), MARKING,
                              Z_DECK_LINE if deck else Z_LOT_LINE)
                continue
            if o.cls == "road" or o.cls == "plaza":
                self._add(prims, fp, _shade(colour_rgb(surf.get(o.id, "light gray")), 1.0,
                                            _jitter(o.id, 3)), Z_PATH)
                continue
            if o.cls == "swimming_pool":
                continue  # drawn as a scene pool
            name = surf.get(o.id)
            if o.cls == "water":
                self._add(prims, fp, _shade(colour_rgb(name or "dark blue"), 1.15), Z_WATER)
            elif name is not None:
                self._add(prims, fp, _shade(colour_rgb(name), 1.0, _jitter(o.id, 4)), Z_LANDUSE)
        for bid, roof in self.scene.roofs.items():
            o = self.prior.get(bid)
            if o is None or o.footprint.geom_type not in ("Polygon", "MultiPolygon"):
                continue
            self._add_roof(prims, bid, o.footprint, roof.colour, roof.shape)

    def _add_roof(self, prims: list[Primitive], bid: str, fp: BaseGeometry, colour: str,
                  shape: str) -> None:
        base = np.asarray(colour_rgb(colour), dtype=float) + _jitter(bid, 4)
        self._add(prims, fp, _shade(base, 0.62), Z_ROOF)  # parapet / eaves line
        inner = fp.buffer(-0.35, join_style="mitre")
        if inner.is_empty:
            return
        if shape == "flat":
            self._add(prims, inner, _shade(base, 1.0), Z_ROOF)
            return
        ux, uy, length, width = long_axis(fp)
        vx, vy = -uy, ux
        c = shapely.oriented_envelope(fp).centroid
        hl, hw = length / 2 * 1.02, width / 2 * 1.02

        def poly(pts: list[tuple[float, float]]) -> Polygon:
            return Polygon([(c.x + a * ux + b * vx, c.y + a * uy + b * vy) for a, b in pts])

        sun = (math.sin(math.radians(SUN_AZ_DEG)), math.cos(math.radians(SUN_AZ_DEG)))

        def lit(nx: float, ny: float, bright: float, dark: float) -> tuple[float, float]:
            return (bright, dark) if nx * sun[0] + ny * sun[1] >= 0 else (dark, bright)

        f_pos, f_neg = lit(vx, vy, 1.12, 0.80)  # planes facing +v / -v
        if shape == "gable":
            planes = [(poly([(-hl, 0), (hl, 0), (hl, hw), (-hl, hw)]), f_pos),
                      (poly([(-hl, 0), (hl, 0), (hl, -hw), (-hl, -hw)]), f_neg)]
        else:  # hip
            r = max(hl - hw, 0.0)
            e_pos, e_neg = lit(ux, uy, 0.98, 0.66)
            planes = [(poly([(-hl, hw), (hl, hw), (r, 0), (-r, 0)]), f_pos),
                      (poly([(-hl, -hw), (hl, -hw), (r, 0), (-r, 0)]), f_neg),
                      (poly([(hl, hw), (hl, -hw), (r, 0)]), e_pos),
                      (poly([(-hl, hw), (-hl, -hw), (-r, 0)]), e_neg)]
        for plane, f in planes:
            self._add(prims, inner.intersection(plane), _shade(base, f), Z_ROOF)

    def _add_scene(self, prims: list[Primitive]) -> None:
        for it in self.scene.items:
            if it.kind == "vehicle":
                self._add_vehicle(prims, it)
            elif it.kind == "pool":
                self._add(prims, it.footprint.buffer(0.5, join_style="mitre"), COPING, Z_POOL)
                self._add(prims, it.footprint, _shade(colour_rgb(it.colour), 1.0,
                                                      _jitter(it.id, 4)), Z_POOL)
            elif it.kind == "tree":
                rgb = colour_rgb(it.colour)
                self._add(prims, it.footprint, _shade(rgb, 0.85, _jitter(it.id, 4)), Z_TREE)
                c = it.footprint.centroid
                r = math.sqrt(it.footprint.area / math.pi)
                sx, sy = math.sin(math.radians(SUN_AZ_DEG)), math.cos(math.radians(SUN_AZ_DEG))
                hi = shapely.Point(c.x + 0.2 * r * sx, c.y + 0.2 * r * sy).buffer(0.6 * r, 3)
                self._add(prims, hi, _shade(rgb, 1.1, _jitter(it.id, 4)), Z_TREE)
            elif it.kind == "court":
                self._add(prims, it.footprint, _shade(colour_rgb(it.colour), 1.0,
                                                      _jitter(it.id, 3)), Z_COURT)
                ux, uy, length, width = long_axis(it.footprint)
                c = shapely.oriented_envelope(it.footprint).centroid
                m = min(2.0, 0.12 * width)
                court = rects(np.array([c.x]), np.array([c.y]), np.array([length - 2 * m]),
                               np.array([width - 2 * m]), np.array([ux]), np.array([uy]))[0]
                lines = shapely.union(court.exterior, shapely.LineString(
                    [(c.x - uy * (width / 2 - m), c.y + ux * (width / 2 - m)),
                     (c.x + uy * (width / 2 - m), c.y - ux * (width / 2 - m))]))
                self._add(prims, lines.buffer(0.1, cap_style="flat"), MARKING, Z_COURT_LINE)

    def _add_vehicle(self, prims: list[Primitive], it: SceneItem) -> None:
        body = np.asarray(colour_rgb(it.colour), dtype=float) + _jitter(it.id, 5)
        fp = it.footprint
        self._add(prims, fp, _shade(body, 1.0), Z_VEHICLE)
        hd = math.radians(it.heading_deg or 0.0)
        ux, uy = math.sin(hd), math.cos(hd)
        vx, vy = -uy, ux
        c = fp.centroid
        length = float(it.attributes.get("length_m", 4.4))
        width = float(it.attributes.get("width_m", 1.8))
        inset = min(0.22, 0.12 * width)
        hw = width / 2 - inset

        def band(a0: float, a1: float, w: float = hw) -> Polygon:
            return Polygon([(c.x + a * length * ux + b * vx, c.y + a * length * uy + b * vy)
                            for a, b in ((a0, -w), (a1, -w), (a1, w), (a0, w))])

        layout = {  # windows as fractions of the length from the centre (front is +)
            "car": [(0.12, 0.26), (-0.32, -0.2)],
            "suv": [(0.15, 0.29), (-0.45, -0.39)],
            "van": [(0.3, 0.41)],
            "truck": [(0.40, 0.46)],
            "bus": [(0.43, 0.485)],
        }.get(it.subtype or "car", [(0.12, 0.26)])
        for a0, a1 in layout:
            self._add(prims, band(a0, a1), WINDOW, Z_VEHICLE)
        if it.subtype == "truck":  # cargo box: slightly lighter, with a seam behind the cab
            self._add(prims, band(-0.5 + inset / length, 0.3), _shade(body, 1.06), Z_VEHICLE)
            self._add(prims, band(0.3, 0.32), _shade(body, 0.7), Z_VEHICLE)
        if it.subtype == "bus":
            for a in (-0.25, 0.1):
                self._add(prims, band(a, a + 0.08, 0.4), _shade(body, 0.85), Z_VEHICLE)

    # --- rendering -------------------------------------------------------------------------
    def render(self, x: float, y: float, alt: float) -> np.ndarray:
        """RGB uint8 image (image_px square) of the footprint centred at (x, y), ``alt`` high."""
        geo = self.contract.observation
        width_m = geo.footprint_width(alt)
        n = geo.render_px(alt)
        gsd = width_m / n
        x_min, y_max = x - width_m / 2, y + width_m / 2
        canvas = np.empty((n, n, 3), dtype=np.uint8)
        canvas[:] = GROUND
        box = shapely.box(x_min, y_max - width_m, x_min + width_m, y_max)
        idx = np.sort(self.tree.query(box))
        if len(idx):
            self._fill(canvas, idx, x_min, y_max, gsd)
        out_px = geo.image_px
        if n != out_px:
            interp = cv2.INTER_AREA if n > out_px else cv2.INTER_LINEAR
            canvas = cv2.resize(canvas, (out_px, out_px), interpolation=interp)
        return self._add_noise(canvas, x_min, y_max, width_m / out_px)

    def _fill(self, canvas: np.ndarray, idx: np.ndarray, x_min: float, y_max: float,
              gsd: float) -> None:
        geoms = self._geoms[idx]
        _, coords, (ring_off, poly_off) = shapely.to_ragged_array(geoms)
        px = np.empty_like(coords)
        px[:, 0] = (coords[:, 0] - x_min) / gsd - 0.5
        px[:, 1] = (y_max - coords[:, 1]) / gsd - 0.5
        pts = np.round(px * _SCALE).astype(np.int32)
        rings = np.split(pts, ring_off[1:-1])
        rgb = self._rgb[idx]
        for k in range(len(idx)):
            cv2.fillPoly(canvas, rings[poly_off[k]:poly_off[k + 1]],
                         tuple(int(v) for v in rgb[k]), lineType=cv2.LINE_8, shift=_SHIFT)

    def _add_noise(self, img: np.ndarray, x_min: float, y_max: float, gsd: float) -> np.ndarray:
        h, w = img.shape[:2]
        t = self._noise.shape[0]
        ox = int(round(x_min / gsd)) % t
        oy = int(round(-y_max / gsd)) % t
        reps_y, reps_x = (h + oy) // t + 1, (w + ox) // t + 1
        noise = np.tile(self._noise, (reps_y, reps_x))[oy:oy + h, ox:ox + w]
        out = img.astype(np.int16)
        out += noise[..., None]
        np.clip(out, 0, 255, out=out)
        return out.astype(np.uint8)
