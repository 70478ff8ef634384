"""What the image shows inside a map footprint: the Examiner's view of one object (paper §III-C:
"up to two views in which the object's map footprint and the detected masks are drawn").

`describe_region(image, observation, footprint)` rasterises the footprint into the observation's
pixel grid and reports, from the pixels only (never from the scene truth): the palette colour
fractions (`lexicon` names and families), the dominant colour, a roof-shape estimate from the
shading structure, the vehicles the OpenCV rules find inside, the pixel count, the share of the
footprint the image covers and a confidence. That is enough to grade "is the roof gray?", "is it a
hip roof?" or "is there a red car in this parking lot?".
"""

from __future__ import annotations

from dataclasses import dataclass, field

import cv2
import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from worlds_flow.errors import SensingError
from worlds_flow.perception.lexicon import (
    COLOUR_NAMES,
    colour_family,
    colour_matches,
    label_colours,
)
from worlds_flow.perception.project import map_to_pixels, pixels_to_map
from worlds_flow.records import Observation


@dataclass(frozen=True)
class RegionVehicle:
    subtype: str
    colour: str
    x: float
    y: float
    score: float


@dataclass(frozen=True)
class RegionDescription:
    """Image statistics inside one footprint (see the module doc)."""

    pixel_count: int
    coverage: float  # share of the footprint's area inside the image
    colour_fractions: dict[str, float]  # palette name -> share of the pixels
    family_fractions: dict[str, float]  # colour family -> share
    dominant_colour: str | None
    dominant_family: str | None
    mean_rgb: tuple[int, int, int] | None
    roof_shape: str  # flat | gable | hip | unknown
    roof_shape_confidence: float
    vehicles: list[RegionVehicle] = field(default_factory=list)
    confidence: float = 0.0

    def colour_share(self, asked: str) -> float:
        """Share of the pixels whose colour answers the asked colour word (family rules)."""
        return float(sum(f for n, f in self.colour_fractions.items() if colour_matches(asked, n)))

    def vehicles_matching(self, subtype: str | None = None, colour: str | None = None) -> list[
            RegionVehicle]:
        return [v for v in self.vehicles if (subtype is None or v.subtype == subtype)
                and (colour is None or colour_matches(colour, v.colour))]


def footprint_mask(observation: Observation, footprint: BaseGeometry,
                   shape: tuple[int, int]) -> tuple[np.ndarray, tuple[int, int, int, int]]:
    """The footprint rasterised into the image grid: (bool mask in its bbox, (c0, r0, c1, r1))."""
    h, w = shape
    geom = footprint if footprint.geom_type in ("Polygon", "MultiPolygon") else footprint.buffer(
        observation.gsd_m * 2)
    x0, y0, x1, y1 = geom.bounds
    c_lo, r_hi = map_to_pixels(observation, x0, y0)
    c_hi, r_lo = map_to_pixels(observation, x1, y1)
    c0, r0 = max(0, int(np.floor(c_lo))), max(0, int(np.floor(r_lo)))
    c1, r1 = min(w, int(np.ceil(c_hi)) + 1), min(h, int(np.ceil(r_hi)) + 1)
    if c1 <= c0 or r1 <= r0:
        return np.zeros((0, 0), dtype=bool), (0, 0, 0, 0)
    m = np.zeros((r1 - r0, c1 - c0), dtype=np.uint8)
    for part in shapely.get_parts(geom):
        rings = [part.exterior, *part.interiors]
        pts = []
        for ring in rings:
            xy = np.asarray(ring.coords)
            col, row = map_to_pixels(observation, xy[:, 0], xy[:, 1])
            pts.append(np.round(np.column_stack([col - c0, row - r0]) * 16).astype(np.int32))
        cv2.fillPoly(m, pts, 1, shift=4)
    return m.astype(bool), (c0, r0, c1, r1)


