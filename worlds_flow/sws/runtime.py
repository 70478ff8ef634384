"""The runtime layer of the SWS: nodes that only perception writes (paper §III-B, "Updates from
perception").

A `RuntimeLayer` is an immutable, serialisable snapshot (it lives in the LangGraph state). The only
way to get a new one is `PerceptionWriter.apply(layer, detections)`, which the perception step
holds; agents get read access through the SWS facade and have no method that changes a fact.

Merge rule (documented, tested): a detection merges into an existing runtime node when

1. both have the same class, compatible subtypes (equal, or either unknown) and compatible colours
   (same colour family, or either unknown: a red car is never merged into a blue one);
2. the node has no evidence from the detection's own observation yet (two instances in one image
   are two objects) -- except the same instance found under another concept: a detection from an
   observation the node already holds, for a concept the node does not have yet, whose footprint
   matches with IoU >= ``SAME_INSTANCE_IOU``, is that instance again ("yellow suv" and "suv"
   prompt the same mask); it adds its concept to the node and does not count as another
   observation;
3. and either their footprints overlap with IoU >= ``MERGE_IOU``, or their centroids lie within
   ``clamp(MERGE_SIZE_FACTOR * sqrt(smaller area), MERGE_MIN_DIST_M, MERGE_MAX_DIST_M)`` metres
   (for two cars 1 m; neighbours in a parking row, 2.5-3 m apart, stay apart).

Among several matches the highest IoU wins, then the nearest. Unmatched detections create new nodes.
A merge refines the node: its footprint becomes the one of the stronger evidence (score x count),
shifted to the evidence-weighted centroid; confidence is combined by noisy-OR; observation refs,
concepts and attributes accumulate. Detections are never merged into prior features: the prior
layer is not an input of the writer. A runtime node that passes parts 1 and 3 of the rule against
a prior feature (a point feature, such as a mapped tree, under the node's footprint counts) is a
detection of that mapped object, its *prior twin* (`twin_of`): the facts stay apart, but a
commitment names the map object (paper §III-B: a detected node can coincide with an object also
represented in the prior).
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
MERGE_IOU = 0.3
SAME_INSTANCE_IOU = 0.8
MERGE_MIN_DIST_M = 1.0
MERGE_MAX_DIST_M = 5.0
MERGE_SIZE_FACTOR = 0.35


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


def _footprint_match(a: BaseGeometry, b: BaseGeometry) -> tuple[float, float] | None:
    """Rule part 3 of the module doc: (IoU, centroid distance) when the footprints match, else
    None. One test for merging detections and for finding a node's prior twin."""
    iou = _iou(a, b)
    dist = float(a.centroid.distance(b.centroid))
    if iou >= MERGE_IOU or dist <= _match_radius(a, b):
        return iou, dist
    return None


def _match_radius(a: BaseGeometry, b: BaseGeometry) -> float:
    r = MERGE_SIZE_FACTOR * math.sqrt(max(min(a.area, b.area), 0.0))
    return min(MERGE_MAX_DIST_M, max(MERGE_MIN_DIST_M, r))


def _colour_family(attrs: dict[str, str]) -> str | None:
    c = attrs.get("colour")
    if not c:
        return None
    from worlds_flow.perception.lexicon import colour_family

    return colour_family(c) or c


def compatible(node: RuntimeNode, det: Detection, *, same_observation_ok: bool = False) -> bool:
    """Rule parts 1 and 2 of the module doc (class, subtype, colour, not the same observation)."""
    if node.cls != det.cls:
        return False
    if node.subtype and det.subtype and node.subtype != det.subtype:
        return False
    a, b = _colour_family(node.attributes), _colour_family(det.attributes)
    if a and b and a != b:
        return False
    return same_observation_ok or det.observation_ref not in node.evidence.observation_refs


def twin_of(node: WorldObject, priors: Iterable[WorldObject]) -> WorldObject | None:
    """The prior feature a runtime node is a detection of (module doc), or None: the same class
    (or one of the feature's classes), compatible subtypes and colours, and footprints that match
    as two detections would (IoU, or centroids within the match radius), or a point feature that
    lies under the node's footprint (the trunk point of a mapped tree under its crown). Among
    several, the highest IoU wins, then the nearest."""
    geom = node.footprint
    best: tuple[float, float, str, WorldObject] | None = None
    for o in priors:
        if o.provenance is not Provenance.PRIOR or not o.is_a(node.cls):
            continue
        if node.subtype and o.subtype and node.subtype != o.subtype:
            continue
        a, b = (_colour_family({k: str(v) for k, v in x.attributes.items()}) for x in (node, o))
        if a and b and a != b:
            continue
        fp = o.footprint
        match = _footprint_match(fp, geom)
        if match is None and fp.geom_type == "Point" and geom.covers(fp):
            match = (_iou(fp, geom), float(fp.centroid.distance(geom.centroid)))
        if match is not None:
            key = (-match[0], match[1], o.id, o)
            if best is None or key[:3] < best[:3]:
                best = key
    return best[3] if best is not None else None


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
        """Merge detections into the layer; return the new layer and each detection's node id."""
        nodes: list[RuntimeNode] = list(layer.nodes)
        geoms: list[BaseGeometry] = [n.footprint for n in nodes]  # parsed once per call
        next_index = layer.next_index
        assigned: list[str] = []
        for det in detections:
            geom = det.footprint
            best: tuple[float, float, int] | None = None  # (-iou, dist, index)
            reach = geom.buffer(MERGE_MAX_DIST_M)
            same_instance: int | None = None
            for i, node in enumerate(nodes):
                ngeom = geoms[i]
                if not reach.intersects(ngeom):
                    continue
                if det.observation_ref in node.evidence.observation_refs:
                    if (
                        det.concept not in node.concepts
                        and compatible(node, det, same_observation_ok=True)
                        and _iou(ngeom, geom) >= SAME_INSTANCE_IOU
                    ):
                        same_instance = i
                        break
                    continue
                if not compatible(node, det):
                    continue
                match = _footprint_match(ngeom, geom)
                if match is not None:
                    key = (-match[0], match[1], i)
                    if best is None or key < best:
                        best = key
            if same_instance is not None:
                nodes[same_instance] = _add_concept(nodes[same_instance], det)
                assigned.append(nodes[same_instance].id)
            elif best is None:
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
                geoms.append(geom)
                assigned.append(node.id)
            else:
                i = best[2]
                nodes[i] = _merge(nodes[i], det, geom)
                geoms[i] = nodes[i].footprint
                assigned.append(nodes[i].id)
        return RuntimeLayer(nodes=tuple(nodes), next_index=next_index), assigned


def _add_concept(node: RuntimeNode, det: Detection) -> RuntimeNode:
    """The same instance of the same observation under another concept: no new evidence count."""
    attrs = dict(node.attributes)
    for k, v in det.attributes.items():
        attrs.setdefault(k, v)
    concepts = node.concepts if det.concept in node.concepts else (*node.concepts, det.concept)
    return node.model_copy(
        update={"subtype": node.subtype or det.subtype, "concepts": concepts, "attributes": attrs}
    )


def _merge(node: RuntimeNode, det: Detection, geom: BaseGeometry) -> RuntimeNode:
    """Refine a node with one more observation: weighted footprint, noisy-OR confidence."""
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
