"""Per-process services of a mission: the prior (map), the scene (truth layer), the observer
and the segmenter, memoised per process, and the FlowContext one run gets from them.

An evaluation worker runs many episodes on one map and scene seed: `warm_services` builds these
once, ahead of its first run, and `service_builds` counts what this process has built.
"""

from __future__ import annotations

import math
from typing import Any

from worlds_flow.checkpoint import open_saver
from worlds_flow.config import MissionConfig
from worlds_flow.context import FlowContext
from worlds_flow.errors import ConfigError, WorldsError
from worlds_flow.graph import compile_graph
from worlds_flow.records import Pose
from worlds_flow.runfolder import RunFolder

# Per-process memo of immutable services: an evaluation worker runs many episodes on one map and
# scene seed, and both the prior and the scene are frozen objects (safe to share between runs).
# The observer (its renderer rasterises prior + scene, ~2 s on the demo map) and the segmenter (a
# SAM 3 model, the MiniLM router) are built once per process too: both are read-only after set-up.
_MEMO: dict[tuple[Any, ...], Any] = {}
# Entries kept per kind (the least recently used goes first): a scene and its renderer take
# hundreds of MB on a city map, and a benchmark worker meets a new scene seed per episode, so it
# keeps the newest two of those (sixteen of any kind grew one worker to 12 GB on vancouver).
MEMO_LIMITS: dict[str, int] = {"prior": 4, "scene": 2, "observer": 2, "segmenter": 2}


_BUILDS = [0]  # services built by this process (a warmed worker builds none per episode)


def _memo(key: tuple[Any, ...], build):
    if key in _MEMO:
        _MEMO[key] = _MEMO.pop(key)  # most recently used last
        return _MEMO[key]
    same = [k for k in _MEMO if k[0] == key[0]]
    for old in same[: max(0, len(same) - MEMO_LIMITS[key[0]] + 1)]:
        del _MEMO[old]
    _MEMO[key] = build()
    _BUILDS[0] += 1
    return _MEMO[key]


def memo_counts() -> dict[str, int]:
    """How many services of each kind this process holds now."""
    out: dict[str, int] = {}
    for k in _MEMO:
        out[k[0]] = out.get(k[0], 0) + 1
    return out


def clear_memo() -> None:
    """Forget this process's memoised services, so the next run builds them as a fresh process
    does (`worlds bench flow`)."""
    _MEMO.clear()


def service_builds() -> int:
    """How many memoised services (prior, scene, observer, segmenter) this process has built."""
    return _BUILDS[0]


def prior_of(cfg: MissionConfig):
    """The mission's prior (its map, cut to the bbox), loaded once per process per map file."""
    from worlds_flow.sws.osm import load_prior

    path = cfg.map_path()
    st = path.stat() if path.exists() else None
    key = ("prior", str(path.resolve()), cfg.mission.bbox, st and (st.st_size, st.st_mtime_ns))
    return _memo(key, lambda: load_prior(path, cfg.mission.bbox))


def scene_window(cfg: MissionConfig, prior: Any) -> tuple[float, float, float, float] | None:
    """The local-frame box the mission's scene is generated over: None (the whole map) unless
    `perception.scene_extent: reach`, then the square the budget can reach from the start."""
    if cfg.perception.scene_extent == "map":
        return None
    from worlds_flow.sim.observers import map_extent
    from worlds_flow.sim.window import reach_window

    p = start_pose(cfg, prior)
    return reach_window((p.x, p.y), cfg.contract, map_extent(prior))


def scene_of(cfg: MissionConfig, prior: Any):
    """The mission's truth layer (scene seed, window and density knobs), built once per process
    and cached on disk beside the prior (`sim.setup_cache`)."""
    from worlds_flow.sim.setup_cache import scene_for

    density = cfg.perception.scene.model_dump()
    window = scene_window(cfg, prior)
    key = ("scene", prior.content_hash, cfg.mission.scene_seed, window,
           tuple(sorted(density.items())))
    return _memo(key, lambda: scene_for(prior, cfg.mission.scene_seed, window=window, **density))


