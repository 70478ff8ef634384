"""`worlds tour plan ...`: plan a sensing tour for a list of requests on a map; `worlds bench tour`.

REQUESTS.json is a JSON list (or ``{"requests": [...]}``) of objects with ``object_id`` and
``question`` (required), and optionally ``reasoner_id`` (default "cli"), ``request_id`` (default
"<reasoner_id>:q<n>"), ``concept`` and ``kind`` ("visual" | "geometric") — i.e. full
`records.Request` records are accepted as they are. Example::

    [{"object_id": "osm:way/4253585", "question": "is there a red car on the top deck?"},
     {"object_id": "osm:node/25508583", "question": "is the entrance on the north side?",
      "reasoner_id": "r1"}]

Every bad input (missing file, bad JSON, empty list, unknown object id, bad --start) is a
WorldsError printed as what / where / fix, exit 2.
"""

from __future__ import annotations

import json
import math
from pathlib import Path
from typing import Annotated, Any

import typer

from worlds_flow.cli.app import app, bench_app
from worlds_flow.errors import ConfigError, PlanningError
from worlds_flow.fileio import dumps_json
from worlds_flow.planning.limits import DEFAULT_COVER_WORK, DEFAULT_WALL_S, SolveLimits

tour_app = typer.Typer(
    help="Tour synthesis: fewest views covering the requests, short open path.",
    no_args_is_help=True,
)
app.add_typer(tour_app, name="tour")

MapArg = Annotated[
    str, typer.Argument(help="map file, 'demo', or a ../shared map stem (london_city)")
]


def parse_start(spec: str) -> Any:  # -> Pose
    """``x,y,z[,yaw]`` in local metres (z = height above ground, yaw in degrees)."""
    from worlds_flow.records import Pose

    parts = [p for p in spec.replace(" ", "").split(",") if p]
    try:
        vals = [float(p) for p in parts]
    except ValueError:
        vals = []
    if len(vals) not in (3, 4) or not all(math.isfinite(v) for v in vals):
        raise ConfigError(
            f"start {spec!r} is not x,y,z[,yaw]",
            where="--start",
            fix="write local metres and degrees, e.g. --start 0,0,50,90",
        )
    if vals[2] < 0:
        raise ConfigError(
            "start height is below ground",
            where="--start",
            fix="z is the height above ground (>= 0)",
        )
    return Pose(x=vals[0], y=vals[1], z=vals[2], yaw_deg=vals[3] if len(vals) == 4 else 0.0)


def load_requests(path: Path) -> list[Any]:  # -> list[Request]
    """Read REQUESTS.json (format in the module docstring) into Request records."""
    from pydantic import ValidationError

    from worlds_flow.records import Request

    where = str(path)
    if not path.is_file():
        raise PlanningError(
            "requests file not found",
            where=where,
            fix="pass a JSON list of {object_id, question[, reasoner_id]}",
        )
    try:
        doc = json.loads(path.read_text())
    except (json.JSONDecodeError, UnicodeDecodeError) as e:
        raise PlanningError(
            f"not valid JSON: {e}",
            where=where,
            fix="write a JSON list of {object_id, question[, reasoner_id]}",
        ) from None
    if isinstance(doc, dict) and "requests" in doc:
        doc = doc["requests"]
    if not isinstance(doc, list):
        raise PlanningError(
            f"expected a JSON list of requests, got {type(doc).__name__}",
            where=where,
            fix='write [{"object_id": ..., "question": ...}, ...]',
        )
    if not doc:
        raise PlanningError(
            "the request list is empty", where=where, fix="add at least one {object_id, question}"
        )
    out = []
    for i, item in enumerate(doc):
        if not isinstance(item, dict):
            raise PlanningError(
                f"request {i} is a {type(item).__name__}, not an object",
                where=f"{where}[{i}]",
                fix="each request is {object_id, question}",
            )
        rec = dict(item)
        rec.setdefault("reasoner_id", "cli")
        rec.setdefault("request_id", f"{rec['reasoner_id']}:q{i}")
        try:
            out.append(Request.model_validate(rec))
        except ValidationError as e:
            err = e.errors()[0]
            loc = ".".join(str(p) for p in err["loc"])
            raise PlanningError(
                f"{err['msg']} ({loc})",
                where=f"{where}[{i}]",
                fix="each request needs object_id and question (strings)",
            ) from None
    return out


