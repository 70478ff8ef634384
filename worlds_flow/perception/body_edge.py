"""A vehicle body's size from its pixels, the same at every altitude and heading.

Below the altitude where a delivered pixel is a source pixel (the renderer's 0.1 m raster or an
orthophoto, upsampled to ``image_px``), every edge is smeared over about one source pixel, and the
blend of a bright body with the asphalt takes other vehicle colours (yellow on dark gray reads
orange, olive, gray). The region grown over the vehicle colours then gains a rim, and a stall
line joined to the body through such blends leaves a stub after the opening that splits them.
Each pixel of the region is placed on the line from the ground's colour to the body's; the body is
the pixels at least half body, its dark glass and the glass's blends with it (darker than half
body, they would cut off the strip beyond a window at either end).

The size is that of the rectangle with the same area and second moments as the body's share of
each pixel. The minimum rotated rectangle of a pixel mask, used before, depends on how the outline
falls on the pixel grid: it differs by heading (a body 8 degrees off the grid measured ~0.3 m more
in length + 2 x width than one 45 degrees off) and by the ratio of the delivered to the source
pixel, so the same body changed size between a low and a high view. Shares carry each edge's
sub-pixel position, so the moments depend on neither. Where body and ground cannot be told apart by
colour (a black body on asphalt), the caller keeps the region's rectangle.
"""

from __future__ import annotations

import cv2
import numpy as np

RIM_PX = 2  # the smeared edge: about one source pixel, in working pixels, plus one
GROUND_PX = 3  # the ground's colour is sampled this far beyond the rim
MIN_CONTRAST2 = 900.0  # squared RGB distance body-ground below which shares are noise (30 levels)
_MIN_SAMPLES = 8
_CHANNEL_OFFSET = np.array([0, 256, 512], np.intp)


def body_size_px(rgb: np.ndarray, labels: np.ndarray, vehicle_lut: np.ndarray, comp: np.ndarray,
                 filled: np.ndarray, x: int, y: int, body_label: int,
                 glass_label: int) -> tuple[float, float] | None:
    """Length and width (working pixels) of the body in ``comp`` (a region's mask in its bbox at
    (x, y) of the working image; ``filled``: the same with its holes filled): those of the
    rectangle with the same area and second moments as the body's share of each pixel. A
    rectangle's drawn outline fixes which pixels fall inside it only up to a pixel, differently at
    each heading and pixel size; the shares of the edge pixels carry the edge's sub-pixel
    position, so the moments do not depend on either. None when body and ground cannot be told
    apart."""
    found = _half_body_window(rgb, labels, vehicle_lut, comp, filled, x, y, body_label,
                              glass_label)
    if found is None:
        return None
    part, share, glass, outline = found
    k = np.ones((3, 3), np.uint8)
    inner = cv2.erode(part, k) > 0  # body for certain (its darker glass and seams included)
    inside = part > 0
    rim = (cv2.dilate(part, k) > 0) & ~inside  # the blend just outside the half-body edge
    weight = np.where(inner | (inside & glass), 1.0, 0.0)
    edge = inside & ~inner & ~glass
    weight[edge] = np.clip(share[edge], 0.0, 1.0)
    # Just beyond the half-body edge: inside the region's outline a pixel of half body or more
    # is not this body (it was left out of the part), so only a blend's body share counts;
    # outside the outline a blend of the body may have taken a ground colour's name (silver on
    # asphalt reads light gray at 60 % body), so its share counts in full.
    out = rim & (share < 0.5)
    weight[out] = np.clip(share[out], 0.0, 0.5)
    beyond = rim & (outline == 0)
    weight[beyond] = np.clip(share[beyond], 0.0, 1.0)
    rows, cols = np.nonzero(weight)
    wt = weight[rows, cols]
    total = float(wt.sum())
    if total <= 0.0:
        return None
    mc, mr = float(cols @ wt) / total, float(rows @ wt) / total
    dc, dr = cols - mc, rows - mr
    # each pixel is a unit square: its own spread (1/12 per axis) adds to that of the centres
    cxx = float((dc * dc) @ wt) / total + 1.0 / 12.0
    cyy = float((dr * dr) @ wt) / total + 1.0 / 12.0
    cxy = float((dc * dr) @ wt) / total
    half_tr, det = (cxx + cyy) / 2.0, cxx * cyy - cxy * cxy
    root = float(np.sqrt(max(half_tr * half_tr - det, 0.0)))
    major, minor = half_tr + root, max(half_tr - root, 0.0)
    length, width = float(np.sqrt(12.0 * major)), float(np.sqrt(12.0 * minor))
    return length, width


def _half_body_window(rgb: np.ndarray, labels: np.ndarray, vehicle_lut: np.ndarray,
                      comp: np.ndarray, filled_comp: np.ndarray, x: int, y: int, body_label: int,
                      glass_label: int) -> tuple[np.ndarray, ...] | None:
    """In a window around ``comp`` (padded by the rim and the ground ring): the pixels that are
    at least half body, or glass enclosed by them (the largest such part, holes filled), each
    pixel's body share on the line from the ground's colour to the body's, the glass pixels and
    the region's outline (``filled_comp``). None when body and ground cannot be told apart."""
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
    rim = cv2.dilate(m, k, iterations=RIM_PX)
    ground = ((cv2.dilate(rim, k, iterations=GROUND_PX) > 0) & (rim == 0)
              & (vehicle_lut[labs] == 0))
    body = (m > 0) & (labs == body_label)
    if ground.sum() < _MIN_SAMPLES or body.sum() < _MIN_SAMPLES:
        return None
    window = rgb[y0:y1, x0:x1]
    g = _median_rgb(window[ground])
    d = _median_rgb(window[body]) - g
    dd = float(d @ d)
    if dd < MIN_CONTRAST2:
        return None
    share = ((px - g) @ d) / dd
    # glass inside the outline, and its blends with the body (darker than half body, they would
    # cut off the strip of body beyond a window at either end)
    filled = np.zeros_like(m)
    filled[y - y0:y - y0 + bh, x - x0:x - x0 + bw] = filled_comp
    glass = (filled > 0) & (labs == glass_label)
    near_glass = cv2.dilate(glass.astype(np.uint8), k, iterations=RIM_PX) > 0
    keep = ((filled > 0) & ((share >= 0.5) | near_glass)).astype(np.uint8)
    n, cc, stats, _ = cv2.connectedComponentsWithStats(keep, connectivity=4)
    if n <= 1:
        return None
    part = (cc == 1 + int(np.argmax(stats[1:, cv2.CC_STAT_AREA]))).astype(np.uint8)
    cnts, _ = cv2.findContours(part, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    cv2.drawContours(part, cnts, -1, 1, thickness=cv2.FILLED)
    return part, share, glass, filled


def _median_rgb(pixels: np.ndarray) -> np.ndarray:
    """Per-channel median of uint8 RGB pixels (N x 3) as float32, equal to ``np.median``'s
    (the mean of the two middle values for an even count), by counting: no sort."""
    n = pixels.shape[0]
    counts = np.bincount((pixels + _CHANNEL_OFFSET).ravel(), minlength=768).reshape(3, 256)
    cum = np.cumsum(counts, axis=1)
    lo = (cum <= (n - 1) // 2).sum(axis=1)  # the first level past the lower middle rank
    hi = (cum <= n // 2).sum(axis=1)
    return (lo.astype(np.float32) + hi.astype(np.float32)) / np.float32(2.0)
