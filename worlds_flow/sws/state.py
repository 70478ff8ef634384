"""The Structured World State facade: prior (immutable) + runtime (perception-written) layers.

Read-only for everyone but perception. Agents, the planner and the Examiner see objects through
`get` / `objects` / `find` / `inspect`; an unknown id raises `UnknownIdError` with close matches.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterator
from typing import TYPE_CHECKING, Any

from worlds_flow.errors import UnknownIdError
from worlds_flow.geo import LocalFrame
from worlds_flow.sws.model import Provenance, WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.runtime import MERGE_MAX_DIST_M, RuntimeLayer, twin_of

if TYPE_CHECKING:
    from worlds_flow.sws.inspection import InspectResult
    from worlds_flow.sws.model import ObjectSummary


class StructuredWorldState:
    """Prior + runtime view. Cheap to rebuild per step with a new runtime layer (`with_runtime`)."""

    def __init__(self, prior: PriorLayer, runtime: RuntimeLayer | None = None) -> None:
        self.prior = prior
        self.runtime = runtime or RuntimeLayer()
        self._runtime_objs = {o.id: o for o in self.runtime.world_objects()}

    @property
    def frame(self) -> LocalFrame:
        return self.prior.frame

    def with_runtime(self, runtime: RuntimeLayer) -> StructuredWorldState:
        return StructuredWorldState(self.prior, runtime)

    def exists(self, object_id: str) -> bool:
        return object_id in self.prior or object_id in self._runtime_objs

    def get(self, object_id: str) -> WorldObject:
        obj = self.prior.get(object_id) or self._runtime_objs.get(object_id)
        if obj is None:
            raise UnknownIdError(object_id, self.close_matches(object_id))
        return obj

    def close_matches(self, object_id: str, n: int = 5) -> list[str]:
        """Ids that look like ``object_id``: the same id with an ``osm:`` prefix or other case, then
        difflib over the ids next to it in sorted order (same kind, nearby numbers): fast on a
        city."""
        import bisect

        out: list[str] = []
        for alias in (f"osm:{object_id}", object_id.lower(), f"osm:{object_id.lower()}"):
            if alias != object_id and self.exists(alias) and alias not in out:
                out.append(alias)
        pool_sorted = self.prior._cache.get("sorted_ids")  # noqa: SLF001 - the prior's lazy cache
        if pool_sorted is None:
            pool_sorted = self.prior._cache["sorted_ids"] = sorted(self.prior.ids)  # noqa: SLF001
        key = out[0] if out else object_id
        at = bisect.bisect_left(pool_sorted, key)
        window = pool_sorted[max(0, at - 200) : at + 200] + list(self._runtime_objs)
        for m in difflib.get_close_matches(object_id, window, n=n, cutoff=0.5):
            if m not in out:
                out.append(m)
        return out[:n]

    def objects(self, provenance: Provenance | None = None) -> Iterator[WorldObject]:
        if provenance in (None, Provenance.PRIOR):
            yield from self.prior
        if provenance in (None, Provenance.RUNTIME):
            yield from self._runtime_objs.values()

    def prior_twin(self, object_id: str) -> WorldObject | None:
        """The mapped object a runtime node is a detection of (`runtime.twin_of`); None for a
        prior id, an unknown one, or a node that matches no prior feature."""
        node = self._runtime_objs.get(object_id)
        if node is None:
            return None
        return twin_of(node, self.prior.query_geometry(node.footprint.buffer(MERGE_MAX_DIST_M)))

    def runtime_objects(self) -> list[WorldObject]:
        return list(self._runtime_objs.values())

    def __len__(self) -> int:
        return len(self.prior) + len(self._runtime_objs)

    # --- retrieval tools as methods (same functions as worlds_flow.sws.find / inspect) -------
    def find(self, **filters: Any) -> list[ObjectSummary]:
        """`worlds_flow.sws.query.find` on this state (name, cls, relation, anchors, ...)."""
        from worlds_flow.sws.query import find

        return find(self, **filters)

    def inspect(self, object_id: str, **options: Any) -> InspectResult:
        """`worlds_flow.sws.inspection.inspect` on this state."""
        from worlds_flow.sws.inspection import inspect

        return inspect(self, object_id, **options)