WORK_HELP = "CP-SAT bound in deterministic seconds (the same tour under any load)"
WALL_HELP = "wall-clock safety net per solve (s); a solve it ends is not repeatable"


def solve_limits(work: float, time_limit: float) -> SolveLimits:
    """The solve bounds from ``--work`` and ``--time-limit``, each checked with its option named."""
    for value, opt, unit, eg in ((work, "--work", "deterministic seconds", "5"),
                                 (time_limit, "--time-limit", "seconds", "60")):
        if not math.isfinite(value) or value <= 0:
            raise ConfigError(f"{opt} {value} is not a positive number of {unit}",
                              where=opt, fix=f"e.g. {opt} {eg}")
    return SolveLimits(cover_work=work, wall_s=time_limit)


def _load_sws(map_spec: str, bbox: str | None):  # -> StructuredWorldState
    from worlds_flow.sws import StructuredWorldState, load_prior, parse_bbox

    return StructuredWorldState(load_prior(map_spec, parse_bbox(bbox, where="--bbox")))


def _resolve(map_spec: str) -> str:
    from worlds_flow.paths import resolve_map

    return str(resolve_map(map_spec))


@tour_app.command("plan")
def plan_cmd(
    map_spec: MapArg,
    requests_file: Annotated[
        Path, typer.Argument(help="REQUESTS.json: list of {object_id, question[, reasoner_id]}")
    ],
    start: Annotated[
        str, typer.Option("--start", help="start pose x,y,z[,yaw] (local metres)")
    ] = "0,0,0",
    as_json: Annotated[bool, typer.Option("--json", help="print the tour as JSON")] = False,
    plan_out: Annotated[Path | None, typer.Option("--plan", help="write a QGC .plan file")] = None,
    wpl_out: Annotated[Path | None, typer.Option("--wpl", help="write a QGC WPL 110 file")] = None,
    contract_file: Annotated[Path | None, typer.Option("--contract", help="contract YAML")] = None,
    bbox: Annotated[str | None, typer.Option("--bbox", help="area of interest W,S,E,N")] = None,
    work: Annotated[float, typer.Option("--work", help=WORK_HELP)] = DEFAULT_COVER_WORK,
    time_limit: Annotated[float, typer.Option("--time-limit", help=WALL_HELP)] = DEFAULT_WALL_S,
    takeoff: Annotated[
        bool, typer.Option("--takeoff", help="exports start with NAV_TAKEOFF")
    ] = False,
) -> None:
    """Print the views, which requests each covers, the order, length and flight time.

    REQUESTS.json: a JSON list of {"object_id": ..., "question": ...} with optional reasoner_id,
    request_id, concept, kind (full Request records work as they are).
    """
    from worlds_flow.fileio import check_output_path
    from worlds_flow.planning.contract import load_contract
    from worlds_flow.planning.export import write_qgc_plan, write_wpl
    from worlds_flow.planning.tour import plan_tour
    from worlds_flow.records import Pose

    pose = parse_start(start)
    for opt, p in (("--plan", plan_out), ("--wpl", wpl_out)):
        if p is not None:
            check_output_path(p, where=opt)  # before planning: a typo costs no solve
    limits = solve_limits(work, time_limit)
    reqs = load_requests(requests_file)
    sws = _load_sws(_resolve(map_spec), bbox)
    contract = load_contract(contract_file).with_frame(sws.frame)
    tour = plan_tour(reqs, sws, contract, pose, limits=limits)
    home = Pose(x=pose.x, y=pose.y, z=0.0, yaw_deg=pose.yaw_deg)
    frame = contract.frame()
    kw = {"hold_s": contract.motion.dwell_s, "takeoff": takeoff}
    if plan_out is not None:
        write_qgc_plan(
            plan_out,
            tour,
            frame,
            home,
            cruise_speed=contract.motion.speed_m_s,
            hover_speed=contract.motion.speed_m_s,
            **kw,
        )
    if wpl_out is not None:
        write_wpl(wpl_out, tour, frame, home, **kw)
    if as_json:
        typer.echo(tour.model_dump_json(indent=2))
        return
    typer.echo(format_tour(tour, reqs, sws, contract))
    for label, p in (("QGC plan", plan_out), ("WPL 110", wpl_out)):
        if p is not None:
            typer.echo(f"wrote {label}: {p}")


