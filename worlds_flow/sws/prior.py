"""The prior layer: immutable objects from the map, their spatial index and precomputed relations.

Built once per (map file, loader options, code version) by `sws.osm.load_prior` and cached on disk;
a run refers to it by `content_hash`. Nothing here changes after construction.
"""

from __future__ import annotations

from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.strtree import STRtree

from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import WorldObject

RELATIONS = ("contains", "inside", "overlaps", "adjacent")


@dataclass(frozen=True, eq=False)
class PriorLayer:
    """Objects of the prior map in the local ENU frame, with an STRtree over their footprints.

    ``relations[name]`` maps an object id to the ids it stands in that relation to
    (``contains``/``inside`` are each other's inverse; ``overlaps`` and ``adjacent`` are symmetric).
    """

    objects: tuple[WorldObject, ...]
    frame: LocalFrame
    content_hash: str = "memory"
    source: str = "memory"
    bbox_wgs84: tuple[float, float, float, float] | None = None
    relations: dict[str, dict[str, tuple[str, ...]]] = field(default_factory=dict)
    stats: dict[str, object] = field(default_factory=dict)
    _index: dict[str, int] = field(init=False, repr=False)
    _tree: STRtree = field(init=False, repr=False)
    _centroids: np.ndarray = field(init=False, repr=False)

    def __post_init__(self) -> None:
        object.__setattr__(self, "_index", {o.id: i for i, o in enumerate(self.objects)})
        object.__setattr__(self, "_tree", STRtree([o.footprint for o in self.objects]))
        cents = np.array([o.centroid for o in self.objects], dtype=float).reshape(-1, 2)
        object.__setattr__(self, "_centroids", cents)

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
        return [o.id for o in self.objects]

    @property
    def tree(self) -> STRtree:
        """STRtree over footprints; result indices index ``objects``."""
        return self._tree

    @property
    def centroids(self) -> np.ndarray:
        """(n, 2) array of object centroids (metres), aligned with ``objects``."""
        return self._centroids

    def related(self, object_id: str, relation: str) -> tuple[str, ...]:
        return self.relations.get(relation, {}).get(object_id, ())

    def query_geometry(self, geom: shapely.Geometry, predicate: str | None = "intersects") -> list[WorldObject]:
        idx = self._tree.query(geom, predicate=predicate)
        return [self.objects[i] for i in np.sort(idx)]

    def bounds(self) -> tuple[float, float, float, float]:
        """Local-frame bounds (minx, miny, maxx, maxy) of all footprints."""
        if not self.objects:
            return (0.0, 0.0, 0.0, 0.0)
        b = shapely.total_bounds([o.footprint for o in self.objects])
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
        """Build a prior from ready objects (tests, synthetic worlds): computes the relations."""
        from worlds_flow.sws.relations import compute_relations

        objs = tuple(objects)
        return cls(
            objects=objs,
            frame=frame,
            content_hash=content_hash,
            source=source,
            bbox_wgs84=bbox_wgs84,
            relations=compute_relations(objs),
            stats=dict(stats or {}),
        )
