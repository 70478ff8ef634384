"""`sws.nearpairs.near_pairs` returns exactly the pairs within their gap that one GEOS distance
per candidate pair finds, with the same distance bit for bit, including the cases where cutting
long footprints into pieces could go wrong: a footprint deep inside a large polygon (far from
its boundary), one inside a hole, multi-part footprints, long lines that pass close to a small
building, footprints that share a vertex, and gaps exactly at the threshold."""

from __future__ import annotations

import numpy as np
import shapely
from shapely.geometry import LineString, MultiLineString, MultiPolygon, Point, Polygon

from worlds_flow.sws import nearpairs, relations
from worlds_flow.sws.nearpairs import WHOLE_MAX_COORDS, near_pairs

GAP = 3.0


def _brute(geoms: np.ndarray, reach: np.ndarray) -> dict[tuple[int, int], float]:
    n = len(geoms)
    i, j = np.triu_indices(n, 1)
    d = shapely.distance(geoms[i], geoms[j])
    thr = GAP + reach[i] + reach[j]
    ok = d <= thr
    return dict(zip(zip(i[ok].tolist(), j[ok].tolist(), strict=True), d[ok].tolist(), strict=True))


def _fast(geoms: np.ndarray, reach: np.ndarray) -> dict[tuple[int, int], float]:
    i, j, d, _ = near_pairs(geoms, reach, GAP)
    thr = GAP + reach[i] + reach[j]
    ok = d <= thr
    return dict(zip(zip(i[ok].tolist(), j[ok].tolist(), strict=True), d[ok].tolist(), strict=True))


def _circle(cx: float, cy: float, r: float, k: int = 64) -> list[tuple[float, float]]:
    t = np.linspace(0, 2 * np.pi, k, endpoint=False)
    return list(zip((cx + r * np.cos(t)).tolist(), (cy + r * np.sin(t)).tolist(), strict=True))


def _scene() -> tuple[np.ndarray, np.ndarray]:
    park = Polygon(_circle(0, 0, 200), holes=[_circle(50, 0, 20)])  # many vertices: cut
    assert len(park.exterior.coords) > WHOLE_MAX_COORDS
    wiggle = LineString([(x, 5 * np.sin(x / 7.0)) for x in np.arange(-300.0, 300.0, 4.0)])
    geoms = [
        park,
        Polygon([(0, 0), (4, 0), (4, 4), (0, 4)]),  # deep inside the park
        Polygon([(48, -2), (52, -2), (52, 2), (48, 2)]),  # inside the hole
        Point(-100, 20),  # a point inside the park
        wiggle,  # long road through everything
        Polygon([(10, 7), (14, 7), (14, 11), (10, 11)]),  # near the road
        Polygon([(14, 7), (18, 7), (18, 11), (14, 11)]),  # shares a wall with the previous
        Polygon([(18 + GAP, 7), (22 + GAP, 7), (22 + GAP, 11), (18 + GAP, 11)]),  # gap = 3 m
        MultiPolygon([Polygon(_circle(260, 0, 30)), Polygon([(300, 0), (304, 0), (304, 4)])]),
        MultiLineString([[(150, 150), (160, 160)], [(205, 0), (215, 0), (225, 5)]]),
        LineString(_circle(400, 400, 50, 80)[:70]),  # long line far from everything else
        Point(400 + 50 + 2.5, 400),
        Point(-205, 0),  # just outside the park's ring
        # a small (whole) two-part footprint: first part outside the park, second deep inside
        MultiPolygon([shapely.box(-290, 0, -286, 4), shapely.box(-100, -100, -96, -96)]),
        shapely.box(25, -25, 75, 25),  # small, in the park, but around its hole: overlaps it
        LineString([(-50, -50), (-60, -40), (-70, -50)]),  # a short line deep inside the park
        shapely.box(-199, -2, -195, 2),  # inside the park, one edge 1 m from its ring
        Polygon(_circle(-100, 100, 30, 40)),  # a cut polygon deep inside the park
        shapely.box(-200, -1, -196, 1),  # across the park's ring at one of its vertices
        LineString([(x, -150 + np.sin(x)) for x in range(-40, 0, 2)]),  # a cut line in the park
    ]
    g = np.array(geoms, dtype=object)
    reach = np.where(np.isin(shapely.get_type_id(g), (1, 5)), 4.0, 0.0)
    return g, reach


