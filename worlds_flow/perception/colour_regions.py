"""The colour regions of one image, found once and shared by the concepts of a call: every pixel
labelled with a palette colour, then connected regions of a colour group measured (size, fill,
dark glass, white lines, colour) and kept where they pass the tests of a kind: vehicle bodies,
pools, tree canopies, courts, parking lots, roofs. Apart from `segment_cv` because this is what
the pixels hold; `segment_cv` reads the concepts asked and answers them with scored instances
from these regions (the rules per kind are in its module doc)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import cv2
import numpy as np

from worlds_flow.perception.body_edge import body_size_px
from worlds_flow.perception.lexicon import COLOUR_NAMES, ConceptSpec, colour_matches, label_colours
from worlds_flow.perception.types import Instance

WORK_GSD_M = 0.1
# Regions include the blended edge pixels around an object, so the rotated rectangle of a mask is
# about one source pixel too large; measured against synthetic renders at 30-120 m (mean +0.1 m in
# length, +0.14 m in width). Real cameras blur differently: recalibrate for real imagery. Used
# where a body cannot be told from the ground by colour (black ones); the others are measured by
# `body_edge.body_size_px`, which needs no bias.
SIZE_BIAS_M = 0.12
_IDX = {n: i for i, n in enumerate(COLOUR_NAMES)}
# Share of a (non-black) vehicle's outline that is dark glass: at least this much for a car-sized
# body, less for a long one (a van, truck or bus has glass at one end only).
GLASS_MIN, GLASS_MIN_LONG = 0.025, 0.018

# Colour groups a region is grown in: shades that blur into each other at object edges, but never
# a ground colour (asphalt is dark gray, pavements light gray, lawns light green).
VEHICLE_GROUPS: tuple[tuple[str, ...], ...] = (
    ("black",), ("gray",), ("silver",), ("white",), ("red", "dark red"), ("orange",),
    ("yellow",), ("beige",), ("brown",), ("green",), ("blue", "dark blue"), ("light blue",),
    ("purple",), ("pink",), ("cyan",), ("terracotta",), ("olive",),
)
ROOF_GROUPS: tuple[tuple[str, ...], ...] = (
    ("dark gray",), ("gray",), ("light gray",), ("silver", "white"),
    ("red", "dark red", "terracotta"), ("brown",), ("beige",), ("green", "olive"),
    ("orange",), ("blue", "dark blue", "light blue"),
)
COURT_COLOURS = ("green", "blue", "terracotta", "orange")
ROOF_EAVES_SHARE = 0.4  # share of the outline that must be an eaves line (precision vs recall)


@dataclass
class Blob:
    """A candidate region at working scale: filled mask in its bbox, stats, colour."""

    crop: np.ndarray  # bool, filled
    bbox: tuple[int, int, int, int]  # working-scale c0, r0, c1, r1
    colour: str
    length_m: float
    width_m: float
    fill: float
    inner_dark: float
    inner_white: float
    area_m2: float


def _lut(names: Sequence[str]) -> np.ndarray:
    lut = np.zeros(256, dtype=np.uint8)
    for n in names:
        lut[_IDX[n]] = 255
    return lut


VEHICLE_LUT = _lut(sorted({n for g in VEHICLE_GROUPS for n in g}))


class ColourRegions:
    """Per-image working state, shared by the concepts of one call (labels computed once)."""

    def __init__(self, image: np.ndarray, gsd: float, work_gsd: float = WORK_GSD_M) -> None:
        self.image = image
        self.gsd = gsd
        h, w = image.shape[:2]
        self.s = max(1, int(work_gsd / gsd + 0.25))
        if self.s > 1:
            self.work = cv2.resize(image, (w // self.s, h // self.s), interpolation=cv2.INTER_AREA)
        else:
            self.work = image
        self.wg = gsd * (w / self.work.shape[1])
        self.labels = label_colours(self.work)
        self._cache: dict[str, list[Blob]] = {}
        self._lum: np.ndarray | None = None

    # blobs ----------------------------------------------------------------------------------
    def _blobs(self, groups: Sequence[Sequence[str]], *, min_m2: float, max_m2: float,
               open_px: int, max_extent_m: float) -> list[Blob]:
        out: list[Blob] = []
        px2 = self.wg * self.wg
        kernel = np.ones((open_px, open_px), np.uint8) if open_px > 1 else None
        black = self.labels == _IDX["black"]
        white = self.labels == _IDX["white"]
        for group in groups:
            mask = _lut(group)[self.labels]
            if kernel is not None:
                mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, kernel)
            n, cc, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=4)
            if n <= 1:
                continue
            area_m2 = stats[1:, cv2.CC_STAT_AREA] * px2
            ext = np.maximum(stats[1:, cv2.CC_STAT_WIDTH], stats[1:, cv2.CC_STAT_HEIGHT]) * self.wg
            ok = np.flatnonzero((area_m2 >= min_m2 * 0.7) & (area_m2 <= max_m2) &
                                (ext <= max_extent_m))
            for k in ok + 1:
                x, y, bw, bh = (int(v) for v in stats[k, :4])
                comp = cc[y:y + bh, x:x + bw] == k
                filled = _fill_holes(comp)
                farea = int(filled.sum())
                if farea * px2 < min_m2:
                    continue
                cnts, _ = cv2.findContours(filled.astype(np.uint8), cv2.RETR_EXTERNAL,
                                           cv2.CHAIN_APPROX_SIMPLE)
                (_, _), (rw, rh), _ = cv2.minAreaRect(max(cnts, key=cv2.contourArea))
                rw, rh = rw + 1.0, rh + 1.0
                length, width = max(rw, rh) * self.wg, min(rw, rh) * self.wg
                labs = self.labels[y:y + bh, x:x + bw]
                names, counts = np.unique(labs[comp], return_counts=True)
                colour = COLOUR_NAMES[int(names[np.argmax(counts)])]
                inner = filled & ~comp
                out.append(Blob(
                    crop=filled, bbox=(x, y, x + bw, y + bh), colour=colour, length_m=length,
                    width_m=width, fill=farea / max(rw * rh, 1.0),
                    inner_dark=float((black[y:y + bh, x:x + bw] & inner).sum()) / farea,
                    inner_white=float((white[y:y + bh, x:x + bw] & filled).sum()) / farea,
                    area_m2=farea * px2))
        return out

    def vehicles(self) -> list[Blob]:
        """Vehicle bodies: connected components over the union of vehicle colours (body and dark
        glass together), then size, fill and glass tests per region. A region too large to be a
        vehicle (a body touching a paint line, say) is opened by ~0.4 m, which removes thin lines
        and their blended fringes, and its parts are tested again."""
        if "vehicle" not in self._cache:
            mask = VEHICLE_LUT[self.labels]
            k = max(2, int(round(0.4 / self.wg)))
            blobs = self._components(mask, min_m2=3.5, max_m2=36.0, max_extent_m=14.5,
                                     split_open_px=k)
            self._cache["vehicle"] = [b for b in blobs if _is_vehicle(b)]
        return self._cache["vehicle"]

    def _components(self, mask: np.ndarray, *, min_m2: float, max_m2: float,
                    max_extent_m: float, split_open_px: int = 0, x0: int = 0,
                    y0: int = 0) -> list[Blob]:
        px2 = self.wg * self.wg
        n, cc, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=4)
        if n <= 1:
            return []
        area_m2 = stats[1:, cv2.CC_STAT_AREA] * px2
        ext = np.maximum(stats[1:, cv2.CC_STAT_WIDTH], stats[1:, cv2.CC_STAT_HEIGHT]) * self.wg
        ok = (area_m2 >= min_m2) & (area_m2 <= max_m2) & (ext <= max_extent_m)
        out: list[Blob] = []
        for k in np.flatnonzero(ok) + 1:
            x, y, bw, bh = (int(v) for v in stats[k, :4])
            blob = self._blob(cc[y:y + bh, x:x + bw] == k, x + x0, y + y0)
            if split_open_px and not _is_vehicle(blob):
                out += self._split(cc[y:y + bh, x:x + bw] == k, x + x0, y + y0, min_m2, max_m2,
                                   max_extent_m, split_open_px)
            else:
                out.append(blob)
        if split_open_px:
            too_big = (area_m2 > max_m2) | (ext > max_extent_m)
            big = np.flatnonzero(too_big) + 1
            for k in big:
                x, y, bw, bh = (int(v) for v in stats[k, :4])
                out += self._split(cc[y:y + bh, x:x + bw] == k, x + x0, y + y0, min_m2, max_m2,
                                   max_extent_m, split_open_px)
        return out

    def _split(self, comp: np.ndarray, x: int, y: int, min_m2: float, max_m2: float,
               max_extent_m: float, k: int) -> list[Blob]:
        # holes first (glass cut off by blended rings), so the opening cannot hollow a body
        opened = cv2.morphologyEx(_fill_holes(comp).astype(np.uint8) * 255, cv2.MORPH_OPEN,
                                  np.ones((k, k), np.uint8))
        return self._components(opened, min_m2=min_m2, max_m2=max_m2,
                                max_extent_m=max_extent_m, x0=x, y0=y)

    def _blob(self, comp: np.ndarray, x: int, y: int) -> Blob:
        """Measure one region (``comp``: its mask in its bbox at (x, y), working scale)."""
        bh, bw = comp.shape
        filled = _fill_holes(comp)
        farea = int(filled.sum())
        rw, rh = _rect_px(filled)
        box = self.labels[y:y + bh, x:x + bw]
        labs = box[comp]
        counts = np.bincount(labs, minlength=len(COLOUR_NAMES))
        colour = COLOUR_NAMES[int(np.argmax(counts))]
        # dark glass anywhere inside the outline (a window may be its own component, cut off
        # from the body by a ring of blended pixels)
        dark = float((box[filled] == _IDX["black"]).sum()) / max(farea, 1) if colour != "black" \
            else 0.0
        length, width = max(rw, rh) * self.wg - SIZE_BIAS_M, min(rw, rh) * self.wg - SIZE_BIAS_M
        fill, area_m2 = farea / max(rw * rh, 1.0), farea * self.wg * self.wg
        # the body measurement only where the size can still decide (most regions of a view
        # fail a test that does not depend on it)
        size = body_size_px(self.work, self.labels, VEHICLE_LUT, comp, filled, x, y,
                            _IDX[colour], _IDX["black"]) if colour != "black" and _may_be_vehicle(
                                colour, fill, area_m2, dark) else None
        if size is not None:
            length, width = size[0] * self.wg, size[1] * self.wg
        return Blob(crop=filled, bbox=(x, y, x + bw, y + bh), colour=colour,
                     length_m=length, width_m=width, fill=fill, inner_dark=dark, inner_white=0.0,
                     area_m2=area_m2)

    def pools(self) -> list[Blob]:
        if "pool" not in self._cache:
            blobs = self._blobs((("cyan", "light blue"),), min_m2=6.0, max_m2=2500.0,
                                open_px=3, max_extent_m=120.0)
            self._cache["pool"] = [b for b in blobs if b.fill >= 0.6]
        return self._cache["pool"]

    def trees(self) -> list[Blob]:
        if "tree" not in self._cache:
            self._cache["tree"] = self._blobs((("dark green",),), min_m2=3.0, max_m2=2000.0,
                                              open_px=3, max_extent_m=80.0)
        return self._cache["tree"]

    def courts(self, colour: str | None = None) -> list[Blob]:
        out: list[Blob] = []
        for group in [(c,) for c in COURT_COLOURS]:
            if colour and not any(colour_matches(colour, n) for n in group):
                continue
            key = f"court:{group}"
            if key not in self._cache:
                blobs = self._blobs([group], min_m2=150.0, max_m2=3500.0, open_px=3,
                                    max_extent_m=90.0)
                self._cache[key] = [b for b in blobs if b.fill >= 0.8 and b.inner_white >= 0.004]
            out += self._cache[key]
        return out

    def roofs(self, colour: str | None = None) -> list[Blob]:
        """Roof regions, grown only in the colour groups an asked colour can match."""
        out: list[Blob] = []
        for group in ROOF_GROUPS:
            if colour and not any(colour_matches(colour, n) for n in group):
                continue
            key = f"roof:{group}"
            if key not in self._cache:
                blobs = self._blobs([group], min_m2=15.0, max_m2=6000.0, open_px=5,
                                    max_extent_m=150.0)
                self._cache[key] = [b for b in blobs if b.fill >= 0.7 and b.inner_white < 0.01
                                    and self._eaves_line(b) >= ROOF_EAVES_SHARE]
            out += self._cache[key]
        return out

    def _eaves_line(self, b: Blob) -> float:
        """Share of a region's outline that is a thin dark line (eaves / parapet seen from
        above): just outside it the image is darker than the region, a little further out it
        is lighter again. Open ground between roads fails (the road beyond is as dark)."""
        if self._lum is None:
            self._lum = cv2.cvtColor(self.work, cv2.COLOR_RGB2GRAY).astype(np.int16)
        c0, r0, c1, r1 = b.bbox
        pad = 6
        H, W = self._lum.shape
        R0, C0, R1, C1 = max(0, r0 - pad), max(0, c0 - pad), min(H, r1 + pad), min(W, c1 + pad)
        m = np.zeros((R1 - R0, C1 - C0), np.uint8)
        m[r0 - R0:r1 - R0, c0 - C0:c1 - C0] = b.crop
        lum = self._lum[R0:R1, C0:C1]
        d1 = cv2.dilate(m, np.ones((3, 3), np.uint8))
        d2 = cv2.dilate(m, np.ones((7, 7), np.uint8))
        ring1 = (d1 > 0) & (m == 0)
        if not ring1.any():
            return 0.0
        inside = float(np.median(lum[m > 0]))
        # for each ring pixel, the pixel 2-3 px further out along the outward direction is
        # approximated by the maximum over the outer band in its 5x5 neighbourhood
        outer = cv2.dilate(np.where((d2 > 0) & (d1 == 0), lum, 0).astype(np.uint8),
                           np.ones((5, 5), np.uint8)).astype(np.int16)
        r1v = lum[ring1]
        dark = r1v < 0.86 * inside
        thin = outer[ring1] > r1v + 12
        return float((dark & thin).mean())

    def parking(self) -> list[Blob]:
        if "parking" not in self._cache:
            white = _lut(("white", "silver"))[self.labels]
            k = max(3, int(round(0.5 / self.wg)) | 1)
            thin = cv2.subtract(white, cv2.morphologyEx(white, cv2.MORPH_OPEN,
                                                        np.ones((k, k), np.uint8)))
            d = max(3, int(round(1.6 / self.wg)) | 1)
            region = cv2.morphologyEx(thin, cv2.MORPH_CLOSE, np.ones((d, d), np.uint8))
            n, cc, stats, _ = cv2.connectedComponentsWithStats(region, connectivity=8)
            out = []
            px2 = self.wg * self.wg
            for i in range(1, n):
                x, y, bw, bh, a = (int(v) for v in stats[i])
                if a * px2 < 40.0:
                    continue
                comp = _fill_holes(cc[y:y + bh, x:x + bw] == i)
                lines = thin[y:y + bh, x:x + bw] > 0
                if lines.sum() < 0.04 * comp.sum():  # a few stray lines are not a lot
                    continue
                out.append(Blob(comp, (x, y, x + bw, y + bh), "white", bw * self.wg,
                                 bh * self.wg, 1.0, 0.0, float(lines.mean()), a * px2))
            self._cache["parking"] = out
        return self._cache["parking"]

    # output ---------------------------------------------------------------------------------
    def instance(self, spec: ConceptSpec, b: Blob, cls: str, subtype: str | None,
                 score: float, attrs: dict[str, str]) -> Instance:
        """Scale a working-scale blob back to a full-resolution instance."""
        h, w = self.image.shape[:2]
        c0, r0, c1, r1 = b.bbox
        fx = w / self.work.shape[1]
        fy = h / self.work.shape[0]
        C0, R0 = int(round(c0 * fx)), int(round(r0 * fy))
        C1, R1 = min(w, int(round(c1 * fx))), min(h, int(round(r1 * fy)))
        if (fx, fy) == (1.0, 1.0):
            crop = b.crop
        else:
            up = cv2.resize(b.crop.astype(np.uint8) * 255, (C1 - C0, R1 - R0),
                            interpolation=cv2.INTER_LINEAR)
            crop = up > 127
        attrs = {**attrs, "concept_kind": spec.kind}
        return Instance(spec.text, cls, subtype, attrs, crop, float(score), (C0, R0, C1, R1),
                        (h, w))


def _is_vehicle(b: Blob) -> bool:
    return (1.3 <= b.width_m <= 3.0 and 2.8 <= b.length_m <= 13.5
            and b.length_m / b.width_m >= 1.6 and _may_be_vehicle(b.colour, b.fill, b.area_m2,
                                                                  b.inner_dark)
            and (b.colour == "black" or b.inner_dark >= (GLASS_MIN if b.length_m < 7.0
                                                         else GLASS_MIN_LONG)))


def _may_be_vehicle(colour: str, fill: float, area_m2: float, inner_dark: float) -> bool:
    """The vehicle tests that do not depend on the measured length and width."""
    return (fill >= 0.72 and 3.5 <= area_m2 <= 36.0
            and (colour == "black" or inner_dark >= min(GLASS_MIN, GLASS_MIN_LONG)))


def _rect_px(filled: np.ndarray) -> tuple[float, float]:
    """Sides (pixels) of a region's minimum rotated rectangle, counting its edge pixels whole."""
    cnts, _ = cv2.findContours(filled.astype(np.uint8), cv2.RETR_EXTERNAL,
                               cv2.CHAIN_APPROX_SIMPLE)
    (_, _), (rw, rh), _ = cv2.minAreaRect(max(cnts, key=cv2.contourArea))
    return rw + 1.0, rh + 1.0


def _fill_holes(comp: np.ndarray) -> np.ndarray:
    """Fill interior holes of a binary region (windows, court lines) via its outer contours."""
    m = comp.astype(np.uint8)
    cnts, _ = cv2.findContours(m, cv2.RETR_EXTERNAL, cv2.CHAIN_APPROX_SIMPLE)
    out = np.zeros_like(m)
    cv2.drawContours(out, cnts, -1, 1, thickness=cv2.FILLED)
    return out.astype(bool) | comp

