"""Tour synthesis (paper §III-C, Algorithm 1 lines 6 and 15): the fewest views that together cover
all requests, ordered into a short open path from the current pose; and the Judge's extensions.

`plan_tour` runs: requests → objects (unknown id: PlanningError) → targets and the coverage rule
(`views`) → candidate views → set cover (`cover`: CP-SAT, greedy fallback) → open path (`order`)
→ a `TourPlan` of stops. Requests that cannot be covered are listed in ``uncovered`` with the
reason, never dropped. `extension_stops` appends centroid stops over objects the Judge names.
Flight time is estimated under κ's motion: each leg takes max(horizontal / speed, |dz| / climb),
plus ``dwell_s`` at each stop.
"""

from __future__ import annotations

import time
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Literal

import numpy as np
from pydantic import BaseModel, ConfigDict

from worlds_flow.errors import PlanningError, UnknownIdError
from worlds_flow.planning.contract import Contract
from worlds_flow.planning.cover import solve_cover, worse
from worlds_flow.planning.limits import Ended, SolveLimits
from worlds_flow.planning.order import path_length, solve_open_path
from worlds_flow.planning.place import place_stops, stop_slack
from worlds_flow.planning.views import (
    Candidates,
    ObjectTargets,
    Targets,
    _fit_alt,
    build_targets,
    generate_candidates,
    map_area_of,
    seen_only,
)
from worlds_flow.records import Pose, Request, Stop, View
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.state import StructuredWorldState


