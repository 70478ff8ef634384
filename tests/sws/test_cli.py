"""`worlds sws ...` through the real entry point: output, and every bad input as exit 2 + a
message."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from worlds_flow.cli import main


def run(capsys: pytest.CaptureFixture[str], *argv: str) -> tuple[int, str, str]:
    rc = main(list(argv))
    out = capsys.readouterr()
    return rc, out.out, out.err


def test_stats_demo(capsys: pytest.CaptureFixture[str]) -> None:
    rc, out, _ = run(capsys, "sws", "stats", "demo")
    assert rc == 0
    assert (
        "incomplete ones skipped" in out
        and "238" in out
        and "building" in out
        and "adjacent" in out
    )
    assert "OpenStreetMap contributors" in out and "cache miss" in out
    rc, out, _ = run(capsys, "sws", "stats", "demo", "--json")
    doc = json.loads(out)
    assert rc == 0 and doc["cache"] == "hit" and doc["incomplete_ways"] == 238


def test_find_inspect_export(
    capsys: pytest.CaptureFixture[str], small_world_path: Path, tmp_path: Path
) -> None:
    m = str(small_world_path)
    rc, out, _ = run(
        capsys,
        "sws",
        "find",
        m,
        "--class",
        "building",
        "--anchor",
        "osm:way/1",
        "--within",
        "25",
        "--bearing",
        "E",
        "--json",
    )
    assert rc == 0 and [h["id"] for h in json.loads(out)] == ["osm:way/2"]
    rc, out, _ = run(capsys, "sws", "find", m, "--name", "beta hall")
    assert rc == 0 and "osm:way/2" in out
    rc, out, _ = run(
        capsys,
        "sws",
        "find",
        m,
        "--relation",
        "inside",
        "--anchor",
        "osm:way/4",
        "--tag",
        "natural=water",
    )
    assert rc == 0 and "osm:way/5" in out
    rc, out, _ = run(capsys, "sws", "inspect", m, "osm:way/4", "--json")
    assert rc == 0 and json.loads(out)["relations"]["contains"] == ["osm:way/5"]
    rc, out, _ = run(capsys, "sws", "inspect", m, "osm:way/4")
    assert rc == 0 and "Green Park" in out and "neighbours" in out
    target = tmp_path / "out.geojson"
    rc, out, _ = run(capsys, "sws", "export", m, str(target))
    assert rc == 0 and json.loads(target.read_text())["type"] == "FeatureCollection"


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["sws", "stats", "/no/such/map.osm.pbf"], "map file not found"),
        (["sws", "stats", "{small}", "--bbox", "10,10,10.01,10.01"], "no map objects inside"),
        (["sws", "stats", "{small}", "--bbox", "1,2,3"], "four numbers"),
        (["sws", "stats", "{corrupt}"], "cannot read OSM data"),
        (["sws", "find", "{small}", "--class", "castle"], "unknown class"),
        (
            ["sws", "find", "{small}", "--relation", "beside", "--anchor", "osm:way/1"],
            "unknown relation",
        ),
        (["sws", "find", "{small}", "--relation", "inside"], "need at least one anchor"),
        (["sws", "find", "{small}", "--bearing", "up", "--anchor", "osm:way/1"], "unknown bearing"),
        (["sws", "inspect", "{small}", "osm:way/44"], "did you mean: osm:way/4"),
        (["sws", "export", "{small}", "/no/such/dir/out.geojson"], "does not exist"),
    ],
)
def test_bad_input_exit_2(
    capsys: pytest.CaptureFixture[str],
    small_world_path: Path,
    tmp_path: Path,
    args: list[str],
    message: str,
) -> None:
    corrupt = tmp_path / "corrupt.osm"
    corrupt.write_text(small_world_path.read_text()[:1500])
    argv = [a.format(small=small_world_path, corrupt=corrupt) for a in args]
    rc, _out, err = run(capsys, *argv)
    assert rc == 2
    assert err.startswith("error: ") and message in err and "fix:" in err
    assert "Traceback" not in err


def test_bench_sws_smoke(capsys: pytest.CaptureFixture[str], small_world_path: Path) -> None:
    """The benchmark command runs end to end on a tiny map (figures are not asserted: not a timed
    test)."""
    rc, out, _ = run(capsys, "bench", "sws", str(small_world_path), "--runs", "1", "--no-osmnx")
    assert rc == 0
    assert "cold build (s)" in out and "Find p50 all (ms)" in out
    assert "floor: pyosmium pass" in out and "cold / floor" in out
    assert "relations forced CPU (s, all threads)" in out and "relations all / parse, CPU" in out
    rc, _out, err = run(capsys, "bench", "sws", "/no/such.osm.pbf", "--runs", "1", "--no-osmnx")
    assert rc == 2 and "map not found" in err
