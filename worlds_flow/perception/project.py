"""Masks -> map-frame detections, with the observation's georeference (paper §III-B: "the resulting
masks are projected into the map frame, so that detections enter the graph in the coordinate frame
of the prior").

Pixel (col, row) centre maps to x = x_min + (col + 0.5) * gsd, y = y_max - (row + 0.5) * gsd
(records.Observation). A mask's outer contours are traced through pixel centres, so each polygon is
grown by half a pixel to cover the mask's area, then simplified to half a pixel.
"""

from __future__ import annotations

from collections.abc import Iterable

import cv2
import numpy as np
import shapely
from shapely.geometry import Polygon
from shapely.geometry.base import BaseGeometry

from worlds_flow.perception.types import Instance
from worlds_flow.records import Observation
from worlds_flow.sws.runtime import Detection


def pixels_to_map(obs: Observation, cols: np.ndarray, rows: np.ndarray) -> tuple[np.ndarray,
                                                                                   np.ndarray]:
    """Pixel coordinates (may be fractional; integers are pixel centres) -> map metres."""
    x = obs.x_min + (np.asarray(cols, dtype=float) + 0.5) * obs.gsd_m
    y = obs.y_max - (np.asarray(rows, dtype=float) + 0.5) * obs.gsd_m
    return x, y


def map_to_pixels(obs: Observation, x: np.ndarray, y: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Map metres -> fractional pixel (col, row); the inverse of `pixels_to_map`."""
    col = (np.asarray(x, dtype=float) - obs.x_min) / obs.gsd_m - 0.5
    row = (obs.y_max - np.asarray(y, dtype=float)) / obs.gsd_m - 0.5
    return col, row


def mask_footprint(inst: Instance, obs: Observation) -> BaseGeometry:
    """The instance's mask as a (Multi)Polygon in the local frame (empty if the mask is empty)."""
    crop = inst.crop.astype(np.uint8)
    if crop.size == 0 or not crop.any():
        return Polygon()
    c0, r0, _, _ = inst.bbox
    cnts, _ = cv2.findContours(np.pad(crop, 1), cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    polys: list[BaseGeometry] = []
    for c in cnts:
        pts = c.reshape(-1, 2).astype(float) - 1.0  # undo the pad
        if len(pts) < 3:
            x, y = pixels_to_map(obs, pts[:, 0] + c0, pts[:, 1] + r0)
            polys.append(shapely.MultiPoint(np.column_stack([x, y])).buffer(obs.gsd_m / 2,
                                                                           cap_style="square"))
            continue
        x, y = pixels_to_map(obs, pts[:, 0] + c0, pts[:, 1] + r0)
        polys.append(shapely.make_valid(Polygon(np.column_stack([x, y]))))
    geom = shapely.union_all(polys).buffer(obs.gsd_m / 2, join_style="mitre")
    return geom.simplify(obs.gsd_m / 2)


def project(instances: Iterable[Instance], observation: Observation,
            min_area_m2: float = 0.0) -> list[Detection]:
    """Segmenter instances -> map-frame `Detection`s for the perception writer.

    The class and subtype are the instance's (from its concept); attributes carry over (colour,
    vehicle type, roof shape). Empty masks and footprints under ``min_area_m2`` are dropped."""
    out: list[Detection] = []
    for inst in instances:
        fp = mask_footprint(inst, observation)
        if fp.is_empty or fp.area < max(min_area_m2, 1e-6):
            continue
        if fp.geom_type == "MultiPolygon":  # keep the main part: one detection is one object
            fp = max(fp.geoms, key=lambda g: g.area)
        out.append(Detection(
            concept=inst.concept, cls=inst.cls, subtype=inst.subtype,
            attributes={k: str(v) for k, v in inst.attributes.items()},
            footprint_wkt=shapely.to_wkt(fp, rounding_precision=3, trim=True),
            score=float(min(max(inst.score, 0.0), 1.0)), observation_ref=observation.ref))
    return out