class UncoveredRequest(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    request_id: str
    object_id: str
    reason: str


class TourPlan(BaseModel):
    """A planned pass (or extension): ordered stops and what could not be covered. Small and
    serialisable: it goes into checkpointed state."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    stops: tuple[Stop, ...] = ()
    uncovered: tuple[UncoveredRequest, ...] = ()
    start: Pose
    pass_index: int = 0
    cover_size: int = 0
    cover_optimal: bool = False
    solver: Literal["cp-sat", "greedy", "none", "extension"] = "none"
    solver_status: str = ""
    candidates: int = 0
    order_method: str = "trivial"
    order_optimal: bool = True
    length_m: float = 0.0
    flight_time_s: float = 0.0
    solve_ms: float = 0.0
    # Which bound ended the CP-SAT solves (the worse of the cover and the path solves) and the
    # ordering (`limits.Ended`): "wall" marks a plan that another machine may not repeat.
    cover_ended: Ended = "not run"
    order_ended: Ended = "exact"
    cover_work: float = 0.0  # CP-SAT deterministic time the solves used

    def end_pose(self) -> Pose:
        """Where the vehicle is after the last stop (the start pose when there are none)."""
        if not self.stops:
            return self.start
        v = self.stops[-1].view
        return Pose(x=v.x, y=v.y, z=v.alt, yaw_deg=self.start.yaw_deg)

    @property
    def covered_request_ids(self) -> tuple[str, ...]:
        seen: dict[str, None] = {}
        for s in self.stops:
            for r in s.request_ids:
                seen.setdefault(r, None)
        return tuple(seen)


def _objects_for(requests: Sequence[Request], sws: StructuredWorldState) -> dict[str, WorldObject]:
    """Resolve each distinct object id; an unknown id is a PlanningError naming the request."""
    out: dict[str, WorldObject] = {}
    for r in requests:
        if r.object_id in out:
            continue
        try:
            out[r.object_id] = sws.get(r.object_id)
        except UnknownIdError as e:
            raise PlanningError(
                f"request {r.request_id!r} names unknown object id {r.object_id!r}",
                where=f"requests[{r.request_id}].object_id",
                fix=e.fix,
            ) from None
    return out


def _validate(requests: Sequence[Request]) -> None:
    if len(requests) == 0:
        raise PlanningError(
            "no requests to plan a tour for",
            where="requests",
            fix="pass at least one request (object id + yes/no question)",
        )
    seen: set[str] = set()
    for r in requests:
        if r.request_id in seen:
            raise PlanningError(
                f"duplicate request id {r.request_id!r}",
                where="requests",
                fix="give every request its own request_id",
            )
        seen.add(r.request_id)


def flight_time_s(start: Pose, views: Sequence[View], contract: Contract) -> float:
    m = contract.motion
    t = 0.0
    x, y, z = start.x, start.y, start.z
    for v in views:
        t += m.leg_time_s(float(np.hypot(v.x - x, v.y - y)), v.alt - z) + m.dwell_s
        x, y, z = v.x, v.y, v.alt
    return t


def _ordered_stops(
    start: Pose,
    xy: np.ndarray,
    alt: np.ndarray,
    request_ids: Sequence[tuple[str, ...]],
    *,
    pass_index: int,
    first_stop_index: int,
    origin: Literal["cover", "extension"],
    limits: SolveLimits,
    goal: tuple[float, float] | None = None,
) -> tuple[tuple[Stop, ...], str, bool, float, Ended]:
    pts = np.column_stack([xy, alt]) if len(alt) else np.zeros((0, 3))
    res = solve_open_path((start.x, start.y, start.z), pts, limits=limits, goal=goal)
    stops = []
    for k, c in enumerate(res.order):
        idx = first_stop_index + k
        view = View(
            view_id=f"p{pass_index}s{idx}",
            x=round(float(xy[c, 0]), 3),
            y=round(float(xy[c, 1]), 3),
            alt=round(float(alt[c]), 3),
        )
        stops.append(
            Stop(
                index=idx,
                view=view,
                request_ids=request_ids[c],
                pass_index=pass_index,
                origin=origin,
            )
        )
    # Length of the stops as recorded (rounded to mm), so it matches what a replay measures.
    flown = np.array([[s.view.x, s.view.y, s.view.alt] for s in stops]).reshape(-1, 3)
    length = path_length((start.x, start.y, start.z), flown, list(range(len(stops))))
    return tuple(stops), res.method, res.optimal, length, res.ended


def _placed(
    stops: Sequence[Stop],
    targets: Targets,
    requests: Sequence[Request],
    contract: Contract,
    start: Pose,
    goal: tuple[float, float] | None,
) -> tuple[Stop, ...]:
    slack = stop_slack(
        stops, targets, {r.request_id: r.object_id for r in requests}, contract,
        seen_only(requests),
    )
    return place_stops(stops, slack, (start.x, start.y, start.z), goal, contract)


def place_tour(
    stops: Sequence[Stop],
    requests: Sequence[Request],
    sws: StructuredWorldState,
    contract: Contract,
    start: Pose,
    goal: tuple[float, float] | None = None,
) -> tuple[Stop, ...]:
    """Cover stops placed again for a changed route (`place`): after the budget drops some, the
    kept ones may move to where the shorter route runs. Extension stops stay where they are."""
    if not stops or any(s.origin != "cover" for s in stops):
        return tuple(stops)
    objs = _objects_for(requests, sws)
    _, targets = build_targets(
        list(objs.values()), contract, map_area_of(sws.prior), seen_only(requests)
    )
    return _placed(stops, targets, requests, contract, start, goal)


@dataclass(frozen=True)
class Prepared:
    """The cover problem of a request set: per-object targets and the candidate views."""

    objects: list[ObjectTargets]
    targets: Targets
    candidates: Candidates


def prepare(requests: Sequence[Request], sws: StructuredWorldState, contract: Contract) -> Prepared:
    """Validate the requests, resolve their objects, apply the coverage rule, build candidates."""
    _validate(requests)
    objs = _objects_for(requests, sws)
    per_obj, targets = build_targets(
        list(objs.values()), contract, map_area_of(sws.prior), seen_only(requests)
    )
    return Prepared(per_obj, targets, generate_candidates(targets, contract))


def plan_tour(
    requests: Sequence[Request],
    sws: StructuredWorldState,
    contract: Contract,
    start: Pose,
    *,
    pass_index: int = 0,
    limits: SolveLimits = SolveLimits(),
    first_stop_index: int = 0,
    num_workers: int = 1,
    goal: tuple[float, float] | None = None,
) -> TourPlan:
    """The fewest views covering all coverable requests (then the shortest tour from ``start``),
    in a short open path from ``start``, each view placed where the route start → stops → ``goal``
    (the commitment leg's expected end, if known) is shortest; a view only the map's questions
    need is taken at the altitude flown when that is above its own (`place`).

    ``limits`` bounds the CP-SAT cover by deterministic work and the routing search for more than
    12 stops by a solution count (`limits`: the same inputs give the same plan under any load);
    more than one worker makes CP-SAT non-deterministic."""
    t0 = time.perf_counter()
    prep = prepare(requests, sws, contract)
    targets, cands = prep.targets, prep.candidates
    info = {o.object_id: o for o in prep.objects}
    uncovered = tuple(
        UncoveredRequest(
            request_id=r.request_id, object_id=r.object_id, reason=info[r.object_id].reason or ""
        )
        for r in requests
        if info[r.object_id].reason is not None
    )
    cover = solve_cover(
        cands.covers,
        len(targets),
        cands.alt,
        limits=limits,
        num_workers=num_workers,
        xy=cands.xy,
        start=(start.x, start.y, start.z),
        goal=goal,
    )
    chosen = list(cover.chosen)
    reqs_by_obj: dict[str, list[str]] = {}
    for r in requests:
        reqs_by_obj.setdefault(r.object_id, []).append(r.request_id)
    served: list[tuple[str, ...]] = []
    for c in chosen:
        owners = dict.fromkeys(targets.owner[t] for t in cands.covers[c].tolist())
        served.append(tuple(rid for o in owners for rid in reqs_by_obj[o]))
    stops, method, order_opt, length, order_ended = _ordered_stops(
        start,
        cands.xy[chosen],
        cands.alt[chosen],
        served,
        pass_index=pass_index,
        first_stop_index=first_stop_index,
        origin="cover",
        limits=limits,
        goal=goal,
    )
    stops = _placed(stops, targets, requests, contract, start, goal)
    flown = np.array([[s.view.x, s.view.y, s.view.alt] for s in stops]).reshape(-1, 3)
    length = path_length((start.x, start.y, start.z), flown, list(range(len(stops))))
    return TourPlan(
        stops=stops,
        uncovered=uncovered,
        start=start,
        pass_index=pass_index,
        cover_size=len(chosen),
        cover_optimal=cover.optimal,
        solver=cover.solver,  # type: ignore[arg-type]
        solver_status=cover.status,
        candidates=len(cands),
        order_method=method,
        order_optimal=order_opt,
        length_m=round(length, 3),
        flight_time_s=round(flight_time_s(start, [s.view for s in stops], contract), 3),
        solve_ms=round((time.perf_counter() - t0) * 1000.0, 3),
        cover_ended=worse(cover.ended, cover.path_ended),
        order_ended=order_ended,
        cover_work=round(cover.work, 6),
    )


def extension_stops(
    object_ids: Sequence[str],
    sws: StructuredWorldState,
    contract: Contract,
    last_pose: Pose,
    *,
    pass_index: int,
    first_stop_index: int,
    requests: Sequence[Request] = (),
    limits: SolveLimits = SolveLimits(),
) -> TourPlan:
    """The Judge's extension: one centroid stop per named object, ordered from ``last_pose``.

    Each stop is centred on the object's centroid (a point inside it for polygons) at the lowest
    altitude whose footprint holds the object, clamped to [alt_min, min(alt_max, resolvable)]; an
    object too large for that altitude still gets its one centroid stop (the paper's extension is
    centroid stops, not tiles). Unknown ids raise PlanningError; objects outside the map or
    unresolvable are reported in ``uncovered`` (request id "" unless ``requests`` names them).
    Stops list the ids of ``requests`` on their object."""
    t0 = time.perf_counter()
    if len(object_ids) == 0:
        raise PlanningError(
            "an extension needs at least one object id",
            where="extension",
            fix="name the objects the Judge wants observed again",
        )
    ids = list(dict.fromkeys(object_ids))
    objs: list[WorldObject] = []
    for oid in ids:
        try:
            objs.append(sws.get(oid))
        except UnknownIdError as e:
            raise PlanningError(
                f"extension names unknown object id {oid!r}",
                where="extension.object_ids",
                fix=e.fix,
            ) from None
    per_obj, _targets = build_targets(objs, contract, map_area_of(sws.prior))
    obs = contract.observation
    reqs_by_obj: dict[str, list[str]] = {}
    for r in requests:
        reqs_by_obj.setdefault(r.object_id, []).append(r.request_id)
    xy, alt, served, uncovered = [], [], [], []
    for obj, info in zip(objs, per_obj, strict=True):
        if info.reason is not None:
            for rid in reqs_by_obj.get(obj.id, [""]):
                uncovered.append(
                    UncoveredRequest(request_id=rid, object_id=obj.id, reason=info.reason)
                )
            continue
        g = info.geometry  # set whenever the object is coverable (clipped to the map area)
        assert g is not None
        c = g.centroid
        if g.geom_type in ("Polygon", "MultiPolygon") and not g.contains(c):
            c = g.representative_point()  # a point inside, as WorldObject.centroid does
        minx, miny, maxx, maxy = g.bounds
        half = max(abs(c.x - minx), abs(maxx - c.x), abs(c.y - miny), abs(maxy - c.y))
        a = float(_fit_alt(2.0 * half, contract))
        a = min(a, obs.alt_max_m, info.alt_res)
        xy.append((c.x, c.y))
        alt.append(max(a, obs.alt_min_m))
        served.append(tuple(reqs_by_obj.get(obj.id, ())))
    stops, method, order_opt, length, order_ended = _ordered_stops(
        last_pose,
        np.asarray(xy, dtype=float).reshape(-1, 2),
        np.asarray(alt, dtype=float),
        served,
        pass_index=pass_index,
        first_stop_index=first_stop_index,
        origin="extension",
        limits=limits,
    )
    return TourPlan(
        stops=stops,
        uncovered=tuple(uncovered),
        start=last_pose,
        pass_index=pass_index,
        cover_size=len(stops),
        cover_optimal=False,
        solver="extension",
        candidates=len(stops),
        order_method=method,
        order_optimal=order_opt,
        length_m=round(length, 3),
        flight_time_s=round(flight_time_s(last_pose, [s.view for s in stops], contract), 3),
        solve_ms=round((time.perf_counter() - t0) * 1000.0, 3),
        order_ended=order_ended,
    )
