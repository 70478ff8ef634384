"""A bright vehicle's size is measured to its half-body edge, so a low view does not push it into
the next type. Below about 100 m a delivered pixel is finer than the 0.1 m source, each edge is
smeared over a source pixel, and a bright body's blend with the asphalt reads as other vehicle
colours (yellow on dark gray: orange, olive, gray): the region grew a ring, and a top-of-range SUV
(the demo's yellow one, 4.98 x 1.98 m, turned 8 degrees) was typed a van at 22 m in some view
placements and so missed by an "suv" prompt (the demo capped at 35 m committed a lot 278 m off).
Measured to the half-body edge it is an SUV from every placement, low or high."""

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


def one_suv(world) -> SceneRenderer:
    """The test world with one yellow SUV of the demo's size and heading in its surface lot."""
    h = math.radians(HEADING)
    fp = rects(np.array([CENTRE[0]]), np.array([CENTRE[1]]), np.array([LENGTH]),
               np.array([WIDTH]), np.array([math.sin(h)]), np.array([math.cos(h)]))[0]
    suv = SceneItem(id="scene:vehicle/1", kind="vehicle", subtype="suv", colour="yellow",
                    footprint=fp, heading_deg=HEADING, on="osm:way/1",
                    attributes=MappingProxyType({"length_m": f"{LENGTH}",
                                                 "width_m": f"{WIDTH}"}))
    scene = Scene(seed=0, map_hash=world.content_hash, map_source="memory:test-world",
                  items=(suv,), roofs={}, surfaces={})
    return SceneRenderer(world, scene, Contract().with_frame(world.frame))


@pytest.fixture(scope="module")
def renderer(world) -> SceneRenderer:
    return one_suv(world)


def _girths(renderer: SceneRenderer, alt: float) -> list[float | None]:
    """The SUV's measured length + 2 x width under an "suv" prompt, over 25 view
    placements (None where the prompt missed it)."""
    geo = renderer.contract.observation
    w, gsd = geo.footprint_width(alt), geo.effective_gsd(alt)
    out: list[float | None] = []
    for k in range(25):  # placements at no whole number of source pixels from each other
        dx, dy = ((0.618 * k) % 1 - 0.5) * w / 2, ((0.382 * k + 0.1) % 1 - 0.5) * w / 2
        for _ in (0,):
            vx, vy = CENTRE[0] + dx + 0.013, CENTRE[1] + dy - 0.007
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
