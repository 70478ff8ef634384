"""OpenStreetMap -> prior layer: one streaming pyosmium pass, then vectorised shapely.

Pipeline (timings of each phase land in ``prior.stats["timings_s"]``):

1. parse (`sws.osm_pass`): ``osmium.FileProcessor(...).with_locations().with_areas()`` streams
   nodes, ways and the areas libosmium assembles from closed ways and multipolygon relations.
   Nodes that cannot
   be objects (no name, brand or natural=* tag), ways that cannot be lines (no highway,
   railway or waterway key) and areas without a key the area rule reads (`classify.AREA_KEYS`)
   are dropped in C++ (``KeyFilter``, after the area assembler has seen them), so Python touches
   only candidates; geometry is built in C++ as WKB
   (``osmium.geom.WKBFactory``). Each line way is checked for nodes missing from the file
   (clipped extracts): those ways are skipped and counted in ``stats["incomplete_ways"]``
   (``stats["ways"]``: line ways read).
2. classify: `sws.classify` (documented tag -> class rule), once per distinct tag map: objects
   with equal tags share one record (class, read-only tags and name fields).
3. clip: to the area of interest (explicit bbox, else the file header's bbox: real extracts spill
   far beyond it), in WGS84, with vectorised ``shapely.contains``/``intersection``.
4. project: all coordinates at once through `LocalFrame.to_local` (ENU metres around the bbox
   centre), ``shapely.set_coordinates``.
5. objects and names: the `WorldObject` records and the name index (`sws.names.NameIndex`), cached
   with the prior so no query builds it.

Footprint relations are not part of the build: the prior computes an object's relations when they
are first asked (`sws.relations.RelationIndex`), and a whole-map pass only where a whole-map
figure is asked for (relation counts, exports).

`load_prior` wraps this with the on-disk cache (`sws.cache`), keyed by the content hash of
(file bytes, loader options, code version).
"""

from __future__ import annotations

import hashlib
import json
import math
import time
import warnings
from pathlib import Path
from typing import Any

import numpy as np
import shapely

from worlds_flow.datafile import no_gc
from worlds_flow.errors import MapError
from worlds_flow.geo import LocalFrame
from worlds_flow.sws import cache  # every load and content hash uses it: imported with the loader
from worlds_flow.sws.model import prior_objects
from worlds_flow.sws.names import NameIndex
from worlds_flow.sws.osm_pass import BBox, read_osm
from worlds_flow.sws.prior import PriorLayer

SUFFIXES = (".osm", ".osm.pbf", ".pbf", ".osm.bz2", ".osm.gz", ".osm.xml")
LOADER_VERSION = 7
"""Version of what the loader produces (ids, classes, names, tags, geometry, relations). Bump it
whenever that output changes: it is part of every prior's content hash, so cached priors and the
hashes that runs and episode sets record stay honest, while refactors that change nothing keep
the hash. tests/sws/test_real_maps.py pins a fingerprint of the output to this number."""


def code_version() -> str:
    """The code part of the content hash: loader output version and cache format."""
    return f"loader-v{LOADER_VERSION}-cache-v{cache.CACHE_FORMAT}"


def parse_bbox(spec: str | BBox | None, *, where: str = "--bbox") -> BBox | None:
    """``"W,S,E,N"`` or a 4-tuple -> a validated WGS84 bbox (MapError naming the argument)."""
    if spec is None:
        return None
    if isinstance(spec, str):
        parts = [p for p in spec.replace(" ", "").split(",") if p]
        try:
            vals = [float(p) for p in parts]
        except ValueError:
            vals = []
        if len(vals) != 4:
            raise MapError(
                f"bbox {spec!r} is not four numbers",
                where=where,
                fix="write it as W,S,E,N in degrees, e.g. -0.11,51.51,-0.09,51.52",
            )
    else:
        vals = [float(v) for v in spec]
        if len(vals) != 4:
            raise MapError(
                f"bbox {spec!r} does not have 4 values", where=where, fix="pass (W, S, E, N)"
            )
    w, s, e, n = vals
    if not all(math.isfinite(v) for v in vals) or not (-180 <= w < e <= 180 and -90 <= s < n <= 90):
        raise MapError(
            f"bbox {tuple(vals)} is not a valid W,S,E,N box",
            where=where,
            fix="need -180 <= W < E <= 180 and -90 <= S < N <= 90 (degrees)",
        )
    return (w, s, e, n)


def _check_path(path: str | Path) -> Path:
    p = Path(path)
    if not p.exists():
        raise MapError(
            "map file not found",
            where=str(p),
            fix="pass an .osm / .osm.pbf / .osm.bz2 / .osm.gz file, 'demo', or a ../shared map "
            "stem "
            "such as london_city",
        )
    if not p.is_file():
        raise MapError("map path is not a file", where=str(p), fix="pass the path of an OSM file")
    if not p.name.lower().endswith(SUFFIXES):
        raise MapError(
            f"unsupported map file type {p.suffix!r}",
            where=str(p),
            fix=f"use one of {', '.join(SUFFIXES)}",
        )
    return p


