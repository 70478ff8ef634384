"""Episode generator: deterministic, ambiguous on the map, unique in the truth layer."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from worlds_flow.eval import generator as G
from worlds_flow.eval.episodes import load_episode_set, save_episode_set
from worlds_flow.perception.lexicon import colour_family
from worlds_flow.sim.scenegen.generate import generate_scene
from worlds_flow.sws.osm import load_prior


@pytest.fixture(scope="module")
def world(demo_map: Path, tmp_path_factory: pytest.TempPathFactory):
    prior = load_prior(demo_map, use_cache=False)
    return prior, generate_scene(prior, 1)


@pytest.fixture(scope="module")
def episodes(world):
    prior, scene = world
    return G.generate(prior, map_spec="demo", name="t", n=12, seed=3, scene=scene)


def test_deterministic_for_a_seed(world, episodes) -> None:
    prior, scene = world
    again = G.generate(prior, map_spec="demo", name="t", n=12, seed=3, scene=scene)
    assert again == episodes
    other = G.generate(prior, map_spec="demo", name="t", n=12, seed=4, scene=scene)
    assert [e.instruction for e in other.episodes] != [e.instruction for e in episodes.episodes]


def test_kinds_taken_in_turn_and_starts_in_range(world, episodes) -> None:
    prior, _ = world
    kinds = [e.target_kind for e in episodes.episodes]
    assert len(kinds) == 12 and {"building", "parking", "vehicle"} <= set(kinds)
    x0, y0, x1, y1 = prior.bounds()
    for e in episodes.episodes:
        d = math.hypot(e.start.x - e.target_xy[0], e.start.y - e.target_xy[1])
        assert G.START_MIN_M - 0.1 <= d <= G.START_MAX_M + 0.1
        assert e.start.z == G.START_AGL_M
        assert x0 < e.start.x < x1 and y0 < e.start.y < y1
    assert len({e.meta["template"] for e in episodes.episodes}) > 1


def _within(prior, anchor, dist, pred):
    idx = prior.tree.query(anchor.footprint, predicate="dwithin", distance=dist)
    return [prior.objects[int(i)] for i in np.sort(idx) if pred(prior.objects[int(i)])]


def test_ambiguous_on_map_unique_in_truth(world, episodes) -> None:
    prior, scene = world
    for e in episodes.episodes:
        anchor = prior.get(e.meta["anchor_id"])
        assert anchor is not None and anchor.name and anchor.name in e.instruction
        cands = e.meta["map_candidates"]
        assert len(cands) >= 2, e.episode_id
        assert all(c in prior for c in cands)
        attrs = e.meta["attributes"]
        if e.target_kind == "building":
            near = _within(
                prior,
                anchor,
                G.NEXT_TO_M,
                lambda o, a=anchor: o.cls == "building" and o.id != a.id and o.area > 30,
            )
            assert e.target_id in {o.id for o in near} and len(near) >= 2
            wide = _within(
                prior,
                anchor,
                2 * G.NEXT_TO_M,
                lambda o, a=anchor: o.cls == "building" and o.id != a.id and o.area > 30,
            )
            fam = colour_family(attrs["colour"])

            def fits(o, fam=fam, attrs=attrs):
                r = scene.roofs[o.id]
                same_shape = attrs["shape"] == "flat" or r.shape == attrs["shape"]
                return colour_family(r.colour) == fam and same_shape

            assert [o.id for o in wide if fits(o)] == [e.target_id]
            target = prior.get(e.target_id)
            if target.name:
                assert target.name not in e.instruction
        elif e.target_kind == "vehicle":
            assert e.target_id.startswith("scene:vehicle/") and e.target_id not in prior
            fam = colour_family(attrs["colour"])
            idx = scene.tree.query(anchor.footprint, predicate="dwithin", distance=2 * G.NEAR_M)
            same = [
                scene.items[int(i)].id
                for i in idx
                if scene.items[int(i)].kind == "vehicle"
                and colour_family(scene.items[int(i)].colour) == fam
                and scene.items[int(i)].subtype == attrs["vehicle_type"]
            ]
            assert same == [e.target_id]
        elif e.target_kind == "parking":
            fam = colour_family(attrs["vehicle_colour"])
            wide = _within(
                prior, anchor, 2 * G.NEAR_M, lambda o: o.cls == "parking" and o.area > 200
            )
            holding = [
                lot.id
                for lot in wide
                if any(
                    v.on == lot.id
                    and colour_family(v.colour) == fam
                    and v.subtype == attrs["vehicle_type"]
                    for v in scene.of_kind("vehicle")
                )
            ]
            assert holding == [e.target_id]
        assert prior.get(e.target_id) is not None or e.target_kind in ("vehicle", "pool")


def test_saved_set_round_trips(episodes, tmp_path: Path) -> None:
    p = save_episode_set(episodes, tmp_path / "t.json")
    assert load_episode_set(p) == episodes


def test_bad_request_is_an_error(world) -> None:
    from worlds_flow.errors import ConfigError

    prior, scene = world
    with pytest.raises(ConfigError):
        G.generate(prior, map_spec="demo", name="t", n=2, kinds=("castle",), scene=scene)


def test_fixed_demo_set_still_matches_the_truth_layer(world) -> None:
    """configs/bench/episodes/demo-v1.json was generated against today's scene; if the truth
    layer changes, regenerate the set under a new version (`worlds eval episodes make demo`)."""
    from worlds_flow.paths import REPO_ROOT

    prior, scene = world
    es = load_episode_set(REPO_ROOT / "configs" / "bench" / "episodes" / "demo-v1.json")
    assert es.generator["scene_seed"] == 1 and len(es.episodes) == 24
    for e in es.episodes:
        attrs = e.meta["attributes"]
        if e.target_kind == "building":
            roof = scene.roofs[e.target_id]
            assert (roof.colour, roof.shape) == (attrs["colour"], attrs["shape"]), e.episode_id
        elif e.target_kind == "vehicle":
            v = scene.get(e.target_id)
            assert (v.colour, v.subtype) == (attrs["colour"], attrs["vehicle_type"])
            assert v.scoring_point == pytest.approx(e.target_xy, abs=0.01)
        if e.target_kind != "vehicle":  # scored where the commitment aims (not the view point)
            assert prior.get(e.target_id).scoring_point == pytest.approx(e.target_xy, abs=0.01)
