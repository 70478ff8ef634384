"""`worlds sws ...`: SWS stats / find / inspect / export on a map, and `worlds bench sws`.

MAP is a path, ``demo`` (the bundled Helsinki extract) or a ../shared map stem (``london_city``).
Every bad input is a WorldsError (printed as what / where / fix by `worlds_flow.cli.main`, exit 2).
"""

from __future__ import annotations

import time
from pathlib import Path
from typing import Annotated

import typer

from worlds_flow.cli.app import app, bench_app
from worlds_flow.fileio import dumps_json

sws_app = typer.Typer(
    help="Structured World State of a map: stats, find, inspect, export.", no_args_is_help=True
)
app.add_typer(sws_app, name="sws")

MapArg = Annotated[
    str, typer.Argument(help="map file, 'demo', or a ../shared map stem (london_city)")
]
BBoxOpt = Annotated[
    str | None, typer.Option("--bbox", help="area of interest W,S,E,N (default: the file header's)")
]
JsonOpt = Annotated[bool, typer.Option("--json", help="print JSON instead of text")]
NoCacheOpt = Annotated[bool, typer.Option("--no-cache", help="rebuild instead of using the cache")]


def _load(map_spec: str, bbox: str | None, no_cache: bool = False):  # -> StructuredWorldState
    from worlds_flow.sws import StructuredWorldState, load_prior, parse_bbox

    box = parse_bbox(bbox, where="--bbox")
    return StructuredWorldState(load_prior(map_spec, box, use_cache=not no_cache))


@sws_app.command("stats")
def stats_cmd(
    map_spec: MapArg, bbox: BBoxOpt = None, as_json: JsonOpt = False, no_cache: NoCacheOpt = False
) -> None:
    """Counts by class, relation counts, incomplete ways skipped, build time, cache hit/miss."""
    from worlds_flow.sws.export import ATTRIBUTION

    sws = _load(map_spec, bbox, no_cache)
    prior = sws.prior
    st = dict(prior.stats)
    # a whole-map figure: the build leaves relations to be computed where asked, so counting
    # them runs the whole-map pass here (timed, beside the build)
    t = time.perf_counter()
    st["relations"] = prior.relation_counts()
    st["relations_all_s"] = round(time.perf_counter() - t, 4)
    doc = {
        "map": prior.source,
        "content_hash": prior.content_hash,
        "bbox_wgs84": prior.bbox_wgs84,
        "frame": prior.frame.as_dict(),
        "extent_m": [round(v, 1) for v in prior.bounds()],
        **st,
    }
    if as_json:
        typer.echo(dumps_json(doc, indent=2, default=str))
        return
    w, s, e, n = prior.bbox_wgs84 or (0, 0, 0, 0)
    x0, y0, x1, y1 = prior.bounds()
    lines = [
        f"SWS prior of {prior.source}",
        f"  content hash   {prior.content_hash[:16]}  (cache {st.get('cache', '?')})",
        f"  area           W {w:.5f}  S {s:.5f}  E {e:.5f}  N {n:.5f}"
        f"  ({st.get('bbox_source', '?')} bbox)",
        f"  local frame    ENU around lat {prior.frame.lat0:.6f}, lon {prior.frame.lon0:.6f};"
        f" extent {x1 - x0:.0f} m x {y1 - y0:.0f} m",
        f"  objects        {len(prior)}",
        f"  line ways read {st.get('ways', '?')}; incomplete ones skipped"
        f" (nodes missing from the file): {st.get('incomplete_ways', '?')}",
        f"  outside bbox   {st.get('dropped_outside_bbox', '?')} objects dropped",
        f"  load           {st.get('load_s', 0.0):.3f} s"
        + (
            f" (from cache; original build {st.get('build_s', 0.0):.3f} s)"
            if st.get("cache") == "hit"
            else f" (build {st.get('build_s', 0.0):.3f} s: "
            + ", ".join(f"{k} {v:.3f}" for k, v in dict(st.get("timings_s", {})).items())
            + ")"
        ),
        "",
        "  objects by class",
    ]
    by_class = dict(st.get("by_class", {}))
    width = max((len(c) for c in by_class), default=5)
    for c, k in by_class.items():
        lines.append(f"    {c:<{width}}  {k:>7}")
    rel = dict(st.get("relations", {}))
    lines += [
        "",
        "  relations (directed pairs; overlaps/adjacent are symmetric, so each pair counts twice;"
        f" whole map computed for this count in {st['relations_all_s']:.3f} s)",
    ]
    for r, k in rel.items():
        lines.append(f"    {r:<9}  {k:>8}")
    lines += ["", f"  data {ATTRIBUTION}"]
    typer.echo("\n".join(lines))


