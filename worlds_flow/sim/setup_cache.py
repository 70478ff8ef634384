"""On-disk cache of a mission's set-up beyond the prior: the seeded scene and the renderer's
primitives (both deterministic, both most of a mission's set-up time when built).

- ``scene-<key>.wfs``: the `Scene` of (prior content hash, scene seed, window, density knobs,
  code);
- ``render-<key>.wfr``: `SceneRenderer`'s sorted primitive arrays (polygons as coordinate arrays,
  `datafile.enc_geoms`; z order, colours) for (that scene, ground sample distance).

"code" is a sha256 of the source files that generate them (`CODE_FILES`) and of the entries'
layout (`ENTRY_FORMAT`), so an edit to the generator, the renderer or the layout can never be
served a stale entry. Files use the data-only format of
`worlds_flow.datafile` (no pickle: reading runs no code); a corrupt or planted entry is a miss
with a `CacheWarning`, rebuilt and overwritten. They share the prior cache's folder and its LRU
size bound (`sws.cache.prune`).
"""

from __future__ import annotations

import contextlib
import dataclasses
import hashlib
import json
import math
import os
import warnings
import weakref
from collections.abc import Callable, Mapping
from functools import cache
from pathlib import Path
from types import MappingProxyType
from typing import Any, TypeVar

import numpy as np
import shapely

from worlds_flow import datafile, paths
from worlds_flow.datafile import (
    BadDataFile,
    check_bytes,
    check_str_maps,
    check_strs,
    dec,
    dec_geoms,
    enc,
    enc_geoms,
)
from worlds_flow.sim.scene import Roof, Scene, SceneItem
from worlds_flow.sim.scenegen.generate import generate_scene
from worlds_flow.sim.window import Box
from worlds_flow.sws.cache import CacheWarning, prune
from worlds_flow.sws.prior import PriorLayer

ENTRY_FORMAT = 2  # footprints and primitives as coordinate arrays (1: WKB)
SCENE_MAGIC = b"WFSCENE1\n"
RENDER_MAGIC = b"WFRENDER1\n"
_HERE = Path(__file__).resolve().parent
# Every file the scene generator and the renderer live in: the truth layer, the footprints both
# share, the window, each module of the generator package (globbed, so a new one is covered), the
# renderer and the colour lexicon it paints with.
CODE_FILES = (
    _HERE / "scene.py",
    _HERE / "footprints.py",
    _HERE / "window.py",
    *sorted((_HERE / "scenegen").glob("*.py")),
    _HERE / "render.py",
    _HERE.parent / "perception" / "lexicon.py",
)
_KEYS: weakref.WeakKeyDictionary[Scene, str] = weakref.WeakKeyDictionary()
T = TypeVar("T")


@cache
def code_hash() -> str:
    h = hashlib.sha256()
    for f in CODE_FILES:
        h.update(f.read_bytes())
    return h.hexdigest()


def _key(*parts: Any) -> str:
    doc = [*parts, code_hash(), ENTRY_FORMAT]
    return hashlib.sha256(json.dumps(doc, sort_keys=True).encode()).hexdigest()


def scene_key(prior: PriorLayer, seed: int, density: Mapping[str, float],
              window: Box | None = None) -> str:
    parts: list[Any] = ["scene", prior.content_hash, int(seed), sorted(density.items())]
    if window is not None:  # whole-map keys stay what they were
        parts.append([float(v) for v in window])
    return _key(*parts)


def _cached(path: Path, magic: bytes, parse: Callable[[dict[str, Any]], T]) -> T | None:
    try:
        blob = path.read_bytes()
    except FileNotFoundError:
        return None
    except OSError as e:
        warnings.warn(f"cache entry {path} is unreadable ({e}); rebuilding", CacheWarning,
                      stacklevel=3)
        return None
    try:
        with datafile.no_gc():  # tens of thousands of items: GC scans over a big prior cost more
            out = parse(datafile.decode(blob, magic))
    except Exception as e:  # a corrupt or planted entry is a miss, never an error
        warnings.warn(f"cache entry {path} is not usable ({e}); rebuilding", CacheWarning,
                      stacklevel=3)
        return None
    with contextlib.suppress(OSError):
        os.utime(path)  # last use, for the LRU bound
    return out