def format_tour(tour: Any, reqs: list[Any], sws: Any, contract: Any) -> str:
    """A readable table: one line per stop, the requests it serves, then the summary."""
    by_id = {r.request_id: r for r in reqs}
    obs = contract.observation
    lines = [
        f"tour from ({tour.start.x:.1f}, {tour.start.y:.1f}, {tour.start.z:.1f}):"
        f" {len(tour.stops)} stops for {len(reqs)} requests"
    ]
    lines.append(f"  {'#':>3}  {'x':>9} {'y':>9} {'alt':>6} {'width':>6} {'m/px':>6}  requests")
    for s in tour.stops:
        v = s.view
        served = ", ".join(f"{rid} ({by_id[rid].object_id})" for rid in s.request_ids)
        lines.append(
            f"  {s.index:>3}  {v.x:>9.1f} {v.y:>9.1f} {v.alt:>6.1f} "
            f"{obs.footprint_width(v.alt):>6.1f} {obs.effective_gsd(v.alt):>6.3f}  {served}"
        )
    for u in tour.uncovered:
        lines.append(f"  NOT COVERED {u.request_id} ({u.object_id}): {u.reason}")
    opt = "proven optimal" if tour.cover_optimal else "not proven optimal"
    lines += [
        f"cover     {tour.cover_size} views ({tour.solver} {tour.solver_status}, {opt};"
        f" {tour.candidates} candidates)",
        f"order     {tour.order_method}{' (exact)' if tour.order_optimal else ''}",
        f"length    {tour.length_m:.1f} m (3D)   flight time {tour.flight_time_s:.0f} s"
        f" at {contract.motion.speed_m_s:g} m/s",
        f"planned   in {tour.solve_ms:.1f} ms",
    ]
    return "\n".join(lines)


@bench_app.command("tour")
def bench_tour_cmd(
    map_spec: Annotated[
        str, typer.Option("--map", help="map (default london_city)")
    ] = "london_city",
    sizes: Annotated[
        str, typer.Option("--sizes", help="requested objects per set")
    ] = "2,5,10,20,50,100",
    seeds: Annotated[int, typer.Option("--seeds", help="random request sets per size")] = 5,
    repeats: Annotated[int, typer.Option("--repeats", help="timed runs per set")] = 3,
    work: Annotated[float, typer.Option("--work", help=WORK_HELP)] = DEFAULT_COVER_WORK,
    time_limit: Annotated[float, typer.Option("--time-limit", help=WALL_HELP)] = DEFAULT_WALL_S,
    as_json: Annotated[bool, typer.Option("--json", help="print rows as JSON")] = False,
) -> None:
    """CP-SAT vs greedy cover, proven-optimal share, plan time p50/p99, path vs NN/brute force."""
    from worlds_flow.bench.tour import format_table, run_tour_bench

    try:
        size_list = [int(s) for s in sizes.split(",") if s.strip()]
    except ValueError:
        raise ConfigError(
            f"sizes {sizes!r} are not integers", where="--sizes", fix="e.g. --sizes 2,5,10"
        ) from None
    res = run_tour_bench(
        map_spec,
        size_list,
        seeds=seeds,
        repeats=repeats,
        limits=solve_limits(work, time_limit),
        log=lambda m: typer.echo(m, err=True),
    )
    if as_json:
        typer.echo(dumps_json(res, indent=2))
    else:
        typer.echo(format_table(res))
