"""The SWS's Inspect tool (paper §III-B, "Agentic retrieval"): everything stored about one object,
its nearest neighbours with bearings, its relations (the prior's, computed on first ask, for
prior objects; on the fly for runtime nodes) and its observation context (the runtime nodes in
or near it). Find is `worlds_flow.sws.query`.
"""

from __future__ import annotations

import math

import numpy as np
import shapely
from pydantic import BaseModel, ConfigDict, Field

from worlds_flow.geo import BEARINGS
from worlds_flow.sws.model import EvidenceSummary, Provenance, WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.relations import ADJACENT_GAP_M, RELATIONS
from worlds_flow.sws.runtime_relations import bearing_index, relation_holds
from worlds_flow.sws.state import StructuredWorldState


class Neighbour(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    id: str
    cls: str
    subtype: str | None = None
    name: str | None = None
    provenance: Provenance = Provenance.PRIOR
    distance_m: float = Field(description="centroid to centroid")
    bearing: str = Field(
        description="compass bearing of the neighbour seen from the inspected object"
    )


class ObservedNode(BaseModel):
    """A runtime node seen in or near the inspected object (its observation context)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    id: str
    cls: str
    subtype: str | None = None
    relation: str
    distance_m: float
    evidence: EvidenceSummary


class InspectResult(BaseModel):
    """Everything the SWS stores about one object, JSON-able (``model_dump()``)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    id: str
    cls: str
    subtype: str | None = None
    also: tuple[str, ...] = ()
    label: str
    names: dict[str, str] = Field(default_factory=dict)
    tags: dict[str, str] = Field(default_factory=dict)
    attributes: dict[str, str | float] = Field(default_factory=dict)
    provenance: Provenance
    geometry_type: str
    area_m2: float
    length_m: float
    centroid: tuple[float, float]
    centroid_wgs84: tuple[float, float] = Field(description="(lon, lat)")
    bounds: tuple[float, float, float, float]
    evidence: EvidenceSummary
    neighbours: list[Neighbour] = Field(default_factory=list)
    relations: dict[str, list[str]] = Field(
        default_factory=dict, description="at most max_related ids each"
    )
    relation_counts: dict[str, int] = Field(default_factory=dict)
    observed: list[ObservedNode] = Field(
        default_factory=list, description="runtime nodes in or near it"
    )


def inspect(
    sws: StructuredWorldState,
    object_id: str,
    *,
    k: int = 8,
    radius_m: float = 150.0,
    max_related: int = 25,
) -> InspectResult:
    """Attributes, the ``k`` nearest neighbours within ``radius_m`` (centroid distance, with
    bearings), relations and observation context of one object. Unknown ids raise
    UnknownIdError."""
    if isinstance(sws, PriorLayer):
        sws = StructuredWorldState(sws)
    obj = sws.get(object_id)
    prior = sws.prior
    cx, cy = obj.centroid
    # neighbours: prior centroids (vectorised) + runtime nodes
    cand: list[tuple[float, WorldObject]] = []
    if len(prior):
        xs, ys = prior.centroids[:, 0], prior.centroids[:, 1]
        idx = np.flatnonzero((np.abs(xs - cx) <= radius_m) & (np.abs(ys - cy) <= radius_m))
        d = np.hypot(xs[idx] - cx, ys[idx] - cy)
        kk = min(k + 1, d.size)
        near = np.argpartition(d, kk - 1)[:kk] if d.size > kk else np.arange(d.size)
        for r in near.tolist():
            j = int(idx[r])
            if d[r] <= radius_m and prior.objects[j].id != obj.id:
                cand.append((float(d[r]), prior.objects[j]))
    runtime = sws.runtime_objects()
    for o in runtime:
        if o.id != obj.id:
            ox, oy = o.centroid
            dd = math.hypot(ox - cx, oy - cy)
            if dd <= radius_m:
                cand.append((dd, o))
    cand.sort(key=lambda t: (t[0], t[1].id))
    neighbours = []
    for dd, o in cand[:k]:
        ox, oy = o.centroid
        b = BEARINGS[int(bearing_index(np.array([ox - cx]), np.array([oy - cy]))[0])]
        neighbours.append(
            Neighbour(
                id=o.id,
                cls=o.cls,
                subtype=o.subtype,
                name=o.name,
                provenance=o.provenance,
                distance_m=round(dd, 2),
                bearing=b,
            )
        )
    # relations
    relations: dict[str, list[str]] = {}
    counts: dict[str, int] = {}
    if obj.provenance == Provenance.PRIOR and obj.id in prior:
        pos = prior.index_of(obj.id)
        assert pos is not None
        for r in RELATIONS:
            rel_idx = prior.related_indices(pos, r)
            counts[r] = int(rel_idx.size)
            relations[r] = [prior.objects[j].id for j in rel_idx[:max_related].tolist()]
    else:  # runtime node: relations to prior objects on the fly
        reach = ADJACENT_GAP_M + 10.0
        idx = (
            prior.tree.query(obj.footprint, predicate="dwithin", distance=reach)
            if len(prior)
            else []
        )
        for r in RELATIONS:
            ids = [
                prior.objects[j].id
                for j in sorted(int(x) for x in idx)
                if relation_holds(r, obj, prior.objects[j])
            ]
            counts[r] = len(ids)
            relations[r] = ids[:max_related]
    # observation context: runtime nodes in / overlapping / near this object
    observed: list[ObservedNode] = []
    for o in runtime:
        if o.id == obj.id:
            continue
        dist = float(shapely.distance(obj.footprint, o.footprint))
        if dist > radius_m:
            continue
        rel = next(
            (r for r in ("contains", "overlaps", "adjacent") if relation_holds(r, obj, o)), "near"
        )
        observed.append(
            ObservedNode(
                id=o.id,
                cls=o.cls,
                subtype=o.subtype,
                relation=rel,
                distance_m=round(dist, 2),
                evidence=o.evidence,
            )
        )
    observed.sort(key=lambda n: (n.distance_m, n.id))
    lon, lat = sws.frame.to_wgs84(np.array([cx]), np.array([cy]))
    fp = obj.footprint
    b = fp.bounds if not fp.is_empty else (cx, cy, cx, cy)
    length = float(fp.length) if fp.geom_type in ("LineString", "MultiLineString") else 0.0
    return InspectResult(
        id=obj.id,
        cls=obj.cls,
        subtype=obj.subtype,
        also=obj.also,
        label=obj.label(),
        names=dict(obj.names),
        tags=dict(obj.tags),
        attributes=dict(obj.attributes),
        provenance=obj.provenance,
        geometry_type=fp.geom_type,
        area_m2=round(obj.area, 2),
        length_m=round(length, 2),
        centroid=(round(cx, 2), round(cy, 2)),
        centroid_wgs84=(round(float(lon[0]), 7), round(float(lat[0]), 7)),
        bounds=tuple(round(float(v), 2) for v in b),  # type: ignore[arg-type]
        evidence=obj.evidence,
        neighbours=neighbours,
        relations=relations,
        relation_counts=counts,
        observed=observed[:max_related],
    )
