"""The runtime layer of the SWS: nodes that only perception writes (paper §III-B, "Updates from
perception").

A `RuntimeLayer` is an immutable, serialisable snapshot (it lives in the LangGraph state). The only
way to get a new one is `PerceptionWriter.apply(layer, detections)`, which the perception step holds;
agents get read access through the SWS facade and have no method that changes a fact.

Merge rule (documented, tested): a detection merges into an existing runtime node when both have
the same class, compatible subtypes (equal, or either unknown), and either their footprints overlap
with IoU >= ``MERGE_IOU`` or their centroids lie within ``max(MERGE_MIN_DIST_M, MERGE_SIZE_FACTOR *
sqrt(smaller area))`` metres. Among several matches the nearest wins. Detections are never merged
into prior features: the prior layer is not an input of the writer.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from types import MappingProxyType

import shapely
from pydantic import BaseModel, ConfigDict, Field
from shapely import wkt as shapely_wkt
from shapely.geometry.base import BaseGeometry

from worlds_flow.sws.model import EvidenceSummary, Provenance, WorldObject

RUNTIME_SCHEMA_VERSION = 1
MERGE_IOU = 0.25
MERGE_MIN_DIST_M = 2.5
MERGE_SIZE_FACTOR = 0.5


def _wkt(geom: BaseGeometry) -> str:
    return shapely.to_wkt(geom, rounding_precision=2, trim=True)


class Detection(BaseModel):
    """One segmenter instance projected into the map frame (input of the writer)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    concept: str
    cls: str
    subtype: str | None = None
    attributes: dict[str, str] = Field(default_factory=dict)  # e.g. {"colour": "red"}
    footprint_wkt: str
    score: float = Field(ge=0.0, le=1.0)
    observation_ref: str

    @property
    def footprint(self) -> BaseGeometry:
        return shapely_wkt.loads(self.footprint_wkt)


class RuntimeNode(BaseModel):
    """A node perception added; serialisable so it can live in checkpointed state."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    id: str
    cls: str
    subtype: str | None = None
    concepts: tuple[str, ...] = ()
    attributes: dict[str, str] = Field(default_factory=dict)
    footprint_wkt: str
    evidence: EvidenceSummary = EvidenceSummary()

    @property
    def footprint(self) -> BaseGeometry:
        return shapely_wkt.loads(self.footprint_wkt)

    def as_world_object(self) -> WorldObject:
        return WorldObject(
            id=self.id,
            cls=self.cls,
            subtype=self.subtype,
            footprint=self.footprint,
            names=MappingProxyType({}),
            tags=MappingProxyType({}),
            provenance=Provenance.RUNTIME,
            evidence=self.evidence,
            attributes=MappingProxyType(dict(self.attributes)),
        )


class RuntimeLayer(BaseModel):
    """Immutable snapshot of every runtime node; ids are ``rt:<n>`` in creation order."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    schema_version: int = RUNTIME_SCHEMA_VERSION
    nodes: tuple[RuntimeNode, ...] = ()
    next_index: int = 1

    def get(self, node_id: str) -> RuntimeNode | None:
        for n in self.nodes:
            if n.id == node_id:
                return n
        return None

    def ids(self) -> list[str]:
        return [n.id for n in self.nodes]

    def world_objects(self) -> list[WorldObject]:
        return [n.as_world_object() for n in self.nodes]


def _match_radius(a: BaseGeometry, b: BaseGeometry) -> float:
    return max(MERGE_MIN_DIST_M, MERGE_SIZE_FACTOR * math.sqrt(max(min(a.area, b.area), 0.0)))


def _iou(a: BaseGeometry, b: BaseGeometry) -> float:
    if not a.intersects(b):
        return 0.0
    inter = a.intersection(b).area
    union = a.area + b.area - inter
    return inter / union if union > 0 else 0.0


class PerceptionWriter:
    """The only writer of runtime facts. Held by the perception step, never handed to agents."""

    def apply(
        self, layer: RuntimeLayer, detections: Iterable[Detection]
    ) -> tuple[RuntimeLayer, list[str]]:
        """Merge detections into the layer. Returns the new layer and, per detection, its node id."""
        nodes: list[RuntimeNode] = list(layer.nodes)
        next_index = layer.next_index
        assigned: list[str] = []
        for det in detections:
            geom = det.footprint
            best: tuple[float, int] | None = None
            for i, node in enumerate(nodes):
                if node.cls != det.cls:
                    continue
                if node.subtype and det.subtype and node.subtype != det.subtype:
                    continue
                ngeom = node.footprint
                dist = ngeom.centroid.distance(geom.centroid)
                if _iou(ngeom, geom) >= MERGE_IOU or dist <= _match_radius(ngeom, geom):
                    if best is None or dist < best[0]:
                        best = (dist, i)
            if best is None:
                node = RuntimeNode(
                    id=f"rt:{next_index}",
                    cls=det.cls,
                    subtype=det.subtype,
                    concepts=(det.concept,),
                    attributes=dict(det.attributes),
                    footprint_wkt=_wkt(geom),
                    evidence=EvidenceSummary(
                        observation_count=1,
                        confidence=round(det.score, 4),
                        observation_refs=(det.observation_ref,),
                    ),
                )
                next_index += 1
                nodes.append(node)
                assigned.append(node.id)
            else:
                i = best[1]
                nodes[i] = _merge(nodes[i], det, geom)
                assigned.append(nodes[i].id)
        return RuntimeLayer(nodes=tuple(nodes), next_index=next_index), assigned


def _merge(node: RuntimeNode, det: Detection, geom: BaseGeometry) -> RuntimeNode:
    """Refine a node with one more observation: confidence-weighted footprint, noisy-OR confidence."""
    ev = node.evidence
    w_old = max(ev.confidence, 1e-3) * ev.observation_count
    w_new = max(det.score, 1e-3)
    # Keep the footprint of the more trusted evidence; shift it toward the new centroid by weight.
    old = node.footprint
    base = geom if w_new > w_old else old
    ox, oy = old.centroid.x, old.centroid.y
    nx, ny = geom.centroid.x, geom.centroid.y
    cx = (ox * w_old + nx * w_new) / (w_old + w_new)
    cy = (oy * w_old + ny * w_new) / (w_old + w_new)
    bx, by = base.centroid.x, base.centroid.y
    refined = shapely.transform(base, lambda c: c + [cx - bx, cy - by])
    conf = 1.0 - (1.0 - ev.confidence) * (1.0 - det.score)
    refs: Sequence[str] = ev.observation_refs
    if det.observation_ref not in refs:
        refs = (*refs, det.observation_ref)
    attrs = dict(node.attributes)
    for k, v in det.attributes.items():
        attrs.setdefault(k, v)
    concepts = node.concepts if det.concept in node.concepts else (*node.concepts, det.concept)
    return node.model_copy(
        update={
            "subtype": node.subtype or det.subtype,
            "concepts": concepts,
            "attributes": attrs,
            "footprint_wkt": _wkt(refined),
            "evidence": EvidenceSummary(
                observation_count=ev.observation_count + 1,
                confidence=round(min(conf, 0.9999), 4),
                observation_refs=tuple(refs),
            ),
        }
    )
