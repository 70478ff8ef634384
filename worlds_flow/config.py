"""Mission configuration: one strict, typed YAML document per mission (what to find, where, with
which settings), loaded with errors that name the YAML path (``flow.reasoners.launched: input
should be a valid integer``) so a user can fix the file without reading a traceback.

Layout of a mission YAML (every section but ``mission`` is optional)::

    mission:   name, instruction, map, bbox, scene_seed, start, target (scoring only)
    flow:      seed, reasoners {launched L, retained M, order}, max_extensions, concept_cap
    agents:    worlds_flow.agents.base.AgentsConfig (backend, examiner ablation switch, ...)
    perception: worlds_flow.perception.PerceptionConfig (observer, segmenter, scene density)
    contract:  worlds_flow.planning.contract.Contract (observation geometry, motion)
    planner:   cover_work, order_solutions, wall_s (`planning.limits.SolveLimits`; the old
               time_limit_s is read as wall_s)
    checkpoint: path (SQLite file) or dsn (PostgreSQL)

``--set key=value`` overrides are applied to the raw document before validation, so they get the
same checks and the same error paths. The config hash covers everything that changes a run's
decisions (the checkpoint location does not).
"""

from __future__ import annotations

import datetime as _dt
import hashlib
import json
import math
from pathlib import Path
from typing import Any, Literal

import yaml
from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator

from worlds_flow.agents.base import AgentsConfig
from worlds_flow.errors import ConfigError
from worlds_flow.perception.config import PerceptionConfig
from worlds_flow.planning.contract import Contract
from worlds_flow.planning.limits import SolveLimits

MAX_SEED = 2**32 - 1
MAX_CONCEPTS = 32  # the paper's cap on the frozen concept union
MAX_EXTENSIONS = 2  # the paper's cap on extra passes


class _Strict(BaseModel):
    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


def _check_seed(v: int) -> int:
    if not 0 <= v <= MAX_SEED:
        raise ValueError(f"seed must be an integer in [0, {MAX_SEED}], got {v}")
    return v


MAX_START_DISTANCE_M = 5000.0  # start pose to the map's area: farther is a wrong map or a typo
MAX_ALTITUDE_M = 1000.0  # above ground; a small UAS flies far lower (the contract caps views)


class StartPose(_Strict):
    """Start pose: local ENU metres (x, y) or WGS84 (lat, lon); z is height above ground."""

    x: float | None = None
    y: float | None = None
    lat: float | None = Field(None, ge=-90.0, le=90.0)
    lon: float | None = Field(None, ge=-180.0, le=180.0)
    z: float = Field(50.0, gt=0, le=MAX_ALTITUDE_M)
    yaw_deg: float = Field(0.0, ge=-360.0, le=360.0)

    @model_validator(mode="after")
    def _one_position(self) -> StartPose:
        local = self.x is not None and self.y is not None
        wgs = self.lat is not None and self.lon is not None
        if local == wgs:
            raise ValueError(
                "give either x and y (local metres) or lat and lon (WGS84), not both/neither"
            )
        return self


class TargetSpec(_Strict):
    """The mission's true target, for scoring and reporting only: never given to the agents."""

    object_id: str | None = None
    x: float | None = None
    y: float | None = None
    lat: float | None = Field(None, ge=-90.0, le=90.0)
    lon: float | None = Field(None, ge=-180.0, le=180.0)
    description: str = ""

    @model_validator(mode="after")
    def _some_position(self) -> TargetSpec:
        if (
            self.object_id is None
            and (self.x is None or self.y is None)
            and (self.lat is None or self.lon is None)
        ):
            raise ValueError("give object_id, or x and y, or lat and lon")
        return self


