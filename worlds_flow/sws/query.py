"""The SWS's Find tool (paper §III-B, "Agentic retrieval"); Inspect is `worlds_flow.sws.inspection`
and the relation rules for runtime nodes `worlds_flow.sws.runtime_relations`.

``find`` filters objects by name (exact or fuzzy, case- and accent-insensitive, over every name
field: name, alt_name, ref, operator, brand, addr:*, ...), class, subtype, tags, provenance,
size, and spatial relation to one or more anchors (contains / inside / overlaps / adjacent /
near), centroid distance and compass bearing. Prior objects are filtered with numpy masks over
column arrays and the prior's relations (each anchor's row computed on first ask); runtime nodes
(few, perception-written) are tested with shapely on the fly.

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
from collections.abc import Callable, Iterable, Mapping, Sequence
from functools import wraps
from threading import Event, Lock
from typing import Any

import numpy as np
import shapely

from worlds_flow.errors import QueryError
from worlds_flow.geo import BEARINGS
from worlds_flow.sws.model import (
    PRIOR_CLASSES,
    RUNTIME_CLASSES,
    ObjectSummary,
    Provenance,
    WorldObject,
)
from worlds_flow.sws.names import NameIndex, normalize_name
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.relations import ADJACENT_GAP_M, half_width
from worlds_flow.sws.runtime_relations import (
    FIND_RELATIONS,
    NEAR_M,
    bearing_index,
    relation_holds,
)
from worlds_flow.sws.state import StructuredWorldState

_INVERSE = {"contains": "inside", "inside": "contains"}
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


def _prior_related_mask(
    sws: StructuredWorldState,
    relation: str,
    anchor: WorldObject,
    near_m: float,
    among: np.ndarray | None = None,
) -> np.ndarray:
    """Prior objects in ``relation`` to one anchor: the prior's relations for prior
    anchors, STRtree otherwise. ``among`` (a mask of the other filters) limits the exact distance
    tests of ``near`` to the candidates still in play."""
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


FIND_MEMO_ROWS = 20_000
"""Summaries the find memo of one prior holds before it starts afresh (a few MB)."""
FIND_WAIT_S = 30.0
"""How long an asker waits for the first asker of the same question before computing it itself
(every wait is bounded: a stuck first asker costs the others this much, never a hang)."""


def _key_part(value: object) -> object:
    if isinstance(value, Mapping):
        return ("mapping", tuple(value.items()))
    if isinstance(value, list | tuple):
        return tuple(value)
    return value


def _per_prior(fn: Callable[..., list[ObjectSummary]]) -> Callable[..., list[ObjectSummary]]:
    """Answers of a state without runtime objects depend on its prior alone, and a prior never
    changes: they are kept on the prior, so the L Reasoners of a stage (each with its own state
    over the same prior) and every later step find each thing once. The Reasoners run in
    parallel threads and ask the same questions at the same moment: the first to ask computes,
    the others wait for its answer. Summaries are frozen; each caller gets its own list."""

    @wraps(fn)
    def find(sws: StructuredWorldState | PriorLayer, **filters: Any) -> list[ObjectSummary]:
        if isinstance(sws, PriorLayer):
            sws = StructuredWorldState(sws)
        if sws.runtime_objects():
            return fn(sws, **filters)
        key = tuple(sorted((k, _key_part(v)) for k, v in filters.items()))
        try:
            hash(key)
        except TypeError:
            return fn(sws, **filters)
        cache = sws.prior._cache  # noqa: SLF001 - the prior's lazy cache
        with _MEMO_LOCK:
            memo: dict[tuple, tuple[ObjectSummary, ...]] = cache.setdefault("finds", {})
            hit = memo.get(key)
            asking: dict[tuple, Event] = cache.setdefault("finds_asking", {})
            first = hit is None and key not in asking
            if first:
                asking[key] = Event()
            answer = asking.get(key)
        if hit is not None:
            return list(hit)
        if not first and answer is not None:
            if answer.wait(FIND_WAIT_S):
                hit = memo.get(key)
                if hit is not None:
                    return list(hit)
            return fn(sws, **filters)  # first asker failed or slow, or memo afresh
        try:
            out = fn(sws, **filters)
            with _MEMO_LOCK:
                rows = cache.get("finds_rows", 0) + len(out)
                if rows > FIND_MEMO_ROWS:
                    memo.clear()
                    rows = len(out)
                memo[key] = tuple(out)
                cache["finds_rows"] = rows
        finally:
            with _MEMO_LOCK:
                done = asking.pop(key, None)
            if done is not None:
                done.set()
        return out

    return find


_MEMO_LOCK = Lock()


@_per_prior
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
            bidx = bearing_index(dx, dy)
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
                        bearing_index(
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
