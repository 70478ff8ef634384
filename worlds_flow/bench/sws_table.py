"""The table `worlds bench sws` prints: one column per map, one row per figure, the phases of the
cold build, the OSMnx notes, the linearity of build time in object count and which issue-14
targets each map meets. Apart from `sws` because it only shows figures; `sws` measures them."""

from __future__ import annotations

from typing import Any

import typer


def print_table(results: list[dict[str, Any]]) -> None:
    rows = [
        ("objects", "objects", 0),
        ("incomplete ways skipped", "incomplete_ways", 0),
        ("relation pairs (directed)", "rel_total", 0),
        ("floor: pyosmium pass + areas + WKB (s)", "pyosmium_s", 3),
        ("cold build (s)", "cold_s", 3),
        ("  cold / floor", "ratio_vs_pyosmium", 2),
        ("relations, whole map forced (s)", "relations_all_s", 3),
        ("  relations all / parse", "relations_all_vs_parse", 2),
        ("relations forced CPU (s, all threads)", "relations_all_cpu_s", 3),
        ("  relations all / parse, CPU", "relations_all_vs_parse_cpu", 2),
        ("relation rows the queries asked", "relation_rows_asked", 0),
        ("  their time on demand (s)", "relation_rows_s", 3),
        ("  rows asked / parse", "relation_rows_vs_parse", 3),
        ("floor CPU (s, all threads)", "pyosmium_cpu_s", 3),
        ("cold build CPU (s, all threads)", "cold_cpu_s", 3),
        ("  cold / floor, CPU", "cpu_ratio_vs_pyosmium", 2),
        ("warm load from cache (s)", "warm_s", 4),
        ("peak RSS, cold build (MB)", "rss_mb", 0),
        ("  before the build: python+imports (MB)", "rss_python_mb", 0),
        ("Find p50 all (ms)", "find_all_p50_ms", 3),
        ("Find p99 all (ms)", "find_all_p99_ms", 3),
        ("Find p50 name (ms)", "find_name_p50_ms", 3),
        ("Find p99 name (ms)", "find_name_p99_ms", 3),
        ("Find p50 class+relation (ms)", "find_rel_p50_ms", 3),
        ("Find p99 class+relation (ms)", "find_rel_p99_ms", 3),
        ("Inspect p50 (ms)", "inspect_p50_ms", 3),
        ("first name query, warm prior (s)", "first_name_query_s", 4),
        ("first class/relation queries (s)", "first_query_s", 3),
        ("OSMnx features_from_xml (s)", "osmnx_s", 2),
        ("  OSMnx features", "osmnx_features", 0),
        ("  OSMnx / cold build", "osmnx_ratio", 1),
        ("cold runs (median of)", "runs", 0),
    ]
    for r in results:
        r["rel_total"] = sum(r["relations"].values())
    w0 = max(len(r[0]) for r in rows)
    cols = [r["map"] for r in results]
    cw = max(12, *(len(c) for c in cols))
    typer.echo(f"{'':<{w0}}  " + "  ".join(f"{c:>{cw}}" for c in cols))
    for label, key, nd in rows:
        vals = []
        for r in results:
            v = r.get(key, r.get("osmnx", "-") if key.startswith("osmnx") else "-")
            vals.append((f"{v:.{nd}f}" if isinstance(v, float) else str(v))[:cw])
        typer.echo(f"{label:<{w0}}  " + "  ".join(f"{v:>{cw}}" for v in vals))
    typer.echo(
        "\nphases of the cold build (median s): "
        + "; ".join(
            f"{r['map']}: " + ", ".join(f"{k} {v:.3f}" for k, v in r["phases_s"].items())
            for r in results
        )
    )
    for r in results:
        if r.get("osmnx_input_cleaned"):
            typer.echo(
                f"note: OSMnx fails on {r['map']} as given (a clipped extract); it was timed on the"
                " same data with incomplete ways and relations removed"
            )
        elif "osmnx" in r:
            typer.echo(f"note: {r['map']}: {r['osmnx']}")
    by = {r["map"]: r for r in results}
    small = min(results, key=lambda r: r["objects"]) if results else None
    large = max(results, key=lambda r: r["objects"]) if results else None
    if small and large and small is not large:
        tr = large["cold_s"] / small["cold_s"]
        orat = large["objects"] / small["objects"]
        typer.echo(
            f"linearity {large['map']}/{small['map']}: build time x{tr:.2f} for objects x{orat:.2f}"
            f" (time/object ratio {tr / orat:.2f}; 1.0 = linear)"
        )
    targets = []
    for r in results:
        targets += [
            (
                f"{r['map']} cold <= 2x floor",
                r["ratio_vs_pyosmium"] <= 2.0,
                f"{r['ratio_vs_pyosmium']:.2f}x",
            ),
            (
                f"{r['map']} relations, all forced <= parse",
                r["relations_all_vs_parse"] <= 1.0,
                f"{r['relations_all_vs_parse']:.2f}x, CPU {r['relations_all_vs_parse_cpu']:.2f}x; "
                f"off the build, asked rows {r['relation_rows_vs_parse']:.3f}x",
            ),
        ]
    if "london_city" in by:
        r = by["london_city"]
        targets.append(
            ("london_city warm load <= 0.05 s", r["warm_s"] <= 0.05, f"{r['warm_s']:.4f} s")
        )
    if "vancouver" in by:
        r = by["vancouver"]
        targets.append(
            ("vancouver peak RSS <= 300 MB", r["rss_mb"] <= 300, f"{r['rss_mb']:.0f} MB")
        )
    for name, ok, val in targets:
        typer.echo(f"target {name:<44} {'met' if ok else 'MISSED':<6} ({val})")
