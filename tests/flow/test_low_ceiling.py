"""The demo mission with views capped low (the flight tests' multi-stop variant): its lot, 74 m
long, is tiled over several views, and the yellow SUV is still found and committed within
CityNav's 20 m. Before, the 35 m variant committed a lot 278 m off (the view holding the SUV
measured it a van, `tests/sensing/test_vehicle_edge.py`), and at 20 m the tile holding it was
never examined (the examine node graded only views holding the lot's centre)."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from shapely.geometry import box
from worlds_flow.nodes.examine import observed_objects

from tests.flow.support import MISSIONS_DIR
from worlds_flow.geo import LocalFrame
from worlds_flow.records import Observation, Request, View
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState

DEMO = MISSIONS_DIR / "helsinki_yellow_suv.yaml"


def test_a_stop_placed_for_a_tile_of_an_object_observes_that_object() -> None:
    lot = WorldObject(id="osm:way/1", cls="parking", subtype="surface",
                      footprint=box(-12, -37, 12, 37))
    sws = StructuredWorldState(PriorLayer.from_objects([lot], LocalFrame(60.17, 24.94),
                                                       source="memory:tile", content_hash="tile1"))
    q = Request(request_id="r0:q1", reasoner_id="r0", object_id="osm:way/1", question="?",
                concept="yellow suv")
    tile = View(view_id="p0s2", x=0, y=-22, alt=16)  # 32 m wide: the lot's centre is outside
    obs = Observation(ref="p0s2", view=tile, image_path="mem", sha256="0", width_px=2016,
                      height_px=2016, x_min=-16, y_max=-6, gsd_m=32 / 2016)
    assert observed_objects([q], sws, obs) == {}
    assert observed_objects([q], sws, obs, served={"r0:q1"}) == {"osm:way/1": [q]}


@pytest.mark.parametrize("ceiling", [20.0, 35.0])
def test_the_demo_with_views_capped_low_commits_within_20_m(tmp_path, ceiling) -> None:
    from worlds_flow.runner import run_mission

    doc = yaml.safe_load(Path(DEMO).read_text())
    doc.setdefault("contract", {}).setdefault("observation", {})["alt_max_m"] = ceiling
    path = tmp_path / "low.yaml"
    path.write_text(yaml.safe_dump(doc, sort_keys=False))
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("WORLDS_RUNS", str(tmp_path / "runs"))
        r = run_mission(str(path), f"low-{ceiling:g}")
    assert r.stops >= 2, "a low ceiling tiles the lot over several views"
    assert r.status == "committed" and r.target_id.startswith("rt:"), r
    assert r.scoring["commit_error_m"] <= 20.0, r.scoring