def content_hash(path: Path, bbox: BBox | None) -> str:
    """sha256 over (file bytes, loader options, code version): the prior's identity."""
    h = hashlib.sha256()
    with path.open("rb") as f:
        while chunk := f.read(1 << 20):
            h.update(chunk)
    h.update(json.dumps({"bbox": bbox, "code": code_version()}, sort_keys=True).encode())
    return h.hexdigest()


def load_prior(
    path: str | Path, bbox: BBox | str | None = None, *, use_cache: bool = True
) -> PriorLayer:
    """Load (or fetch from the cache) the prior layer of an OSM file, clipped to ``bbox``.

    ``bbox`` is (W, S, E, N) in WGS84 degrees; default: the file header's bbox. Raises MapError for
    a
    missing, unsupported or corrupt file and for a bbox with nothing in it.
    """
    t0 = time.perf_counter()
    p = _check_path(path)
    box = parse_bbox(bbox, where="bbox")
    key = content_hash(p, box)
    state = "miss" if use_cache else "off"
    if use_cache:
        try:
            hit = cache.load(key, source=str(p))
        except OSError as e:  # no usable cache folder: build without it (slower, same prior)
            warnings.warn(f"prior cache unavailable ({e}); building without it",
                          cache.CacheWarning, stacklevel=2)
            hit, state = None, "unavailable"
        if hit is not None:
            hit.stats["cache"] = "hit"
            hit.stats["load_s"] = round(time.perf_counter() - t0, 4)
            return hit
    prior = build_prior(p, box, content_hash=key)
    prior.stats["cache"] = state
    if state == "miss":
        try:
            cache.save(prior)
        except OSError as e:  # a read-only or full cache folder costs speed, not the load
            warnings.warn(f"cannot write the prior cache ({e})", cache.CacheWarning, stacklevel=2)
    prior.stats["load_s"] = round(time.perf_counter() - t0, 4)
    return prior


def _clip(geoms: np.ndarray, box: BBox) -> tuple[np.ndarray, np.ndarray]:
    """Geometries clipped to ``box`` (WGS84); returns (clipped, kept mask). Areas stay areas, lines
    lines."""
    # Envelopes decide all but the objects near the box's edge (2 % of porto's): an envelope in
    # the box's interior is contained, one apart from the box misses it; NaN (empty) envelopes
    # and the rest take GEOS's predicates.
    w, s, e, n = box
    b = shapely.bounds(geoms)
    within = (b[:, 0] > w) & (b[:, 2] < e) & (b[:, 1] > s) & (b[:, 3] < n)
    apart = (b[:, 2] < w) | (b[:, 0] > e) | (b[:, 3] < s) | (b[:, 1] > n)
    edge = np.flatnonzero(~(within | apart))
    aoi = shapely.box(*box)
    shapely.prepare(aoi)
    inside, hit = within.copy(), within.copy()
    inside[edge] = shapely.contains(aoi, geoms[edge])
    hit[edge] = shapely.intersects(aoi, geoms[edge])
    spill = hit & ~inside
    out = geoms.copy()
    if spill.any():
        dims = shapely.get_dimensions(geoms[spill])
        cut = shapely.intersection(geoms[spill], aoi)
        # Keep only the part of the original dimension (an intersection may add stray points/lines).
        fixed = np.array([_same_dim(g, d) for g, d in zip(cut, dims, strict=True)], dtype=object)
        out[spill] = fixed
    keep = hit & ~shapely.is_empty(out)
    return out, keep


def _same_dim(g: shapely.Geometry, dim: int) -> shapely.Geometry:
    if shapely.get_dimensions(g) == dim and g.geom_type != "GeometryCollection":
        return g
    parts = [p for p in shapely.get_parts(g) if shapely.get_dimensions(p) == dim]
    if not parts:
        return shapely.Polygon() if dim == 2 else shapely.LineString()
    if dim == 2:
        return shapely.union_all(parts)
    return shapely.line_merge(shapely.multilinestrings(parts)) if len(parts) > 1 else parts[0]


def _centroids(geoms: np.ndarray) -> np.ndarray:
    """A point on each object: centroid; mid-length point for lines; inside point for concave
    areas."""
    n = len(geoms)
    out = np.zeros((n, 2))
    if n == 0:
        return out
    tid = shapely.get_type_id(geoms)
    lineal = np.isin(tid, (1, 5))
    point = tid == 0
    rest = ~(lineal | point)  # a point is its own centroid; a line's is not used
    out[point] = shapely.get_coordinates(geoms[point])
    out[rest] = shapely.get_coordinates(shapely.centroid(geoms[rest]))
    if lineal.any():
        out[lineal] = shapely.get_coordinates(
            shapely.line_interpolate_point(geoms[lineal], 0.5, normalized=True)
        )
    areal = np.isin(tid, (3, 6))
    if areal.any():
        idx = np.flatnonzero(areal)
        ok = shapely.contains_xy(geoms[idx], out[idx, 0], out[idx, 1])
        bad = idx[~ok]
        if bad.size:
            out[bad] = shapely.get_coordinates(shapely.point_on_surface(geoms[bad]))
    return out


