"""The lexicon's API and the Examiner's region description (from pixels only)."""

from __future__ import annotations

import pytest

from worlds_flow.perception.lexicon import (
    canonical_colour,
    colour_family,
    colour_matches,
    parse_concept,
)
from worlds_flow.perception.regions import describe_region
from worlds_flow.records import View
from worlds_flow.sim.observers import SyntheticObserver
from worlds_flow.sim.scenegen.generate import generate_scene


@pytest.mark.parametrize("text,kind,cls,subtype,colour", [
    ("red SUV", "vehicle", "vehicle", "suv", "red"),
    ("dark grey hatchback", "vehicle", "vehicle", "car", "dark gray"),
    ("Silver sedan", "vehicle", "vehicle", "car", "silver"),
    ("navy van", "vehicle", "vehicle", "van", "dark blue"),
    ("white lorry", "vehicle", "vehicle", "truck", "white"),
    ("swimming pool", "pool", "swimming_pool", None, None),
    ("car park", "parking", "parking", None, None),
    ("hipped red roof", "roof", "building", "hip", "red"),
    ("gabled roof", "roof", "building", "gable", None),
    ("tennis court", "court", "pitch", "tennis", None),
    ("trees", "tree", "tree", None, None),
    ("beige vehicle", "vehicle", "vehicle", None, "beige"),
])
def test_parse_concept(text, kind, cls, subtype, colour):
    spec = parse_concept(text)
    assert spec is not None
    assert (spec.kind, spec.cls, spec.subtype, spec.colour) == (kind, cls, subtype, colour)


def test_lexicon_api():
    assert parse_concept("zebra crossing") is None and parse_concept("") is None
    spec = parse_concept("red SUV with a roof rack")
    assert spec is not None and spec.ignored == ("roof", "rack") or spec.kind == "roof"
    assert parse_concept("my red car").canonical == "red car"
    assert canonical_colour("Grey") == "gray" and colour_family("maroon") == "red"
    assert colour_matches("gray", "silver") and colour_matches("grey", "dark gray")
    assert colour_matches("red", "dark red") and not colour_matches("dark red", "pink")
    assert not colour_matches("blue", "cyan") and not colour_matches("red", "orange")
    assert colour_matches("silver", "light gray") and not colour_matches("silver", "dark gray")


def test_describe_region_roofs_and_lot(world, tmp_path):
    scene = generate_scene(world, 7)
    o = SyntheticObserver(world, scene)
    obs, img = o.observe(View(view_id="h", x=66, y=35, alt=32), ref="h", out_dir=tmp_path)
    for bid in ("osm:way/10", "osm:way/11", "osm:way/13"):
        roof = scene.roofs[bid]
        d = describe_region(img, obs, world.get(bid).footprint)
        assert d.coverage > 0.95 and d.pixel_count > 1000 and d.confidence > 0.9
        assert colour_matches(roof.colour, d.dominant_colour), (bid, roof, d.dominant_colour)
        assert d.colour_share(roof.colour) > 0.6
        assert d.roof_shape == roof.shape, (bid, roof.shape, d.roof_shape)
    obs, img = o.observe(View(view_id="l", x=-30, y=-20, alt=40), ref="l", out_dir=tmp_path)
    lot = world.get("osm:way/1").footprint
    d = describe_region(img, obs, lot)
    truth = [v for v in scene.items_in(lot, "vehicle") if obs.view.footprint().contains(
        v.footprint)]
    assert abs(len(d.vehicles) - len(truth)) <= max(2, int(0.15 * len(truth)))
    reds = [v for v in truth if colour_matches("red", v.colour)]
    assert bool(d.vehicles_matching(colour="red")) == bool(reds)
    # outside the image: nothing seen, no confidence
    far = describe_region(img, obs, world.get("osm:way/13").footprint)
    assert far.pixel_count == 0 and far.confidence == 0.0
