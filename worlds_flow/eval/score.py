"""Score one recorded run (`worlds eval score RUN_ID`): replay its stops and commitment under one or
more budgets. Works on flow runs (read from their last checkpoint) and on baseline runs (their
outcome.json); the scoring target comes from the run folder's config copy, never from the policy.
"""

from __future__ import annotations

import statistics
from collections.abc import Sequence
from typing import Any

from worlds_flow.errors import ConfigError
from worlds_flow.eval.executor import DEFAULT_BUDGET, SHORT_BUDGET


def score_run(
    run_id: str, budgets: Sequence[int] = (DEFAULT_BUDGET, SHORT_BUDGET)
) -> dict[str, Any]:
    from worlds_flow import services
    from worlds_flow.config import load_config
    from worlds_flow.eval.arms import final_state, outcome_from_state, read_outcome
    from worlds_flow.eval.outcome import score_outcome
    from worlds_flow.runfolder import RunFolder
    from worlds_flow.sws.osm import load_prior
    from worlds_flow.sws.state import StructuredWorldState

    run = RunFolder(run_id)
    if not run.exists():
        raise ConfigError(
            f"no run {run_id!r} in {run.root.parent}",
            where="RUN_ID",
            fix="list runs with `worlds runs` (set WORLDS_RUNS for a bench's runs)",
        )
    cfg = load_config(run.config_path, check_map=False)
    if not cfg.map_path().is_file():
        raise ConfigError(
            f"map file {cfg.mission.map!r} of run {run_id!r} is gone; scoring places the target "
            "and the candidates on it",
            where=f"{run.config_path}: mission.map",
            fix="restore the map file (`worlds inspect` and `worlds runs` work without it)",
        )
    prior = load_prior(cfg.map_path(), cfg.mission.bbox)
    outcome = read_outcome(run)
    if outcome is None:
        values = final_state(cfg, run_id)
        if not values or values.get("result") is None:
            raise ConfigError(
                f"run {run_id!r} has not finished",
                where=str(run.root),
                fix=f"worlds resume {run_id}",
            )
        stored = run.result() or {}
        outcome = outcome_from_state(
            run_id,
            values,
            StructuredWorldState(prior),
            wall_s=float(stored.get("wall_s", 0.0)),
            usage=stored.get("usage"),
        )
    target = services.target_xy(cfg, prior)
    if target is None and cfg.mission.target is not None:
        # The same truth layer the run observed (seed and the mission's density knobs).
        target = services.target_xy(cfg, prior, services.scene_of(cfg, prior))
    if target is None:
        raise ConfigError(
            f"run {run_id!r} has no scoring target",
            where=str(run.config_path),
            fix="add mission.target (object_id or x/y) to score it",
        )
    scores, legs = score_outcome(outcome, target, tuple(budgets), cfg.contract.motion)
    pe = [a for a, _ in legs]
    return {
        "run_id": run_id,
        "target_xy": [round(target[0], 2), round(target[1], 2)],
        "stops": len(outcome.stops),
        "committed": outcome.committed,
        "via": outcome.via,
        "commit_leg": outcome.commitment_leg_xy is not None,
        "commit_xy": (
            None
            if outcome.target_xy is None
            else [round(outcome.target_xy[0], 2), round(outcome.target_xy[1], 2)]
        ),
        "coverage": outcome.coverage(target),
        "scores": {k: v.model_dump(mode="json") for k, v in scores.items()},
        "arrival": (
            {
                "n": len(legs),
                "median_m": statistics.median(pe),
                "max_m": max(pe),
                "max_altitude_m": max(b for _, b in legs),
            }
            if legs
            else {"n": 0}
        ),
    }