def roof_shape_from_pixels(rgb: np.ndarray, mask: np.ndarray) -> tuple[str, float]:
    """flat | gable | hip | unknown, with a confidence, from the shading of the roof planes.

    The region's minimum rotated rectangle gives the ridge direction. A gable roof is two planes
    split along the long axis; a hip roof adds two end planes (pixels nearer a short side than a
    long side). The partition explaining most luminance variance (R^2) wins; when none explains
    much, the roof is flat (uniform) or unknown (textured)."""
    m = cv2.erode(mask.astype(np.uint8), np.ones((5, 5), np.uint8)).astype(bool)
    if m.sum() < 60:
        return "unknown", 0.0
    lum = cv2.GaussianBlur(cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY).astype(np.float32), (0, 0), 1.0)
    rows, cols = np.nonzero(m)
    vals = lum[rows, cols]
    var = float(vals.var())
    cnts, _ = cv2.findContours(mask.astype(np.uint8), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    (cx, cy), (rw, rh), ang = cv2.minAreaRect(max(cnts, key=cv2.contourArea))
    t = np.radians(ang if rw >= rh else ang + 90.0)
    hl, hw = max(rw, rh) / 2, min(rw, rh) / 2
    a = (cols - cx) * np.cos(t) + (rows - cy) * np.sin(t)
    b = -(cols - cx) * np.sin(t) + (rows - cy) * np.cos(t)

    def r2(groups: np.ndarray) -> float:
        if var < 1e-6:
            return 0.0
        within = 0.0
        for g in np.unique(groups):
            v = vals[groups == g]
            within += float(v.var()) * len(v)
        return 1.0 - within / (var * len(vals))

    gable = (b > 0).astype(int)
    end = (hl - np.abs(a)) < (hw - np.abs(b))
    hip = np.where(end, 2 + (a > 0), gable)
    r_g, r_h = r2(gable), r2(hip)
    if max(r_g, r_h) < 0.3:
        return ("flat", round(1.0 - max(r_g, r_h), 3)) if np.sqrt(var) < 12 else ("unknown", 0.2)
    if r_h > r_g + 0.08:
        return "hip", round(r_h, 3)
    return "gable", round(r_g, 3)


def describe_region(image: np.ndarray, observation: Observation, footprint: BaseGeometry, *,
                    with_vehicles: bool = True) -> RegionDescription:
    """Image statistics inside a map footprint (local frame) of one observation."""
    if not isinstance(image, np.ndarray) or image.ndim != 3:
        raise SensingError("expected an RGB image array", where="describe_region(image)",
                           fix="pass the array the observer returned")
    mask, (c0, r0, c1, r1) = footprint_mask(observation, footprint, image.shape[:2])
    n = int(mask.sum())
    area = footprint.area if footprint.area > 0 else max(n, 1) * observation.gsd_m ** 2
    coverage = min(1.0, n * observation.gsd_m ** 2 / area) if area > 0 else 0.0
    if n == 0:
        return RegionDescription(0, 0.0, {}, {}, None, None, None, "unknown", 0.0, [], 0.0)
    crop = np.ascontiguousarray(image[r0:r1, c0:c1, :3])
    labels = label_colours(crop)[mask]
    counts = np.bincount(labels, minlength=len(COLOUR_NAMES)) / n
    fr = {COLOUR_NAMES[i]: round(float(f), 4) for i, f in enumerate(counts) if f >= 0.005}
    fam: dict[str, float] = {}
    for name, f in fr.items():
        key = colour_family(name) or name
        fam[key] = round(fam.get(key, 0.0) + f, 4)
    dom = max(fr, key=fr.__getitem__) if fr else None
    dom_f = max(fam, key=fam.__getitem__) if fam else None
    mean = tuple(int(v) for v in crop[mask].mean(axis=0))
    shape, shape_conf = roof_shape_from_pixels(crop, mask)
    vehicles: list[RegionVehicle] = []
    if with_vehicles and n * observation.gsd_m ** 2 >= 4.0:
        from worlds_flow.perception.segment_cv import OpenCVSegmenter

        pad = int(round(3.0 / observation.gsd_m))
        R0, C0 = max(0, r0 - pad), max(0, c0 - pad)
        R1, C1 = min(image.shape[0], r1 + pad), min(image.shape[1], c1 + pad)
        sub = np.ascontiguousarray(image[R0:R1, C0:C1, :3])
        res = OpenCVSegmenter().segment(sub, ["vehicle"], gsd_m=observation.gsd_m)
        for inst in res.instances:
            rr, cc = np.nonzero(inst.crop)
            col = cc.mean() + inst.bbox[0] + C0
            row = rr.mean() + inst.bbox[1] + R0
            x, y = pixels_to_map(observation, np.array(col), np.array(row))
            if footprint.buffer(0.5).contains(shapely.Point(float(x), float(y))):
                vehicles.append(RegionVehicle(inst.subtype or "vehicle",
                                              inst.attributes.get("colour", "unknown"),
                                              round(float(x), 2), round(float(y), 2),
                                              round(inst.score, 3)))
    conf = round(coverage * min(1.0, n / 400.0), 3)
    return RegionDescription(n, round(coverage, 4), fr, fam, dom, dom_f, mean, shape,  # type: ignore[arg-type]
                             shape_conf, vehicles, conf)