def test_near_pairs_equal_one_geos_distance_per_pair() -> None:
    geoms, reach = _scene()
    want = _brute(geoms, reach)
    got = _fast(geoms, reach)
    assert got == want  # same pairs, same float values
    assert want[(0, 1)] == 0.0 and want[(0, 3)] == 0.0  # containment far from the park's ring
    assert (0, 2) not in want  # inside the hole, 18 m from its ring
    assert want[(5, 6)] == 0.0 and want[(6, 7)] == GAP  # shared wall; exactly at the gap
    assert want[(0, 13)] == 0.0  # found through its second part


def test_near_pairs_random_city() -> None:
    rng = np.random.default_rng(7)
    boxes = []
    for _ in range(300):
        x, y = rng.uniform(0, 500, 2)
        w, h = rng.uniform(3, 20, 2)
        boxes.append(shapely.box(x, y, x + w, y + h))
    roads = [
        LineString(np.cumsum(rng.normal(0, 15, (40, 2)), axis=0) + rng.uniform(0, 500, 2))
        for _ in range(25)
    ]
    blobs = [Polygon(_circle(*rng.uniform(0, 500, 2), rng.uniform(20, 80), 40)) for _ in range(8)]
    geoms = np.array(boxes + roads + blobs, dtype=object)
    reach = np.where(np.isin(shapely.get_type_id(geoms), (1, 5)), rng.uniform(1, 10), 0.0)
    want = _brute(geoms, reach)
    assert len(want) > 300 and sum(v == 0.0 for v in want.values()) > 50
    assert _fast(geoms, reach) == want


def test_near_pairs_empty_and_all_whole() -> None:
    empty = np.zeros(0, dtype=object)
    i, j, d, c = near_pairs(empty, np.zeros(0), GAP)
    assert len(i) == len(j) == len(d) == len(c) == 0
    geoms = np.array([Point(0, 0), Point(2, 0), Point(10, 0)], dtype=object)
    assert _fast(geoms, np.zeros(3)) == {(0, 1): 2.0}


def _diamond(cx: float, cy: float, r: float) -> Polygon:
    return Polygon([(cx - r, cy), (cx, cy - r), (cx + r, cy), (cx, cy + r)])


def _diagonal_scene() -> tuple[np.ndarray, np.ndarray]:
    """A diagonal street (cut into pieces) with diamond buildings beside it, their edges parallel
    to it, at gaps around its threshold, and diamond pairs along x = y at gaps around GAP: pairs
    whose axis envelopes meet while their diagonal envelopes are apart, and ones at the edge."""
    t = np.linspace(0.0, 400.0, 60)
    reach = 4.0
    geoms: list[shapely.Geometry] = [LineString(np.column_stack([t, t]))]
    r2 = 1 / np.sqrt(2)
    for k, off in enumerate((0.0, 1.0, 3.5, GAP + reach, GAP + reach + 1e-9, 9.0, 20.0)):
        c, h = 20.0 + 50.0 * k, off + 3 * r2  # centre to street: the edge's gap + 3 / sqrt(2)
        geoms.append(_diamond(c + h * r2, c - h * r2, 3.0))
    for k, g in enumerate((0.0, GAP, GAP + 0.5, GAP + 2.0)):
        x0, x1 = 500.0 + 40 * k, 500.0 + 40 * k + 2 + g * r2  # facing edges g apart
        geoms += [_diamond(x0, x0, 2.0), _diamond(x1, x1, 2.0)]
    g = np.array(geoms, dtype=object)
    return g, np.where(np.isin(shapely.get_type_id(g), (1, 5)), reach, 0.0)


def test_diagonal_prune_equals_the_axis_only_candidates(monkeypatch) -> None:
    """The diagonal-envelope prune drops candidate pairs, never a result: the output equals the
    axis-envelope-only path's (diagonal bounds that never separate anything) and brute force."""
    geoms, reach = _diagonal_scene()
    want = _brute(geoms, reach)
    assert len(want) >= 4 and any(v == 0.0 for v in want.values())
    fast = _fast(geoms, reach)
    with_diag = len(nearpairs._candidates(*_elements(geoms), reach, GAP)[0])

    def no_diagonal(elems: np.ndarray) -> np.ndarray:
        return np.tile([-np.inf, -np.inf, np.inf, np.inf], (len(elems), 1))

    monkeypatch.setattr(nearpairs, "_diagonal_bounds", no_diagonal)
    axis_only = _fast(geoms, reach)
    without = len(nearpairs._candidates(*_elements(geoms), reach, GAP)[0])
    assert with_diag < without  # the diagonal frame prunes here
    assert fast == axis_only == want  # same pairs within the gap, same float values


