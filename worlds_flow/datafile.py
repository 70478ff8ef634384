"""Data-only cache files: a magic line, then one MessagePack document of plain values.

Used by the prior cache (`sws.cache`) and the scene/renderer cache (`sim.setup_cache`). Reading a
file runs no code, whoever wrote it: the decoder refuses MessagePack extension types, numpy
arrays travel as (dtype, shape, raw bytes) with the dtype from a short numeric allowlist, and the
``check_*`` helpers validate lists of strings/maps at C speed (``map(type, ...)``) before anything
is built from them. Anything wrong raises `BadDataFile`; callers turn it into a cache miss.
"""

from __future__ import annotations

import gc
import os
import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from itertools import chain
from pathlib import Path
from typing import Any

import numpy as np
import ormsgpack
import shapely

DTYPES = frozenset({"<i8", "<i4", "<f8", "|u1"})


class BadDataFile(Exception):
    """Why a data file is refused (corrupt, truncated, other format, planted)."""


@contextmanager
def no_gc() -> Iterator[None]:
    """Pause the cyclic GC while allocating tens of thousands of long-lived objects (the objects,
    their tag dicts): its generation-0 scans would otherwise cost more than building them.

    On a normal exit what the block made is moved straight to the oldest generation
    (``gc.freeze`` then ``gc.unfreeze``: two list splices), where it would land anyway after
    surviving two scans: otherwise the first allocation after the block runs a generation-0
    scan over all of it (0.03 s on vancouver's build) and a generation-1 scan follows. A full
    collection still sees it. On an exception the block's objects are garbage: they stay young,
    so the next young collection frees them."""
    was = gc.isenabled()
    gc.disable()
    try:
        yield
    except BaseException:
        if was:
            gc.enable()
        raise
    if was:
        gc.freeze()
        gc.unfreeze()
        gc.enable()


def write(path: Path, magic: bytes, doc: dict[str, Any]) -> Path:
    """Write ``magic + msgpack(doc)`` atomically (temp file in the same folder + rename)."""
    blob = magic + ormsgpack.packb(doc)
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(blob)
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return path


def decode(blob: bytes, magic: bytes) -> dict[str, Any]:
    """The document of a file's bytes (BadDataFile unless it is a magic-prefixed msgpack map)."""
    if not blob.startswith(magic):
        raise BadDataFile(f"not a {magic.strip().decode(errors='replace')} file")
    try:
        # no ext_hook: extension types are refused; a memoryview skips copying the payload
        d = ormsgpack.unpackb(memoryview(blob)[len(magic) :])
    except (ValueError, TypeError) as e:
        raise BadDataFile(f"undecodable ({e})") from e
    if not isinstance(d, dict):
        raise BadDataFile("the document is not a map")
    return d


def enc(a: np.ndarray) -> dict[str, Any]:
    """A numpy array as plain data (little-endian, allowlisted dtype)."""
    a = np.ascontiguousarray(a)
    if a.dtype.byteorder == ">":
        a = a.astype(a.dtype.newbyteorder("<"))
    code = a.dtype.str
    if code not in DTYPES:
        raise TypeError(f"data-file arrays are {sorted(DTYPES)}, not {code}")
    return {"dtype": code, "shape": list(a.shape), "data": a.tobytes()}


def dec(v: Any, name: str, *, ndim: int = 1) -> np.ndarray:
    """The array `enc` wrote (read-only view on the bytes); BadDataFile when malformed."""
    if not isinstance(v, dict) or set(v) != {"dtype", "shape", "data"}:
        raise BadDataFile(f"array {name} is not a (dtype, shape, data) map")
    dt, shape, data = v["dtype"], v["shape"], v["data"]
    if dt not in DTYPES:
        raise BadDataFile(f"array {name} has dtype {dt!r}")
    if (
        not isinstance(shape, list)
        or len(shape) != ndim
        or not all(isinstance(s, int) and s >= 0 for s in shape)
        or not isinstance(data, bytes)
    ):
        raise BadDataFile(f"array {name} has a bad shape or payload")
    a = np.frombuffer(data, dtype=np.dtype(dt))
    if a.size != int(np.prod(shape)):
        raise BadDataFile(f"array {name} holds {a.size} values, not {shape}")
    return a.reshape(shape)


def types(items: Any) -> set[type]:
    return set(map(type, items))


def check_strs(v: Any, name: str, n: int | None = None, *, none_ok: bool = False) -> list[Any]:
    """``v`` is a list of (``n``) strings (or None where ``none_ok``)."""
    if not isinstance(v, list) or (n is not None and len(v) != n):
        raise BadDataFile(f"{name} is not a list of {n if n is not None else ''} strings")
    if not types(v) <= ({str, type(None)} if none_ok else {str}):
        raise BadDataFile(f"{name} holds something other than strings")
    return v


