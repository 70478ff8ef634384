"""`worlds bench sws`: how fast the SWS prior is built, loaded and queried, against baselines.

Per map (default: every map in ../shared/data/osm, else london_city, monaco, vancouver; absent
ones are skipped):

- cold build (parse + classify + clip + project + objects + name index, no cache), each run in
  a fresh subprocess so peak RSS (``VmHWM``) is per map; median of ``runs`` (default 5). Like the
  floor, it is timed after ``import osmium`` (a fixed ~10-20 ms, a tenth of a small map's floor);
- relations, which the build no longer computes (a prior answers an object's relations when first
  asked): the whole-map pass forced after each cold build (what a relation count or an export
  pays), and on the warm prior the rows the Find / Inspect queries below ask, each with its
  ratio to the parse (the forced pass also in CPU seconds of all threads, against the parse's:
  steadier on a busy machine, where its threads wait for a core);
- the floor, in the same run and also in fresh subprocesses, interleaved with the cold builds: one
  pyosmium pass with location index, area assembly and WKB geometry of every way, area and tagged
  node, and nothing else (`_floor`). Printed: cold / floor, relations / parse;
- warm load from the on-disk cache (median of 7, in this process), and the first name query on
  the warm prior (the name index comes from the cache: no query builds it);
- Find p50 / p99 over name queries (exact, fuzzy with a typo) and class + relation / distance /
  bearing queries around real anchors; Inspect p50;
- OSMnx ``features_from_xml`` on the same data (PBF converted to .osm XML with pyosmium first), as
  a ratio;
- linearity: (build time ratio) vs (object count ratio) of the largest to the smallest map.

Figures are printed as a table (`sws_table`; ``--json`` for machine use). Never run as a test.
"""

from __future__ import annotations

import json
import os
import random
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import typer

from worlds_flow import paths
from worlds_flow.bench.sws_table import print_table

DEFAULT_MAPS = ("london_city", "monaco", "vancouver")
DEFAULT_RUNS = 5
LARGE_BYTES = 2_500_000  # OSMnx runs once on maps above this (it takes minutes)
OSMNX_TAGS = (
    "building",
    "highway",
    "amenity",
    "leisure",
    "landuse",
    "natural",
    "shop",
    "railway",
    "waterway",
)


def _shared_maps() -> list[str]:
    """Every map in ../shared/data/osm (the issue-14 targets are per map), else the defaults."""
    d = paths.shared_dir()
    found = (
        sorted(p.name.removesuffix(".osm.pbf") for p in (d / "data" / "osm").glob("*.osm.pbf"))
        if d
        else []
    )
    return found or list(DEFAULT_MAPS)


def _median(xs: list[float]) -> float:
    return float(statistics.median(xs)) if xs else float("nan")


def _pct(xs: list[float], q: float) -> float:
    if not xs:
        return float("nan")
    s = sorted(xs)
    return s[min(len(s) - 1, int(round(q * (len(s) - 1))))]


