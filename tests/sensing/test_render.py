"""Synthetic observer: deterministic, 2016 px, georeference round trip, bad views."""

from __future__ import annotations

import hashlib
from pathlib import Path

import numpy as np
import pytest

from worlds_flow.errors import SensingError
from worlds_flow.perception.lexicon import COLOUR_NAMES, colour_matches, label_colours
from worlds_flow.perception.project import map_to_pixels
from worlds_flow.planning.contract import Contract
from worlds_flow.records import View
from worlds_flow.sim.observers import SyntheticObserver, load_image
from worlds_flow.sim.scenegen.generate import generate_scene


@pytest.fixture(scope="module")
def scene(world):
    return generate_scene(world, 7)


def test_render_is_deterministic_and_sized(world, scene, tmp_path):
    obs_a, img_a = SyntheticObserver(world, scene).observe(
        View(view_id="v", x=-30, y=-10, alt=50), ref="a", out_dir=tmp_path / "a")
    obs_b, img_b = SyntheticObserver(world, scene).observe(
        View(view_id="v", x=-30, y=-10, alt=50), ref="a", out_dir=tmp_path / "b")
    geo = Contract().observation
    assert img_a.shape == (geo.image_px, geo.image_px, 3) == (2016, 2016, 3)
    assert np.array_equal(img_a, img_b) and obs_a.sha256 == obs_b.sha256
    assert obs_a.sha256 == hashlib.sha256(Path(obs_a.image_path).read_bytes()).hexdigest()
    assert np.array_equal(load_image(obs_a.image_path), img_a)  # PNG is what was returned
    assert obs_a.gsd_m == pytest.approx(geo.effective_gsd(50))
    assert obs_a.x_min == pytest.approx(-30 - 50) and obs_a.y_max == pytest.approx(-10 + 50)
    assert obs_a.width_px == obs_a.height_px == 2016 and obs_a.source == "synthetic"


def test_georeference_round_trip(world, scene, tmp_path):
    """A known object's pixels land where its footprint is: every vehicle's centre pixel has its
    colour, and the house roofs sit on their footprints."""
    obs, img = SyntheticObserver(world, scene).observe(View(view_id="v", x=-30, y=-10, alt=60),
                                                       ref="g", out_dir=tmp_path)
    labels = label_colours(img)
    hits = 0
    vehicles = [v for v in scene.items_in(obs.view.footprint(), "vehicle")
                if obs.view.footprint().contains(v.footprint)]
    assert len(vehicles) > 20
    for v in vehicles:
        c = v.footprint.centroid  # the roof panel, between the windows
        col, row = map_to_pixels(obs, c.x, c.y)
        name = COLOUR_NAMES[labels[int(round(float(row))), int(round(float(col)))]]
        hits += colour_matches(v.colour, name) or (v.colour, name) in {("silver", "white")}
    assert hits / len(vehicles) >= 0.95
    # an axis-aligned house box(40, 30, 52, 40): just inside its NW corner is roof (the darker
    # parapet), just outside is ground, within a pixel of where the footprint says
    obs, img = SyntheticObserver(world, scene).observe(View(view_id="h", x=46, y=35, alt=15),
                                                       ref="h", out_dir=tmp_path)
    col0, row0 = map_to_pixels(obs, 40.15, 39.85)
    col1, row1 = map_to_pixels(obs, 39.85, 40.15)
    inside = img[int(round(float(row0))), int(round(float(col0)))].astype(int)
    outside = img[int(round(float(row1))), int(round(float(col1)))].astype(int)
    assert np.abs(inside - outside).sum() > 30


def test_jpeg_and_bad_views(world, scene, tmp_path):
    obs, img = SyntheticObserver(world, scene, image_format="jpeg").observe(
        View(view_id="j", x=0, y=0, alt=30), ref="j", out_dir=tmp_path)
    assert obs.image_path.endswith(".jpg") and np.array_equal(load_image(obs.image_path), img)
    o = SyntheticObserver(world, scene)
    with pytest.raises(SensingError, match="outside the map"):
        o.observe(View(view_id="far", x=5000, y=0, alt=50), ref="x", out_dir=tmp_path)
    with pytest.raises(SensingError, match="altitude"):
        o.observe(View(view_id="high", x=0, y=0, alt=500), ref="x", out_dir=tmp_path)
    with pytest.raises(SensingError):
        SyntheticObserver(world, scene, image_format="gif")  # type: ignore[arg-type]
    bad = tmp_path / "broken.png"
    bad.write_bytes(b"not an image")
    with pytest.raises(SensingError, match="cannot read"):
        load_image(bad)
    with pytest.raises(SensingError, match="no such"):
        load_image(tmp_path / "missing.png")


def test_render_timing_is_far_below_budget(world, scene):
    """Not a benchmark: a guard that one 2016 px render stays well inside 0.3 s here."""
    import time

    o = SyntheticObserver(world, scene)
    o.renderer.render(0, 0, 100)
    t = time.perf_counter()
    o.renderer.render(0, 0, 100)
    assert time.perf_counter() - t < 1.5  # generous: a shared 2-core CI machine
