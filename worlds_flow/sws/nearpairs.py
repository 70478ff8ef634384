"""Exact footprint distances for every pair of footprints that may lie within a per-pair gap.

`near_pairs` returns, for each pair of footprints whose distance is at most its threshold, the
same ``shapely.distance`` value GEOS computes for the whole footprints, bit for bit, at a fraction
of the cost of one GEOS call per bbox candidate pair. GEOS's ``DistanceOp`` is

1. a containment test: the first point of each component of one geometry (a point, a line's first
   vertex, a polygon's exterior ring's first vertex) inside a polygon of the other -> 0, else
2. the facet distance: the minimum of one segment-to-segment distance per pair of segments,

and its cost grows with the number of segment pairs, most of them far apart when a long road or a
large park meets a small building. Here footprints with many vertices are cut into pieces of a few
segments of their linework (lines and polygon rings), everything else stays whole; candidate pairs
of pieces come from one STRtree of piece envelopes, each grown by half the gap plus its own reach,
then pruned by the exact per-pair envelope gap, on the axes and on the diagonals (each a lower
bound of the distance), and GEOS computes the distance of each surviving piece pair. The minimum
over a pair's pieces is the facet minimum over the same segment pairs, so the value is GEOS's own;
step 1 is done once, exactly as GEOS does it, for the cut polygons (an STRtree of every component's
first point, queried with each cut polygon for ``intersects``), and whole geometries keep their own
containment test inside GEOS. A pair farther apart than its threshold may be missing from the
result or carry a distance above the threshold; nothing within it is missed.
"""

from __future__ import annotations

import os
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import NamedTuple

import numpy as np
import shapely
from shapely.strtree import STRtree

PIECE_SEGMENTS = 4
"""Segments per piece of a cut footprint (fewer: more pairs; more: more segment pairs each)."""

WHOLE_MAX_COORDS = 16
"""Footprints with at most this many vertices stay whole (a typical building): cutting them
costs more in pairs than it saves in segment pairs. Measured on monaco: 16/4 beat 8/4, 16/6,
32/6 and 32/8."""

MARGIN_M = 1e-6
"""Slack on the envelope-gap pruning, so float rounding of a gap never drops a pair at the
threshold."""

_QUERY_BATCH = 8_192  # elements per STRtree query batch (bounds the transient pair arrays)

_MIN_CHUNK = 25_000  # pairs per thread below which threads cost more than they save


