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

Relations are computed where they are asked, not by the build (a whole-map pass cost more than
the parse, and a mission asks about a few hundred objects of tens of thousands): `RelationIndex`
answers an object's row (its four relations) on first ask from the prior's STRtree and memoises it
(`RelationIndex.on_demand`). Both paths classify pairs with the same function (`_classify`):

- a row: the candidates whose envelope lies within the largest possible threshold, their exact
  ``shapely.distance`` (in the pair's (lower, higher) position order), then ``shapely.touches``
  and, where one envelope holds the other's, ``shapely.contains`` for the touching ones
  (distance 0);
- the whole map (`compute_relation_index`; whole-map counts and exports, `RelationIndex.force`):
  `sws.nearpairs.near_pairs` gives every pair within its gap with the same GEOS distance (bbox
  STRtree candidates over pieces of long footprints, pruned by the exact envelope gap) and the
  pairs it proves to lie one in the other's interior (contains without a GEOS predicate), then
  the same two vectorised predicates over the other touching pairs; the result is stored as CSR
  integer arrays, never as an n² table.

tests/sws/test_relations_on_demand.py checks on every ../shared map that every row equals the
whole-map pass.
"""

from __future__ import annotations

import threading
import time
from collections.abc import Iterator, Mapping, Sequence
from functools import cached_property
from typing import Protocol

import numpy as np
import shapely
from shapely.strtree import STRtree

from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.nearpairs import MARGIN_M, near_pairs, pairwise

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
    """Per-object half-width (m): nonzero only for line footprints of roads, railways, waterways.
    Only the lines are looked up (a third of a city's objects or fewer); the rest stay 0."""
    hw = np.zeros(len(classes))
    if not len(hw):
        return hw
    lineal = np.flatnonzero(np.isin(shapely.get_type_id(geoms), (1, 5))).tolist()
    hw[lineal] = [
        HALF_WIDTH_M.get((classes[i], subtypes[i]), _CLASS_HALF_WIDTH.get(classes[i], 0.0))
        for i in lineal
    ]
    return hw


class FootprintSource(Protocol):
    """What on-demand rows read (the prior layer): footprints, half-widths, their STRtree."""

    @property
    def footprints(self) -> np.ndarray: ...

    @property
    def half_widths(self) -> np.ndarray: ...

    @property
    def tree(self) -> STRtree: ...


class _RelationView(Mapping[str, tuple[str, ...]]):
    """``relations[name]``: object id -> related ids (only ids with at least one). Looking one id
    up computes its row only; iterating or counting walks the whole map (forces the full set)."""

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
    """The relations of a prior: complete CSR arrays over object positions (hand-built or forced),
    or rows computed on first ask from a `FootprintSource` and memoised (`on_demand`).

    ``rows_computed`` / ``row_s`` count the on-demand rows and their time, ``force_s`` the
    whole-map pass when one ran: what relations cost where they are asked (`worlds bench`)."""

    def __init__(
        self,
        ids: Sequence[str],
        csr: dict[str, tuple[np.ndarray, np.ndarray]] | None = None,
        *,
        source: FootprintSource | None = None,
    ) -> None:
        if csr is None and source is None:
            raise ValueError("a RelationIndex needs its CSR arrays or a footprint source")
        self.ids = ids if isinstance(ids, list) else list(ids)
        self._csr = csr
        self._source = source
        self._rows: dict[int, dict[str, np.ndarray]] = {}
        self._lock = threading.Lock()
        self.rows_computed = 0
        self.row_s = 0.0
        self.force_s: float | None = None

    @classmethod
    def on_demand(cls, ids: Sequence[str], source: FootprintSource) -> RelationIndex:
        """Rows computed on first ask from ``source`` (aligned with ``ids``), memoised."""
        return cls(ids, source=source)

    @cached_property
    def position(self) -> dict[str, int]:
        """Object id -> position, for the id-keyed views only (built on first use: the prior
        keeps its own index, and a warm load need not build a second one)."""
        return dict(zip(self.ids, range(len(self.ids)), strict=True))

    @property
    def complete(self) -> bool:
        """Whether every relation is at hand (hand-built, or forced)."""
        return self._csr is not None

    @property
    def csr(self) -> dict[str, tuple[np.ndarray, np.ndarray]]:
        """All relations as (indptr, indices) per name; forces the whole-map pass if needed."""
        if self._csr is None:
            self.force()
        assert self._csr is not None
        return self._csr

    def force(self) -> None:
        """Compute every relation in one whole-map pass (counts, exports, whole-map checks)."""
        with self._lock:
            if self._csr is not None:
                return
            src = self._source
            assert src is not None
            t = time.perf_counter()
            full = compute_relation_index(self.ids, src.footprints, src.half_widths)
            self._csr = full.csr
            self.force_s = time.perf_counter() - t
            self._rows.clear()

    def __getitem__(self, name: str) -> Mapping[str, tuple[str, ...]]:
        if name not in RELATIONS:
            raise KeyError(name)
        return _RelationView(self, name)

    def __iter__(self) -> Iterator[str]:
        return iter(RELATIONS)

    def __len__(self) -> int:
        return len(RELATIONS)

    def indices_of(self, name: str, i: int) -> np.ndarray:
        """Positions related to position ``i`` by ``name`` (ascending)."""
        if self._csr is not None:
            indptr, indices = self._csr[name]
            return indices[indptr[i] : indptr[i + 1]]
        if name not in RELATIONS:
            raise KeyError(name)
        row = self._rows.get(i)
        if row is None:
            row = self._row(i)
        return row[name]

    def ids_of(self, name: str, i: int) -> tuple[str, ...]:
        ids = self.ids
        return tuple(ids[j] for j in self.indices_of(name, i).tolist())

    def _row(self, i: int) -> dict[str, np.ndarray]:
        """The four relations of position ``i``: candidates from the STRtree within the largest
        threshold any partner can have, then the module rule (`_classify`) on each pair."""
        t = time.perf_counter()
        src = self._source
        assert src is not None
        geoms, hw = src.footprints, src.half_widths
        b, hw_max = self._bounds
        reach = ADJACENT_GAP_M + float(hw[i]) + hw_max + MARGIN_M
        x0, y0, x1, y1 = b[i].tolist()
        box = shapely.box(x0 - reach, y0 - reach, x1 + reach, y1 + reach)
        cand = src.tree.query(np.array([box], dtype=object))[1]  # an array: no per-call reshape
        cand = np.sort(cand[cand != i]).astype(np.int64)
        # the exact envelope gap is a lower bound of the distance: drop the pairs beyond their
        # threshold before GEOS measures them
        thr = ADJACENT_GAP_M + hw[i] + hw[cand] + MARGIN_M
        bc = b[cand]
        gx = np.maximum(0.0, np.maximum(bc[:, 0] - x1, x0 - bc[:, 2]))
        gy = np.maximum(0.0, np.maximum(bc[:, 1] - y1, y0 - bc[:, 3]))
        cand = cand[gx * gx + gy * gy <= thr * thr]
        lo, hi = np.minimum(cand, i), np.maximum(cand, i)
        dist = shapely.distance(geoms[lo], geoms[hi])
        pairs = _classify(geoms, hw, lo, hi, dist, np.full(len(lo), -1, dtype=np.int64))
        row = {}
        for name, (a, b) in pairs.items():
            row[name] = np.sort(b[a == i]).astype(np.int32)
        self._rows[i] = row
        self.rows_computed += 1
        self.row_s += time.perf_counter() - t
        return row

    @cached_property
    def _bounds(self) -> tuple[np.ndarray, float]:
        """Envelopes of all footprints and the largest half-width (what a row's candidate
        search reads)."""
        src = self._source
        assert src is not None
        hw = src.half_widths
        return shapely.bounds(src.footprints), float(hw.max()) if len(hw) else 0.0

    def pair_counts(self) -> dict[str, int]:
        """Number of directed (A, B) pairs per relation (symmetric ones count each pair twice);
        a whole-map figure, so it forces the full set."""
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
    """CSR arrays of the directed pairs, rows by ``src``, each row's ``dst`` ascending: one sort
    of the key ``src * n + dst``, which orders the pairs as ``lexsort((dst, src))`` does (equal
    keys are equal pairs) at a tenth of its cost (a city's 2 x 10^5 pairs: 38 ms -> 3 ms)."""
    key = np.sort(src.astype(np.int64) * n + dst)
    src, dst = np.divmod(key, max(n, 1))
    indptr = np.zeros(n + 1, dtype=np.int64)
    np.cumsum(np.bincount(src, minlength=n), out=indptr[1:])
    return indptr, dst.astype(np.int32)


def _areal_holds(
    geoms: np.ndarray, a: np.ndarray, b: np.ndarray, ba: np.ndarray, bb: np.ndarray
) -> np.ndarray:
    """Per pair whose interiors meet, whether the areal footprint ``geoms[a]`` (Polygon,
    MultiPolygon) contains ``geoms[b]`` (``shapely.contains``, T*****FF*); False for any other
    kind. GEOS is asked only where ``a``'s envelope (``ba``) holds ``b``'s (``bb``), which
    containment needs: with the shared interior, one touching pair in five to seven."""
    tid = shapely.get_type_id(geoms[a])
    ask = ((tid == 3) | (tid == 6)) & np.all(ba[:, :2] <= bb[:, :2], axis=1)
    ask &= np.all(ba[:, 2:] >= bb[:, 2:], axis=1)
    k = np.flatnonzero(ask)
    out = np.zeros(len(a), dtype=bool)
    out[k] = pairwise(shapely.contains, geoms[a[k]], geoms[b[k]])
    return out


def _classify(
    geoms: np.ndarray,
    hw: np.ndarray,
    qi: np.ndarray,
    qj: np.ndarray,
    dist: np.ndarray,
    container: np.ndarray,
) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """The module rule over pairs (qi < qj) with their exact distance: directed (src, dst) pairs
    per relation. ``container`` names, per pair, the footprint proved to hold the other in its
    interior (contains, nothing else; -1 where not proved: a touching pair gets ``touches`` and,
    where an envelope allows it, ``contains``)."""
    thr = ADJACENT_GAP_M + hw[qi] + hw[qj]
    touching = dist == 0.0
    close = ~touching & (dist <= thr)
    ni, nj = qi[close], qj[close]

    inside = container >= 0
    in_src = container[inside]
    in_dst = np.where(qi[inside] == in_src, qj[inside], qi[inside])
    touching &= ~inside
    ti, tj = qi[touching], qj[touching]
    # A touching pair intersects, so its interiors meet exactly where it does not "touch"
    # (II = F while some point of the intersection lies in I∩B, B∩I or B∩B): one predicate,
    # a little cheaper than a DE-9IM matrix and releasing the GIL (`pairwise` runs it on every
    # core; a matrix string holds it), then `contains` only where it can hold.
    ii_ = ~pairwise(shapely.touches, geoms[ti], geoms[tj])
    # containment needs shared interior (T*****FF*): only those pairs are asked
    mi, mj = ti[ii_], tj[ii_]
    # envelopes of these pairs only: an on-demand row passes the whole map's footprints, whose
    # envelopes cost 2.5 ms on vancouver, more than the rest of the row
    bi, bj = shapely.bounds(geoms[mi]), shapely.bounds(geoms[mj])
    c_ij = np.zeros(len(ti), dtype=bool)
    c_ji = np.zeros(len(ti), dtype=bool)
    c_ij[ii_] = _areal_holds(geoms, mi, mj, bi, bj)
    c_ji[ii_] = _areal_holds(geoms, mj, mi, bj, bi)
    contained = c_ij | c_ji
    ov = ii_ & ~contained
    adj_touch = ~ii_ & ~contained  # intersecting without shared interior: they touch

    cont_src = np.concatenate([in_src, ti[c_ij], tj[c_ji]])
    cont_dst = np.concatenate([in_dst, tj[c_ij], ti[c_ji]])
    ov_a, ov_b = ti[ov], tj[ov]
    adj_a = np.concatenate([ni, ti[adj_touch]])
    adj_b = np.concatenate([nj, tj[adj_touch]])
    return {
        "contains": (cont_src, cont_dst),
        "inside": (cont_dst, cont_src),
        "overlaps": (np.concatenate([ov_a, ov_b]), np.concatenate([ov_b, ov_a])),
        "adjacent": (np.concatenate([adj_a, adj_b]), np.concatenate([adj_b, adj_a])),
    }


def compute_relation_index(
    ids: Sequence[str], geoms: np.ndarray, hw: np.ndarray | None = None
) -> RelationIndex:
    """Every relation over footprints ``geoms`` (local metres) in one whole-map pass."""
    n = len(ids)
    empty = np.zeros(0, dtype=np.int64)
    if n == 0:
        return RelationIndex(ids, {r: _csr(empty, empty, 0) for r in RELATIONS})
    geoms = np.asarray(geoms, dtype=object)
    hw = np.zeros(n) if hw is None else np.asarray(hw, dtype=float)
    # every pair within its gap, with its exact GEOS distance (sws.nearpairs): 0 answers "do
    # they touch", the value "within the gap"; and the pairs proved one in the other's interior
    qi, qj, dist, container = near_pairs(geoms, hw, ADJACENT_GAP_M)
    pairs = _classify(geoms, hw, qi, qj, dist, container)
    return RelationIndex(ids, {name: _csr(a, b, n) for name, (a, b) in pairs.items()})


def compute_relations(objects: Sequence[WorldObject]) -> RelationIndex:
    """Relations of ready objects in one whole-map pass (a reference for tests)."""
    geoms = np.array([o.footprint for o in objects], dtype=object)
    hw = half_widths([o.cls for o in objects], [o.subtype for o in objects], geoms)
    return compute_relation_index([o.id for o in objects], geoms, hw)
