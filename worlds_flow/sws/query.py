"""The SWS retrieval tools of the paper (§III-B, "Agentic retrieval"): Find and Inspect.

``find`` filters objects by name (exact or fuzzy, case- and accent-insensitive, over every name
field: name, alt_name, ref, operator, brand, addr:*, ...), class, subtype, tags, provenance,
size, and spatial relation to one or more anchors (contains / inside / overlaps / adjacent /
near), centroid distance and compass bearing. Prior objects are filtered with numpy masks over
column arrays and the precomputed relations; runtime nodes (few, perception-written) are tested
with shapely on the fly.

Rules (documented, tested):

- ``relation="inside", anchors=[park]`` returns objects X with "X inside park" (X is the
  subject, the anchor the object of the relation).
- Several anchors: an object qualifies when it satisfies the relation for *any* anchor; distance
  and bearing are measured from the *nearest* anchor's centroid. Anchors are never returned.
- ``near``: footprint-to-footprint distance <= ``within_m`` (default ``NEAR_M``). ``within_m``
  alone filters by centroid distance to the nearest anchor.
- ``bearing``: the object's centroid lies in the 45° sector centred on that compass direction,
  seen from the anchor's centroid.
- Fuzzy name score in [0, 1]: 1 exact (normalised) match; 0.9 every query word is a word of the
  name; 0.8 the query is a substring of the name; else the trigram Dice coefficient x 0.75, kept
  when >= ``FUZZY_MIN``; times the field weight (`field_weight`: 1 for name/alt_name/..., 0.95
  ref and brand, 0.85 operator and addr:*). An object's score is the best over its name fields.
- Order: by name score (if a name was queried), then distance to the nearest anchor (if any),
  then area (largest first), then id.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence

import numpy as np
import shapely
from pydantic import BaseModel, ConfigDict, Field

from worlds_flow.errors import QueryError
from worlds_flow.geo import BEARINGS
from worlds_flow.sws.model import (
    PRIOR_CLASSES,
    RUNTIME_CLASSES,
    EvidenceSummary,
    ObjectSummary,
    Provenance,
    WorldObject,
)
from worlds_flow.sws.names import NameIndex, normalize_name
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.relations import ADJACENT_GAP_M, RELATIONS, half_width
from worlds_flow.sws.state import StructuredWorldState

FIND_RELATIONS: tuple[str, ...] = (*RELATIONS, "near")
_INVERSE = {"contains": "inside", "inside": "contains"}
NEAR_M = 50.0
ALL_CLASSES: tuple[str, ...] = tuple(dict.fromkeys(PRIOR_CLASSES + RUNTIME_CLASSES))


def _name_index(prior: PriorLayer) -> NameIndex:
    return prior.name_index


def _tag_mask(prior: PriorLayer, key: str, value: str | None) -> np.ndarray:
    masks: dict[tuple[str, str | None], np.ndarray] = prior._cache.setdefault("tag_masks", {})  # noqa: SLF001
    m = masks.get((key, value))
    if m is None:
        if value is None or value == "*":
            it: Iterable[bool] = (key in o.tags for o in prior.objects)
        else:
            it = (o.tags.get(key) == value for o in prior.objects)
        m = masks[(key, value)] = np.fromiter(it, dtype=bool, count=len(prior))
    return m


def parse_tags(
    tags: Mapping[str, str | None] | Sequence[str] | None,
) -> list[tuple[str, str | None]]:
    """``{"k": "v"}`` or ``["k=v", "k"]`` -> [(k, v|None)]; ``k`` / ``k=*`` means "has key k"."""
    if not tags:
        return []
    if isinstance(tags, Mapping):
        return [(k, None if v in (None, "*") else str(v)) for k, v in tags.items()]
    out: list[tuple[str, str | None]] = []
    for t in tags:
        k, _, v = str(t).partition("=")
        if not k:
            raise QueryError(
                f"bad tag filter {t!r}", where="tags", fix="write tags as key=value or key"
            )
        out.append((k.strip(), None if v in ("", "*") else v.strip()))
    return out


def _check_choice(value: str, valid: Sequence[str], what: str) -> str:
    if value not in valid:
        raise QueryError(
            f"unknown {what} {value!r}", where=what, fix=f"use one of: {', '.join(valid)}"
        )
    return value


def _bearing_index(dx: np.ndarray, dy: np.ndarray) -> np.ndarray:
    deg = np.degrees(np.arctan2(dx, dy)) % 360.0
    return (((deg + 22.5) // 45.0) % 8).astype(np.int64)


def relation_holds(
    relation: str, obj: WorldObject, anchor: WorldObject, *, near_m: float = NEAR_M
) -> bool:
    """The relation rule of `sws.relations` evaluated on the fly (runtime nodes have no precomputed
    relations): does ``obj`` stand in ``relation`` to ``anchor``?"""
    a, b = obj.footprint, anchor.footprint
    if relation == "near":
        return bool(shapely.distance(a, b) <= near_m)
    areal = ("Polygon", "MultiPolygon")
    if relation == "contains":
        return a.geom_type in areal and bool(a.contains(b))
    if relation == "inside":
        return b.geom_type in areal and bool(b.contains(a))
    contained = (a.geom_type in areal and a.contains(b)) or (b.geom_type in areal and b.contains(a))
    if contained:
        return False
    d = float(shapely.distance(a, b))
    if relation == "overlaps":
        return d == 0.0 and not a.touches(b)
    if relation == "adjacent":
        if d == 0.0:
            return bool(a.touches(b))
        return d <= ADJACENT_GAP_M + half_width(obj) + half_width(anchor)
    raise QueryError(
        f"unknown relation {relation!r}",
        where="relation",
        fix=f"use one of: {', '.join(FIND_RELATIONS)}",
    )


def _prior_related_mask(
    sws: StructuredWorldState,
    relation: str,
    anchor: WorldObject,
    near_m: float,
    among: np.ndarray | None = None,
) -> np.ndarray:
    """Prior objects in ``relation`` to one anchor: precomputed for prior anchors,
    STRtree otherwise. ``among`` (a mask of the other filters) limits the exact distance tests
    of ``near`` to the candidates still in play."""
    prior = sws.prior
    m = np.zeros(len(prior), dtype=bool)
    i = prior.index_of(anchor.id) if anchor.provenance == Provenance.PRIOR else None
    if relation == "near":
        x0, y0, x1, y1 = anchor.footprint.bounds
        idx = prior.tree.query(shapely.box(x0 - near_m, y0 - near_m, x1 + near_m, y1 + near_m))
        if among is not None:
            idx = idx[among[idx]]
        if idx.size:
            d = shapely.distance(prior.footprints[idx], anchor.footprint)
            m[idx[d <= near_m]] = True
        return m
    if i is not None:  # X rel A  <=>  A inverse(rel) X
        m[prior.related_indices(i, _INVERSE.get(relation, relation))] = True
        return m
    # runtime anchor: candidates from the tree, then the on-the-fly rule
    reach = ADJACENT_GAP_M + half_width(anchor) + 10.0
    idx = prior.tree.query(anchor.footprint, predicate="dwithin", distance=reach)
    for j in idx.tolist():
        if relation_holds(relation, prior.objects[j], anchor, near_m=near_m):
            m[j] = True
    return m


def find(
    sws: StructuredWorldState,
    *,
    name: str | None = None,
    fuzzy: bool = True,
    cls: str | None = None,
    subtype: str | None = None,
    tags: Mapping[str, str | None] | Sequence[str] | None = None,
    provenance: str | Provenance | None = None,
    min_area: float | None = None,
    max_area: float | None = None,
    relation: str | None = None,
    anchors: str | Sequence[str] | None = None,
    within_m: float | None = None,
    bearing: str | None = None,
    limit: int = 50,
) -> list[ObjectSummary]:
    """Find objects of the SWS (prior and runtime) matching every given filter. See module doc."""
    if isinstance(sws, PriorLayer):
        sws = StructuredWorldState(sws)
    prior = sws.prior
    if cls is not None:
        _check_choice(cls, ALL_CLASSES, "class")
    if relation is not None:
        _check_choice(relation, FIND_RELATIONS, "relation")
    if bearing is not None:
        bearing = _check_choice(bearing.upper(), BEARINGS, "bearing")
    prov: Provenance | None = None
    if provenance is not None:
        try:
            prov = Provenance(str(provenance).lower())
        except ValueError:
            raise QueryError(
                f"unknown provenance {provenance!r}",
                where="provenance",
                fix="use one of: prior, runtime",
            ) from None
    if limit <= 0:
        raise QueryError(
            f"limit must be positive, got {limit}", where="limit", fix="pass limit >= 1"
        )
    if within_m is not None and (not math.isfinite(within_m) or within_m < 0):
        raise QueryError(
            f"within_m must be a distance >= 0, got {within_m}",
            where="within_m",
            fix="pass metres, e.g. within_m=200",
        )
    anchor_ids = [anchors] if isinstance(anchors, str) else list(anchors or [])
    if (relation is not None or bearing is not None or within_m is not None) and not anchor_ids:
        raise QueryError(
            "relation, within_m and bearing need at least one anchor",
            where="anchors",
            fix="find the anchor first (e.g. the park) and pass its id as anchors=[id]",
        )
    anchor_objs = [sws.get(a) for a in anchor_ids]  # UnknownIdError with close matches
    near_m = within_m if within_m is not None else NEAR_M
    tag_filters = parse_tags(tags)
    anchor_xy = np.array([a.centroid for a in anchor_objs], dtype=float).reshape(-1, 2)

    hits: list[
        tuple[WorldObject, float | None, float | None, str | None]
    ] = []  # obj, score, dist, bearing

    # --- prior: numpy masks ----------------------------------------------------------------
    if prov in (None, Provenance.PRIOR) and len(prior):
        mask = np.ones(len(prior), dtype=bool)
        if cls is not None:
            mask &= prior.class_mask(cls)
        if subtype is not None:
            mask &= prior.subtype_mask(subtype)
        for k, v in tag_filters:
            mask &= _tag_mask(prior, k, v)
        if min_area is not None:
            mask &= prior.areas >= min_area
        if max_area is not None:
            mask &= prior.areas <= max_area
        if relation is not None:
            rel_mask = np.zeros(len(prior), dtype=bool)
            for a in anchor_objs:
                rel_mask |= _prior_related_mask(sws, relation, a, near_m, mask)
            mask &= rel_mask
        for a in anchor_objs:
            j = prior.index_of(a.id)
            if j is not None:
                mask[j] = False
        scores: np.ndarray | None = None
        if name is not None:
            scores = _name_index(prior).scores(name, fuzzy)
            sel = np.flatnonzero(mask & (scores > 0))
        else:
            sel = np.flatnonzero(mask)
        dist = bidx = None
        if anchor_objs and sel.size and within_m is not None and relation != "near":
            # cheap square prefilter on centroids before any distance is computed
            cx, cy = prior.centroids[sel, 0], prior.centroids[sel, 1]
            box = np.zeros(sel.size, dtype=bool)
            for ax, ay in anchor_xy.tolist():
                box |= (np.abs(cx - ax) <= within_m) & (np.abs(cy - ay) <= within_m)
            sel = sel[box]
        if anchor_objs and sel.size:
            d = prior.centroids[sel][:, None, :] - anchor_xy[None, :, :]
            dd = np.hypot(d[..., 0], d[..., 1])
            nearest = dd.argmin(axis=1)
            rows = np.arange(sel.size)
            dist = dd[rows, nearest]
            keep = np.ones(sel.size, dtype=bool)
            if within_m is not None and relation != "near":
                keep &= dist <= within_m
            sel, dist, dx, dy = (
                sel[keep],
                dist[keep],
                d[rows, nearest, 0][keep],
                d[rows, nearest, 1][keep],
            )
            bidx = _bearing_index(dx, dy)
            if bearing is not None:
                keep = bidx == BEARINGS.index(bearing)
                sel, dist, bidx = sel[keep], dist[keep], bidx[keep]
        # order before building summaries, so only `limit` objects are materialised
        if sel.size:
            areas = prior.areas[sel]
            keys: list[np.ndarray] = [sel, -areas]
            if dist is not None:
                keys.append(dist)
            if scores is not None:
                keys.append(-scores[sel])
            order = np.lexsort(keys)[:limit]
            for r in order.tolist():
                p = int(sel[r])
                hits.append(
                    (
                        prior.objects[p],
                        None if scores is None else float(scores[p]),
                        None if dist is None else float(dist[r]),
                        None if bidx is None else BEARINGS[int(bidx[r])],
                    )
                )

    # --- runtime: few nodes, shapely on the fly --------------------------------------------
    if prov in (None, Provenance.RUNTIME):
        for o in sws.runtime_objects():
            if o.id in anchor_ids:
                continue
            if cls is not None and not o.is_a(cls):
                continue
            if subtype is not None and (o.subtype or "").casefold() != subtype.casefold():
                continue
            if tag_filters and not all(
                (k in o.tags or k in o.attributes)
                if v is None
                else (o.tags.get(k) == v or o.attributes.get(k) == v)
                for k, v in tag_filters
            ):
                continue
            if min_area is not None and o.area < min_area:
                continue
            if max_area is not None and o.area > max_area:
                continue
            score = None
            if name is not None:
                score = _runtime_name_score(o, name, fuzzy)
                if score is None:
                    continue
            d_min = b_name = None
            if anchor_objs:
                if relation is not None and not any(
                    relation_holds(relation, o, a, near_m=near_m) for a in anchor_objs
                ):
                    continue
                cx, cy = o.centroid
                ds = np.hypot(cx - anchor_xy[:, 0], cy - anchor_xy[:, 1])
                k = int(ds.argmin())
                d_min = float(ds[k])
                b_name = BEARINGS[
                    int(
                        _bearing_index(
                            np.array([cx - anchor_xy[k, 0]]), np.array([cy - anchor_xy[k, 1]])
                        )[0]
                    )
                ]
                if within_m is not None and relation != "near" and d_min > within_m:
                    continue
                if bearing is not None and b_name != bearing:
                    continue
            hits.append((o, score, d_min, b_name))

    def sort_key(
        h: tuple[WorldObject, float | None, float | None, str | None],
    ) -> tuple[float, float, float, str]:
        o, s, d, _b = h
        return (-(s or 0.0), d if d is not None else 0.0, -o.area, o.id)

    if prov in (None, Provenance.RUNTIME) and sws.runtime_objects():
        hits.sort(key=sort_key)
    out: list[ObjectSummary] = []
    for o, s, d, b in hits[:limit]:
        cx, cy = o.centroid
        out.append(
            ObjectSummary(
                id=o.id,
                cls=o.cls,
                subtype=o.subtype,
                name=o.names.get("name"),
                provenance=o.provenance,
                centroid=(round(cx, 2), round(cy, 2)),
                area_m2=round(o.area, 1),
                distance_m=None if d is None else round(d, 2),
                bearing=b,
                score=None if s is None else round(s, 3),
            )
        )
    return out


def _runtime_name_score(o: WorldObject, name: str, fuzzy: bool) -> float | None:
    q = normalize_name(name)
    pool = [*o.names.values(), *(str(v) for v in o.attributes.values())]
    best: float | None = None
    for v in pool:
        n = normalize_name(v)
        if n == q:
            return 1.0
        if fuzzy and q and (q in n or set(q.split()) <= set(n.split())):
            best = max(best or 0.0, 0.8)
    return best


# --- Inspect --------------------------------------------------------------------------------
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
        b = BEARINGS[int(_bearing_index(np.array([ox - cx]), np.array([oy - cy]))[0])]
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