def _store(path: Path, magic: bytes, doc: dict[str, Any]) -> None:
    try:
        datafile.write(path, magic, doc)
        prune(keep=path)
    except OSError as e:  # a read-only or full cache folder costs speed, not the run
        warnings.warn(f"cannot write cache entry {path} ({e})", CacheWarning, stacklevel=3)


# --- scene ------------------------------------------------------------------------------------
def scene_for(prior: PriorLayer, seed: int, *, window: Box | None = None,
              **density: float) -> Scene:
    """`generate_scene(prior, seed, window=window, **density)`, from the cache when it was
    generated before. The prior must come from the loader (a real content hash); in-memory priors
    are generated every time."""
    if prior.content_hash in ("memory", "uncached"):
        return generate_scene(prior, seed, window=window, **density)
    key = scene_key(prior, seed, density, window)
    path = paths.cache_dir() / f"scene-{key[:32]}.wfs"
    scene = _cached(path, SCENE_MAGIC, lambda d: _scene_from(d, key))
    if scene is not None and scene.map_source != prior.source:
        # keyed by content: the entry may name the path of whoever generated it first
        scene = dataclasses.replace(scene, map_source=prior.source)
    if scene is None:
        scene = generate_scene(prior, seed, window=window, **density)
        _store(path, SCENE_MAGIC, _scene_doc(scene, key))
    _KEYS[scene] = key
    return scene


def _scene_doc(s: Scene, key: str) -> dict[str, Any]:
    its = s.items
    return {
        "key": key,
        "seed": s.seed,
        "map_hash": s.map_hash,
        "map_source": s.map_source,
        "map_bbox": list(s.map_bbox) if s.map_bbox else None,
        "window": [float(v) for v in s.window] if s.window else None,
        "ids": [i.id for i in its],
        "kinds": [i.kind for i in its],
        "subtypes": [i.subtype for i in its],
        "colours": [i.colour for i in its],
        "on": [i.on for i in its],
        "attributes": [dict(i.attributes) for i in its],
        "footprints": enc_geoms(np.array([i.footprint for i in its], dtype=object)),
        "heading": enc(np.array([math.nan if i.heading_deg is None else i.heading_deg
                                 for i in its], dtype="<f8")),
        "roof_ids": list(s.roofs),
        "roof_colours": [r.colour for r in s.roofs.values()],
        "roof_shapes": [r.shape for r in s.roofs.values()],
        "roof_footprints": [b"" if r.footprint is None else shapely.to_wkb(r.footprint)
                            for r in s.roofs.values()],
        "surfaces": dict(s.surfaces),
        "marking_ids": list(s.markings),
        "markings": enc_geoms(np.array(list(s.markings.values()), dtype=object)),
        "density": {k: float(v) for k, v in s.density.items()},
    }


def _geoms(wkb: list[bytes], name: str) -> np.ndarray:
    if not wkb:
        return np.zeros(0, dtype=object)
    g = shapely.from_wkb(wkb)
    if np.any(shapely.is_missing(g)):
        raise BadDataFile(f"{name}: invalid WKB")
    return g


