"""A vehicle body measured to its half-body edge, the same at every altitude.

Below the altitude where a delivered pixel is a source pixel (the renderer's 0.1 m raster or an
orthophoto, upsampled to ``image_px``), every edge is smeared over about one source pixel, and the
blend of a bright body with the asphalt takes other vehicle colours (yellow on dark gray reads
orange, olive, gray). The region grown over the vehicle colours then gains a rim, and a stall
line joined to the body through such blends leaves a stub after the opening that splits them: a
top-of-range SUV measured as a van in low views. Each pixel of the region is placed on the line
from the ground's colour to the body's; the body is the pixels at least half body (and its dark
glass), which is where its edge lies at any scale. Where body and ground cannot be told apart by
colour (a black body on asphalt), the region is kept as it is.
"""

from __future__ import annotations

import cv2
import numpy as np

RIM_PX = 2  # the smeared edge: about one source pixel, in working pixels, plus one
GROUND_PX = 3  # the ground's colour is sampled this far beyond the rim
MIN_CONTRAST2 = 900.0  # squared RGB distance body-ground below which shares are noise (30 levels)
_MIN_SAMPLES = 8


def half_body(rgb: np.ndarray, labels: np.ndarray, vehicle_lut: np.ndarray, comp: np.ndarray,
              x: int, y: int, body_label: int, glass_label: int) -> np.ndarray | None:
    """The pixels of ``comp`` (a region's mask in its bbox at (x, y) of the working image) that
    are at least half body, or glass enclosed by them: the largest such part, holes filled. None
    when body and ground cannot be told apart."""
    bh, bw = comp.shape
    h, w = labels.shape
    pad = RIM_PX + GROUND_PX
    y0, x0, y1, x1 = max(0, y - pad), max(0, x - pad), min(h, y + bh + pad), min(w, x + bw + pad)
    m = np.zeros((y1 - y0, x1 - x0), np.uint8)
    m[y - y0:y - y0 + bh, x - x0:x - x0 + bw] = comp
    labs = labels[y0:y1, x0:x1]
    px = rgb[y0:y1, x0:x1].astype(np.float32)
    k = np.ones((3, 3), np.uint8)
    # the ground just beyond the smeared edge (the pixels next to the region are blends too)
    ground = ((cv2.dilate(m, k, iterations=pad) > 0) & (cv2.dilate(m, k, iterations=RIM_PX) == 0)
              & (vehicle_lut[labs] == 0))
    body = (m > 0) & (labs == body_label)
    if ground.sum() < _MIN_SAMPLES or body.sum() < _MIN_SAMPLES:
        return None
    g = np.median(px[ground], axis=0)
    d = np.median(px[body], axis=0) - g
    dd = float(d @ d)
    if dd < MIN_CONTRAST2:
        return None
    share = ((px - g) @ d) / dd
    keep = ((m > 0) & ((share >= 0.5) | (labs == glass_label))).astype(np.uint8)
    n, cc, stats, _ = cv2.connectedComponentsWithStats(keep, connectivity=4)
    if n <= 1:
        return None
    part = (cc == 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))).astype(np.uint8)
    cnts, _ = cv2.findContours(part, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    cv2.drawContours(part, cnts, -1, 1, thickness=cv2.FILLED)
    return part[y - y0:y - y0 + bh, x - x0:x - x0 + bw] > 0