def pairwise(
    fn: Callable[[np.ndarray, np.ndarray], np.ndarray], a: np.ndarray, b: np.ndarray
) -> np.ndarray:
    """``fn(a, b)`` over pair arrays, split across threads when large: shapely releases the GIL
    inside vectorised GEOS calls, so a city's pairs use every core. Prepared geometries (whose GEOS
    index is built lazily, not thread-safe) are never split across threads. The pool lives for
    one call only, so a process that forks later (a worker pool) inherits no dead threads."""
    n = len(a)
    if n < 2 * _MIN_CHUNK:  # one chunk: no threads (and no per-call cost for a small batch)
        return fn(a, b)
    k = min(os.cpu_count() or 1, 8, n // _MIN_CHUNK)
    if k <= 1 or shapely.is_prepared(a).any() or shapely.is_prepared(b).any():
        return fn(a, b)
    cuts = np.linspace(0, n, k + 1).astype(int)
    with ThreadPoolExecutor(max_workers=k, thread_name_prefix="sws-relations") as pool:
        parts = list(pool.map(lambda lo, hi: fn(a[lo:hi], b[lo:hi]), cuts[:-1], cuts[1:]))
    return np.concatenate(parts)


def _first_coords(geoms: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """First coordinate of every component (point, line, polygon exterior) and its owner.
    Single-part footprints (nearly all) are read straight from their coordinates: a polygon's
    start with its exterior ring's, a line's with its first vertex; only multi-part ones are
    split into parts (get_parts copies geometries)."""
    multi = np.isin(shapely.get_type_id(geoms), (4, 5, 6, 7))
    single = np.flatnonzero(~multi)
    parts, powner = shapely.get_parts(geoms[multi], return_index=True)
    todo = np.concatenate([geoms[single], parts])
    owner = np.concatenate([single, np.flatnonzero(multi)[powner]]).astype(np.int64)
    if not len(todo):
        return np.zeros((0, 2)), owner
    counts = shapely.get_num_coordinates(todo)
    coords = shapely.get_coordinates(todo)
    return coords[np.cumsum(counts) - counts], owner


def _pieces(
    geoms: np.ndarray, cut: np.ndarray
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Pieces of PIECE_SEGMENTS segments of the linework of ``geoms[cut]`` (lines and rings),
    their owners, and the first coordinate of each cut footprint's components with owners."""
    ci = np.flatnonzero(cut)
    parts, pown = shapely.get_parts(geoms[ci], return_index=True)
    pown = ci[pown]
    poly = shapely.get_type_id(parts) == 3
    rings, rown = shapely.get_rings(parts[poly], return_index=True)
    lines = np.concatenate([parts[~poly], rings])
    lown = np.concatenate([pown[~poly], pown[poly][rown]])
    coords, cidx = shapely.get_coordinates(lines, return_index=True)
    nc = np.bincount(cidx, minlength=len(lines))
    nseg = nc - 1
    start = np.cumsum(nc) - nc
    k = PIECE_SEGMENTS
    per = np.maximum(1, -(-nseg // k))  # pieces per line or ring
    line_of = np.repeat(np.arange(len(lines)), per)
    rank = np.arange(len(line_of)) - np.repeat(np.cumsum(per) - per, per)
    lo = start[line_of] + rank * k
    cnt = np.minimum(lo + k, start[line_of] + nseg[line_of]) - lo + 1
    at = np.repeat(lo - (np.cumsum(cnt) - cnt), cnt) + np.arange(int(cnt.sum()))
    pieces = shapely.linestrings(coords[at], indices=np.repeat(np.arange(len(line_of)), cnt))
    # components' first points: each line's first vertex, each polygon's first (exterior) ring's
    n_lines = int((~poly).sum())
    ext = n_lines + np.flatnonzero(np.r_[True, rown[1:] != rown[:-1]]) if len(rown) else []
    firsts = np.concatenate([np.arange(n_lines), np.asarray(ext, dtype=np.int64)])
    return pieces, lown[line_of], coords[start[firsts]], lown[firsts]


def _diagonal_bounds(elems: np.ndarray) -> np.ndarray:
    """(n, 4) bounds of each element in the frame turned by 45 degrees, unscaled: min and max of
    u = x + y, then of v = x - y (NaN for an empty element, like ``shapely.bounds``)."""
    out = np.full((len(elems), 4), np.nan)
    counts = shapely.get_num_coordinates(elems)
    has = np.flatnonzero(counts > 0)
    if not len(has):
        return out
    xy = shapely.get_coordinates(elems[has])
    u, v = xy[:, 0] + xy[:, 1], xy[:, 0] - xy[:, 1]
    start = np.cumsum(counts[has]) - counts[has]
    out[has, 0], out[has, 1] = np.minimum.reduceat(u, start), np.minimum.reduceat(v, start)
    out[has, 2], out[has, 3] = np.maximum.reduceat(u, start), np.maximum.reduceat(v, start)
    return out


def _box_gap2(b: np.ndarray, ea: np.ndarray, eb: np.ndarray) -> np.ndarray:
    """Squared gap between the boxes ``b[ea]`` and ``b[eb]`` (xmin, ymin, xmax, ymax rows)."""
    gx = np.maximum(0.0, np.maximum(b[eb, 0] - b[ea, 2], b[ea, 0] - b[eb, 2]))
    gy = np.maximum(0.0, np.maximum(b[eb, 1] - b[ea, 3], b[ea, 1] - b[eb, 3]))
    return gx * gx + gy * gy


def _candidates(
    elems: np.ndarray, owner: np.ndarray, reach: np.ndarray, gap: float
) -> tuple[np.ndarray, np.ndarray]:
    """Element pairs (a < b, different owners) whose envelope gap is within their owners'
    threshold, both for the envelopes and for the envelopes in the frame turned by 45 degrees:
    each gap is a lower bound of the distance, and the diagonal one drops a quarter to a third
    of the pairs the axis one keeps (diagonal streets, their pieces and the buildings along
    them), each a GEOS distance saved. The STRtree is queried in batches and each batch pruned
    at once: the raw bbox pairs of a city (10^6) would otherwise all be alive together and set
    the build's peak RSS."""
    b = shapely.bounds(elems)
    diag = _diagonal_bounds(elems)
    # each envelope grown by half the gap plus its own reach: two grown boxes meet exactly when
    # the envelopes are within gap + reach_a + reach_b on both axes (the pair's threshold)
    r = (gap / 2 + reach[owner] + MARGIN_M)[:, None]
    # each grown envelope as the diagonal of the box, a 2-point line: the tree and its queries
    # test envelopes only, and a line costs a fifth of a box polygon to make
    grown = shapely.linestrings(np.stack([b[:, :2] - r, b[:, 2:] + r], axis=1))
    tree = STRtree(grown)
    out_a, out_b = [], []
    for lo in range(0, len(elems), _QUERY_BATCH):
        qa, eb = tree.query(grown[lo : lo + _QUERY_BATCH])
        ea = qa + lo
        keep = ea < eb  # each pair is found from both sides
        ea, eb = ea[keep], eb[keep]
        oa, ob = owner[ea], owner[eb]
        keep = oa != ob
        ea, eb, oa, ob = ea[keep], eb[keep], oa[keep], ob[keep]
        thr = gap + reach[oa] + reach[ob] + MARGIN_M
        keep = _box_gap2(b, ea, eb) <= thr * thr
        ea, eb, thr = ea[keep], eb[keep], thr[keep]
        # the diagonal frame's unit is sqrt(2) m: half its squared gap is the squared gap in m
        keep = 0.5 * _box_gap2(diag, ea, eb) <= thr * thr
        out_a.append(ea[keep])
        out_b.append(eb[keep])
    if not out_a:
        return np.zeros(0, dtype=np.int64), np.zeros(0, dtype=np.int64)
    return np.concatenate(out_a), np.concatenate(out_b)


class NearPairs(NamedTuple):
    """Pairs (i < j) within their threshold, their GEOS distance, and for each pair the footprint
    that holds the other in its interior where step 1 proves it (else -1, see `near_pairs`)."""

    i: np.ndarray
    j: np.ndarray
    distance: np.ndarray
    container: np.ndarray


def near_pairs(geoms: np.ndarray, reach: np.ndarray, gap: float) -> NearPairs:
    """Every pair within ``gap + reach[i] + reach[j]`` (see the module docstring), the distance
    equal to ``shapely.distance(geoms[i], geoms[j])``.

    ``container`` answers "is one inside the other's interior" for the pairs whose zero comes from
    step 1 alone: a single-part footprint B (point, line, polygon: connected; whole, or a cut line)
    whose first point lies in a cut polygon A while no piece of A's boundary is at distance 0 from
    B lies, all of it, in A's interior (connected, it cannot cross a boundary it never meets); A
    contains B, B does not contain A, their interiors meet, and no GEOS predicate is needed (the
    footprints inside a park or a large landuse cost a fifth to a third of a city's relate
    time)."""
    n = len(geoms)
    tid = shapely.get_type_id(geoms)
    cut = (shapely.get_num_coordinates(geoms) > WHOLE_MAX_COORDS) & (tid != 0)
    whole = np.flatnonzero(~cut)
    pieces, pown, cut_first, cut_first_own = _pieces(geoms, cut)
    elems = np.concatenate([geoms[whole], pieces])
    owner = np.concatenate([whole, pown]).astype(np.int64)

    # step 1 of DistanceOp for the cut polygons: a component's first point inside one -> 0
    cut_areal = np.flatnonzero(cut & np.isin(tid, (3, 6)))
    whole_first, wown = _first_coords(geoms[whole])
    probe = shapely.points(np.concatenate([whole_first, cut_first]))
    probe_own = np.concatenate([whole[wown], cut_first_own]).astype(np.int64)
    # the tree holds the points and each cut polygon queries it: a query geometry is prepared
    # once for all its hits, which pays for a polygon (point-in-area index) and not for a point
    pa, pi = STRtree(probe).query(geoms[cut_areal], predicate="intersects")
    ca, cb = probe_own[pi], cut_areal[pa]
    keep = ca != cb
    ca, cb, pi = ca[keep], cb[keep], pi[keep]
    contained = np.minimum(ca, cb) * n + np.maximum(ca, cb)

    # step 2 over pieces: envelope candidates, pruned by the exact per-pair envelope gap
    ea, eb = _candidates(elems, owner, reach, gap)
    oa, ob = owner[ea], owner[eb]
    d = pairwise(shapely.distance, elems[ea], elems[eb])

    # per footprint pair: the minimum over its pieces, 0 where step 1 found containment
    facet_key = np.minimum(oa, ob) * n + np.maximum(oa, ob)
    key = np.concatenate([facet_key, contained])
    empty = np.zeros(0, dtype=np.int64)
    if not len(key):
        return NearPairs(empty, empty, np.zeros(0), empty)
    # inside A's interior: a single-part footprint's probe (a line also when cut: its pieces
    # are all of it; a cut polygon's are only its rings), no facet pair at 0
    from_whole = pi < len(whole_first)
    inner = (from_whole & np.isin(tid[ca], (0, 1, 3))) | (~from_whole & (tid[ca] == 1))
    inner &= ~np.isin(contained, facet_key[d == 0.0])
    d = np.concatenate([d, np.zeros(len(contained))])
    order = np.argsort(key)  # not stable: only each key's minimum is read (4x faster)
    key, d = key[order], d[order]
    first = np.flatnonzero(np.r_[True, key[1:] != key[:-1]])
    uk = key[first]
    container = np.full(len(uk), -1, dtype=np.int64)
    container[np.searchsorted(uk, contained[inner])] = cb[inner]
    return NearPairs(uk // n, uk % n, np.minimum.reduceat(d, first), container)