def _peak_rss_mb() -> float:
    """Peak RSS of this process in MB. Linux: VmHWM, which belongs to the address space exec made;
    ``ru_maxrss`` would carry the parent's peak across fork + exec and blur the per-map figure."""
    try:
        for line in Path("/proc/self/status").read_text().splitlines():
            if line.startswith("VmHWM:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    import resource

    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def _child_build(path: str) -> dict[str, Any]:
    """One cold build in this (fresh) process: time and peak RSS. pyosmium is imported before
    the clock starts, as `_floor` imports it: both time their work, not the library's import."""
    import osmium  # noqa: F401

    from worlds_flow.sws.osm import build_prior, content_hash

    rss0 = _peak_rss_mb()
    t = time.perf_counter()
    c = time.process_time()
    p = Path(path)
    key = content_hash(p, None)
    prior = build_prior(p, None, content_hash=key)
    dt = time.perf_counter() - t
    cpu = time.process_time() - c
    rss = _peak_rss_mb()
    t = time.perf_counter()
    c = time.process_time()
    prior.relations.force()  # type: ignore[attr-defined]  # the whole-map pass, off the build
    force_s = time.perf_counter() - t
    force_cpu = time.process_time() - c
    return {
        "build_s": dt,
        "build_cpu_s": cpu,
        "relations_all_s": force_s,
        "relations_all_cpu_s": force_cpu,
        "parse_cpu_s": prior.stats["parse_cpu_s"],
        "rss_mb": rss,
        "rss_before_mb": rss0,
        "objects": len(prior),
        "timings": prior.stats["timings_s"],
        "relations": prior.relation_counts(),
        "incomplete_ways": prior.stats["incomplete_ways"],
    }


def _child(kind: str, path: Path) -> dict[str, Any]:
    r = subprocess.run(
        [sys.executable, "-m", "worlds_flow.bench.sws", f"--{kind}", str(path)],
        capture_output=True,
        text=True,
        check=False,
        timeout=600,
    )
    if r.returncode != 0:
        raise RuntimeError(f"{kind} of {path} failed:\n{r.stderr[-2000:]}")
    return json.loads(r.stdout.strip().splitlines()[-1])


def _cold_runs(path: Path, runs: int) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """``runs`` pairs of (floor, cold build), each in a fresh process, interleaved so that load
    on the machine hits both alike."""
    floors, builds = [], []
    for _ in range(runs):
        floors.append(_child("floor", path))
        builds.append(_child("child", path))
    return floors, builds


def _floor(path: str) -> dict[str, Any]:
    """The floor of any pyosmium loader: one pass with locations and area assembly that makes
    the WKB of every way, assembled area and tagged node, and nothing else."""
    import osmium

    t = time.perf_counter()
    c = time.process_time()
    wkb = osmium.geom.WKBFactory()
    fp = (
        osmium.FileProcessor(path)
        .with_locations()
        .with_areas()
        .with_filter(osmium.filter.EmptyTagFilter().enable_for(osmium.osm.NODE))
        .with_filter(osmium.filter.EntityFilter(osmium.osm.NODE | osmium.osm.WAY | osmium.osm.AREA))
    )
    n = 0
    for o in fp:
        kind = o.type_str()
        try:
            if kind == "w":
                wkb.create_linestring(o)
            elif kind == "a":
                wkb.create_multipolygon(o)
            else:
                wkb.create_point(o)
        except Exception:  # noqa: S110 - degenerate geometry: the loader skips it too
            pass
        n += 1
    return {
        "floor_s": time.perf_counter() - t,
        "floor_cpu_s": time.process_time() - c,
        "objects": n,
        "rss_mb": _peak_rss_mb(),
    }


def _to_xml(path: Path, xml: Path, *, complete_only: bool) -> None:
    """Write ``path`` as .osm XML with pyosmium; ``complete_only`` drops ways with nodes missing
    from the file and relations with missing members (clipped extracts), which OSMnx cannot
    parse."""
    import osmium

    keep_ways: set[int] = set()
    nodes: set[int] = set()
    if complete_only:
        for o in osmium.FileProcessor(str(path), osmium.osm.NODE | osmium.osm.WAY).with_locations():
            if o.is_node():
                nodes.add(o.id)
            elif all(n.location.valid() for n in o.nodes):
                keep_ways.add(o.id)
    with osmium.SimpleWriter(str(xml), overwrite=True) as w:
        for o in osmium.FileProcessor(str(path)):
            if complete_only:
                if o.is_way() and o.id not in keep_ways:
                    continue
                if o.is_relation() and not all(
                    (m.type == "w" and m.ref in keep_ways) or (m.type == "n" and m.ref in nodes)
                    for m in o.members
                ):
                    continue
            w.add(o)


def _osmnx(path: Path, runs: int, workdir: Path) -> tuple[float, int, bool] | str:
    """OSMnx features_from_xml on the same data (converted to XML first, not timed). Returns
    (median s, features, whether incomplete ways/relations had to be removed for OSMnx)."""
    try:
        import osmnx as ox
    except ImportError as e:  # benchmark-only dependency
        return f"osmnx not installed ({e})"
    stem = path.name.removesuffix(".pbf").removesuffix(".osm")
    tags: dict[str, bool | str | list[str]] = {k: True for k in OSMNX_TAGS}
    error = ""
    for cleaned in (False, True):
        xml = workdir / f"{stem}{'.complete' if cleaned else ''}.osm"
        _to_xml(path, xml, complete_only=cleaned)
        ts: list[float] = []
        n = 0
        try:
            for _ in range(runs):
                t = time.perf_counter()
                gdf = ox.features_from_xml(str(xml), tags=tags)
                ts.append(time.perf_counter() - t)
                n = len(gdf)
        except Exception as e:  # osmnx raises its own errors on clipped data
            error = f"osmnx failed: {e}"
            continue
        return _median(ts), n, cleaned
    return error


def _queries(
    sws: Any, seed: int = 0
) -> tuple[list[dict[str, Any]], list[dict[str, Any]], list[str]]:
    """Realistic Find queries drawn from the map itself (deterministic), and ids for Inspect."""
    from worlds_flow.sws import find

    rng = random.Random(seed)
    prior = sws.prior
    named = [o for o in prior if o.name]
    rng.shuffle(named)
    name_q: list[dict[str, Any]] = []
    for o in named[:40]:
        nm = o.name or ""
        name_q.append({"name": nm, "fuzzy": False})
        typo = nm[:-2] + nm[-1] if len(nm) > 4 else nm
        name_q.append({"name": typo})
    anchors = [h.id for h in find(sws, cls="park", limit=10)] + [
        h.id for h in find(sws, cls="building", min_area=2000, limit=10)
    ]
    rel_q: list[dict[str, Any]] = []
    for a in anchors:
        rel_q += [
            {"cls": "building", "relation": "adjacent", "anchors": [a]},
            {"cls": "road", "relation": "adjacent", "anchors": [a]},
            {"cls": "tree", "relation": "inside", "anchors": [a]},
            {"relation": "overlaps", "anchors": [a]},
            {"cls": "building", "anchors": [a], "within_m": 200.0, "bearing": "W"},
            {"cls": "parking", "relation": "near", "anchors": [a], "within_m": 300.0},
        ]
    ids = [o.id for o in rng.sample(list(prior.objects), min(200, len(prior)))]
    return name_q, rel_q, ids


def _time_calls(fn: Any, args: list[dict[str, Any]], repeat: int = 3) -> list[float]:
    out = []
    for kw in args:
        best = float("inf")
        for _ in range(repeat):
            t = time.perf_counter()
            fn(**kw)
            best = min(best, time.perf_counter() - t)
        out.append(best)
    return out


def bench_map(path: Path, runs: int, *, osmnx: bool, workdir: Path) -> dict[str, Any]:
    from worlds_flow.sws import StructuredWorldState, find, inspect, load_prior

    res: dict[str, Any] = {
        "map": path.stem.replace(".osm", ""),
        "file_mb": path.stat().st_size / 1e6,
        "runs": runs,
    }
    floors, cold = _cold_runs(path, runs)
    base = _median([f["floor_s"] for f in floors])
    res["pyosmium_s"] = base
    res["cold_s"] = _median([c["build_s"] for c in cold])
    res["rss_mb"] = max(c["rss_mb"] for c in cold)
    res["rss_python_mb"] = min(c["rss_before_mb"] for c in cold)
    res["objects"] = cold[0]["objects"]
    res["relations"] = cold[0]["relations"]
    res["incomplete_ways"] = cold[0]["incomplete_ways"]
    res["phases_s"] = {k: _median([c["timings"][k] for c in cold]) for k in cold[0]["timings"]}
    res["ratio_vs_pyosmium"] = res["cold_s"] / base if base else float("nan")
    # CPU seconds (all threads: libosmium's reader pool, the relations threads): steadier than
    # wall time on a shared machine, and what a busy host pays
    res["pyosmium_cpu_s"] = _median([f["floor_cpu_s"] for f in floors])
    res["cold_cpu_s"] = _median([c["build_cpu_s"] for c in cold])
    res["cpu_ratio_vs_pyosmium"] = (
        res["cold_cpu_s"] / res["pyosmium_cpu_s"] if res["pyosmium_cpu_s"] else float("nan")
    )
    ph = res["phases_s"]
    parse = ph.get("parse") or float("nan")
    res["relations_all_s"] = _median([c["relations_all_s"] for c in cold])
    res["relations_all_vs_parse"] = res["relations_all_s"] / parse
    # the same in CPU seconds of all threads (the pass's GEOS calls run on every core), per run
    res["relations_all_cpu_s"] = _median([c["relations_all_cpu_s"] for c in cold])
    res["parse_cpu_s"] = _median([c["parse_cpu_s"] for c in cold])
    res["relations_all_vs_parse_cpu"] = _median(
        [c["relations_all_cpu_s"] / (c["parse_cpu_s"] or float("nan")) for c in cold]
    )

    os.environ["WORLDS_CACHE"] = str(workdir / "cache")
    load_prior(path)  # populate the cache
    warm = []
    for _ in range(7):
        t = time.perf_counter()
        prior = load_prior(path)
        warm.append(time.perf_counter() - t)
        if prior.stats["cache"] != "hit":  # the loader source changed mid-run, or a bad cache dir
            raise RuntimeError(f"warm load of {path} missed the cache")
    res["warm_s"] = _median(warm)

    sws = StructuredWorldState(prior)
    t = time.perf_counter()
    find(sws, name="first name query on the warm prior")
    res["first_name_query_s"] = time.perf_counter() - t  # the name index comes from the cache
    t = time.perf_counter()
    name_q, rel_q, ids = _queries(sws)
    res["first_query_s"] = time.perf_counter() - t  # lazy indices (class masks, tree)
    _time_calls(lambda **kw: find(sws, **kw), name_q + rel_q, repeat=1)  # warm every lazy mask
    tn = _time_calls(lambda **kw: find(sws, **kw), name_q)
    tr = _time_calls(lambda **kw: find(sws, **kw), rel_q)
    res["find_name_p50_ms"], res["find_name_p99_ms"] = _pct(tn, 0.5) * 1e3, _pct(tn, 0.99) * 1e3
    res["find_rel_p50_ms"], res["find_rel_p99_ms"] = _pct(tr, 0.5) * 1e3, _pct(tr, 0.99) * 1e3
    res["find_all_p50_ms"], res["find_all_p99_ms"] = (
        _pct(tn + tr, 0.5) * 1e3,
        _pct(tn + tr, 0.99) * 1e3,
    )
    res["find_queries"] = len(tn) + len(tr)
    ti = _time_calls(lambda object_id: inspect(sws, object_id), [{"object_id": i} for i in ids])
    res["inspect_p50_ms"] = _pct(ti, 0.5) * 1e3
    res["inspect_p99_ms"] = _pct(ti, 0.99) * 1e3
    rel = prior.relations
    res["relation_rows_asked"] = rel.rows_computed  # type: ignore[attr-defined]
    res["relation_rows_s"] = rel.row_s  # type: ignore[attr-defined]
    res["relation_rows_vs_parse"] = res["relation_rows_s"] / parse

    if osmnx:
        ox = _osmnx(path, 1 if path.stat().st_size > LARGE_BYTES else 3, workdir)
        if isinstance(ox, str):
            res["osmnx"] = ox
        else:
            res["osmnx_s"], res["osmnx_features"], res["osmnx_input_cleaned"] = ox
            res["osmnx_ratio"] = ox[0] / res["cold_s"]
    return res


def run_bench(
    maps: list[str] | None, *, runs: int | None = None, osmnx: bool = True, as_json: bool = False
) -> list[dict[str, Any]]:
    from worlds_flow.errors import MapError

    chosen: list[Path] = []
    for m in maps or _shared_maps():
        p = paths.resolve_map(m)
        if not p.is_file():
            if maps:
                raise MapError(
                    "map not found", where=m, fix="pass a path, 'demo' or a ../shared map stem"
                )
            typer.echo(f"skipping {m}: ../shared/data/osm/{m}.osm.pbf is absent")
            continue
        chosen.append(p)
    results = []
    with tempfile.TemporaryDirectory(prefix="worlds-bench-") as tmp:
        old = os.environ.get("WORLDS_CACHE")
        try:
            for p in chosen:
                n = runs or DEFAULT_RUNS
                typer.echo(f"benchmarking {p.name} ({n} cold runs) ...", err=True)
                results.append(bench_map(p, n, osmnx=osmnx, workdir=Path(tmp)))
        finally:
            if old is None:
                os.environ.pop("WORLDS_CACHE", None)
            else:
                os.environ["WORLDS_CACHE"] = old
    if as_json:
        typer.echo(json.dumps(results, indent=2))
    elif results:
        print_table(results)
    return results


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--child":
        print(json.dumps(_child_build(sys.argv[2])))
    elif len(sys.argv) == 3 and sys.argv[1] == "--floor":
        print(json.dumps(_floor(sys.argv[2])))
    else:
        sys.exit(
            "usage: python -m worlds_flow.bench.sws --child|--floor MAP (see `worlds bench sws`)"
        )
