"""On-disk cache of prior layers, keyed by content hash (file bytes, loader options, code version).

One file per prior under `paths.cache_dir()`: ``prior-<hash[:32]>-f5.wfp``, a data-only document:
the magic line ``WFPRIOR5`` then one MessagePack map of plain values (strings, numbers, lists, maps,
bytes): ids, classes, footprints in the local frame (coordinate arrays: `datafile.enc_geoms`), the
distinct name maps, tag maps and secondary-class lists once each with one index per object (a
city's 53 k objects have ~10 k distinct tag maps and mostly no names: fewer maps to decode, check
and wrap, and objects with equal maps share one read-only view), and numpy arrays stored as
(dtype, shape, raw bytes) for those indices, centroids and the name index (no relations: the
prior computes them where they are asked). Reading it runs no code: the decoder refuses
MessagePack extension types, every array's dtype must be one of a few plain numeric ones, and the
document is checked field by field before anything is built.
A cache directory anyone can write to can therefore at worst make a prior *wrong* for that hash,
never run code; a corrupt, truncated, planted or other-format entry is a cache miss with a
`CacheWarning`, and the loader rebuilds and overwrites it. (Format 1 was a pickle; those
``prior-*.pkl`` files are never opened, and `prune` deletes them.)

The cache is bounded: after each write, entries are removed least recently used first (a hit
refreshes the entry's mtime) until the total is at most ``$WORLDS_CACHE_MAX_MB`` (default
`DEFAULT_MAX_MB`). Writes are atomic (temp file + rename).
"""

from __future__ import annotations

import contextlib
import os
import time
import warnings
from dataclasses import dataclass
from itertools import chain
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np

from worlds_flow import datafile, paths
from worlds_flow.datafile import (
    BadDataFile,
    check_csr,
    check_str_maps,
    check_strs,
    dec,
    dec_geoms,
    enc,
    enc_geoms,
    types,
)
from worlds_flow.errors import ConfigError
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import prior_objects
from worlds_flow.sws.names import NameIndex
from worlds_flow.sws.prior import PriorLayer

CACHE_FORMAT = 2
"""The cache generation named in every prior's content hash (`sws.osm.code_version`): bumping it
changes every prior's identity, so a new file layout bumps `FILE_FORMAT` instead."""
FILE_FORMAT = 5
"""Layout of the entry files (in the magic line, the document and the file name, so an entry of
another layout is never opened: it ages out under the LRU bound). 5: no relation arrays (a prior
computes relations where they are asked, `sws.relations.RelationIndex`)."""
MAGIC = b"WFPRIOR5\n"
SUFFIX = ".wfp"
DEFAULT_MAX_MB = 2048.0
MAX_MB_ENV = "WORLDS_CACHE_MAX_MB"
_STALE_TMP_S = 3600.0
ENTRY_GLOBS = (f"prior-*{SUFFIX}", "scene-*.wfs", "render-*.wfr")
"""Every kind of entry in the cache folder (priors here, scenes and renderers in
`sim.setup_cache`): the LRU bound counts them all."""


class CacheWarning(UserWarning):
    """A cache entry could not be used (corrupt, planted, other format): it is rebuilt."""


def cache_path(content_hash: str) -> Path:
    return paths.cache_dir() / f"prior-{content_hash[:32]}-f{FILE_FORMAT}{SUFFIX}"


def max_bytes() -> int:
    """The cache bound in bytes, from ``$WORLDS_CACHE_MAX_MB`` (ConfigError when unparsable)."""
    raw = os.environ.get(MAX_MB_ENV, "").strip()
    if not raw:
        return int(DEFAULT_MAX_MB * 1e6)
    try:
        mb = float(raw)
    except ValueError:
        mb = float("nan")
    if not (mb >= 0 and mb != float("inf")):
        raise ConfigError(
            f"{MAX_MB_ENV}={raw!r} is not a size in MB",
            where=MAX_MB_ENV,
            fix=f"set it to a number of megabytes >= 0 (default {DEFAULT_MAX_MB:.0f}), or unset it",
        )
    return int(mb * 1e6)