def _scene_from(d: dict[str, Any], key: str) -> Scene:
    if d.get("key") != key:
        raise BadDataFile("entry belongs to another key")
    ids = check_strs(d.get("ids"), "ids")
    n = len(ids)
    kinds = check_strs(d.get("kinds"), "kinds", n)
    subtypes = check_strs(d.get("subtypes"), "subtypes", n, none_ok=True)
    colours = check_strs(d.get("colours"), "colours", n, none_ok=True)
    on = check_strs(d.get("on"), "on", n, none_ok=True)
    attrs = check_str_maps(d.get("attributes"), "attributes", n)
    fps = dec_geoms(d.get("footprints"), "footprints", n)
    heading = dec(d.get("heading"), "heading")
    if heading.size != n:
        raise BadDataFile("heading does not match the items")
    rids = check_strs(d.get("roof_ids"), "roof_ids")
    m = len(rids)
    rcol = check_strs(d.get("roof_colours"), "roof_colours", m)
    rshape = check_strs(d.get("roof_shapes"), "roof_shapes", m)
    rwkb = check_bytes(d.get("roof_footprints"), "roof_footprints", m)
    surfaces = check_str_maps([d.get("surfaces")], "surfaces", 1)[0]
    mids = check_strs(d.get("marking_ids"), "marking_ids")
    marks = dec_geoms(d.get("markings"), "markings", len(mids))
    density = d.get("density")
    if not isinstance(density, dict) or not all(
        isinstance(k, str) and isinstance(v, float) for k, v in density.items()
    ):
        raise BadDataFile("density is not a map of numbers")
    seed, mh, ms, bbox = d.get("seed"), d.get("map_hash"), d.get("map_source"), d.get("map_bbox")
    if not isinstance(seed, int) or not isinstance(mh, str) or not isinstance(ms, str):
        raise BadDataFile("seed or map identity missing")
    window = d.get("window")
    for name, box in (("map_bbox", bbox), ("window", window)):
        if box is not None and (not isinstance(box, list) or len(box) != 4
                                or not all(isinstance(v, int | float) for v in box)):
            raise BadDataFile(f"{name} is not four numbers")
    hl = heading.tolist()
    items = tuple(
        SceneItem(ids[i], kinds[i], subtypes[i], colours[i], fps[i],
                  None if math.isnan(hl[i]) else hl[i], on[i], MappingProxyType(attrs[i]))
        for i in range(n)
    )
    drawn = [k for k in range(m) if rwkb[k]]  # one vectorised parse for every roof outline
    rfp: list[Any] = [None] * m
    for k, g in zip(drawn, _geoms([rwkb[k] for k in drawn], "roof_footprints"), strict=True):
        rfp[k] = g
    roofs = {rids[k]: Roof(rcol[k], rshape[k], rfp[k]) for k in range(m)}
    return Scene(seed=seed, map_hash=mh, map_source=ms, items=items,
                 roofs=MappingProxyType(roofs), surfaces=MappingProxyType(surfaces),
                 markings=MappingProxyType(dict(zip(mids, marks, strict=True))),
                 density=MappingProxyType(density),
                 map_bbox=tuple(bbox) if bbox else None,  # type: ignore[arg-type]
                 window=tuple(window) if window else None)  # type: ignore[arg-type]


# --- renderer primitives ----------------------------------------------------------------------
def _render_path(scene: Scene, gsd_m: float) -> Path | None:
    key = _KEYS.get(scene)
    if key is None:  # a scene that did not come from `scene_for` (tests, GeoJSON files)
        return None
    return paths.cache_dir() / f"render-{_key('render', key, float(gsd_m))[:32]}.wfr"


def load_primitives(
    scene: Scene, gsd_m: float
) -> tuple[np.ndarray, np.ndarray, np.ndarray] | None:
    """The renderer's (polygons, z, rgb) arrays for ``scene`` at ``gsd_m``, if cached."""
    path = _render_path(scene, gsd_m)
    if path is None:
        return None
    return _cached(path, RENDER_MAGIC, _primitives_from)


def save_primitives(
    scene: Scene, gsd_m: float, geoms: np.ndarray, z: np.ndarray, rgb: np.ndarray
) -> None:
    path = _render_path(scene, gsd_m)
    if path is None:
        return
    doc = {
        "geoms": enc_geoms(geoms),
        "z": enc(np.asarray(z, dtype="<i8")),
        "rgb": enc(np.asarray(rgb, dtype=np.uint8).reshape(-1, 3)),
    }
    _store(path, RENDER_MAGIC, doc)


def _primitives_from(d: dict[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    z = dec(d.get("z"), "z")
    rgb = dec(d.get("rgb"), "rgb", ndim=2)
    geoms = dec_geoms(d.get("geoms"), "geoms", z.size)
    if rgb.shape != (z.size, 3) or not np.all(shapely.get_type_id(geoms) == 3):
        raise BadDataFile("primitive arrays do not match")
    return geoms, z.copy(), rgb.copy()
