"""On-disk cache of prior layers, keyed by content hash (file bytes, loader options, code version).

One file per prior under `paths.cache_dir()`: ``prior-<hash[:32]>.pkl``, a pickle of plain columns
(ids, classes, tags, names, WKB footprints in the local frame, centroids, relation CSR
arrays, frame, stats). Columns rather than pickled shapely objects keep it compact and fast to
load: footprints come
back with one vectorised ``shapely.from_wkb``. Writes are atomic (temp file + rename); an unreadable
or stale entry is a miss, never an error.
"""

from __future__ import annotations

import os
import pickle
import tempfile
from pathlib import Path
from types import MappingProxyType
from typing import Any

import numpy as np
import shapely

from worlds_flow import paths
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import Provenance, WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.relations import RelationIndex

CACHE_FORMAT = 1


def cache_path(content_hash: str) -> Path:
    return paths.cache_dir() / f"prior-{content_hash[:32]}.pkl"


def save(prior: PriorLayer) -> Path:
    """Write ``prior`` under its content hash (atomic). Returns the file path."""
    rel = prior.relations
    assert isinstance(rel, RelationIndex)
    objs = prior.objects
    payload: dict[str, Any] = {
        "format": CACHE_FORMAT,
        "content_hash": prior.content_hash,
        "source": prior.source,
        "bbox": prior.bbox_wgs84,
        "frame": prior.frame.as_dict(),
        "ids": [o.id for o in objs],
        "cls": [o.cls for o in objs],
        "sub": [o.subtype for o in objs],
        "also": [o.also for o in objs],
        "names": [dict(o.names) for o in objs],
        "tags": [dict(o.tags) for o in objs],
        "wkb": shapely.to_wkb(prior.footprints) if objs else np.zeros(0, dtype=object),
        "centroids": prior.centroids,
        "relations": rel.csr,
        "stats": {k: v for k, v in prior.stats.items() if k not in ("cache", "load_s")},
    }
    target = cache_path(prior.content_hash)
    fd, tmp = tempfile.mkstemp(dir=target.parent, prefix=".prior-", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            pickle.dump(payload, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, target)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise
    return target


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


def load(content_hash: str) -> PriorLayer | None:
    """The cached prior for ``content_hash``, or None (absent, unreadable, other format)."""
    from worlds_flow.sws.osm import no_gc

    with no_gc():
        return _load(content_hash)


def _load(content_hash: str) -> PriorLayer | None:
    p = cache_path(content_hash)
    try:
        with p.open("rb") as f:
            d = pickle.load(f)
    except (OSError, pickle.UnpicklingError, EOFError, AttributeError, ValueError, ImportError):
        return None
    if (
        not isinstance(d, dict)
        or d.get("format") != CACHE_FORMAT
        or d.get("content_hash") != content_hash
    ):
        return None
    geoms = shapely.from_wkb(d["wkb"]) if len(d["ids"]) else np.zeros(0, dtype=object)
    cents = d["centroids"].tolist()
    ids, cls, sub, also, names, tags = (
        d["ids"],
        d["cls"],
        d["sub"],
        d["also"],
        d["names"],
        d["tags"],
    )
    prior_ = Provenance.PRIOR
    objects = tuple(
        WorldObject(
            id=ids[i],
            cls=cls[i],
            subtype=sub[i],
            footprint=geoms[i],
            names=MappingProxyType(names[i]),
            tags=MappingProxyType(tags[i]),
            provenance=prior_,
            also=also[i],
            centroid_xy=(cents[i][0], cents[i][1]),
        )
        for i in range(len(ids))
    )
    prior = PriorLayer(
        objects=objects,
        frame=LocalFrame(**d["frame"]),
        content_hash=content_hash,
        source=d["source"],
        bbox_wgs84=tuple(d["bbox"]) if d["bbox"] else None,
        relations=RelationIndex(ids, d["relations"]),
        stats=dict(d["stats"]),
    )
    prior._cache["footprints"] = np.asarray(geoms, dtype=object)  # noqa: SLF001 - same package
    return prior
