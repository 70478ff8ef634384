"""Candidate views for a set of requested objects (paper §III-C, "Tour synthesis").

Coverage rule (what "a view covers a request" means, everywhere in the planner):

1. The object's *coverage geometry* G is its footprint in the local ENU frame, clipped to the map
   area; a point (POI, tree) is a disc of radius ``coverage.point_radius_m``; a line (road,
   waterway) is a corridor of half-width ``coverage.line_halfwidth_m``.
2. Its *smallest dimension* d is the short side of G's minimum rotated rectangle (polygons),
   ``2 × point_radius_m`` (points) or ``2 × line_halfwidth_m`` (lines). The object is *resolvable*
   at altitude a when d spans at least ``coverage.min_object_px`` delivered pixels:
   d / observation.effective_gsd(a) >= min_object_px, i.e. a <= a_res(d).
3. A view (x, y, a) — north-up square footprint of width observation.footprint_width(a) — covers a
   *target* when the target's axis-aligned bounding box lies inside the footprint shrunk by
   ``coverage.margin_m`` on every side, alt_min <= a <= alt_max, and a <= a_res(d) of its object.
4. What a request needs decides its object's targets (`needs_footprint`). A visual request (the
   eye looks for something in or on the object: a car in the car park, the roof's colour) needs
   the whole footprint: the object is one target when its bbox fits a view at
   a_fit = min(alt_max, a_res(d)); otherwise it is *tiled*: its bbox is cut into a grid of cells
   that each fit at a_fit (with ``coverage.tile_overlap_m`` overlap) and every non-empty piece
   G ∩ cell is a target. A geometric request (the map answers it; the flow grades it at a stop
   where the object is observed) needs the object *seen*: its one target is the object's
   representative point (``WorldObject.centroid``), the point the flow's observed rule
   (nodes/examine.py) tests against a view's footprint, so one view holds it at any size of the
   object. An object with both kinds of request takes the whole footprint (which holds that point
   too); one whose point lies outside the map area falls back to the whole footprint. A request is
   covered when every target of its object is covered by some chosen view; all requests on the
   same object are covered together.
5. A request is *uncoverable* (reported, never dropped) when its object has no geometry, lies
   entirely outside the map area, or cannot be resolved even at alt_min (a_res(d) < alt_min).

Candidates: one lowest-altitude view per target (centred on its bbox), plus merged views grown
from every target by adding the neighbour that least enlarges the enclosing square, while the
square still fits the altitude and resolvability bounds (``coverage.merge_steps`` steps per seed;
neighbours from an STRtree query within the largest footprint). Each candidate's full coverage is
then computed with one vectorised STRtree ``contains`` query, so a merged square also counts every
other target that happens to fall inside it. Candidates with the same coverage keep the lowest one.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry
from shapely.strtree import STRtree

from worlds_flow.planning.contract import Contract
from worlds_flow.records import Request
from worlds_flow.sws.model import WorldObject

EPS = 1e-6
SEEN_HALF_M = 1e-3  # half-side of the target square round a representative point (rule 4)


@dataclass(frozen=True)
class ObjectTargets:
    """How one requested object is to be covered: its targets, or why it cannot be."""

    object_id: str
    geometry: BaseGeometry | None
    smallest_m: float
    alt_res: float
    targets: tuple[int, ...] = ()  # indices into Targets
    reason: str | None = None  # set when uncoverable
    tiled: bool = False
    seen: bool = False  # one target: the representative point (rule 4, geometric requests only)


@dataclass
class Targets:
    """Flat arrays over all targets (whole objects or tile pieces)."""

    bounds: np.ndarray = field(
        default_factory=lambda: np.zeros((0, 4))
    )  # (n, 4) minx miny maxx maxy
    alt_res: np.ndarray = field(
        default_factory=lambda: np.zeros(0)
    )  # resolvability bound per target
    owner: list[str] = field(default_factory=list)  # object id per target

    def __len__(self) -> int:
        return len(self.owner)


@dataclass(frozen=True)
class Candidates:
    """Candidate views: centres, altitudes and the targets each covers (CSR-like lists)."""

    xy: np.ndarray  # (m, 2)
    alt: np.ndarray  # (m,)
    covers: tuple[np.ndarray, ...]  # per candidate: sorted target indices

    def __len__(self) -> int:
        return len(self.alt)


def needs_footprint(request: Request) -> bool:
    """Rule 4: a visual request needs its object's whole footprint in view; a geometric one, which
    the map answers, needs the object seen once."""
    return request.kind == "visual"


def seen_only(requests: Sequence[Request]) -> frozenset[str]:
    """The objects whose every request needs them only seen (rule 4)."""
    whole = {r.object_id for r in requests if needs_footprint(r)}
    return frozenset(r.object_id for r in requests if r.object_id not in whole)


def coverage_geometry(obj: WorldObject, contract: Contract) -> tuple[BaseGeometry, float]:
    """(G, smallest dimension d) per rule 1-2 of the module docstring."""
    cov = contract.coverage
    g = obj.footprint
    dim = int(shapely.get_dimensions(g)) if not g.is_empty else -1
    if dim == 0:
        return g.buffer(cov.point_radius_m), 2.0 * cov.point_radius_m
    if dim == 1:
        return g.buffer(cov.line_halfwidth_m, cap_style="flat"), 2.0 * cov.line_halfwidth_m
    return g, _short_side(g)


def _short_side(g: BaseGeometry) -> float:
    mrr = shapely.minimum_rotated_rectangle(g)
    if mrr.geom_type != "Polygon":  # degenerate (zero-area) polygon
        return 0.0
    c = np.asarray(mrr.exterior.coords)
    sides = np.hypot(*(c[1:3] - c[0:2]).T)
    return float(sides.min())


def _fit_alt(width: np.ndarray | float, contract: Contract) -> np.ndarray:
    """Lowest altitude whose footprint holds ``width`` plus the margin on both sides."""
    obs = contract.observation
    need = (
        np.asarray(width, dtype=float) + 2.0 * contract.coverage.margin_m
    ) / obs.footprint_factor
    return np.maximum(obs.alt_min_m, need)


def build_targets(
    objects: Sequence[WorldObject],
    contract: Contract,
    map_area: BaseGeometry | None,
    seen: Collection[str] = (),
) -> tuple[list[ObjectTargets], Targets]:
    """Apply rules 1, 2, 4 and 5: each object becomes one target, several tiles, or a reason.
    Objects in ``seen`` need only be seen (rule 4): their one target is their representative
    point."""
    obs, cov = contract.observation, contract.coverage
    out: list[ObjectTargets] = []
    bounds: list[tuple[float, float, float, float]] = []
    alt_res: list[float] = []
    owner: list[str] = []
    for obj in objects:
        if obj.footprint is None or obj.footprint.is_empty:
            out.append(
                ObjectTargets(
                    obj.id, None, 0.0, 0.0, reason="no_geometry: the object has no footprint"
                )
            )
            continue
        g, d = coverage_geometry(obj, contract)
        if map_area is not None:
            if not g.intersects(map_area):
                out.append(
                    ObjectTargets(
                        obj.id,
                        g,
                        d,
                        0.0,
                        reason="outside_map: the object lies outside the map area",
                    )
                )
                continue
            if not map_area.contains(g):
                g = g.intersection(map_area)
        a_res = obs.resolvable_alt(d, cov.min_object_px)
        if a_res < obs.alt_min_m:
            out.append(
                ObjectTargets(
                    obj.id,
                    g,
                    d,
                    a_res,
                    reason=(
                        f"unresolvable: its smallest dimension {d:.2f} m spans fewer than "
                        f"{cov.min_object_px:g} px even at alt_min {obs.alt_min_m:g} m "
                        f"(needs altitude <= {a_res:.2f} m)"
                    ),
                )
            )
            continue
        a_fit = min(obs.alt_max_m, a_res)
        start = len(owner)
        px, py = obj.centroid
        if obj.id in seen and (map_area is None or map_area.contains(shapely.Point(px, py))):
            # A square of 2 × SEEN_HALF_M round the point: STRtree predicates fail on a
            # zero-area box (dwithin finds no neighbour), so merged views never formed.
            h = SEEN_HALF_M
            bounds.append((px - h, py - h, px + h, py + h))
            alt_res.append(a_res)
            owner.append(obj.id)
            out.append(ObjectTargets(obj.id, g, d, a_res, targets=(start,), seen=True))
            continue
        minx, miny, maxx, maxy = g.bounds
        side = max(maxx - minx, maxy - miny)
        if float(_fit_alt(side, contract)) <= a_fit + EPS:
            bounds.append((minx, miny, maxx, maxy))
            alt_res.append(a_res)
            owner.append(obj.id)
            out.append(ObjectTargets(obj.id, g, d, a_res, targets=(start,)))
            continue
        # Tiling: cells of width <= usable, stepping by usable - overlap.
        usable = obs.footprint_width(a_fit) - 2.0 * cov.margin_m
        if usable <= cov.tile_overlap_m + EPS:
            out.append(
                ObjectTargets(
                    obj.id,
                    g,
                    d,
                    a_res,
                    reason="untileable: the footprint at the highest usable altitude "
                    "is not wider than margin and tile overlap",
                )
            )
            continue
        cells = _tile_cells((minx, miny, maxx, maxy), usable, cov.tile_overlap_m)
        pieces = shapely.intersection(g, cells)
        keep = ~shapely.is_empty(pieces) & (shapely.area(pieces) > 1e-6)
        for pb in shapely.bounds(pieces[keep]):
            bounds.append(tuple(float(v) for v in pb))  # type: ignore[arg-type]
            alt_res.append(a_res)
            owner.append(obj.id)
        out.append(
            ObjectTargets(obj.id, g, d, a_res, targets=tuple(range(start, len(owner))), tiled=True)
        )
    t = Targets(
        bounds=np.asarray(bounds, dtype=float).reshape(-1, 4),
        alt_res=np.asarray(alt_res, dtype=float),
        owner=owner,
    )
    return out, t


def _tile_cells(b: tuple[float, float, float, float], usable: float, overlap: float) -> np.ndarray:
    """A grid of square-ish cells (side <= usable) covering bbox b, neighbours overlapping."""
    minx, miny, maxx, maxy = b
    step = usable - overlap
    nx = max(1, math.ceil((maxx - minx - overlap) / step - EPS))
    ny = max(1, math.ceil((maxy - miny - overlap) / step - EPS))
    # Spread the cells evenly: cell side = (extent + (n-1) overlap) / n <= usable.
    wx = (maxx - minx + (nx - 1) * overlap) / nx
    wy = (maxy - miny + (ny - 1) * overlap) / ny
    ix, iy = np.meshgrid(np.arange(nx), np.arange(ny), indexing="ij")
    x0 = minx + ix.ravel() * (wx - overlap)
    y0 = miny + iy.ravel() * (wy - overlap)
    return shapely.box(x0, y0, x0 + wx, y0 + wy)


def generate_candidates(targets: Targets, contract: Contract) -> Candidates:
    """Single and merged candidate views over the targets, with their full coverage (rule 3)."""
    n = len(targets)
    if n == 0:
        return Candidates(np.zeros((0, 2)), np.zeros(0), ())
    obs = contract.observation
    b = targets.bounds
    cap = np.minimum(obs.alt_max_m, targets.alt_res)  # highest altitude usable for each target
    # Seeds: one lowest view per target.
    sq: list[tuple[float, float, float, float]] = [tuple(r) for r in b]  # union bboxes
    steps = contract.coverage.merge_steps
    if steps > 0 and n > 1:
        reach = obs.footprint_width(obs.alt_max_m)
        tree = STRtree(shapely.box(b[:, 0], b[:, 1], b[:, 2], b[:, 3]))
        src, nbr = tree.query(
            shapely.box(b[:, 0], b[:, 1], b[:, 2], b[:, 3]), predicate="dwithin", distance=reach
        )
        order = np.argsort(src, kind="stable")
        src, nbr = src[order], nbr[order]
        splits = np.searchsorted(src, np.arange(n + 1))
        # alt(side) <= cap  <=>  side <= cap * factor - 2 * margin  (cap >= alt_min always).
        max_side = cap * obs.footprint_factor - 2.0 * contract.coverage.margin_m + EPS
        for i in range(n):
            nb = nbr[splits[i] : splits[i + 1]]
            nb = nb[nb != i]
            if nb.size == 0:
                continue
            nb_lo, nb_hi, nb_max = b[nb, :2], b[nb, 2:], max_side[nb]
            alive = np.ones(nb.size, dtype=bool)
            u = b[i].copy()
            limit = max_side[i]
            for _ in range(steps):
                lo = np.minimum(u[:2], nb_lo)
                hi = np.maximum(u[2:], nb_hi)
                side = (hi - lo).max(axis=1)
                ok = alive & (side <= np.minimum(limit, nb_max))
                if not ok.any():
                    break
                k = int(np.argmin(np.where(ok, side, np.inf)))
                u = np.concatenate([lo[k], hi[k]])
                # Absorb every neighbour the new square already holds (same square, no new step).
                inside = (
                    ok
                    & (lo[:, 0] >= u[0])
                    & (lo[:, 1] >= u[1])
                    & (hi[:, 0] <= u[2])
                    & (hi[:, 1] <= u[3])
                )
                inside[k] = True
                limit = min(limit, float(nb_max[inside].min()))
                alive &= ~inside
                sq.append(tuple(u))
                if not alive.any():
                    break
    u = np.asarray(sq, dtype=float)
    cx = (u[:, 0] + u[:, 2]) / 2.0
    cy = (u[:, 1] + u[:, 3]) / 2.0
    side = np.maximum(u[:, 2] - u[:, 0], u[:, 3] - u[:, 1])
    alt = _fit_alt(side, contract)
    return _with_coverage(np.column_stack([cx, cy]), alt, targets, contract)


def _with_coverage(
    xy: np.ndarray, alt: np.ndarray, targets: Targets, contract: Contract
) -> Candidates:
    """Rule 3 for every (candidate, target) pair the STRtree proposes; dedupe equal coverage."""
    b = targets.bounds
    tree = STRtree(shapely.box(b[:, 0], b[:, 1], b[:, 2], b[:, 3]))
    half = contract.observation.footprint_width(1.0) * alt / 2.0 - contract.coverage.margin_m + EPS
    inner = shapely.box(xy[:, 0] - half, xy[:, 1] - half, xy[:, 0] + half, xy[:, 1] + half)
    ci, ti = tree.query(inner, predicate="contains")
    ok = alt[ci] <= targets.alt_res[ti] + EPS
    ci, ti = ci[ok], ti[ok]
    order = np.lexsort((ti, ci))
    ci, ti = ci[order], ti[order]
    splits = np.searchsorted(ci, np.arange(len(alt) + 1))
    best: dict[bytes, int] = {}
    for c in np.argsort(alt, kind="stable"):
        cov = ti[splits[c] : splits[c + 1]]
        if cov.size == 0:
            continue
        key = cov.astype(np.int32).tobytes()
        if key not in best:
            best[key] = int(c)
    keep = np.array(sorted(best.values()), dtype=int)
    covers = tuple(ti[splits[c] : splits[c + 1]].copy() for c in keep)
    return Candidates(xy[keep], alt[keep], covers)


def map_area_of(prior: object) -> BaseGeometry | None:
    """The map area in the local frame: the prior's WGS84 bbox (what the loader clipped to).

    None when the prior has no bbox (hand-built worlds): then nothing counts as outside."""
    frame = getattr(prior, "frame", None)
    bb = getattr(prior, "bbox_wgs84", None)
    if bb is None or frame is None:
        return None
    w, s, e, n = bb
    x, y = frame.to_local(np.array([w, e, e, w]), np.array([s, s, n, n]))
    return shapely.Polygon(np.column_stack([x, y]))