@sws_app.command("find")
def find_cmd(
    map_spec: MapArg,
    name: Annotated[str | None, typer.Option("--name", help="name (fuzzy unless --exact)")] = None,
    exact: Annotated[
        bool, typer.Option("--exact", help="exact (normalised) name match only")
    ] = False,
    cls: Annotated[
        str | None, typer.Option("--class", help="semantic class (building, park, ...)")
    ] = None,
    subtype: Annotated[
        str | None, typer.Option("--subtype", help="subtype (e.g. multi-storey)")
    ] = None,
    tag: Annotated[
        list[str] | None, typer.Option("--tag", help="tag filter key=value or key")
    ] = None,
    relation: Annotated[
        str | None, typer.Option("--relation", help="contains|inside|overlaps|adjacent|near")
    ] = None,
    anchor: Annotated[
        list[str] | None, typer.Option("--anchor", help="anchor object id (repeatable)")
    ] = None,
    within: Annotated[float | None, typer.Option("--within", help="metres from the anchor")] = None,
    bearing: Annotated[
        str | None, typer.Option("--bearing", help="N, NE, E, SE, S, SW, W, NW")
    ] = None,
    provenance: Annotated[str | None, typer.Option("--provenance", help="prior | runtime")] = None,
    min_area: Annotated[float | None, typer.Option("--min-area", help="m²")] = None,
    max_area: Annotated[float | None, typer.Option("--max-area", help="m²")] = None,
    limit: Annotated[int, typer.Option("--limit")] = 20,
    bbox: BBoxOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Find objects by name, class, tags, size and relation to anchors."""
    from worlds_flow.sws import find

    sws = _load(map_spec, bbox)
    hits = find(
        sws,
        name=name,
        fuzzy=not exact,
        cls=cls,
        subtype=subtype,
        tags=tag or None,
        provenance=provenance,
        min_area=min_area,
        max_area=max_area,
        relation=relation,
        anchors=anchor or None,
        within_m=within,
        bearing=bearing,
        limit=limit,
    )
    if as_json:
        typer.echo(dumps_json([h.model_dump(mode="json") for h in hits], indent=2))
        return
    if not hits:
        typer.echo("no objects match")
        return
    for h in hits:
        extra = []
        if h.score is not None:
            extra.append(f"score {h.score:.2f}")
        if h.distance_m is not None:
            extra.append(f"{h.distance_m:.0f} m {h.bearing}")
        if h.area_m2:
            extra.append(f"{h.area_m2:.0f} m²")
        label = h.cls if not h.subtype else f"{h.cls} ({h.subtype})"
        nm = f' "{h.name}"' if h.name else ""
        typer.echo(
            f"{h.id:<24} {label}{nm}  [{', '.join(extra)}]" if extra else f"{h.id:<24} {label}{nm}"
        )
    typer.echo(f"{len(hits)} objects" + (f" (limit {limit})" if len(hits) == limit else ""))


@sws_app.command("inspect")
def inspect_cmd(
    map_spec: MapArg,
    object_id: Annotated[str, typer.Argument(help="object id, e.g. osm:way/123")],
    bbox: BBoxOpt = None,
    as_json: JsonOpt = False,
) -> None:
    """Attributes, neighbours (distance, bearing), relations and observation context of one
    object."""
    from worlds_flow.sws import inspect

    r = inspect(_load(map_spec, bbox), object_id)
    if as_json:
        typer.echo(dumps_json(r.model_dump(mode="json"), indent=2, ensure_ascii=False))
        return
    lines = [f"{r.id}  {r.label}  [{r.provenance}]"]
    if r.also:
        lines.append(f"  also        {', '.join(r.also)}")
    for k, v in r.names.items():
        lines.append(f"  {k:<11} {v}")
    lines.append(
        f"  geometry    {r.geometry_type}, area {r.area_m2:.0f} m², length {r.length_m:.0f} m"
    )
    lines.append(
        f"  centroid    ({r.centroid[0]:.1f}, {r.centroid[1]:.1f}) m;"
        f" lon {r.centroid_wgs84[0]:.6f}, lat {r.centroid_wgs84[1]:.6f}"
    )
    ev = r.evidence
    lines.append(
        f"  evidence    {ev.observation_count} observations, confidence {ev.confidence:.2f}"
    )
    lines.append("  tags        " + ", ".join(f"{k}={v}" for k, v in r.tags.items()))
    lines.append("  relations   " + ", ".join(f"{k} {v}" for k, v in r.relation_counts.items()))
    for rel, ids in r.relations.items():
        if ids:
            more = r.relation_counts.get(rel, 0) - len(ids)
            lines.append(
                f"    {rel:<9} {', '.join(ids)}" + (f" (+{more} more)" if more > 0 else "")
            )
    lines.append("  neighbours")
    for nb in r.neighbours:
        nm = f' "{nb.name}"' if nb.name else ""
        sub = f" ({nb.subtype})" if nb.subtype else ""
        lines.append(f"    {nb.distance_m:7.1f} m {nb.bearing:<2}  {nb.id}  {nb.cls}{sub}{nm}")
    if r.observed:
        lines.append("  observed nearby")
        for o in r.observed:
            lines.append(
                f"    {o.id} {o.cls} {o.relation} {o.distance_m:.1f} m,"
                f" {o.evidence.observation_count} obs"
            )
    typer.echo("\n".join(lines))


@sws_app.command("export")
def export_cmd(
    map_spec: MapArg,
    out: Annotated[Path, typer.Argument(help="output .geojson file")],
    bbox: BBoxOpt = None,
) -> None:
    """Write the SWS (prior and runtime) as GeoJSON in WGS84 (QGIS, geojson.io)."""
    from worlds_flow.sws import export_geojson

    n = export_geojson(_load(map_spec, bbox), out)
    typer.echo(f"wrote {n} features to {out}")


@bench_app.command("sws")
def bench_sws_cmd(
    maps: Annotated[
        list[str] | None, typer.Argument(help="maps (default: every ../shared map)")
    ] = None,
    runs: Annotated[
        int | None,
        typer.Option("--runs", help="cold builds and floor passes per map (fresh processes; 5)"),
    ] = None,
    no_osmnx: Annotated[bool, typer.Option("--no-osmnx", help="skip the OSMnx comparison")] = False,
    as_json: JsonOpt = False,
) -> None:
    """SWS benchmark: cold build, warm load, Find/Inspect latency, RSS, vs pyosmium and OSMnx."""
    from worlds_flow.bench.sws import run_bench

    run_bench(maps or None, runs=runs, osmnx=not no_osmnx, as_json=as_json)
