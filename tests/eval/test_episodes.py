"""Episode formats: our own sets (JSON/YAML round trip, bad input) and CityNav records."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest
import yaml

from worlds_flow.errors import ConfigError
from worlds_flow.eval.episodes import (
    Episode,
    EpisodeSet,
    load_episode_set,
    parse_episode_set,
    save_episode_set,
)
from worlds_flow.eval.executor import Action, ExecPose, step
from worlds_flow.planning.contract import Motion
from worlds_flow.records import Pose


def _ep(i: int = 0, **kw: object) -> Episode:
    base = dict(
        episode_id=f"t/{i}",
        instruction="the red car next to the school",
        map="demo",
        scene_seed=3,
        start=Pose(x=0, y=0, z=50, yaw_deg=90),
        target_xy=(10.0, 20.0),
    )
    return Episode.model_validate({**base, **kw})


def test_json_and_yaml_round_trip(tmp_path: Path) -> None:
    es = EpisodeSet(name="t-v1", map="demo", episodes=(_ep(0), _ep(1, target_kind="vehicle")))
    p = save_episode_set(es, tmp_path / "t.json")
    assert load_episode_set(p) == es
    y = tmp_path / "t.yaml"
    y.write_text(yaml.safe_dump(json.loads(p.read_text())))
    assert load_episode_set(y) == es


def test_episode_map_defaults_to_the_sets_map() -> None:
    doc = {
        "name": "x",
        "map": "london_city",
        "episodes": [
            {
                "episode_id": "a",
                "instruction": "pool",
                "start": {"x": 0, "y": 0, "z": 50},
                "target_xy": [1, 2],
            }
        ],
    }
    assert parse_episode_set(doc).episodes[0].map == "london_city"


@pytest.mark.parametrize(
    ("doc", "needle"),
    [
        ({"name": "x"}, "no 'episodes'"),
        (
            {
                "name": "x",
                "episodes": [
                    {
                        "episode_id": "a",
                        "instruction": "i",
                        "map": "demo",
                        "start": {"x": 0, "y": 0, "z": 50},
                    }
                ],
            },
            "target",
        ),
        (
            {
                "name": "x",
                "episodes": [
                    {
                        "episode_id": "a",
                        "instruction": "i",
                        "map": "demo",
                        "start": {"x": 0, "y": 0},
                        "target_xy": [0, 0],
                    }
                ],
            },
            "start.z",
        ),
    ],
)
def test_bad_sets_say_where(doc: dict, needle: str) -> None:
    with pytest.raises(ConfigError) as e:
        parse_episode_set(doc, where="f.json")
    assert needle in e.value.message and "f.json" in e.value.message


def test_duplicate_ids_rejected() -> None:
    with pytest.raises(ConfigError, match="duplicate"):
        parse_episode_set({"name": "x", "episodes": [_ep(0).model_dump(), _ep(0).model_dump()]})


def test_missing_file_is_config_error(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="does not exist"):
        load_episode_set(tmp_path / "nope.json")


def test_target_id_needs_a_prior() -> None:
    e = _ep(target_xy=None, target_id="osm:way/1")
    with pytest.raises(ConfigError, match="cannot be resolved"):
        e.target_position()


def test_citynav_fixture_parses_with_ids_and_yaw(shared_data_dir: Path) -> None:
    es = load_episode_set(shared_data_dir / "citynav" / "sample_episodes.json")
    raw = json.loads((shared_data_dir / "citynav" / "sample_episodes.json").read_text())
    assert len(es.episodes) == len(raw)
    e = es.episodes[0]
    assert e.episode_id == "birmingham_block_1:1:7"
    assert e.map == "birmingham_block_1" and e.frame == "sensaturban" and e.source == "citynav"
    assert e.start.z == pytest.approx(50.0)  # CityNav starts at ground + 50 m
    assert e.start.yaw_deg == pytest.approx(math.degrees(raw[0]["trajectory"][0][3]))
    assert e.target_xy == pytest.approx(tuple(raw[0]["target_positions"][0][:2]))
    assert "dark gray roof" in e.instruction
    # The yaw convention: a forward step moves along (cos yaw, sin yaw) in CityNav's radians.
    p = ExecPose.from_pose(e.start)
    moved = step(p, Action.MOVE_FORWARD, Motion())
    yaw = raw[0]["trajectory"][0][3]
    assert (moved.x - p.x, moved.y - p.y) == pytest.approx((5 * math.cos(yaw), 5 * math.sin(yaw)))
    assert len({x.episode_id for x in es.episodes}) == len(raw)


def test_citynav_with_objects_file_moves_into_the_maps_frame(
    shared_data_dir: Path, tmp_path: Path
) -> None:
    objects = {
        "format": "worlds-citynav-objects/1",
        "maps": {
            "birmingham_block_1": {
                "map": "demo",
                "offset_xy": [-100.0, -500.0],
                "rotation_deg": 90.0,
                "ground_z": 15.0,
            }
        },
        "objects": {
            "birmingham_block_1/1": {
                "cls": "building",
                "footprint": [[30, 555], [44, 555], [44, 570]],
            }
        },
    }
    op = tmp_path / "objects.yaml"
    op.write_text(yaml.safe_dump(objects))
    es = load_episode_set(shared_data_dir / "citynav" / "sample_episodes.json", citynav_objects=op)
    raw = json.loads((shared_data_dir / "citynav" / "sample_episodes.json").read_text())[0]
    e = es.episodes[0]
    x, y, z, yaw = raw["trajectory"][0][:4]
    # rotation by +90°: (x, y) -> (-y, x), then the offset
    assert (e.start.x, e.start.y) == pytest.approx((-y - 100.0, x - 500.0))
    assert e.start.z == pytest.approx(z - 15.0)
    assert e.start.yaw_deg == pytest.approx(math.degrees(yaw) + 90.0)
    tx, ty = raw["target_positions"][0][:2]
    assert e.target_xy == pytest.approx((-ty - 100.0, tx - 500.0))
    assert e.map == "demo" and e.frame == "local" and e.target_kind == "building"
    assert e.target_footprint[0] == pytest.approx((-555 - 100.0, 30 - 500.0))


def test_citynav_record_missing_keys(tmp_path: Path) -> None:
    p = tmp_path / "c.json"
    p.write_text(json.dumps([{"area": "a", "trajectory": [[0, 0, 0, 0, 0]]}]))
    with pytest.raises(ConfigError, match="lacks"):
        load_episode_set(p)


def test_example_objects_file_binds_the_fixture(shared_data_dir: Path) -> None:
    from worlds_flow.paths import REPO_ROOT

    es = load_episode_set(
        shared_data_dir / "citynav" / "sample_episodes.json",
        citynav_objects=REPO_ROOT / "configs" / "bench" / "citynav-objects.example.yaml",
    )
    assert all(e.map == "demo" and e.frame == "local" for e in es.episodes)
    assert es.episodes[0].start.z == pytest.approx(50.0)
    assert es.episodes[0].target_kind == "building" and es.episodes[1].target_kind is None


def test_the_scored_target_of_an_id_is_its_scoring_point_not_the_view_point() -> None:
    """A U-shaped target: its centroid lies outside, so the loader's view point (``centroid``,
    some interior point) and the scoring point (the interior point nearest the centroid, where
    the Judge commits) differ by metres; an episode given only target_id, and a mission's
    target object, are scored at the scoring point, the same point the commitment aims at."""
    from shapely.geometry import Polygon

    from worlds_flow.config import MissionConfig
    from worlds_flow.geo import LocalFrame, commitment_point
    from worlds_flow.services import target_xy
    from worlds_flow.sws.model import WorldObject
    from worlds_flow.sws.prior import PriorLayer

    u = Polygon([(0, 0), (30, 0), (30, 30), (20, 30), (20, 10), (10, 10), (10, 30), (0, 30)])
    o = WorldObject(id="osm:way/7", cls="building", subtype="yes", footprint=u)
    prior = PriorLayer.from_objects([o], LocalFrame(48.1, 11.5), source="memory:u",
                                    content_hash="u0001")
    assert math.dist(prior.get("osm:way/7").centroid, commitment_point(u)) > 3.0  # metres apart
    e = _ep(target_xy=None, target_id="osm:way/7")
    assert e.target_position(prior) == commitment_point(u)
    cfg = MissionConfig.model_validate(
        {"mission": {"name": "u", "instruction": "x", "map": "demo",
                     "start": {"x": 0, "y": 0, "z": 50}, "target": {"object_id": "osm:way/7"}}})
    assert target_xy(cfg, prior) == commitment_point(u)
    assert prior.get("osm:way/7").scoring_point == commitment_point(u)
