"""`worlds scene make / observe / segment` end to end on the demo map, and their bad inputs."""

from __future__ import annotations

import json

import pytest

from worlds_flow.cli import main
from worlds_flow.sim.scene import Scene


@pytest.fixture(scope="module")
def scene_file(tmp_path_factory):
    out = tmp_path_factory.mktemp("cli") / "scene.geojson"
    assert main(["scene", "make", "demo", "--seed", "3", str(out),
                 "--density", "parking_occupancy=0.9"]) == 0
    return out


def test_scene_observe_segment(scene_file, tmp_path, capsys):
    head = Scene.header(scene_file)
    assert head["seed"] == 3 and head["density"]["parking_occupancy"] == 0.9
    scene = Scene.load_geojson(scene_file)
    v = scene.of_kind("vehicle")[0]
    x, y = v.centroid
    img = tmp_path / "view.png"
    assert main(["observe", str(scene_file), "--at", f"{x:.1f},{y:.1f},40", str(img)]) == 0
    rec = json.loads((tmp_path / "view.png.json").read_text())
    assert rec["width_px"] == 2016 and rec["image_path"] == str(img) and img.is_file()
    capsys.readouterr()
    assert main(["segment", str(img), "--concept", "vehicle", "--concept", "unicorn",
                 "--json"]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["unsupported"] == ["unicorn"] and doc["instances"]
    nearest = min(doc["instances"], key=lambda r: (r["map_xy"][0] - x) ** 2
                  + (r["map_xy"][1] - y) ** 2)
    assert abs(nearest["map_xy"][0] - x) < 0.5 and abs(nearest["map_xy"][1] - y) < 0.5
    assert (tmp_path / "view.overlay.png").is_file()


@pytest.mark.parametrize("argv,needle", [
    (["observe", "{scene}", "--at", "1e6,0,50", "{out}"], "outside the map"),
    (["observe", "{scene}", "--at", "1,2", "{out}"], "--at"),
    (["observe", "{bad}", "--at", "0,0,50", "{out}"], "not a worlds scene"),
    (["segment", "{bad}", "--concept", "car"], "cannot read the image"),
    (["segment", "{out}.missing.png", "--concept", "car"], "no such image"),
    (["segment", "{bad}"], "empty concept list"),
    (["scene", "make", "demo", "{out}", "--density", "cars=3"], "density"),
])
def test_bad_inputs(scene_file, tmp_path, capsys, argv, needle):
    bad = tmp_path / "bad.png"
    bad.write_text("not an image")
    args = [a.format(scene=scene_file, out=tmp_path / "o.png", bad=bad) for a in argv]
    assert main(args) == 2
    assert needle in capsys.readouterr().err


def test_bench_perception_report(world):
    """The benchmark's plumbing on the small world (figures come from `worlds bench perception`)."""
    from worlds_flow.bench.perception import format_table, run_perception_bench

    r = run_perception_bench(seeds=1, views=2, alt=40.0, prior=world, say=lambda s: None)
    rows = {row["concept"]: row for row in r["concepts"]}
    assert r["views"] >= 4 and rows["vehicle"]["tp"] > 10
    assert rows["vehicle"]["recall"] >= 0.8 and rows["vehicle"]["precision"] >= 0.9
    assert r["merge"]["truth_in_overlap"] > 0 and r["merge"]["correct_share"] >= 0.8
    assert r["localisation_error_m"]["median"] < 0.2
    assert "precision" in format_table(r) and "synthetic renders" in format_table(r)