def check_str_maps(v: Any, name: str, n: int) -> list[dict[str, str]]:
    """``v`` is a list of ``n`` str -> str maps."""
    if not isinstance(v, list) or len(v) != n or not types(v) <= {dict}:
        raise BadDataFile(f"{name} is not a list of {n} maps")
    if not types(chain.from_iterable(v)) <= {str} or not types(
        chain.from_iterable(map(dict.values, v))
    ) <= {str}:
        raise BadDataFile(f"{name} holds something other than string maps")
    return v


def check_bytes(v: Any, name: str, n: int) -> list[bytes]:
    if not isinstance(v, list) or len(v) != n or not types(v) <= {bytes}:
        raise BadDataFile(f"{name} is not a list of {n} byte strings")
    return v


def check_csr(ptr: np.ndarray, idx: np.ndarray, rows: int, cols: int, name: str) -> None:
    """CSR arrays with ``rows`` rows whose column indices lie in [0, cols)."""
    if (
        ptr.size != rows + 1
        or (rows and (ptr[0] != 0 or ptr[-1] != idx.size or np.any(np.diff(ptr) < 0)))
        or (idx.size and (idx.min() < 0 or idx.max() >= cols))
    ):
        raise BadDataFile(f"{name} arrays are inconsistent")


# --- geometries -------------------------------------------------------------------------------
_RAGGED = {0: "point", 1: "linestring", 3: "polygon"}  # shapely type id -> document key
_LEVELS = {0: 0, 1: 1, 3: 2}  # offset arrays of each kind (coords <- lines <- polygons)


def enc_geoms(geoms: np.ndarray) -> dict[str, Any]:
    """Geometries as plain data: the non-empty 2-D points, lines and polygons as coordinate arrays
    with offsets (shapely's ragged arrays: decoding them is a few array copies, where WKB is one
    parse per geometry, a third of a warm set-up's decoding on a city map), the rest as WKB."""
    geoms = np.asarray(geoms, dtype=object)
    tid = shapely.get_type_id(geoms)
    ragged = np.isin(tid, list(_RAGGED)) & ~shapely.is_empty(geoms) & ~shapely.has_z(geoms)
    doc: dict[str, Any] = {"type": enc(np.where(ragged, tid, -1).astype("<i4"))}
    for t, key in _RAGGED.items():
        sel = ragged & (tid == t)
        if sel.any():
            _, coords, offsets = shapely.to_ragged_array(geoms[sel])
            doc[key] = {"coords": enc(coords.astype("<f8")),
                        "offsets": [enc(o.astype("<i8")) for o in offsets]}
    doc["wkb"] = list(shapely.to_wkb(geoms[~ragged])) if (~ragged).any() else []
    return doc


def dec_geoms(v: Any, name: str, n: int) -> np.ndarray:
    """The ``n`` geometries `enc_geoms` wrote (BadDataFile when malformed: every offset array
    is checked before shapely reads it)."""
    if not isinstance(v, dict):
        raise BadDataFile(f"{name} is not a geometry map")
    tid = dec(v.get("type"), f"{name}.type")
    if tid.size != n or not np.isin(tid, [-1, *_RAGGED]).all():
        raise BadDataFile(f"{name} geometry types do not match")
    out = np.empty(n, dtype=object)
    for t, key in _RAGGED.items():
        sel = tid == t
        if not sel.any():
            continue
        part = v.get(key)
        if not isinstance(part, dict) or not isinstance(part.get("offsets"), list):
            raise BadDataFile(f"{name}: no {key} arrays")
        coords = dec(part.get("coords"), f"{name}.{key}", ndim=2)
        offsets = [dec(o, f"{name}.{key}.offsets") for o in part["offsets"]]
        if coords.shape[1] != 2 or len(offsets) != _LEVELS[t]:
            raise BadDataFile(f"{name}: {key} arrays have a bad shape")
        inner = len(coords)
        for o in offsets:  # each level indexes the one below, from 0 to its length
            if o.size < 1 or o[0] != 0 or o[-1] != inner or np.any(np.diff(o) < 0):
                raise BadDataFile(f"{name}: {key} offsets are inconsistent")
            inner = o.size - 1
        if int(sel.sum()) != inner:  # points: one coordinate row each
            raise BadDataFile(f"{name}: {key} count does not match")
        out[sel] = shapely.from_ragged_array(shapely.GeometryType(t), coords, tuple(offsets))
    rest = tid == -1
    wkb = check_bytes(v.get("wkb"), f"{name}.wkb", int(rest.sum()))
    if wkb:
        g = shapely.from_wkb(wkb)
        if np.any(shapely.is_missing(g)):
            raise BadDataFile(f"{name}: invalid WKB")
        out[rest] = g
    return out
