"""Precomputed footprint relations over prior objects (paper §III-B, "Spatial relations").

The rule, for two prior objects A and B with footprints in the local ENU frame (metres):

- ``contains`` (A, B): A is an area (polygon) and B lies inside it (``shapely.contains``: no
  point of B outside A, boundaries may touch). ``inside`` is its inverse. Equal footprints contain
  each other.
- ``overlaps`` (A, B): the interiors of A and B intersect and neither contains the other (two
  buildings that share floor area, a road line running through a park, two crossing roads).
  Symmetric.
- ``adjacent`` (A, B): they do not share interior, and the gap between them is at most
  ``ADJACENT_GAP_M`` plus the half-widths of any road/rail/water *lines* among them (a road is
  stored as its centreline; ``HALF_WIDTH_M`` estimates its half carriageway by highway kind, so "the
  building next to the road" holds for a facade on the kerb). Touching footprints (a shared wall,
  two road segments meeting at a junction) are adjacent. Symmetric.

Everything is computed in bulk: `sws.nearpairs.near_pairs` gives every pair within its gap with
its exact GEOS distance (bbox STRtree candidates over pieces of long footprints, pruned by the
exact envelope gap) and the pairs it proves to lie one in the other's interior (contains without
a DE-9IM matrix), then vectorised ``shapely.relate`` over the other touching pairs (contains both
ways and touches from one DE-9IM matrix); the result is stored as CSR integer arrays
(`RelationIndex`), never as an n² table.
"""

from __future__ import annotations

from collections.abc import Iterator, Mapping, Sequence
from functools import cached_property

import numpy as np
import shapely

from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.nearpairs import near_pairs, pairwise

RELATIONS: tuple[str, ...] = ("contains", "inside", "overlaps", "adjacent")
"""Precomputed relations (``near`` is computed at query time from ``within_m``)."""

ADJACENT_GAP_M = 3.0
"""Largest gap (metres) between two footprints that still counts as adjacent (a narrow alley)."""

# Half carriageway width (metres) of line objects, by (class, subtype); lines not listed use the
# class default. Areas and points have 0.
HALF_WIDTH_M: dict[tuple[str, str | None], float] = {
    ("road", "motorway"): 10.0,
    ("road", "trunk"): 9.0,
    ("road", "primary"): 7.0,
    ("road", "secondary"): 6.0,
    ("road", "tertiary"): 5.0,
    ("road", "motorway_link"): 4.0,
    ("road", "trunk_link"): 4.0,
    ("road", "primary_link"): 4.0,
    ("road", "secondary_link"): 4.0,
    ("road", "tertiary_link"): 4.0,
    ("road", "residential"): 4.0,
    ("road", "unclassified"): 4.0,
    ("road", "living_street"): 3.5,
    ("road", "service"): 3.0,
    ("road", "pedestrian"): 3.0,
    ("road", "busway"): 3.5,
    ("road", "track"): 2.0,
    ("road", "cycleway"): 1.5,
    ("road", "footway"): 1.0,
    ("road", "path"): 1.0,
    ("road", "steps"): 1.0,
    ("road", "bridleway"): 1.0,
    ("road", "corridor"): 1.0,
    ("railway", "tram"): 1.5,
    ("waterway", "river"): 8.0,
    ("waterway", "canal"): 6.0,
}
_CLASS_HALF_WIDTH = {"road": 2.5, "railway": 2.0, "waterway": 1.5}


def half_width(obj: WorldObject) -> float:
    """Half-width (m) of one object: nonzero only for a road/rail/water line (see HALF_WIDTH_M)."""
    if obj.footprint.geom_type not in ("LineString", "MultiLineString"):
        return 0.0
    return HALF_WIDTH_M.get((obj.cls, obj.subtype), _CLASS_HALF_WIDTH.get(obj.cls, 0.0))


def half_widths(
    classes: Sequence[str], subtypes: Sequence[str | None], geoms: np.ndarray
) -> np.ndarray:
    """Per-object half-width (m): nonzero only for line footprints of roads, railways, waterways."""
    hw = np.array(
        [
            HALF_WIDTH_M.get((c, s), _CLASS_HALF_WIDTH.get(c, 0.0))
            for c, s in zip(classes, subtypes, strict=True)
        ],
        dtype=float,
    )
    if len(hw):
        lineal = np.isin(shapely.get_type_id(geoms), (1, 5))  # LineString, MultiLineString
        hw[~lineal] = 0.0
    return hw


class _RelationView(Mapping[str, tuple[str, ...]]):
    """``relations[name]``: object id -> related ids (only ids with at least one)."""

    def __init__(self, index: RelationIndex, name: str) -> None:
        self._ix = index
        self._name = name

    def __getitem__(self, object_id: str) -> tuple[str, ...]:
        i = self._ix.position.get(object_id)
        if i is None:
            raise KeyError(object_id)
        out = self._ix.ids_of(self._name, i)
        if not out:
            raise KeyError(object_id)
        return out

    def __iter__(self) -> Iterator[str]:
        indptr = self._ix.csr[self._name][0]
        ids = self._ix.ids
        for i in np.flatnonzero(np.diff(indptr)).tolist():
            yield ids[i]

    def __len__(self) -> int:
        return int(np.count_nonzero(np.diff(self._ix.csr[self._name][0])))


