"""The prior layer: immutable objects from the map, their spatial index and footprint relations.

Built once per (map file, loader options, code version) by `sws.osm.load_prior` and cached on disk;
a run refers to it by `content_hash`. Nothing here changes after construction.

Column arrays aligned with ``objects`` (centroids, areas, footprints, class masks) are kept beside
the objects so Find / Inspect filter with numpy instead of looping over the city; the STRtree
is built lazily on first use, so a warm load from the cache pays only for what it uses; the name
index is built with the prior and cached with it (`name_index`); the relations of an object are
computed from the STRtree when first asked and memoised (`sws.relations.RelationIndex`).
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from itertools import chain
from operator import attrgetter
from typing import Any

import numpy as np
import shapely
from shapely.strtree import STRtree

from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.names import NameIndex
from worlds_flow.sws.relations import RELATIONS, RelationIndex, half_widths

__all__ = ["RELATIONS", "PriorLayer"]

_ID = attrgetter("id")
_CENTROID_XY = attrgetter("centroid_xy")


@dataclass(frozen=True, eq=False)
class PriorLayer:
    """Objects of the prior map in the local ENU frame, with an STRtree over their footprints.

    ``relations[name]`` maps an object id to the ids it stands in that relation to
    (``contains``/``inside`` are each other's inverse; ``overlaps`` and ``adjacent`` are symmetric);
    see `sws.relations` for the rule. By default (``None``) each object's relations are computed
    on first ask from this prior's footprints and STRtree; a plain ``{relation: {id: ids}}`` dict
    (hand-built priors) is converted to a complete `RelationIndex`.
    """

    objects: tuple[WorldObject, ...]
    frame: LocalFrame
    content_hash: str = "memory"
    source: str = "memory"
    bbox_wgs84: tuple[float, float, float, float] | None = None
    relations: Mapping[str, Mapping[str, tuple[str, ...]]] | None = None
    stats: dict[str, object] = field(default_factory=dict)
    _index: dict[str, int] = field(init=False, repr=False)
    _centroids: np.ndarray = field(init=False, repr=False)
    _cache: dict[str, Any] = field(init=False, repr=False)

    def __post_init__(self) -> None:
        objs = tuple(self.objects)
        object.__setattr__(self, "objects", objs)
        # C-level passes over the objects (a warm load of a city spends its time in Python
        # loops): the loader's objects carry their centroid, others compute it on access
        object.__setattr__(self, "_index", dict(zip(map(_ID, objs), range(len(objs)), strict=True)))
        xy = list(map(_CENTROID_XY, objs))
        if None in xy:
            xy = [o.centroid for o in objs]
        cents = np.fromiter(chain.from_iterable(xy), dtype=float, count=2 * len(xy)).reshape(-1, 2)
        object.__setattr__(self, "_centroids", cents)
        object.__setattr__(self, "_cache", {})
        if self.relations is None:
            object.__setattr__(self, "relations", RelationIndex.on_demand(self.ids, self))
        elif not isinstance(self.relations, RelationIndex):
            object.__setattr__(self, "relations", RelationIndex.from_dict(self.ids, self.relations))

    # --- access -----------------------------------------------------------------------------
    def __len__(self) -> int:
        return len(self.objects)

    def __iter__(self) -> Iterator[WorldObject]:
        return iter(self.objects)

    def __contains__(self, object_id: object) -> bool:
        return object_id in self._index

    def get(self, object_id: str) -> WorldObject | None:
        i = self._index.get(object_id)
        return None if i is None else self.objects[i]

    def index_of(self, object_id: str) -> int | None:
        return self._index.get(object_id)

    @property
    def ids(self) -> Sequence[str]:
        ids = self._cache.get("ids")
        if ids is None:
            ids = self._cache["ids"] = [o.id for o in self.objects]
        return ids

    @property
    def footprints(self) -> np.ndarray:
        """Object array of footprints aligned with ``objects``."""
        g = self._cache.get("footprints")
        if g is None:
            g = self._cache["footprints"] = np.array(
                [o.footprint for o in self.objects], dtype=object
            )
        return g

    @property
    def half_widths(self) -> np.ndarray:
        """(n,) half carriageway widths (m) of road/rail/water lines, 0 for others (the
        relation rule's kerb, `sws.relations.HALF_WIDTH_M`)."""
        hw = self._cache.get("half_widths")
        if hw is None:
            objs = self.objects
            hw = self._cache["half_widths"] = half_widths(
                [o.cls for o in objs], [o.subtype for o in objs], self.footprints
            )
        return hw

    @property
    def name_index(self) -> NameIndex:
        """Normalised names and trigram postings of every object (`sws.names`). The loader builds
        it with the prior and the cache stores it; hand-built priors build it on first use."""
        ix = self._cache.get("name_index")
        if ix is None:
            ix = self._cache["name_index"] = NameIndex.build(
                (o.names for o in self.objects), len(self)
            )
        return ix

    @property
    def tree(self) -> STRtree:
        """STRtree over footprints; result indices index ``objects`` (built on first use)."""
        t = self._cache.get("tree")
        if t is None:
            t = self._cache["tree"] = STRtree(self.footprints)
        return t

    @property
    def centroids(self) -> np.ndarray:
        """(n, 2) array of object centroids (metres), aligned with ``objects``."""
        return self._centroids

    @property
    def areas(self) -> np.ndarray:
        """(n,) footprint areas in m² (0 for lines and points)."""
        a = self._cache.get("areas")
        if a is None:
            a = self._cache["areas"] = shapely.area(self.footprints) if len(self) else np.zeros(0)
        return a

    def class_mask(self, cls: str) -> np.ndarray:
        """Boolean mask of objects of class ``cls`` (primary or secondary class)."""
        masks: dict[str, np.ndarray] = self._cache.setdefault("class_masks", {})
        m = masks.get(cls)
        if m is None:
            m = np.fromiter(
                (o.is_a(cls) for o in self.objects), dtype=bool, count=len(self.objects)
            )
            masks[cls] = m
        return m

    def subtype_mask(self, subtype: str) -> np.ndarray:
        masks: dict[str, np.ndarray] = self._cache.setdefault("subtype_masks", {})
        m = masks.get(subtype)
        if m is None:
            s = subtype.casefold()
            m = np.fromiter(
                ((o.subtype or "").casefold() == s for o in self.objects),
                dtype=bool,
                count=len(self.objects),
            )
            masks[subtype] = m
        return m

    def classes(self) -> list[str]:
        """Classes present in this prior (primary and secondary), sorted."""
        return sorted({o.cls for o in self.objects} | {c for o in self.objects for c in o.also})

    def related(self, object_id: str, relation: str) -> tuple[str, ...]:
        rel = self.relations
        assert isinstance(rel, RelationIndex)
        i = self._index.get(object_id)
        if i is None or relation not in RELATIONS:
            return ()
        return rel.ids_of(relation, i)

    def related_indices(self, i: int, relation: str) -> np.ndarray:
        """Positions related to position ``i`` (fast path for Find)."""
        rel = self.relations
        assert isinstance(rel, RelationIndex)
        return rel.indices_of(relation, i)

    def relation_counts(self) -> dict[str, int]:
        """Directed pairs per relation over the whole map (forces every relation)."""
        rel = self.relations
        assert isinstance(rel, RelationIndex)
        return rel.pair_counts()

    def query_geometry(
        self, geom: shapely.Geometry, predicate: str | None = "intersects"
    ) -> list[WorldObject]:
        idx = self.tree.query(geom, predicate=predicate)
        return [self.objects[i] for i in np.sort(idx)]

    def bounds(self) -> tuple[float, float, float, float]:
        """Local-frame bounds (minx, miny, maxx, maxy) of all footprints."""
        if not self.objects:
            return (0.0, 0.0, 0.0, 0.0)
        b = shapely.total_bounds(self.footprints)
        return tuple(float(v) for v in b)  # type: ignore[return-value]

    @classmethod
    def from_objects(
        cls,
        objects: Sequence[WorldObject],
        frame: LocalFrame,
        *,
        source: str = "memory",
        content_hash: str = "memory",
        bbox_wgs84: tuple[float, float, float, float] | None = None,
        stats: dict[str, object] | None = None,
    ) -> PriorLayer:
        """Build a prior from ready objects (tests, synthetic worlds); relations on demand."""
        objs = tuple(objects)
        return cls(
            objects=objs,
            frame=frame,
            content_hash=content_hash,
            source=source,
            bbox_wgs84=bbox_wgs84,
            stats=dict(stats or {}),
        )