def start_pose(cfg: MissionConfig, prior: Any) -> Pose:
    """The start in the map's frame; refused when not finite or farther than
    MAX_START_DISTANCE_M from the map's area (Sydney on the Helsinki map)."""
    from worlds_flow.config import MAX_START_DISTANCE_M
    from worlds_flow.sim.observers import map_extent

    s = cfg.mission.start
    if s.x is not None and s.y is not None:
        x, y = float(s.x), float(s.y)
    else:
        lx, ly = prior.frame.to_local(s.lon, s.lat)
        x, y = round(float(lx), 3), round(float(ly), 3)
    x0, y0, x1, y1 = map_extent(prior)
    off = math.hypot(max(x0 - x, 0.0, x - x1), max(y0 - y, 0.0, y - y1))
    if not (math.isfinite(x) and math.isfinite(y)) or off > MAX_START_DISTANCE_M:
        where = f"lat {s.lat}, lon {s.lon}" if s.lat is not None else f"x {s.x}, y {s.y}"
        raise ConfigError(
            f"the start ({where}) is {off / 1000:.1f} km outside the map's area "
            f"({cfg.mission.map}); the limit is {MAX_START_DISTANCE_M / 1000:g} km",
            where="mission.start",
            fix="check the start coordinates (lat/lon order?) and that mission.map is the map of "
            "that place",
        )
    return Pose(x=x, y=y, z=s.z, yaw_deg=s.yaw_deg)


def target_xy(cfg: MissionConfig, prior: Any, scene: Any = None) -> tuple[float, float] | None:
    """The scoring target's position: coordinates as given, else the scoring point
    (`WorldObject.scoring_point`) of the object id in the prior or the scene."""
    t = cfg.mission.target
    if t is None:
        return None
    if t.x is not None and t.y is not None:
        return (t.x, t.y)
    if t.lat is not None and t.lon is not None:
        x, y = prior.frame.to_local(t.lon, t.lat)
        return (float(x), float(y))
    obj = prior.get(t.object_id) if t.object_id else None
    if obj is not None:
        return obj.scoring_point
    if scene is not None and t.object_id:
        try:
            return scene.get(t.object_id).scoring_point
        except WorldsError:
            return None
    return None


def warm_services(cfg: MissionConfig) -> None:
    """An evaluation worker's one-time set-up, ahead of its first run: this process's memoised
    services for the mission (prior, scene, observer, segmenter), the checkpointer (its tables,
    a PostgreSQL connection check) and the graph."""
    from worlds_flow.perception import make_segmenter

    prior = prior_of(cfg)
    if cfg.perception.observer != "mavlink":
        _observer(cfg, prior, scene_of(cfg, prior), cfg.contract.with_frame(prior.frame), None)
    _memo(("segmenter", cfg.perception.model_dump_json()), lambda: make_segmenter(cfg.perception))
    with open_saver(cfg.checkpoint) as saver:
        compile_graph(saver)


def _observer(cfg: MissionConfig, prior: Any, scene: Any, contract: Any, run: Any) -> Any:
    """The run's observer: shared by the runs of a process (the synthetic renderer rasterises
    the whole map once), except a MAVLink one, which flies a vehicle for this run."""
    from worlds_flow.perception import make_observer

    pcfg = cfg.perception
    if pcfg.observer == "mavlink":
        return make_observer(pcfg, prior, scene, contract, run=run)
    key = ("observer", prior.content_hash, cfg.mission.scene_seed, scene.window,
           pcfg.model_dump_json(), contract.model_dump_json())
    return _memo(key, lambda: make_observer(pcfg, prior, scene, contract))


def build_context(
    cfg: MissionConfig, run: RunFolder, progress=None, prior: Any = None, agents: Any = None
) -> FlowContext:
    """Services for one run, from the config's policy view (the scoring target removed).
    ``agents`` replaces the configured backend (a custom AgentBackend from Python)."""
    from worlds_flow.agents.base import make_agents
    from worlds_flow.perception import make_segmenter

    policy = cfg.policy_view()
    prior = prior if prior is not None else prior_of(cfg)
    contract = cfg.contract.with_frame(prior.frame)
    pcfg = cfg.perception
    scene = scene_of(cfg, prior)
    observer = _observer(cfg, prior, scene, contract, run)
    segmenter = _memo(("segmenter", pcfg.model_dump_json()), lambda: make_segmenter(pcfg))
    agents = agents if agents is not None else make_agents(cfg.agents)
    if hasattr(agents, "attach"):  # llm backend: reply journal + model-call trace
        agents.attach(run.root, run.trace)
    return FlowContext(
        cfg=policy,
        prior=prior,
        observer=observer,
        segmenter=segmenter,
        agents=agents,
        contract=contract,
        planner=cfg.planner,
        run=run,
        start=start_pose(cfg, prior),
        scene=scene,
        progress=progress,
    )
