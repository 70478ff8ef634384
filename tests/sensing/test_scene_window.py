"""The scene window (`sim.window`, `perception.scene_extent: reach`): on a city-sized map the
truth layer and the renderer's primitives are made only over the square the action budget can
reach and see, and a worker keeps at most a couple of scenes in memory."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
import shapely

from worlds_flow import paths
from worlds_flow.config import config_from_dict
from worlds_flow.errors import ConfigError
from worlds_flow.planning.contract import Contract
from worlds_flow.sim import setup_cache
from worlds_flow.sim.render import SceneRenderer
from worlds_flow.sim.scenegen.generate import generate_scene
from worlds_flow.sim.window import reach_half_m, reach_window
from worlds_flow.sws import load_prior

BOX = (-300.0, -300.0, 300.0, 300.0)  # the middle of the demo map (1.0 x 1.7 km)


def _mission(budget: int | None, extent: str = "reach", **target: Any) -> dict[str, Any]:
    doc: dict[str, Any] = {
        "mission": {"name": "w", "instruction": "the red car", "map": "demo", "scene_seed": 1,
                    "start": {"x": 0.0, "y": 0.0, "z": 50.0}},
        "perception": {"scene_extent": extent},
        "contract": {"action_budget": budget},
    }
    if target:
        doc["mission"]["target"] = target
    return doc


def test_reach_window_is_the_budget_flight_plus_the_widest_view_snapped_outward() -> None:
    c = Contract(action_budget=20)
    # 20 forward steps of 5 m, the half-diagonal of a 240 m footprint at 120 m, a 50 m edge
    assert reach_half_m(c) == pytest.approx(100 + 240 / 2**0.5 + 50)
    assert reach_window((10.0, -20.0), c, (-5000, -5000, 5000, 5000)) == (
        -350.0, -350.0, 350.0, 300.0)
    assert reach_window((0.0, 0.0), Contract(), (-5000, -5000, 5000, 5000)) is None  # unbounded
    # a window that covers the map is the whole-map scene (same cache entry as `map`)
    assert reach_window((0.0, 0.0), Contract(action_budget=400), (-900, -900, 900, 900)) is None


def test_a_window_scene_furnishes_only_the_window_and_is_cached_under_its_own_key() -> None:
    prior = load_prior(paths.demo_map())
    whole = generate_scene(prior, 1)
    scene = setup_cache.scene_for(prior, 1, window=BOX)
    box = shapely.box(*BOX)
    fps = np.array([it.footprint for it in scene.items], dtype=object)
    assert 0 < len(scene.items) < len(whole.items) / 2
    assert shapely.intersects(fps, box).all()  # long streets are not lined beyond the window
    inside = {o.id for o in prior.query_geometry(box)}
    assert set(scene.roofs) <= inside and set(scene.surfaces) <= inside
    assert len(scene.roofs) < len(whole.roofs)
    assert {it.kind for it in scene.items} >= {"vehicle", "tree"}
    assert scene.window == BOX
    again = setup_cache.scene_for(prior, 1, window=BOX)  # the disk entry, window kept
    assert again.window == BOX and [i.id for i in again.items] == [i.id for i in scene.items]
    assert all(shapely.equals_exact(a.footprint, b.footprint, 0.0)
               for a, b in zip(scene.items, again.items, strict=True))
    assert len(list(paths.cache_dir().glob("scene-*.wfs"))) == 1
    setup_cache.scene_for(prior, 1)  # the whole map is another entry
    assert len(list(paths.cache_dir().glob("scene-*.wfs"))) == 2


def test_the_renderer_rasterises_only_the_window() -> None:
    prior = load_prior(paths.demo_map())
    full = SceneRenderer(prior, generate_scene(prior, 1))
    win = SceneRenderer(prior, generate_scene(prior, 1, window=BOX))
    assert len(win._geoms) < len(full._geoms) / 2  # noqa: SLF001
    # only map objects meeting the window are drawn (whole: a part of one may lie beyond it)
    x0, y0, x1, y1 = shapely.total_bounds(
        [o.footprint for o in prior.query_geometry(shapely.box(*BOX))])
    gx0, gy0, gx1, gy1 = shapely.total_bounds(win._geoms)  # noqa: SLF001
    assert x0 - 20 <= gx0 and y0 - 20 <= gy0 and gx1 <= x1 + 20 and gy1 <= y1 + 20
    img = win.render(0.0, 0.0, 80.0)
    assert img.std() > 5  # the map and the scene are drawn where the drone can be


def test_scene_extent_reach_through_the_mission_services() -> None:
    from worlds_flow.services import clear_memo, prior_of, scene_of, scene_window

    clear_memo()
    cfg = config_from_dict(_mission(20), source="test")
    prior = prior_of(cfg)
    assert scene_window(cfg, prior) == (-350.0, -350.0, 350.0, 350.0)
    assert scene_of(cfg, prior).window == (-350.0, -350.0, 350.0, 350.0)
    # a budget whose window covers the demo map gets the whole-map scene itself
    big = config_from_dict(_mission(2000), source="test")
    whole = config_from_dict(_mission(2000, extent="map"), source="test")
    assert scene_window(big, prior) is None
    assert scene_of(big, prior) is scene_of(whole, prior)


@pytest.mark.parametrize(("doc", "says"), [
    (_mission(None), "needs contract.action_budget"),
    (_mission(200, object_id="scene:vehicle/26"), "is a scene item"),
])
def test_scene_extent_reach_refuses_what_it_cannot_serve(doc: dict[str, Any], says: str) -> None:
    with pytest.raises(ConfigError) as e:
        config_from_dict(doc, source="test")
    assert says in str(e.value) and "scene_extent" in str(e.value)
    assert e.value.exit_code == 2


def test_a_worker_keeps_the_newest_two_scenes_not_every_seed() -> None:
    """A benchmark worker meets a new scene seed per episode: it holds two scenes, not sixteen
    (on vancouver sixteen whole-map scenes and renderers grew one worker to 12 GB)."""
    from worlds_flow.services import clear_memo, memo_counts, prior_of, scene_of, service_builds

    clear_memo()
    cfgs = [config_from_dict({**_mission(20), "mission": {**_mission(20)["mission"],
                                                           "scene_seed": s}}, source="test")
            for s in (1, 2, 3, 4)]
    prior = prior_of(cfgs[0])
    scenes = [scene_of(c, prior) for c in cfgs]
    assert memo_counts() == {"prior": 1, "scene": 2}
    n = service_builds()
    assert scene_of(cfgs[3], prior) is scenes[3]  # kept: no build
    assert service_builds() == n
    assert scene_of(cfgs[0], prior) is not scenes[0]  # evicted: built again (from disk)
    assert service_builds() == n + 1 and memo_counts()["scene"] == 2