class RelationIndex(Mapping[str, Mapping[str, tuple[str, ...]]]):
    """All precomputed relations as CSR arrays over object positions (compact, cacheable, fast)."""

    def __init__(self, ids: Sequence[str], csr: dict[str, tuple[np.ndarray, np.ndarray]]) -> None:
        self.ids = list(ids)
        self.csr = csr

    @cached_property
    def position(self) -> dict[str, int]:
        """Object id -> position, for the id-keyed views only (built on first use: the prior
        keeps its own index, and a warm load need not build a second one)."""
        return dict(zip(self.ids, range(len(self.ids)), strict=True))

    def __getitem__(self, name: str) -> Mapping[str, tuple[str, ...]]:
        if name not in self.csr:
            raise KeyError(name)
        return _RelationView(self, name)

    def __iter__(self) -> Iterator[str]:
        return iter(self.csr)

    def __len__(self) -> int:
        return len(self.csr)

    def indices_of(self, name: str, i: int) -> np.ndarray:
        """Positions related to position ``i`` by ``name``."""
        indptr, indices = self.csr[name]
        return indices[indptr[i] : indptr[i + 1]]

    def ids_of(self, name: str, i: int) -> tuple[str, ...]:
        ids = self.ids
        return tuple(ids[j] for j in self.indices_of(name, i).tolist())

    def pair_counts(self) -> dict[str, int]:
        """Number of directed (A, B) pairs per relation (symmetric ones count each pair twice)."""
        return {k: int(v[1].size) for k, v in self.csr.items()}

    @classmethod
    def from_dict(
        cls, ids: Sequence[str], rel: Mapping[str, Mapping[str, Sequence[str]]]
    ) -> RelationIndex:
        """From a plain ``{relation: {id: [ids]}}`` mapping (hand-built priors in tests)."""
        pos = {k: i for i, k in enumerate(ids)}
        csr = {}
        for name in RELATIONS:
            src: list[int] = []
            dst: list[int] = []
            for a, bs in rel.get(name, {}).items():
                for b in bs:
                    if a in pos and b in pos:
                        src.append(pos[a])
                        dst.append(pos[b])
            csr[name] = _csr(np.array(src, dtype=np.int64), np.array(dst, dtype=np.int64), len(ids))
        return cls(ids, csr)


def _csr(src: np.ndarray, dst: np.ndarray, n: int) -> tuple[np.ndarray, np.ndarray]:
    order = np.lexsort((dst, src))
    src, dst = src[order], dst[order]
    indptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(src, minlength=n), out=indptr[1:])
    return indptr, dst.astype(np.int32)


def _de9im(matrices: np.ndarray) -> np.ndarray:
    """(n, 9) uint32 code points of DE-9IM strings (``"212101212"``), for vectorised tests."""
    if len(matrices) == 0:
        return np.zeros((0, 9), dtype=np.uint32)
    return np.asarray(matrices, dtype="U9").view(np.uint32).reshape(-1, 9)


def compute_relation_index(
    ids: Sequence[str], geoms: np.ndarray, hw: np.ndarray | None = None
) -> RelationIndex:
    """Bulk relations over footprints ``geoms`` (local metres), per the module rule."""
    n = len(ids)
    empty = np.zeros(0, dtype=np.int64)
    if n == 0:
        return RelationIndex(ids, {r: _csr(empty, empty, 0) for r in RELATIONS})
    geoms = np.asarray(geoms, dtype=object)
    hw = np.zeros(n) if hw is None else np.asarray(hw, dtype=float)
    # every pair within its gap, with its exact GEOS distance (sws.nearpairs): 0 answers "do
    # they touch", the value "within the gap"
    qi, qj, dist, container = near_pairs(geoms, hw, ADJACENT_GAP_M)
    thr = ADJACENT_GAP_M + hw[qi] + hw[qj]
    touching = dist == 0.0
    close = ~touching & (dist <= thr)
    ni, nj = qi[close], qj[close]

    # pairs near_pairs proved to lie one in the other's interior: contains, nothing else
    inside = container >= 0
    in_src = container[inside]
    in_dst = np.where(qi[inside] == in_src, qj[inside], qi[inside])
    touching &= ~inside
    ti, tj = qi[touching], qj[touching]
    # One DE-9IM matrix per touching pair answers contains both ways and touches (the same
    # patterns GEOS's predicates test): one GEOS relate instead of three predicate calls.
    m = _de9im(pairwise(shapely.relate, geoms[ti], geoms[tj]))
    areal = np.isin(shapely.get_type_id(geoms), (3, 6))  # Polygon, MultiPolygon
    f = ord("F")
    ii_ = m[:, 0] != f  # interiors intersect
    c_ij = areal[ti] & ii_ & (m[:, 6] == f) & (m[:, 7] == f)  # T*****FF*
    c_ji = areal[tj] & ii_ & (m[:, 2] == f) & (m[:, 5] == f)  # T*F**F***
    contained = c_ij | c_ji
    ov = ii_ & ~contained
    adj_touch = ~ii_ & ~contained  # intersecting without shared interior: they touch

    cont_src = np.concatenate([in_src, ti[c_ij], tj[c_ji]])
    cont_dst = np.concatenate([in_dst, tj[c_ij], ti[c_ji]])
    ov_a, ov_b = ti[ov], tj[ov]
    adj_a = np.concatenate([ni, ti[adj_touch]])
    adj_b = np.concatenate([nj, tj[adj_touch]])
    csr = {
        "contains": _csr(cont_src, cont_dst, n),
        "inside": _csr(cont_dst, cont_src, n),
        "overlaps": _csr(np.concatenate([ov_a, ov_b]), np.concatenate([ov_b, ov_a]), n),
        "adjacent": _csr(np.concatenate([adj_a, adj_b]), np.concatenate([adj_b, adj_a]), n),
    }
    return RelationIndex(ids, csr)


def compute_relations(objects: Sequence[WorldObject]) -> RelationIndex:
    """Relations of ready objects (``PriorLayer.from_objects``)."""
    geoms = np.array([o.footprint for o in objects], dtype=object)
    hw = half_widths([o.cls for o in objects], [o.subtype for o in objects], geoms)
    return compute_relation_index([o.id for o in objects], geoms, hw)