def _elements(geoms: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """near_pairs' elements (whole footprints and pieces of the cut ones) and their owners."""
    tid = shapely.get_type_id(geoms)
    cut = (shapely.get_num_coordinates(geoms) > WHOLE_MAX_COORDS) & (tid != 0)
    whole = np.flatnonzero(~cut)
    pieces, pown, _, _ = nearpairs._pieces(geoms, cut)
    return np.concatenate([geoms[whole], pieces]), np.concatenate([whole, pown]).astype(np.int64)


def _all_relate(monkeypatch) -> None:
    """Make compute_relation_index take the DE-9IM path for every touching pair (the path before
    near_pairs proved containment): near_pairs proves nothing."""
    real = nearpairs.near_pairs

    def proves_nothing(*args: object) -> nearpairs.NearPairs:
        r = real(*args)  # type: ignore[arg-type]
        return r._replace(container=np.full(len(r.i), -1, dtype=np.int64))

    monkeypatch.setattr(relations, "near_pairs", proves_nothing)


def test_container_is_inside_the_interior() -> None:
    """Every pair near_pairs proves is one footprint in the other's interior (contains_properly),
    the cases that only look like it are not proved (inside the hole, around the hole, across
    the ring), and the proved ones include points, lines and polygons."""
    geoms, reach = _scene()
    i, j, d, c = near_pairs(geoms, reach, GAP)
    proved = {(int(a), int(b)): int(k) for a, b, k in zip(i, j, c, strict=True) if k >= 0}
    for (a, b), k in proved.items():
        other = b if k == a else a
        assert d[(i == a) & (j == b)][0] == 0.0
        assert shapely.contains_properly(geoms[k], geoms[other]), (a, b)
    assert {(0, 1), (0, 3), (0, 15), (0, 16), (0, 19)} <= set(proved) and proved[(0, 1)] == 0
    assert (0, 2) not in proved and (0, 14) not in proved and (0, 18) not in proved
    assert (0, 17) not in proved  # cut: its own linework can hide the park's hole inside it
    assert not shapely.contains(geoms[0], geoms[14])  # around the hole: not inside the park


def test_relations_equal_the_all_relate_path(monkeypatch) -> None:
    """compute_relation_index with proved containment equals the DE-9IM-for-every-touching-pair
    path, on the scene, a random city and (when present) a real map."""
    from worlds_flow import paths
    from worlds_flow.sws.osm import build_prior

    cases = [_scene(), _diagonal_scene()]
    m = paths.shared_map("monaco")
    if m is not None and m.is_file():
        prior = build_prior(m, None)
        fp = prior._cache["footprints"]  # noqa: SLF001
        objs = prior.objects
        hw = relations.half_widths([o.cls for o in objs], [o.subtype for o in objs], fp)
        cases.append((fp, hw))
    for geoms, reach in cases:
        ids = [str(k) for k in range(len(geoms))]
        fast = relations.compute_relation_index(ids, geoms, reach)
        with monkeypatch.context() as mp:
            _all_relate(mp)
            slow = relations.compute_relation_index(ids, geoms, reach)
        assert fast.pair_counts() == slow.pair_counts()
        for name in relations.RELATIONS:
            for a, b in zip(fast.csr[name], slow.csr[name], strict=True):
                assert np.array_equal(a, b), name
    assert fast.pair_counts()["contains"] > 0


def _relate_reading(geoms: np.ndarray, reach: np.ndarray) -> dict[str, set[tuple[int, int]]]:
    """The module rule read from one DE-9IM matrix per intersecting pair, over every pair: the
    reference the predicates (`touches`, `contains` where an envelope allows) must equal."""
    out: dict[str, set[tuple[int, int]]] = {name: set() for name in relations.RELATIONS}
    n = len(geoms)
    i, j = np.triu_indices(n, 1)
    d = shapely.distance(geoms[i], geoms[j])
    for a, b, dist in zip(i.tolist(), j.tolist(), d.tolist(), strict=True):
        if dist > GAP + reach[a] + reach[b]:
            continue
        m = shapely.relate(geoms[a], geoms[b]) if dist == 0.0 else "FF*FF****"
        ii = m[0] != "F"
        areal = (geoms[a].geom_type.endswith("Polygon"), geoms[b].geom_type.endswith("Polygon"))
        c_ab = areal[0] and ii and m[6] == "F" and m[7] == "F"
        c_ba = areal[1] and ii and m[2] == "F" and m[5] == "F"
        for src, dst, holds in ((a, b, c_ab), (b, a, c_ba)):
            if holds:
                out["contains"].add((src, dst))
                out["inside"].add((dst, src))
        if not (c_ab or c_ba):
            name = "overlaps" if ii else "adjacent"
            out[name] |= {(a, b), (b, a)}
    return out


def _touching_cases() -> tuple[np.ndarray, np.ndarray]:
    """Touching pairs of every kind the predicates must read as a DE-9IM matrix does: shared
    walls, a room inside its building sharing a wall, equal footprints, a line along a wall or
    inside an area up to its ring, lines meeting end to end, at a vertex, crossing, overlapping,
    a closed line, multi-part footprints, points on a ring and inside."""
    sq = shapely.box(0, 0, 10, 10)
    geoms = [
        sq,
        shapely.box(10, 0, 20, 10),  # shares a wall
        shapely.box(0, 0, 5, 5),  # inside sq, two walls on its ring
        shapely.box(0, 0, 10, 10),  # equal to sq
        shapely.box(5, 5, 15, 15),  # overlaps sq and its neighbour
        LineString([(0, 0), (10, 0)]),  # along sq's wall
        LineString([(2, 2), (8, 8), (10, 10)]),  # inside sq up to its corner
        LineString([(10, 10), (20, 20)]),  # end to end with the previous, at sq's corner
        LineString([(15, 5), (25, 5)]),  # from inside the neighbour out
        LineString([(20, 0), (20, 10), (30, 10)]),  # along the neighbour's outer wall
        LineString([(-5, 5), (5, 5), (5, -5)]),  # crossing sq's ring twice
        LineString([(-5, 5), (0, 5)]),  # ends on sq's wall
        LineString([(0, 5), (0, 5.0001), (-3, 9)]),  # starts on the wall, leaves
        LineString([(30, 0), (40, 0), (40, 10), (30, 0)]),  # a closed line
        LineString([(35, -5), (35, 20)]),  # crosses the closed line
        MultiPolygon([shapely.box(0, 10, 5, 15), shapely.box(30, 10, 35, 15)]),  # two walls
        MultiLineString([[(5, 10), (5, 20)], [(40, 10), (45, 10)]]),  # one part on a ring
        Point(10, 5),  # on two rings
        Point(3, 3),  # inside three areas
        Point(20, 20),  # a line's end
    ]
    g = np.array(geoms, dtype=object)
    return g, np.where(np.isin(shapely.get_type_id(g), (1, 5)), 2.0, 0.0)


def test_touching_pairs_read_as_one_de9im_matrix() -> None:
    """`touches` and `contains` where an envelope allows it give the relations one DE-9IM matrix
    per touching pair gives (the reading before), on the touching cases and a random city."""
    rng = np.random.default_rng(11)
    city = [shapely.box(x, y, x + w, y + h) for x, y, w, h in rng.integers(0, 60, (120, 4)) + 1]
    roads = [LineString(rng.integers(0, 120, (5, 2)).astype(float)) for _ in range(15)]
    random_city = np.array(city + roads, dtype=object)
    random_reach = np.where(np.isin(shapely.get_type_id(random_city), (1, 5)), 1.5, 0.0)
    for geoms, reach in (_touching_cases(), (random_city, random_reach)):
        ids = [str(k) for k in range(len(geoms))]
        fast = relations.compute_relation_index(ids, geoms, reach)
        want = _relate_reading(geoms, reach)
        for name in relations.RELATIONS:
            ptr, idx = fast.csr[name]
            got = {(a, int(b)) for a in range(len(geoms)) for b in idx[ptr[a] : ptr[a + 1]]}
            assert got == want[name], name
        assert all(want[name] for name in relations.RELATIONS)