def build_prior(path: Path, bbox: BBox | None, *, content_hash: str = "uncached") -> PriorLayer:
    """Parse, classify, clip, project and relate (no cache). See the module docstring."""
    with no_gc():
        return _build_prior(path, bbox, content_hash=content_hash)


def _build_prior(path: Path, bbox: BBox | None, *, content_hash: str) -> PriorLayer:
    t = time.perf_counter()
    parse_cpu = time.process_time()
    timings: dict[str, float] = {}
    col, header_bbox = read_osm(path)
    timings["parse"] = time.perf_counter() - t
    parse_cpu = time.process_time() - parse_cpu  # all threads: libosmium's reader pool too

    t1 = time.perf_counter()
    # one vectorised from_wkb over the bytes (4x faster than shapely's hex path)
    line_area = shapely.from_wkb(col.wkb) if col.wkb else np.zeros(0, dtype=object)
    col.wkb.clear()  # the geometries hold it now: lower peak RSS
    pts = shapely.points(col.point_lonlat()) if col.pt_ids else np.zeros(0, dtype=object)
    geoms = np.concatenate([np.asarray(line_area, dtype=object), np.asarray(pts, dtype=object)])
    ids = col.ids + col.pt_ids
    records = col.records + col.pt_records
    if len(geoms):
        # single-part MultiPolygons left (the parse unwraps little-endian ones) become Polygons
        single = (shapely.get_type_id(geoms) == 6) & (shapely.get_num_geometries(geoms) == 1)
        geoms[single] = shapely.get_geometry(geoms[single], 0)
        invalid = ~shapely.is_valid(geoms)
        if invalid.any():
            geoms[invalid] = shapely.make_valid(geoms[invalid])
    timings["geometry"] = time.perf_counter() - t1

    box = bbox or header_bbox
    if box is None:  # an .osm without <bounds>: the data's own extent
        if not len(geoms):
            raise MapError(
                "the file holds no mappable objects",
                where=str(path),
                fix="use an extract with buildings, roads or named places",
            )
        b = shapely.total_bounds(geoms)
        box = (float(b[0]), float(b[1]), float(b[2]), float(b[3]))
    t2 = time.perf_counter()
    if len(geoms):
        geoms, keep = _clip(geoms, box)
    else:
        keep = np.zeros(0, dtype=bool)
    if not keep.any():
        where = f"{path} (bbox {','.join(f'{v:.5f}' for v in box)})"
        raise MapError(
            "no map objects inside the area of interest",
            where=where,
            fix="pass a --bbox W,S,E,N that overlaps the map "
            "(the file header's bbox is the default)",
        )
    kidx = np.flatnonzero(keep)
    geoms = geoms[kidx]
    timings["clip"] = time.perf_counter() - t2

    t3 = time.perf_counter()
    frame = LocalFrame.around_bbox(*box)
    coords = shapely.get_coordinates(geoms)
    x, y = frame.to_local(coords[:, 0], coords[:, 1])
    geoms = shapely.set_coordinates(geoms.copy(), np.column_stack([x, y]))
    timings["project"] = time.perf_counter() - t3

    t4 = time.perf_counter()
    if len(kidx) < len(ids):  # the clip dropped some: keep the columns aligned with geoms
        pick = kidx.tolist()
        ids, records = (list(map(col_.__getitem__, pick)) for col_ in (ids, records))
    # the columns, unzipped in C: objects with equal tags share their records' views
    tags, names, classified = zip(*records, strict=True)
    classes, subs, alsos = zip(*classified, strict=True)
    c = _centroids(geoms)
    cents = list(zip(c[:, 0].tolist(), c[:, 1].tolist(), strict=True))  # tuples, made in C
    objects = prior_objects(ids, classes, subs, geoms, names, tags, alsos, cents)
    timings["objects"] = time.perf_counter() - t4
    t6 = time.perf_counter()
    name_index = NameIndex.build(names, len(objects))
    timings["names"] = time.perf_counter() - t6

    by_class: dict[str, int] = {}
    for c in classes:
        by_class[c] = by_class.get(c, 0) + 1
    stats: dict[str, Any] = {
        "objects": len(objects),
        "by_class": dict(sorted(by_class.items(), key=lambda kv: (-kv[1], kv[0]))),
        "ways": col.ways,
        "incomplete_ways": col.incomplete_ways,
        "areas_read": col.areas_read,
        "dropped_outside_bbox": int(len(keep) - keep.sum()),
        "bbox_source": "argument" if bbox else ("header" if header_bbox else "data extent"),
        "timings_s": {k2: round(v, 4) for k2, v in timings.items()},
        "parse_cpu_s": round(parse_cpu, 4),
        "build_s": round(time.perf_counter() - t, 4),
    }
    prior = PriorLayer(
        objects=objects,
        frame=frame,
        content_hash=content_hash,
        source=str(path),
        bbox_wgs84=box,
        stats=stats,
    )
    prior._cache["footprints"] = geoms  # noqa: SLF001 - same package
    prior._cache["name_index"] = name_index  # noqa: SLF001
    return prior
