"""Episode formats: our own episode sets (JSON or YAML) and CityNav's official records.

Our format (``worlds-episodes/1``), one file per set::

    format: worlds-episodes/1
    name: demo-v1                 # the set's name and version, recorded with every result
    map: demo                     # default map (a stem such as london_city, "demo", or a path)
    generator: {...}              # how the set was generated (seed, version), informational
    episodes:
      - episode_id: demo-v1/0003
        instruction: "the building with a gray gable roof next to the Ateneum"
        map: demo                 # optional, defaults to the set's map
        scene_seed: 17            # seed of the synthetic truth layer (sim.generate_scene)
        start: {x: 120.0, y: -340.0, z: 50.0, yaw_deg: 90.0}   # local ENU, z above ground
        target_xy: [12.5, 40.1]   # target position (local ENU metres), or
        target_id: osm:way/123    #   a prior/truth id resolved with the prior (one is required)
        target_kind: building     # building | parking | vehicle | pool | ...
        meta: {...}               # free-form: anchors, distractors, template id ...

CityNav (``sample_episodes.json`` shape): a list of records with ``area``, ``block``,
``object_ids``, ``ann_ids``, ``descriptions``, ``trajectory`` ([x, y, z, yaw, pitch] with yaw in
radians CCW from +x), ``target_positions``, ``split`` ... The map name is
``f"{area}_block_{block}"`` and the episode id ``(map_name, object_ids[0], ann_ids[0])``, written
``"birmingham_block_1:1:7"``. CityNav's z is absolute in the SensatUrban frame and its start is
ground + 50 m by construction, so without better knowledge ground = start z - 50.

CityNav objects file (``worlds-citynav-objects/1``, user supplied: CityNav's SensatUrban meshes are
not OSM, so the user says which map and transform stands for each block)::

    format: worlds-citynav-objects/1
    maps:
      birmingham_block_1:
        map: /data/birmingham.osm.pbf     # the prior for this block (path or stem)
        offset_xy: [-412.0, 96.5]         # local ENU = R(rotation_deg) · SensatUrban xy + offset
        rotation_deg: 0.0                 # optional, default 0
        ground_z: 16.0                    # optional SensatUrban z of the ground
    objects:                              # optional CityRefer annotations, "map_name/object_id"
      birmingham_block_1/1:
        cls: building
        name: null
        footprint: [[30.0, 555.0], [44.0, 555.0], [44.0, 570.0], [30.0, 570.0]]  # SensatUrban xy

With it, a record's start, target position and object footprint are moved into the map's local
frame and the episode names that map, so it runs like any other episode. Without it the episode
keeps CityNav's frame and its map name (scoring works; running a mission needs the map).
"""

from __future__ import annotations

import json
import math
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, model_validator

from worlds_flow.errors import ConfigError
from worlds_flow.records import Pose

EPISODES_FORMAT = "worlds-episodes/1"
CITYNAV_OBJECTS_FORMAT = "worlds-citynav-objects/1"
CITYNAV_START_AGL_M = 50.0


