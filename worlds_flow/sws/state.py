"""The Structured World State facade: prior (immutable) + runtime (perception-written) layers.

Read-only for everyone but perception. Agents, the planner and the Examiner see objects through
`get` / `objects` / `find` / `inspect`; an unknown id raises `UnknownIdError` with close matches.
"""

from __future__ import annotations

import difflib
from collections.abc import Iterator

from worlds_flow.errors import UnknownIdError
from worlds_flow.sws.model import Provenance, WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.runtime import RuntimeLayer


class StructuredWorldState:
    """Prior + runtime view. Cheap to rebuild per step with a new runtime layer (`with_runtime`)."""

    def __init__(self, prior: PriorLayer, runtime: RuntimeLayer | None = None) -> None:
        self.prior = prior
        self.runtime = runtime or RuntimeLayer()
        self._runtime_objs = {o.id: o for o in self.runtime.world_objects()}

    @property
    def frame(self):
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
        pool = list(self._runtime_objs) if object_id.startswith("rt:") else None
        if pool is None:
            # Same id kind first (osm:way/ ...), then numeric closeness via difflib on the tail.
            prefix = object_id.rsplit("/", 1)[0] + "/" if "/" in object_id else ""
            pool = [i for i in self.prior.ids if i.startswith(prefix)] or list(self.prior.ids)
            pool += list(self._runtime_objs)
        return difflib.get_close_matches(object_id, pool, n=n, cutoff=0.5)

    def objects(self, provenance: Provenance | None = None) -> Iterator[WorldObject]:
        if provenance in (None, Provenance.PRIOR):
            yield from self.prior
        if provenance in (None, Provenance.RUNTIME):
            yield from self._runtime_objs.values()

    def runtime_objects(self) -> list[WorldObject]:
        return list(self._runtime_objs.values())

    def __len__(self) -> int:
        return len(self.prior) + len(self._runtime_objs)
