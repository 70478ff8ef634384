"""A bright vehicle's size is measured to its half-body edge, so a low view does not push it into
the next type. Below about 100 m a delivered pixel is finer than the 0.1 m source, each edge is
smeared over a source pixel, and a bright body's blend with the asphalt reads as other vehicle
colours (yellow on dark gray: orange, olive, gray): the region grew a ring, and a top-of-range SUV
(the demo's yellow one, 4.98 x 1.98 m, turned 8 degrees) was typed a van at 22 m in some view
placements and so missed by an "suv" prompt (the demo capped at 35 m committed a lot 278 m off).
Measured to the half-body edge it is an SUV from every placement, low or high.

The size of a body is that of the rectangle with its area and second moments: the minimum rotated
rectangle of its pixel mask measured the same SUV 0.2 m larger (length + 2 x width) at 8 degrees
off the pixel grid than its truth and 0.15 m smaller at 45 degrees off, so a near-boundary body
took one type or the other by its heading. Placements are drawn at random sub-pixel offsets: a
regular series whose steps are whole source pixels at some altitude (judge12's, at 100 m) samples
one phase of the raster only, and that showed as a gap between low and high views."""

from __future__ import annotations

import math
from types import MappingProxyType

import numpy as np
import pytest

from worlds_flow.perception.segment_cv import OpenCVSegmenter
from worlds_flow.planning.contract import Contract
from worlds_flow.sim.footprints import rects
from worlds_flow.sim.render import SceneRenderer
from worlds_flow.sim.scene import Scene, SceneItem

LENGTH, WIDTH, HEADING = 4.98, 1.98, 98.0  # the demo's yellow SUV (scene seed 1, vehicle 26)
CENTRE = (-30.0, -20.0)  # in the test world's surface lot


def one_suv(world, heading: float = HEADING, colour: str = "yellow") -> SceneRenderer:
    """The test world with one yellow SUV of the demo's size (and heading) in its surface lot."""
    h = math.radians(heading)
    fp = rects(np.array([CENTRE[0]]), np.array([CENTRE[1]]), np.array([LENGTH]),
               np.array([WIDTH]), np.array([math.sin(h)]), np.array([math.cos(h)]))[0]
    suv = SceneItem(id="scene:vehicle/1", kind="vehicle", subtype="suv", colour=colour,
                    footprint=fp, heading_deg=heading, on="osm:way/1",
                    attributes=MappingProxyType({"length_m": f"{LENGTH}",
                                                 "width_m": f"{WIDTH}"}))
    scene = Scene(seed=0, map_hash=world.content_hash, map_source="memory:test-world",
                  items=(suv,), roofs={}, surfaces={})
    return SceneRenderer(world, scene, Contract().with_frame(world.frame))


@pytest.fixture(scope="module")
def renderer(world) -> SceneRenderer:
    return one_suv(world)


def _girths(renderer: SceneRenderer, alt: float, n: int = 25) -> list[float | None]:
    """The SUV's measured length + 2 x width under an "suv" prompt, over ``n`` view placements
    at random sub-pixel offsets (None where the prompt missed it)."""
    geo = renderer.contract.observation
    w, gsd = geo.footprint_width(alt), geo.effective_gsd(alt)
    rng = np.random.default_rng([int(alt), n])
    out: list[float | None] = []
    for _ in range(n):
        vx, vy = CENTRE[0] + rng.uniform(-w / 4, w / 4), CENTRE[1] + rng.uniform(-w / 4, w / 4)
        res = OpenCVSegmenter().segment(renderer.render(vx, vy, alt), ["suv"], gsd_m=gsd)
        col = (CENTRE[0] - (vx - w / 2)) / gsd
        row = ((vy + w / 2) - CENTRE[1]) / gsd
        hit = [i for i in res.instances if i.bbox[0] <= col <= i.bbox[2]
               and i.bbox[1] <= row <= i.bbox[3]]
        out.append(float(hit[0].attributes["length_m"]) + 2 * float(
            hit[0].attributes["width_m"]) if hit else None)
    return out


@pytest.mark.parametrize("alt", [22.0, 100.0])
def test_a_top_of_range_suv_is_an_suv_from_every_placement(renderer, alt) -> None:
    girths = _girths(renderer, alt)
    assert None not in girths, f"missed in {girths.count(None)} of {len(girths)} placements"
    assert max(girths) - (LENGTH + 2 * WIDTH) < 0.45


@pytest.mark.parametrize("alt", [22.0, 100.0])
def test_a_body_measures_the_same_at_every_heading(world, alt) -> None:
    truth = LENGTH + 2 * WIDTH
    medians = {}
    for heading in (98.0, 112.0, 135.0):  # 8, 22 and 45 degrees off the pixel grid
        girths = _girths(one_suv(world, heading), alt, n=12)
        assert None not in girths
        medians[heading] = float(np.median(np.array(girths, dtype=float))) - truth
    assert max(abs(d) for d in medians.values()) <= 0.13, medians
    assert max(medians.values()) - min(medians.values()) <= 0.2, medians


@pytest.mark.parametrize("alt", [40.0, 100.0])
def test_the_strip_beyond_a_window_is_body(world, alt) -> None:
    """A silver body's blend with its dark glass is darker than half body: counted as ground, it
    cut off the strip behind the rear window, and the SUV measured ~0.5 m short (a car, missed by
    an "suv" prompt in 3-5 of 10 placements). And its blend with the asphalt reads light gray,
    a ground colour, at 60 % body: outside the region, such a pixel's body share was capped at
    one half, and the body measured ~0.2 m small (median length + 2 x width)."""
    girths = _girths(one_suv(world, 290.0, "silver"), alt, n=10)
    assert None not in girths, f"missed in {girths.count(None)} of {len(girths)} placements"
    assert abs(float(np.median(np.array(girths))) - (LENGTH + 2 * WIDTH)) <= 0.12


def test_the_counted_median_is_numpys() -> None:
    """The body and ground colours are medians by counting (no sort): the measured sizes stay
    bit-for-bit those of ``np.median`` (odd and even counts, ties, one level only)."""
    from worlds_flow.perception.body_edge import _median_rgb

    rng = np.random.default_rng(0)
    for n in [*range(1, 30), 500, 501]:
        for trial in range(20):
            px = rng.integers(0, 256, (n, 3)).astype(np.uint8)
            if trial % 3 == 0:
                px[:, 1] = 7
            want = np.median(px.astype(np.float32), axis=0)
            got = _median_rgb(px)
            assert got.dtype == want.dtype and np.array_equal(got, want), (n, got, want)