class Episode(BaseModel):
    """One search episode: instruction, map, scene seed, start pose and target."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    episode_id: str = Field(min_length=1)
    instruction: str = Field(min_length=1)
    map: str = Field(min_length=1)
    scene_seed: int = 0
    start: Pose
    target_xy: tuple[float, float] | None = None
    target_id: str | None = None
    target_kind: str | None = None
    target_footprint: tuple[tuple[float, float], ...] | None = None
    source: Literal["worlds", "citynav"] = "worlds"
    frame: Literal["local", "sensaturban"] = "local"
    meta: dict[str, Any] = Field(default_factory=dict)

    @model_validator(mode="after")
    def _target(self) -> Episode:
        if self.target_xy is None and self.target_id is None:
            raise ValueError("an episode needs target_xy or target_id")
        return self

    def target_position(self, prior: Any | None = None) -> tuple[float, float]:
        """The scored target position: target_xy, else the scoring point of target_id in
        ``prior`` (`WorldObject.scoring_point`; a recorded target_xy must be that point, which
        `worlds bench check-missions` verifies)."""
        if self.target_xy is not None:
            return self.target_xy
        if prior is None or prior.get(self.target_id) is None:
            raise ConfigError(
                f"target {self.target_id!r} cannot be resolved without its prior",
                where=f"episode {self.episode_id}",
                fix="give target_xy, or score with the episode's map loaded",
            )
        xy = prior.get(self.target_id).scoring_point
        if xy is None:
            raise ConfigError(
                f"target {self.target_id!r} has an empty footprint",
                where=f"episode {self.episode_id}",
                fix="give target_xy, or a target with a geometry",
            )
        return xy

    @property
    def run_key(self) -> str:
        """A file-system-safe form of the id (run ids derive from it)."""
        return "".join(c if c.isalnum() or c in "-_." else "_" for c in self.episode_id)


class EpisodeSet(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    format: Literal["worlds-episodes/1"] = EPISODES_FORMAT
    name: str
    map: str | None = None
    generator: dict[str, Any] = Field(default_factory=dict)
    episodes: tuple[Episode, ...]

    def by_id(self) -> dict[str, Episode]:
        return {e.episode_id: e for e in self.episodes}


def _read_structured(path: Path) -> Any:
    if not path.is_file():
        raise ConfigError(
            f"episode file {path} does not exist",
            where=str(path),
            fix="give the path of a .json or .yaml episode file",
        )
    if path.suffix.lower() in (".yaml", ".yml"):
        from worlds_flow.yaml_io import read_yaml

        return read_yaml(path, example="an episode file written by `worlds eval episodes`")
    text = path.read_text(encoding="utf-8")
    try:
        return json.loads(text)
    except json.JSONDecodeError as e:
        raise ConfigError(
            f"cannot parse {path.name}: {e}", where=str(path), fix="fix the JSON/YAML syntax"
        ) from e


def _validation_error(e: ValidationError, where: str) -> ConfigError:
    first = e.errors()[0]
    loc = ".".join(str(p) for p in first["loc"])
    return ConfigError(
        f"{first['msg']} at {loc or '<root>'}",
        where=where,
        fix="see worlds_flow/eval/episodes.py for the episode format",
    )


def parse_episode_set(data: Any, *, where: str = "<memory>") -> EpisodeSet:
    """A parsed episode-set document -> EpisodeSet; episode maps default to the set's."""
    if isinstance(data, list):
        data = {"name": Path(where).stem, "episodes": data}
    if not isinstance(data, dict) or "episodes" not in data:
        raise ConfigError(
            "not an episode set (no 'episodes' list)",
            where=where,
            fix=f"write {{format: {EPISODES_FORMAT}, name: ..., episodes: [...]}}",
        )
    default_map = data.get("map")
    eps = []
    for i, raw in enumerate(data["episodes"]):
        if not isinstance(raw, dict):
            raise ConfigError(
                f"episode {i} is not a mapping",
                where=f"{where}: episodes[{i}]",
                fix="each episode is a mapping with instruction, start, target_xy ...",
            )
        if "map" not in raw and default_map is not None:
            raw = {**raw, "map": default_map}
        try:
            eps.append(Episode.model_validate(raw))
        except ValidationError as e:
            raise _validation_error(e, f"{where}: episodes[{i}]") from e
    ids = [e.episode_id for e in eps]
    dup = sorted({i for i in ids if ids.count(i) > 1})
    if dup:
        raise ConfigError(
            f"duplicate episode ids {dup[:5]}",
            where=where,
            fix="episode ids must be unique within a set (runs are keyed by them)",
        )
    try:
        return EpisodeSet.model_validate({**data, "episodes": eps})
    except ValidationError as e:
        raise _validation_error(e, where) from e


def load_episode_set(path: str | Path, *, citynav_objects: str | Path | None = None) -> EpisodeSet:
    """Load our JSON/YAML set, or a CityNav record list (detected by its keys)."""
    p = Path(path)
    data = _read_structured(p)
    if isinstance(data, list) and data and isinstance(data[0], dict) and "trajectory" in data[0]:
        objects = load_citynav_objects(citynav_objects) if citynav_objects else None
        eps = parse_citynav_records(data, objects=objects, where=str(p))
        return EpisodeSet(
            name=p.stem, generator={"source": "citynav", "file": p.name}, episodes=tuple(eps)
        )
    return parse_episode_set(data, where=str(p))