# --- write ------------------------------------------------------------------------------------
def save(prior: PriorLayer) -> Path:
    """Write ``prior`` under its content hash (atomic), then bound the cache. Returns the path."""
    objs = prior.objects
    ni = prior.name_index
    arrays: dict[str, Any] = {"centroids": enc(np.asarray(prior.centroids, dtype="<f8"))}
    arrays |= {
        "names.pos": enc(ni.pos.astype("<i8")),
        "names.weights": enc(ni.weight_arr.astype("<f8")),
        "names.ntri": enc(ni.ntri.astype("<i8")),
        "names.post_ptr": enc(ni.post_ptr.astype("<i8")),
        "names.post_idx": enc(ni.post_idx.astype("<i8")),
    }
    tables: dict[str, list[Any]] = {}
    for field, values in (
        ("names", [o.names for o in objs]),
        ("tags", [o.tags for o in objs]),
        ("also", [o.also for o in objs]),
    ):
        tables[field], of = _distinct(values)
        arrays[f"{field}.of"] = enc(of)
    doc: dict[str, Any] = {
        "format": FILE_FORMAT,
        "content_hash": prior.content_hash,
        "source": prior.source,
        "bbox": list(prior.bbox_wgs84) if prior.bbox_wgs84 else None,
        "frame": {k: float(v) for k, v in prior.frame.as_dict().items()},
        "stats": {k: v for k, v in prior.stats.items() if k not in ("cache", "load_s")},
        "ids": [o.id for o in objs],
        "cls": [o.cls for o in objs],
        "sub": [o.subtype for o in objs],
        "also": [list(a) for a in tables["also"]],
        "names": [dict(m) for m in tables["names"]],
        "tags": [dict(m) for m in tables["tags"]],
        "footprints": enc_geoms(prior.footprints),
        "name_norms": list(ni.norms),
        "name_tri": list(ni.tri_keys),
        "arrays": arrays,
    }
    target = datafile.write(cache_path(prior.content_hash), MAGIC, doc)
    prune(keep=target)
    return target


def _distinct(values: list[Any]) -> tuple[list[Any], np.ndarray]:
    """The distinct values (maps or tuples, in first-seen order, each map's key order kept) and
    each value's position among them."""
    first: dict[Any, int] = {}
    key = (lambda v: tuple(v.items())) if values and not isinstance(values[0], tuple) else None
    of = np.fromiter(
        (first.setdefault(v if key is None else key(v), len(first)) for v in values),
        dtype="<i4",
        count=len(values),
    )
    table: list[Any] = [None] * len(first)
    for v, i in zip(values, of.tolist(), strict=True):
        table[i] = v
    return table, of


# --- bound ------------------------------------------------------------------------------------
@dataclass(frozen=True)
class PruneReport:
    kept: int
    kept_bytes: int
    removed: tuple[str, ...]
    removed_bytes: int


def entries() -> list[tuple[Path, int, float]]:
    """Cache entries (every kind in `ENTRY_GLOBS`) as (path, bytes, last use), most recently used
    first."""
    out = []
    d = paths.cache_dir()
    for p in chain.from_iterable(d.glob(g) for g in ENTRY_GLOBS):
        try:
            st = p.stat()
        except OSError:
            continue
        out.append((p, st.st_size, st.st_mtime))
    return sorted(out, key=lambda e: -e[2])


def prune(limit: int | None = None, *, keep: Path | None = None) -> PruneReport:
    """Remove least recently used entries until the cache holds at most ``limit`` bytes (default
    `max_bytes`); ``keep`` (the entry just written) is never removed. Also removes format-1
    pickles (never loaded) and temp files left by a crashed write."""
    limit = max_bytes() if limit is None else limit
    d = paths.cache_dir()
    removed: list[str] = []
    removed_bytes = 0
    now = time.time()
    stale = [*d.glob("prior-*.pkl")]
    for t in d.glob(".*.tmp"):
        try:
            if now - t.stat().st_mtime > _STALE_TMP_S:
                stale.append(t)
        except OSError:
            continue
    for p in stale:
        try:
            size = p.stat().st_size
            p.unlink()
        except OSError:
            continue
        removed.append(p.name)
        removed_bytes += size
    total = 0
    kept = 0
    for p, size, _ in entries():  # most recent first: keep while under the limit
        if p == keep or total + size <= limit:
            total += size
            kept += 1
            continue
        try:
            p.unlink()
        except OSError:
            total += size
            kept += 1
            continue
        removed.append(p.name)
        removed_bytes += size
    return PruneReport(kept, total, tuple(removed), removed_bytes)


# --- read -------------------------------------------------------------------------------------
def prior_by_hash(content_hash: str) -> PriorLayer:
    """The cached prior a run refers to by its content hash (MapError when it is not cached)."""
    from worlds_flow.errors import MapError

    prior = load(content_hash)
    if prior is None:
        raise MapError(
            f"no cached prior with content hash {content_hash[:16]}...",
            where=str(paths.cache_dir()),
            fix="load the map once with load_prior(path) (it caches the prior), "
            "or check WORLDS_CACHE",
        )
    prior.stats["cache"] = "hit"
    return prior


def load(content_hash: str, source: str | None = None) -> PriorLayer | None:
    """The cached prior for ``content_hash``, or None: absent (silently) or unusable (with a
    `CacheWarning` that says why). ``source`` is the path the caller loaded: entries are keyed by
    content, so the path stored by whoever built the entry (another checkout, a moved file) is
    not the caller's."""
    p = cache_path(content_hash)
    try:
        blob = p.read_bytes()
    except FileNotFoundError:
        return None
    except OSError as e:
        warnings.warn(
            f"prior cache entry {p} is unreadable ({e}); rebuilding", CacheWarning, stacklevel=2
        )
        return None
    try:
        with datafile.no_gc():
            prior = _from_blob(blob, content_hash, source)
    except Exception as e:  # a corrupt or planted entry must never stop a run: it is a miss
        warnings.warn(
            f"prior cache entry {p} is not usable ({e}); rebuilding", CacheWarning, stacklevel=2
        )
        return None
    with contextlib.suppress(OSError):
        os.utime(p)  # last use, for the LRU bound
    return prior