class MissionSpec(_Strict):
    name: str = Field(min_length=1)
    instruction: str = Field(min_length=1)
    map: str = Field(min_length=1, description="path, 'demo', or a ../shared map stem")
    bbox: tuple[float, float, float, float] | None = Field(None, description="W,S,E,N (WGS84)")
    scene_seed: int = 0
    start: StartPose
    target: TargetSpec | None = None

    _seed = field_validator("scene_seed")(_check_seed)

    @field_validator("name", "instruction")
    @classmethod
    def _not_blank(cls, v: str) -> str:
        if not v.strip():
            raise ValueError("must not be blank (only whitespace)")
        return v

    @field_validator("bbox")
    @classmethod
    def _bbox_wgs84(
        cls, v: tuple[float, float, float, float] | None
    ) -> tuple[float, float, float, float] | None:
        if v is None:
            return v
        w, s_, e, n = v
        if not (-180.0 <= w < e <= 180.0 and -90.0 <= s_ < n <= 90.0):
            raise ValueError(
                f"bbox must be west,south,east,north in degrees with west < east within "
                f"[-180, 180] and south < north within [-90, 90], got {list(v)}"
            )
        return v


class ReasonersConfig(_Strict):
    """L Reasoners launched in parallel (differing only in seed), the first M valid plans retained.

    ``order``: ``completion`` keeps the paper's first-to-finish rule; ``deterministic`` orders by
    reasoner index so runs are reproducible regardless of thread timing (the default here)."""

    launched: int = Field(5, ge=1, le=16)
    retained: int | None = Field(3, ge=1, description="M; null = keep all L (the K arms)")
    order: Literal["completion", "deterministic"] = "deterministic"

    @model_validator(mode="after")
    def _m_le_l(self) -> ReasonersConfig:
        if self.retained is not None and self.retained > self.launched:
            raise ValueError(f"retained ({self.retained}) > launched ({self.launched})")
        return self

    @property
    def m(self) -> int:
        return self.launched if self.retained is None else self.retained


class FlowConfig(_Strict):
    seed: int = 0
    reasoners: ReasonersConfig = ReasonersConfig()
    max_extensions: int = Field(MAX_EXTENSIONS, ge=0, le=MAX_EXTENSIONS)
    concept_cap: int = Field(MAX_CONCEPTS, ge=1, le=MAX_CONCEPTS)

    _seed = field_validator("seed")(_check_seed)


class PlannerConfig(SolveLimits):
    """The tour's solve bounds: deterministic work, a wall-clock safety net (`SolveLimits`)."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


class CheckpointConfig(_Strict):
    """SQLite file (default ``<runs>/checkpoints.sqlite``) or a PostgreSQL DSN (extra postgres)."""

    path: str | None = None
    dsn: str | None = None


class MissionConfig(_Strict):
    mission: MissionSpec
    flow: FlowConfig = FlowConfig()
    agents: AgentsConfig = AgentsConfig()
    perception: PerceptionConfig = PerceptionConfig()
    contract: Contract = Contract()
    planner: PlannerConfig = PlannerConfig()
    checkpoint: CheckpointConfig = CheckpointConfig()

    @model_validator(mode="after")
    def _reach_window(self) -> MissionConfig:
        """`perception.scene_extent: reach` sizes the scene by the budget, and renumbers the
        scene's items: it needs a budget and a target that is not a scene item."""
        if self.perception.scene_extent != "reach":
            return self
        if self.contract.action_budget is None:
            raise ValueError("perception.scene_extent: reach needs contract.action_budget (the "
                             "window is what the budget can reach); set one or use "
                             "scene_extent: map")
        t = self.mission.target
        if t is not None and t.object_id and t.object_id.startswith("scene:"):
            raise ValueError(f"the target {t.object_id} is a scene item, numbered in the "
                             "whole-map scene; use perception.scene_extent: map")
        return self

    # --- derived ---------------------------------------------------------------------------
    def map_path(self) -> Path:
        from worlds_flow.paths import resolve_map

        return resolve_map(self.mission.map)

    def policy_view(self) -> MissionConfig:
        """The config the policy may see: the scoring target removed (agents never see it)."""
        return self.model_copy(update={"mission": self.mission.model_copy(update={"target": None})})

    def config_hash(self) -> str:
        """sha256 over everything that changes decisions (not the checkpoint location, nor the
        vehicle URL: a resumed flight may reach the same vehicle another way), taken on the
        redacted document so a run folder's config copy hashes the same as the original."""
        exclude = {"checkpoint": True, "perception": {"mavlink": {"connect"}}}
        doc = _redacted(self.model_dump(mode="json", exclude=exclude))
        blob = json.dumps(doc, sort_keys=True, separators=(",", ":")).encode()
        return hashlib.sha256(blob).hexdigest()[:16]

    def to_yaml(self) -> str:
        """The config as YAML, credentials in URLs/DSNs removed (see worlds_flow.redact)."""
        doc = _redacted(self.model_dump(mode="json", exclude_none=False))
        return yaml.safe_dump(doc, sort_keys=False, allow_unicode=True)


