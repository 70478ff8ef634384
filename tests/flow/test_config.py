"""Mission config: strict types, errors that name the YAML path, overrides, hash, policy view."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from tests.flow.support import skip_without_its_map
from worlds_flow.config import load_config, parse_overrides
from worlds_flow.errors import ConfigError
from worlds_flow.paths import REPO_ROOT

MISSIONS = sorted((REPO_ROOT / "configs" / "missions").glob("*.yaml"))
BASE = {
    "mission": {
        "name": "t",
        "instruction": "find the cathedral",
        "map": "demo",
        "scene_seed": 1,
        "start": {"lat": 60.17, "lon": 24.95},
    }
}


def write(tmp_path: Path, doc: dict, name: str = "m.yaml") -> Path:
    p = tmp_path / name
    p.write_text(yaml.safe_dump(doc), encoding="utf-8")
    return p


def test_missions_are_shipped() -> None:
    assert len(MISSIONS) >= 3


@pytest.mark.parametrize("p", MISSIONS, ids=lambda p: p.stem)
def test_shipped_missions_load_and_name_their_targets(p: Path) -> None:
    skip_without_its_map(p)
    cfg = load_config(p)
    assert cfg.mission.target is not None and cfg.mission.target.object_id
    assert cfg.mission.start.z == 50.0
    assert cfg.policy_view().mission.target is None  # agents never see the target


def test_unknown_key_names_path_and_allowed_keys(tmp_path: Path) -> None:
    doc = {**BASE, "flow": {"reasoners": {"launched": 5, "retaind": 3}}}
    with pytest.raises(ConfigError) as e:
        load_config(write(tmp_path, doc))
    msg = e.value.message
    assert "flow.reasoners.retaind: unknown key" in msg
    assert "allowed: launched, retained, order" in msg
    assert "m.yaml" in msg


def test_wrong_type_is_not_coerced(tmp_path: Path) -> None:
    doc = {**BASE, "flow": {"reasoners": {"launched": "5"}}}
    with pytest.raises(ConfigError) as e:
        load_config(write(tmp_path, doc))
    assert "flow.reasoners.launched: input should be a valid integer" in e.value.message


def test_missing_map(tmp_path: Path) -> None:
    doc = {**BASE, "mission": {**BASE["mission"], "map": "no_such_city.osm.pbf"}}
    with pytest.raises(ConfigError) as e:
        load_config(write(tmp_path, doc))
    assert "mission.map: map file 'no_such_city.osm.pbf' not found" in e.value.message
    assert e.value.fix


def test_missing_required_section(tmp_path: Path) -> None:
    doc = {"mission": {k: v for k, v in BASE["mission"].items() if k != "instruction"}}
    with pytest.raises(ConfigError) as e:
        load_config(write(tmp_path, doc))
    assert "mission.instruction: required key is missing" in e.value.message


@pytest.mark.parametrize("seed,needle", [(-1, "flow.seed: seed must be an integer"),
                                         (2**40, "flow.seed: seed must be an integer"),
                                         ("seven", "flow.seed: input should be a valid integer"),
                                         (1.5, "flow.seed: input should be a valid integer")])
def test_bad_seed(tmp_path: Path, seed: object, needle: str) -> None:
    with pytest.raises(ConfigError) as e:
        load_config(write(tmp_path, {**BASE, "flow": {"seed": seed}}))
    assert needle in e.value.message


def test_bad_scene_seed_and_m_above_l(tmp_path: Path) -> None:
    doc = {**BASE, "mission": {**BASE["mission"], "scene_seed": -4}}
    with pytest.raises(ConfigError, match="mission.scene_seed"):
        load_config(write(tmp_path, doc))
    with pytest.raises(ConfigError, match="retained \\(4\\) > launched \\(2\\)"):
        load_config(write(tmp_path, {**BASE, "flow": {"reasoners": {"launched": 2,
                                                                     "retained": 4}}}))


def test_overrides_are_validated_like_the_file(tmp_path: Path) -> None:
    p = write(tmp_path, BASE)
    cfg = load_config(p, ["flow.reasoners.launched=2", "flow.reasoners.retained=null",
                          "agents.examiner=false"])
    assert cfg.flow.reasoners.launched == 2 and cfg.flow.reasoners.m == 2
    assert cfg.agents.examiner is False
    with pytest.raises(ConfigError, match="flow.bogus: unknown key"):
        load_config(p, ["flow.bogus=1"])
    with pytest.raises(ConfigError, match="not key=value"):
        parse_overrides(["flow.seed"])
    with pytest.raises(ConfigError, match="flow.max_extensions"):
        load_config(p, ["flow.max_extensions=3"])  # the paper allows at most two extensions


def test_config_hash_tracks_decisions_not_checkpoint_location(tmp_path: Path) -> None:
    p = write(tmp_path, BASE)
    a = load_config(p)
    assert a.config_hash() == load_config(p).config_hash()
    assert a.config_hash() != load_config(p, ["flow.seed=1"]).config_hash()
    assert a.config_hash() == load_config(p, ["checkpoint.path=/tmp/x.sqlite"]).config_hash()


def test_yaml_syntax_error_names_line(tmp_path: Path) -> None:
    p = tmp_path / "bad.yaml"
    p.write_text("mission:\n  name: [unclosed\n", encoding="utf-8")
    with pytest.raises(ConfigError, match="bad.yaml:"):
        load_config(p)


def test_roundtrip_through_yaml_copy(tmp_path: Path) -> None:
    cfg = load_config(MISSIONS[0])
    copy = tmp_path / "copy.yaml"
    copy.write_text(cfg.to_yaml(), encoding="utf-8")
    assert load_config(copy).config_hash() == cfg.config_hash()


def test_perception_section_is_validated_with_its_path(tmp_path: Path) -> None:
    p = write(tmp_path, BASE)
    with pytest.raises(ConfigError, match="perception.segmenter: input should be 'opencv' or"):
        load_config(p, ["perception.segmenter=sam4"])
    with pytest.raises(ConfigError, match="perception.scene.pool_prob"):
        load_config(p, ["perception.scene.pool_prob=3"])
    assert load_config(p, ["perception.image_format=jpeg"]).perception.image_format == "jpeg"


@pytest.mark.parametrize("mission", MISSIONS, ids=lambda p: p.stem)
def test_run_config_copy_round_trips(tmp_path: Path, mission: Path):
    """The run folder's config copy must load back to the same config (resume and scoring read
    it): a null such as `retained: null` (keep all L, the K arms) must survive the copy."""
    skip_without_its_map(mission)
    cfg = load_config(mission, ["flow.reasoners.launched=4", "flow.reasoners.retained=null"])
    assert cfg.flow.reasoners.retained is None
    copy = tmp_path / "config.yaml"
    copy.write_text(cfg.to_yaml(), encoding="utf-8")
    again = load_config(copy)
    assert again == cfg
    assert again.config_hash() == cfg.config_hash()
