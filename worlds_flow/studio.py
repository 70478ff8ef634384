"""LangGraph Studio / Agent Server (`langgraph dev`): the graph factory named in langgraph.json and
the services its runs use.

The server builds a run's runtime context from the run's ``context`` JSON, so the graph it serves
takes a small, all-defaults `StudioContext` (which mission, an instruction, ``--set`` overrides)
instead of `FlowContext` (which holds live services that no JSON can carry). The nodes turn it into
a `FlowContext` through `studio_context`: one per (mission, instruction, overrides, thread), built
from the mission YAML exactly as `worlds run` builds it, with the thread id as the run folder's
name (images, detections and trace.jsonl land in ``$WORLDS_RUNS/<thread id>/``). Checkpoints are
the server's own (its persistence), not the project's SQLite file.
"""

from __future__ import annotations

import functools
import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from worlds_flow.context import FlowContext
from worlds_flow.errors import WorldsError

MISSION_ENV = "WORLDS_MISSION"
DEFAULT_STUDIO_MISSION = "configs/missions/helsinki_yellow_suv.yaml"


@dataclass
class StudioContext:
    """What a Studio run may choose (the "Context" form in Studio; every field has a default)."""

    mission: str = ""  # mission YAML (absolute, or relative to the repo root); "" = $WORLDS_MISSION
    instruction: str = ""  # replaces the mission's instruction when set
    overrides: list[str] = field(default_factory=list)  # key=value, as `worlds run --set`


def _mission_path(mission: str) -> Path:
    from worlds_flow.paths import REPO_ROOT

    spec = mission or os.environ.get(MISSION_ENV) or DEFAULT_STUDIO_MISSION
    p = Path(spec).expanduser()
    if not p.is_absolute() and not p.exists():
        p = REPO_ROOT / p
    return p


class StudioContextError(ValueError):
    """A Studio run's settings are wrong. The Agent Server shows the message of ValueError-family
    errors in the run's error event and masks every other exception as "An internal error
    occurred", so the what / where / fix of a WorldsError travels as this."""


@functools.lru_cache(maxsize=8)
def studio_context(
    mission: str = "",
    instruction: str = "",
    overrides: tuple[str, ...] = (),
    thread_id: str = "studio",
) -> FlowContext:
    """Services for a run the Agent Server started (no runner to inject them). Bad settings raise
    the usual ConfigError (what / where / fix), which the server shows as the run's error."""
    from worlds_flow.config import config_from_dict
    from worlds_flow.runfolder import RunFolder
    from worlds_flow.services import build_context
    from worlds_flow.yaml_io import read_yaml

    path = _mission_path(mission)
    try:
        doc = read_yaml(path, example=DEFAULT_STUDIO_MISSION)
        if instruction and isinstance(doc, dict) and isinstance(doc.get("mission"), dict):
            doc["mission"]["instruction"] = instruction
        cfg = config_from_dict(
            doc, source=str(path), overrides=list(overrides), base_dir=path.parent
        )
        return build_context(cfg, RunFolder(thread_id))
    except WorldsError as e:
        raise StudioContextError(
            f"{e.message}\n(Studio context: mission={mission or '$' + MISSION_ENV!r}, "
            f"overrides={list(overrides)})"
        ) from e


def context_for(runtime_context: Any) -> FlowContext:
    """The FlowContext of a node call: the runner's, or one built for a Studio run."""
    if isinstance(runtime_context, FlowContext):
        return runtime_context
    thread_id = "studio"
    try:
        from langgraph.config import get_config

        thread_id = str(get_config().get("configurable", {}).get("thread_id") or "studio")
    except RuntimeError:  # called outside a run
        pass
    sc = runtime_context if isinstance(runtime_context, StudioContext) else StudioContext()
    return studio_context(sc.mission, sc.instruction, tuple(sc.overrides), thread_id)


def graph(config: Any = None):
    """Graph factory named in langgraph.json (the server provides persistence)."""
    from worlds_flow.graph import build_graph

    return build_graph(context_schema=StudioContext).compile(name="worlds")