def _redacted(doc: Any) -> Any:
    from worlds_flow.redact import redact

    if isinstance(doc, dict):
        return {k: _redacted(v) for k, v in doc.items()}
    if isinstance(doc, list):
        return [_redacted(v) for v in doc]
    return redact(doc) if isinstance(doc, str) else doc


# --------------------------------------------------------------------------------------------
# Loading
# --------------------------------------------------------------------------------------------
def _loc(loc: tuple[Any, ...]) -> str:
    parts: list[str] = []
    for p in loc:
        if isinstance(p, int):
            parts.append(f"[{p}]")
        elif p in ("function-after", "function-before") or str(p).startswith(
            ("function-", "tagged")
        ):
            continue
        else:
            parts.append(("." if parts else "") + str(p))
    return "".join(parts) or "(top level)"


def _message(err: dict[str, Any], allowed: dict[str, list[str]]) -> str:
    kind = err["type"]
    if kind == "extra_forbidden":
        parent = ".".join(str(p) for p in err["loc"][:-1] if not isinstance(p, int))
        keys = allowed.get(parent)
        hint = f" (allowed: {', '.join(keys)})" if keys else ""
        return f"unknown key{hint}"
    if kind == "missing":
        return "required key is missing"
    msg = str(err["msg"])
    msg = msg.removeprefix("Value error, ")
    return msg[:1].lower() + msg[1:]


def _allowed_keys() -> dict[str, list[str]]:
    """Allowed keys per dotted section, for 'unknown key (allowed: ...)' messages."""
    out: dict[str, list[str]] = {}

    def walk(model: type[BaseModel], prefix: str) -> None:
        out[prefix] = list(model.model_fields)
        for name, f in model.model_fields.items():
            ann = f.annotation
            for t in (ann, *getattr(ann, "__args__", ())):
                if isinstance(t, type) and issubclass(t, BaseModel):
                    walk(t, f"{prefix}.{name}" if prefix else name)

    walk(MissionConfig, "")
    return out


def _validation_error(e: ValidationError, source: str) -> ConfigError:
    allowed = _allowed_keys()
    lines = [f"{_loc(tuple(err['loc']))}: {_message(err, allowed)}" for err in e.errors()]
    first = lines[0]
    what = (
        first if len(lines) == 1 else first + "\n" + "\n".join(f"  also {ln}" for ln in lines[1:])
    )
    return ConfigError(what, where=source, fix="edit that key in the YAML (or the --set override)")


def parse_overrides(items: list[str] | None) -> dict[str, Any]:
    """``["flow.seed=3", "agents.examiner=false"]`` -> nested dict; values parsed as YAML."""
    out: dict[str, Any] = {}
    for item in items or []:
        if "=" not in item:
            raise ConfigError(
                f"override {item!r} is not key=value",
                where="--set",
                fix="write e.g. --set flow.seed=3",
            )
        key, raw = item.split("=", 1)
        key = key.strip()
        if not key or any(not p for p in key.split(".")):
            raise ConfigError(
                f"override key {key!r} is empty or malformed",
                where="--set",
                fix="use a dotted path such as flow.reasoners.launched",
            )
        from worlds_flow.yaml_io import parse_yaml

        value = parse_yaml(raw, where=f"--set {key}") if raw.strip() else ""
        node = out
        parts = key.split(".")
        for p in parts[:-1]:
            node = node.setdefault(p, {})
            if not isinstance(node, dict):
                raise ConfigError(
                    f"override {key!r} conflicts with another override",
                    where="--set",
                    fix="set each key once",
                )
        node[parts[-1]] = value
    return out