def save_episode_set(es: EpisodeSet, path: str | Path) -> Path:
    """Write a set as stable, diff-friendly JSON (sorted keys, two-space indent)."""
    from worlds_flow.fileio import write_json

    doc = es.model_dump(mode="json", exclude_none=True)
    return write_json(path, doc, indent=2, sort_keys=True)


# --- CityNav -------------------------------------------------------------------------------------


class CityNavMap(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    map: str
    offset_xy: tuple[float, float] = (0.0, 0.0)
    rotation_deg: float = 0.0
    ground_z: float | None = None

    def to_local(self, x: float, y: float) -> tuple[float, float]:
        c, s = math.cos(math.radians(self.rotation_deg)), math.sin(math.radians(self.rotation_deg))
        return (c * x - s * y + self.offset_xy[0], s * x + c * y + self.offset_xy[1])


class CityNavObject(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    cls: str = "building"
    name: str | None = None
    footprint: tuple[tuple[float, float], ...] | None = None


class CityNavObjects(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")

    format: Literal["worlds-citynav-objects/1"] = CITYNAV_OBJECTS_FORMAT
    maps: dict[str, CityNavMap] = Field(default_factory=dict)
    objects: dict[str, CityNavObject] = Field(default_factory=dict)


def load_citynav_objects(path: str | Path) -> CityNavObjects:
    p = Path(path)
    data = _read_structured(p)
    try:
        return CityNavObjects.model_validate(data)
    except ValidationError as e:
        raise _validation_error(e, str(p)) from e


def citynav_episode_id(rec: dict[str, Any]) -> tuple[str, int, int]:
    """CityNav's episode id: (map_name, object_ids[0], ann_ids[0])."""
    return (
        f"{rec['area']}_block_{rec['block']}",
        int(rec["object_ids"][0]),
        int(rec["ann_ids"][0]),
    )


_CITYNAV_KEYS = (
    "area",
    "block",
    "object_ids",
    "ann_ids",
    "descriptions",
    "trajectory",
    "target_positions",
)


def parse_citynav_records(
    records: Sequence[dict[str, Any]] | Iterable[dict[str, Any]],
    *,
    objects: CityNavObjects | None = None,
    where: str = "<citynav>",
) -> list[Episode]:
    """CityNav records -> Episodes (start = trajectory[0]; target = target_positions[0])."""
    out: list[Episode] = []
    for i, rec in enumerate(records):
        missing = [k for k in _CITYNAV_KEYS if k not in rec]
        if missing:
            raise ConfigError(
                f"CityNav record {i} lacks {missing}",
                where=f"{where}[{i}]",
                fix="records need the official CityNav episode keys",
            )
        map_name, obj_id, ann_id = citynav_episode_id(rec)
        x, y, z, yaw = (float(v) for v in rec["trajectory"][0][:4])
        tx, ty = (float(v) for v in rec["target_positions"][0][:2])
        ground = z - CITYNAV_START_AGL_M
        binding = objects.maps.get(map_name) if objects else None
        obj = objects.objects.get(f"{map_name}/{obj_id}") if objects else None
        footprint = obj.footprint if obj else None
        map_spec, frame = map_name, "sensaturban"
        if binding is not None:
            if binding.ground_z is not None:
                ground = binding.ground_z
            x, y = binding.to_local(x, y)
            tx, ty = binding.to_local(tx, ty)
            yaw += math.radians(binding.rotation_deg)
            if footprint:
                footprint = tuple(binding.to_local(px, py) for px, py in footprint)
            map_spec, frame = binding.map, "local"
        out.append(
            Episode(
                episode_id=f"{map_name}:{obj_id}:{ann_id}",
                instruction=str(rec["descriptions"][0]),
                map=map_spec,
                start=Pose(x=x, y=y, z=z - ground, yaw_deg=math.degrees(yaw)),
                target_xy=(tx, ty),
                target_id=f"citynav:{map_name}/{obj_id}",
                target_kind=(obj.cls if obj else None),
                target_footprint=footprint,
                source="citynav",
                frame=frame,
                meta={
                    "split": rec.get("split"),
                    "citynav_map": map_name,
                    "object_id": obj_id,
                    "ann_id": ann_id,
                    "start_z_abs": float(rec["trajectory"][0][2]),
                    "yaw_rad": float(rec["trajectory"][0][3]),
                    "dist_marker_to_target": rec.get("dist_marker_to_target"),
                },
            )
        )
    return out
