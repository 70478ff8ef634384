"""Deterministic geometric checks on the graph (paper §III-B/§III-C): the spatial questions a
Reasoner asks ("does it border the river road?") are answered by computation on footprints,
independently of the vision model, and accompany the Examiner's visual verdicts.

The request's tag (`geometric_requests`) names the relation; superlatives over a set rank by
`superlatives.superlative_rank`.

Relations (all in the local ENU frame, metres):
- adjacent / next_to: the SWS `adjacent`/`overlaps` relation, or a footprint gap (lines measured
  from their kerb, `sws.relations.half_width`; a point checked against an outline from
  POINT_EDGE_M round it) <= ADJACENT_GAP_M;
- inside / on_top_of / in_parking_of: >= 50 % of the object's footprint lies in the anchor
  (a point within POINT_EDGE_M outside the outline: UNKNOWN, not FAIL)
  (in_parking_of also passes when the object is a parking area within NEAR_M of the anchor);
- contains, overlaps: shapely predicates;
- within=D, near (=NEAR_M), along (=ALONG_M; "off X" states a wider reach, `REACHED`):
  footprint distance <= D;
- <dir>_of (north_of ... northwest_of): bearing from the anchor's centroid to the object's within
  ±45° of the direction (PASS), ±67.5° (UNKNOWN), else FAIL;
- between (two anchors): the object's centroid projects inside the segment joining the anchors'
  centroids and lies within max(30 m, half its length) of it;
- across_from: within ACROSS_M, not adjacent, and a road line crosses the segment between them
  (with more anchors, "across X from Y" = [Y, X's segments]: X itself must cross it);
- at_end_of (a line anchor): within END_M of one of the line's end points.
- <kind>_of (largest, smallest, tallest, lowest, longest, shortest) and closest_to /
  farthest_from: superlatives as predicates over a candidate set (`superlative_rank`); the
  anchors are the other members (after the reference object for the distance ones); PASS when the
  object is the extreme of the set, UNKNOWN when its measure is not mapped (untagged storeys).
- levels=N (no anchor): the object's mapped storey count (``building:levels``) is N; UNKNOWN when
  the map has none. A stated storey count is a map fact like a relation: asked as a check, its
  verdict reaches the Judge instead of only the Reasoners' prior ranking.
- area=LO..HI (no anchor): the object's mapped area lies in the stated bounds; UNKNOWN for a
  point or a line, which maps none (a fountain's node beside the basin sought), or just outside.
Relations that need a viewpoint (behind, in front of, facing) have no geometric check (None).
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import TYPE_CHECKING
from weakref import WeakKeyDictionary

import numpy as np
import shapely
from shapely.geometry import LineString, Point
from shapely.geometry.base import BaseGeometry
from shapely.ops import nearest_points

from worlds_flow.agents.geometric_requests import DIRS, area_asked, parse_geo
from worlds_flow.agents.place_pieces import area_then_roads, one_line, street_crossing
from worlds_flow.agents.superlatives import SET_MEASURES, superlative_rank
from worlds_flow.errors import UnknownIdError
from worlds_flow.geo import bearing_deg
from worlds_flow.records import Outcome, Request, Verdict
from worlds_flow.sws.model import building_levels
from worlds_flow.sws.query import find
from worlds_flow.sws.relations import ADJACENT_GAP_M, half_width

if TYPE_CHECKING:
    from worlds_flow.sws.model import WorldObject
    from worlds_flow.sws.state import StructuredWorldState

NEAR_M = 60.0
ALONG_M = 15.0
ACROSS_M = 80.0
END_M = 30.0
# Relations whose limit an anchor's stated reach replaces ("within 30 m of X": near; "off X
# Road": along, a plot's depth back from the kerb)
REACHED = ("near", "along")
# A point mapped this close outside an area's outline may still mark something in it (the node of
# a park's fountain set by the path at its edge): "inside" is then neither held nor ruled out
POINT_EDGE_M = 10.0


def _end_points(g: BaseGeometry) -> list[Point]:
    if g.geom_type == "LineString":
        return [Point(g.coords[0]), Point(g.coords[-1])]
    if g.geom_type == "MultiLineString":
        return [p for part in g.geoms for p in _end_points(part)]
    return []


def buildings_on(obj: WorldObject, sws: StructuredWorldState | None) -> list[WorldObject] | None:
    """The building footprints standing on a place that is no building itself (the school's
    grounds, a market area), from the prior's containment relation; None when it cannot say (a
    building, a point, an object not in the prior)."""
    if sws is None or obj.is_a("building") or sws.prior.index_of(obj.id) is None or \
            obj.footprint.geom_type not in ("Polygon", "MultiPolygon"):
        return None
    return [b for i in sws.prior.related(obj.id, "contains")
            if (b := sws.get(i)).is_a("building") and b.footprint.geom_type != "Point"]


def _levels_check(obj: WorldObject, want: float | None) -> tuple[Outcome, float, str]:
    """The stated storey count against the mapped one (``building:levels``)."""
    have = building_levels(obj)
    if want is None:
        return Outcome.UNKNOWN, 0.0, "no storey count asked"
    if have is None:
        return Outcome.UNKNOWN, 0.3, f"storeys not mapped ({want:g} asked)"
    if have == want:
        return Outcome.PASS, 0.9, f"{have:g} storeys ({want:g} asked)"
    return Outcome.FAIL, 0.9, f"{have:g} storeys ({want:g} asked)"


# How far past a stated area's nearer end a mapped one stays open (mapped outlines are no
# surveys): beyond it the area fails
AREA_SLACK = 1.67


def area_check(obj: WorldObject,
               bounds: tuple[float | None, float | None] | None) -> tuple[Outcome, float, str]:
    """The stated area against the mapped one (m²)."""
    if bounds is None:
        return Outcome.UNKNOWN, 0.0, "no area asked"
    lo, hi = bounds
    asked = f"{lo or 0:g}..{'' if hi is None else f'{hi:g}'} m² asked"
    have = obj.area
    if have <= 0.0:
        return Outcome.UNKNOWN, 0.3, f"no area mapped ({asked})"
    over = max(lo / have if lo else 1.0, have / hi if hi else 1.0)
    if over <= 1.0:
        return Outcome.PASS, 0.9, f"{have:.0f} m² ({asked})"
    if over <= AREA_SLACK:
        return Outcome.UNKNOWN, 0.4, f"{have:.0f} m², just outside ({asked})"
    return Outcome.FAIL, 0.8, f"{have:.0f} m² ({asked})"


_LINES = ("road", "railway", "waterway")

# Every way of a street's name and their footprints, per world state (a state is never changed
# in place: perception makes a new one), so ranking a thousand candidates against "between A and
# B" finds each street once, not once per candidate and end (that was 40 % of a vancouver plan),
# and measures an object to all its ways in one GEOS call.
_WAYS: WeakKeyDictionary[StructuredWorldState,
                         dict[tuple[str, str], tuple[tuple[WorldObject, ...], np.ndarray]]] = (
    WeakKeyDictionary())


def _named_ways(sws: StructuredWorldState, name: str,
                cls: str) -> tuple[tuple[WorldObject, ...], np.ndarray]:
    memo = _WAYS.setdefault(sws, {})
    if (name, cls) not in memo:
        ways = tuple(w for h in find(sws, name=name, fuzzy=False, cls=cls, limit=60)
                     if (w := sws.get(h.id)).name == name)
        geoms = np.empty(len(ways), dtype=object)
        geoms[:] = [w.footprint for w in ways]
        memo[name, cls] = ways, geoms
    return memo[name, cls]


def _between_end(obj: WorldObject, anchor: WorldObject,
                 sws: StructuredWorldState | None) -> tuple[float, float]:
    """Where an end of "between A and B" lies for ``obj``: a place's centroid; for a street, the
    point of the whole street (every way of its name, not the one segment grounding led with)
    nearest the object, so "between X Street and Y Street" holds anywhere along the two."""
    if anchor.cls not in _LINES:
        return anchor.centroid
    c = Point(obj.centroid)
    near, best = anchor, (float(anchor.footprint.distance(c)), anchor.id)
    if sws is not None and anchor.name:
        ways, geoms = _named_ways(sws, anchor.name, anchor.cls)
        # the nearest way, ties to the smaller id
        for w, d in zip(ways, shapely.distance(geoms, c).tolist(), strict=True):
            if w.id != anchor.id and (d, w.id) < best:
                near, best = w, (d, w.id)
    p = nearest_points(near.footprint, c)[0]
    return float(p.x), float(p.y)


def filled(area: BaseGeometry) -> BaseGeometry:
    """An area with its holes filled: what lies in a hole of a multipolygon (the fountain cut out
    of the square's paving, the courtyard of a block) is within the area as people see it."""
    parts = getattr(area, "geoms", [area])
    if not all(p.geom_type == "Polygon" for p in parts) or not any(p.interiors for p in parts):
        return area
    return shapely.union_all([shapely.Polygon(p.exterior) for p in parts])


def fraction_inside(obj: BaseGeometry, anchor: BaseGeometry) -> float:
    """The share of the object within the anchor's outline (holes filled: `filled`)."""
    anchor = filled(anchor)
    if obj.geom_type in ("Point", "MultiPoint", "LineString", "MultiLineString") or obj.area <= 0:
        return 1.0 if anchor.buffer(0.5).covers(obj) else 0.0
    if not obj.intersects(anchor):
        return 0.0
    return float(obj.intersection(anchor).area / obj.area)


_TWO_PLACE = ("between", "across_from", "at_corner_of")


SIDE_CONF = 0.9  # a compass relation held because the area lies straight behind the object


def _on_side(obj: WorldObject, anchor: WorldObject, want: float) -> bool:
    """The object stands on that side of an area: looking back from its centroid (the opposite
    way), the line of sight meets the area. The bearing from a large area's centroid misjudges
    this: a building joined onto the north side of a long church, at its north-east end, lies
    28° off north from the church's middle, yet the church is straight south of it."""
    a = anchor.footprint
    if a.geom_type not in ("Polygon", "MultiPolygon"):
        return False
    ox, oy = obj.centroid
    here = Point(ox, oy)
    if a.contains(here):
        return False
    x0, y0, x1, y1 = a.bounds
    reach = math.hypot(x1 - x0, y1 - y0) + float(a.distance(here)) + 1.0
    back = math.radians(want + 180.0)
    sight = LineString([(ox, oy), (ox + reach * math.sin(back), oy + reach * math.cos(back))])
    return bool(sight.intersects(a))


# A place the map marks with a point only (place=quarter "Temple", a neighbourhood's label):
# "in the Temple" puts the object within the district the point stands for, so containment is
# measured as a distance from it, this far.
PLACE_NODE_M = 300.0
# How far the land a place node stands for reaches from it: a district's few blocks, a
# settlement's streets and houses by its kind (round figures: the village named at its centre
# reaches its beach a kilometre off)
PLACE_REACH_M: dict[str, float] = {
    **dict.fromkeys(("quarter", "neighbourhood", "city_block", "locality", "borough", "suburb",
                     "square", "hamlet"), PLACE_NODE_M),
    "isolated_dwelling": 100.0, "village": 1500.0, "town": 2500.0, "city": 5000.0,
}


def place_reach(o: WorldObject) -> float | None:
    """Metres around its node that a place mapped as a point stands for (`PLACE_REACH_M`);
    None for anything else (an area has its own extent)."""
    if o.footprint.geom_type != "Point":
        return None
    return PLACE_REACH_M.get(o.subtype or "")


def _inside_no_area(gap: float, anchor: WorldObject) -> tuple[Outcome, float, str]:
    """"inside" an anchor mapped as a point or as lines: no area to be inside, only the distance
    to it (a place's reach for a place node, the near distance for any other point, and for
    a square the map names only on the roads that ring it: "in New Square")."""
    point = anchor.footprint.geom_type == "Point"
    limit = place_reach(anchor) or NEAR_M
    what = "the point that marks it" if point else "the lines that mark it"
    if gap <= limit:
        return Outcome.PASS, 0.7, f"{gap:.1f} m from {what} <= {limit:g} m"
    if gap <= 1.5 * limit:
        return Outcome.UNKNOWN, 0.4, f"{gap:.1f} m from {what}"
    return Outcome.FAIL, 0.8, f"{gap:.1f} m from {what} > {limit:g} m"


def check_relation(
    obj: WorldObject,
    anchors: Sequence[WorldObject],
    relation: str,
    param: float | None = None,
    sws: StructuredWorldState | None = None,
) -> tuple[Outcome, float, str]:
    """Outcome, confidence and a one-line rationale for `obj <relation> anchors`. A one-place
    relation to several segments of one street ("along Elm Street", every way named so) holds
    when it holds for any of them."""
    if relation == "levels":
        return _levels_check(obj, param)
    kind = relation[:-3] if relation.endswith("_of") else relation
    if len(anchors) > 1 and kind not in SET_MEASURES and relation not in _TWO_PLACE and \
            one_line(anchors):
        results = [check_relation(obj, [x], relation, param, sws) for x in anchors]
        return max(results, key=lambda r: (r[0] is Outcome.PASS, r[0] is Outcome.UNKNOWN,
                                           r[1]))
    if kind not in SET_MEASURES and relation not in _TWO_PLACE and \
            (pieces := area_then_roads(anchors)) is not None:
        # in (on, by ...) the square's area, or by the roads of its name that ring it
        results = [check_relation(obj, pieces[:1], relation, param, sws),
                   check_relation(obj, pieces[1:], relation, param, sws)]
        return max(results, key=lambda r: (r[0] is Outcome.PASS, r[0] is Outcome.UNKNOWN,
                                           r[1]))
    if kind in SET_MEASURES:
        if kind in ("closest_to", "farthest_from") and not anchors:
            return Outcome.UNKNOWN, 0.2, f"{kind.replace('_', ' ')} needs its reference object"
        ref = anchors[0] if kind in ("closest_to", "farthest_from") else None
        others = list(anchors[1:] if ref is not None else anchors)
        ranked = superlative_rank([obj, *others], kind, ref)
        if not ranked or obj not in ranked:
            return Outcome.UNKNOWN, 0.3, f"{kind.replace('_', ' ')}: the measure is not mapped"
        pos = ranked.index(obj)
        n = len(others) + 1
        if pos == 0:
            return Outcome.PASS, 0.9, f"{kind.replace('_', ' ')} of the {n}"
        return Outcome.FAIL, 0.85, f"number {pos + 1} of the {n} by {kind.replace('_', ' ')}"
    g = obj.footprint
    a = anchors[0].footprint
    ox, oy = obj.centroid
    ax, ay = anchors[0].centroid
    gap = float(shapely.distance(g, a))
    # Roads, railways and waterways are centrelines: measure from their kerb (the SWS rule).
    gap = max(0.0, gap - (half_width(obj) + half_width(anchors[0])))
    if relation in ("adjacent", "next_to"):
        limit = ADJACENT_GAP_M if param is None else param
        if param is None and g.geom_type == "Point" and a.geom_type != "Point":
            # the node checked marks a thing the map draws no outline of (a statue on its
            # plinth), reaching up to POINT_EDGE_M round it, as "inside" allows a point; an
            # anchor's node (a shop's, in its building) is not widened: the buildings round it
            # would all pass
            gap = max(0.0, gap - POINT_EDGE_M)
        if sws is not None and param is None and anchors[0].id in (
                *sws.prior.related(obj.id, "adjacent"), *sws.prior.related(obj.id, "overlaps")):
            return Outcome.PASS, 0.95, "adjacent in the SWS relations"
        if gap <= limit:
            return Outcome.PASS, 0.95, f"footprint gap {gap:.1f} m <= {limit:g} m"
        if gap <= 3 * limit:
            return Outcome.UNKNOWN, 0.5, f"footprint gap {gap:.1f} m, just over {limit:g} m"
        return Outcome.FAIL, 0.95, f"footprint gap {gap:.1f} m > {limit:g} m"
    if relation == "inside" and a.geom_type in ("Point", "LineString", "MultiLineString"):
        return _inside_no_area(gap, anchors[0])
    if relation in ("inside", "on_top_of", "in_parking_of"):
        f = fraction_inside(g, a)
        if relation == "in_parking_of" and obj.cls == "parking" and gap <= NEAR_M:
            return Outcome.PASS, 0.8, f"a parking area {gap:.1f} m from the anchor"
        if f >= 0.5:
            return Outcome.PASS, round(0.6 + 0.4 * f, 3), f"{100 * f:.0f} % of it inside the anchor"
        if f > 0.1:
            return Outcome.UNKNOWN, 0.5, f"only {100 * f:.0f} % of it inside the anchor"
        if relation == "inside" and g.geom_type == "Point" and gap <= POINT_EDGE_M:
            return Outcome.UNKNOWN, 0.5, f"a point {gap:.1f} m outside the anchor's outline"
        return Outcome.FAIL, 0.9, f"{100 * f:.0f} % of it inside the anchor"
    if relation == "contains":
        ok = bool(shapely.covers(g, a))
        return (Outcome.PASS if ok else Outcome.FAIL), 0.95, f"covers the anchor: {ok}"
    if relation == "overlaps":
        ok = bool(shapely.intersects(g, a)) and (g.intersection(a).area > 0 or g.area == 0)
        return (Outcome.PASS if ok else Outcome.FAIL), 0.95, f"footprints overlap: {ok}"
    if relation in ("within", "near", "along"):
        limit = (
            param if param is not None else {"near": NEAR_M, "along": ALONG_M}.get(relation, NEAR_M)
        )
        if param is None and relation == "near":
            limit = max(limit, place_reach(anchors[0]) or 0.0)  # near a village: in its land
        if gap <= limit:
            return Outcome.PASS, 0.9, f"{gap:.1f} m from the anchor <= {limit:g} m"
        if gap <= 1.5 * limit:
            return Outcome.UNKNOWN, 0.5, f"{gap:.1f} m from the anchor, near the {limit:g} m limit"
        return Outcome.FAIL, 0.9, f"{gap:.1f} m from the anchor > {limit:g} m"
    if relation.endswith("_of") and relation[:-3] in DIRS:
        want = DIRS[relation[:-3]]
        if math.hypot(ox - ax, oy - ay) < 1e-6:
            return Outcome.UNKNOWN, 0.3, "same centroid as the anchor"
        got = bearing_deg(ox - ax, oy - ay)
        off = abs((got - want + 180.0) % 360.0 - 180.0)
        conf = round(0.95 - 0.4 * off / 45.0, 3)
        if conf < SIDE_CONF and _on_side(obj, anchors[0], want):
            return Outcome.PASS, SIDE_CONF, f"on its {relation[:-3]} side (bearing {got:.0f}°)"
        if off <= 45.0:
            return Outcome.PASS, conf, f"bearing {got:.0f}° ({off:.0f}° off)"
        if off <= 67.5:
            return Outcome.UNKNOWN, 0.4, f"bearing {got:.0f}° ({off:.0f}° off)"
        return (
            Outcome.FAIL,
            round(min(0.95, 0.5 + off / 360.0), 3),
            f"bearing {got:.0f}° ({off:.0f}° off)",
        )
    if relation == "between":
        if len(anchors) < 2:
            return Outcome.UNKNOWN, 0.2, "between needs two anchors"
        (ax, ay), (bx, by) = (_between_end(obj, x, sws) for x in anchors[:2])
        seg = LineString([(ax, ay), (bx, by)])
        length = seg.length
        if length < 1e-6:
            return Outcome.UNKNOWN, 0.2, "the two anchors coincide"
        t = seg.project(Point(ox, oy)) / length
        d = seg.distance(Point(ox, oy))
        limit = max(30.0, 0.5 * length)
        if 0.0 < t < 1.0 and d <= limit:
            return Outcome.PASS, 0.85, f"projects at {t:.2f} of the segment, {d:.1f} m off it"
        return Outcome.FAIL, 0.8, f"projects at {t:.2f} of the segment, {d:.1f} m off it"
    if relation == "across_from":
        if gap > ACROSS_M:
            return Outcome.FAIL, 0.85, f"{gap:.1f} m apart > {ACROSS_M:g} m"
        if gap <= ADJACENT_GAP_M:
            return Outcome.FAIL, 0.7, "adjacent, not across"
        if sws is None:
            return Outcome.UNKNOWN, 0.3, "no graph to look for a road between them"
        seg = LineString([(ox, oy), (ax, ay)])
        if len(anchors) > 1:  # "across X Street from Y": the street named must be crossed
            named = anchors[1:]
            if any(seg.intersects(x.footprint) for x in named):
                return Outcome.PASS, 0.85, f"across {named[0].label()}, {gap:.1f} m apart"
            return Outcome.FAIL, 0.75, f"{named[0].label()} is not between them"
        roads = [
            o
            for o in sws.prior.query_geometry(seg)
            if o.cls == "road" and o.id not in (obj.id, anchors[0].id)
        ]
        if roads:
            return Outcome.PASS, 0.8, f"{len(roads)} road(s) between them, {gap:.1f} m apart"
        return Outcome.FAIL, 0.6, f"no road between them ({gap:.1f} m apart)"
    if relation in ("at_end_of", "at_corner_of"):
        if relation == "at_corner_of" and len(anchors) > 1:
            # "the corner of A and B": where the two streets meet
            meet = street_crossing(anchors, sws)
            if not meet.is_empty:
                d = float(shapely.distance(g, meet))
                if d <= END_M:
                    return Outcome.PASS, 0.85 - 0.1 * d / END_M, \
                        f"{d:.1f} m from the corner of the two"  # the nearer fits it better
                return Outcome.FAIL, 0.75, f"{d:.1f} m from the corner of the two"
        ends = _end_points(a)
        if not ends:  # an area anchor: its boundary corners are not modelled; use proximity
            return check_relation(obj, anchors, "near", END_M, sws)
        d = min(float(shapely.distance(g, p)) for p in ends)
        if d <= END_M:
            return Outcome.PASS, 0.8, f"{d:.1f} m from an end of the anchor"
        return Outcome.FAIL, 0.7, f"{d:.1f} m from the nearest end of the anchor"
    raise ValueError(f"no geometric check for relation {relation!r}")


def geometric_verdicts(
    request: Request, sws: StructuredWorldState, observation_ref: str = "graph"
) -> Verdict | None:
    """The deterministic verdict of a geometric request, or None when it carries no check.

    Unknown ids (object or anchors) give UNKNOWN with the error as rationale, never an exception:
    the flow calls this alongside the Examiner for every geometric request at a stop."""
    if request.kind != "geometric":
        return None
    spec = parse_geo(request.question)
    if spec is None:
        return None
    relation, anchor_ids, param = spec
    try:
        obj = sws.get(request.object_id)
        anchors = [sws.get(i) for i in anchor_ids]
    except UnknownIdError as e:
        return Verdict(
            request_id=request.request_id,
            object_id=request.object_id,
            observation_ref=observation_ref,
            outcome=Outcome.UNKNOWN,
            confidence=0.0,
            source="geometric",
            rationale=e.message,
        )
    outcome, conf, why = area_check(obj, area_asked(request.question)) if relation == "area" \
        else check_relation(obj, anchors, relation, param, sws)
    return Verdict(
        request_id=request.request_id,
        object_id=request.object_id,
        observation_ref=observation_ref,
        outcome=outcome,
        confidence=conf,
        source="geometric",
        rationale=f"{relation}: {why}",
    )