def _merge(base: dict[str, Any], over: dict[str, Any]) -> dict[str, Any]:
    out = dict(base)
    for k, v in over.items():
        if isinstance(v, dict) and isinstance(out.get(k), dict):
            out[k] = _merge(out[k], v)
        else:
            out[k] = v
    return out


def _reject_nonfinite(doc: Any, path: str = "") -> None:
    """Non-finite numbers and values JSON cannot hold (a YAML date, binary) are refused here,
    with their key path, before validation."""
    if isinstance(doc, dict):
        for k, v in doc.items():
            if not isinstance(k, str):
                raise ConfigError(f"{path or '(top level)'}: key {k!r} is a {type(k).__name__}, "
                                  "not a string", fix="quote the key")
            _reject_nonfinite(v, f"{path}.{k}" if path else str(k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            _reject_nonfinite(v, f"{path}[{i}]")
    elif isinstance(doc, float) and not math.isfinite(doc):
        raise ConfigError(f"{path}: value must be finite, got {doc}", fix="use a finite number")
    elif isinstance(doc, _dt.date | _dt.datetime | _dt.time):
        raise ConfigError(
            f"{path}: YAML read {doc} as a {type(doc).__name__}, not text",
            fix=f"quote it: '{doc}'",
        )
    elif doc is not None and not isinstance(doc, str | int | float | bool | dict | list):
        raise ConfigError(f"{path}: a {type(doc).__name__} value is not allowed here",
                          fix="use plain text, numbers, lists and mappings")


def config_from_dict(
    doc: dict[str, Any],
    *,
    source: str = "<config>",
    overrides: list[str] | None = None,
    base_dir: Path | None = None,
    check_map: bool = True,
) -> MissionConfig:
    """Validate a raw document (after applying overrides); check the map exists (unless
    ``check_map`` is off: reading a finished run needs no map)."""
    if not isinstance(doc, dict):
        raise ConfigError(
            "the top level must be a mapping with a 'mission' section",
            where=source,
            fix="start the file with 'mission:'",
        )
    doc = _merge(doc, parse_overrides(overrides))
    try:
        _reject_nonfinite(doc)
    except ConfigError as e:
        raise ConfigError(e.what, where=source, fix=e.fix) from None
    try:
        # JSON mode: strict types (no "3" for 3) while YAML lists still fill tuples.
        cfg = MissionConfig.model_validate_json(json.dumps(doc), strict=True)
    except ValidationError as e:
        raise _validation_error(e, source) from None
    if not check_map:
        return cfg
    # Missing map: relative paths are tried against the YAML's folder too.
    path = cfg.map_path()
    if not path.exists() and base_dir is not None and (base_dir / cfg.mission.map).exists():
        rel = str((base_dir / cfg.mission.map).resolve())
        cfg = cfg.model_copy(update={"mission": cfg.mission.model_copy(update={"map": rel})})
        path = cfg.map_path()
    if not path.is_file():
        raise ConfigError(
            f"mission.map: map file {cfg.mission.map!r} not found",
            where=source,
            fix="use 'demo', an .osm/.osm.pbf path, or a ../shared map stem (london_city)",
        )
    return cfg


def load_config(
    path: str | Path, overrides: list[str] | None = None, *, check_map: bool = True
) -> MissionConfig:
    """Load a mission YAML; every error names the file and the YAML path."""
    from worlds_flow.yaml_io import read_yaml

    p = Path(path)
    doc = read_yaml(p, example="configs/missions/helsinki_yellow_suv.yaml")
    return config_from_dict(
        doc, source=str(p), overrides=overrides, base_dir=p.parent, check_map=check_map
    )