def _from_blob(blob: bytes, content_hash: str, caller_source: str | None = None) -> PriorLayer:
    d = datafile.decode(blob, MAGIC)
    if d.get("format") != FILE_FORMAT:
        raise BadDataFile("other cache format")
    if d.get("content_hash") != content_hash:
        raise BadDataFile("entry belongs to another content hash")
    ids = check_strs(d.get("ids"), "ids", None)
    n = len(ids)
    cls = check_strs(d.get("cls"), "cls", n)
    sub = check_strs(d.get("sub"), "sub", n, none_ok=True)
    arrays = d.get("arrays")
    if not isinstance(arrays, dict):
        raise BadDataFile("no arrays")
    also_raw = d.get("also")
    if not isinstance(also_raw, list) or not types(also_raw) <= {list}:
        raise BadDataFile("also is not a list of lists")
    check_strs(list(chain.from_iterable(also_raw)), "also", None)
    also = _per_object(list(map(tuple, also_raw)), arrays, "also", n)
    names = _per_object(_views(d.get("names"), "names"), arrays, "names", n)
    tags = _per_object(_views(d.get("tags"), "tags"), arrays, "tags", n)
    cents = dec(arrays.get("centroids"), "centroids", ndim=2)
    if cents.shape != (n, 2):
        raise BadDataFile("centroids do not match the objects")
    names_index = _name_index(d, arrays, n)
    frame_d = d.get("frame")
    if not isinstance(frame_d, dict) or not all(
        isinstance(k, str) and isinstance(v, float) for k, v in frame_d.items()
    ):
        raise BadDataFile("frame is not a map of numbers")
    bbox = d.get("bbox")
    if bbox is not None and (
        not isinstance(bbox, list) or len(bbox) != 4 or not all(isinstance(v, float) for v in bbox)
    ):
        raise BadDataFile("bbox is not four numbers")
    stats, source = d.get("stats"), d.get("source")
    if not isinstance(stats, dict) or not isinstance(source, str):
        raise BadDataFile("stats or source missing")
    geoms = dec_geoms(d.get("footprints"), "footprints", n)
    objects = prior_objects(ids, cls, sub, geoms, names, tags, also, cents.tolist())
    prior = PriorLayer(
        objects=objects,
        frame=LocalFrame(**frame_d),
        content_hash=content_hash,
        source=source if caller_source is None else caller_source,
        bbox_wgs84=tuple(bbox) if bbox else None,  # type: ignore[arg-type]
        stats=dict(stats),
    )
    if len(prior._index) != n:  # noqa: SLF001 - duplicate ids
        raise BadDataFile("ids are not unique")
    prior._cache["footprints"] = np.asarray(geoms, dtype=object)  # noqa: SLF001 - same package
    prior._cache["name_index"] = names_index  # noqa: SLF001
    return prior


def _views(v: Any, name: str) -> list[Any]:
    """One read-only view per distinct str -> str map of the entry."""
    if not isinstance(v, list):
        raise BadDataFile(f"{name} is not a list of maps")
    return list(map(MappingProxyType, check_str_maps(v, name, len(v))))


def _per_object(table: list[Any], arrays: dict[str, Any], name: str, n: int) -> list[Any]:
    """Each object's value, from the distinct ``table`` and the ``<name>.of`` index array."""
    of = dec(arrays.get(f"{name}.of"), f"{name}.of")
    if of.size != n or (n and (of.min() < 0 or of.max() >= len(table))):
        raise BadDataFile(f"{name} index does not match the objects")
    return list(map(table.__getitem__, of.tolist()))


def _name_index(d: dict[str, Any], arrays: dict[str, Any], n: int) -> NameIndex:
    norms = check_strs(d.get("name_norms"), "name_norms", None)
    keys = check_strs(d.get("name_tri"), "name_tri", None)
    e = len(norms)
    pos = dec(arrays.get("names.pos"), "names.pos")
    weights = dec(arrays.get("names.weights"), "names.weights")
    ntri = dec(arrays.get("names.ntri"), "names.ntri")
    ptr = dec(arrays.get("names.post_ptr"), "names.post_ptr")
    idx = dec(arrays.get("names.post_idx"), "names.post_idx")
    if pos.size != e or weights.size != e or ntri.size != e:
        raise BadDataFile("name index arrays do not match the names")
    if pos.size and (pos.min() < 0 or pos.max() >= n):
        raise BadDataFile("name index points outside the objects")
    check_csr(ptr, idx, len(keys), e, "name postings")
    return NameIndex(n, pos, norms, weights, ntri, keys, ptr, idx)
