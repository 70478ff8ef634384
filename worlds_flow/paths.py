"""Where things are: the bundled demo map, the shared data folder, the cache and the runs folder."""

from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

REPO_ROOT = Path(__file__).resolve().parent.parent


def demo_map() -> Path:
    """The embedded demo map (Helsinki centre, © OpenStreetMap contributors, ODbL)."""
    return Path(str(resources.files("worlds_flow.data") / "helsinki_centre.osm.pbf"))


def shared_dir() -> Path | None:
    """The ../shared folder beside the checkout (or $WORLDS_SHARED), if present."""
    env = os.environ.get("WORLDS_SHARED")
    candidates = [Path(env)] if env else []
    candidates += [REPO_ROOT.parent / "shared", Path.cwd().parent / "shared"]
    for c in candidates:
        if (c / "data").is_dir():
            return c.resolve()
    return None


def shared_map(name: str) -> Path | None:
    """A map from ../shared/data/osm by stem (``london_city``) or file name; None when absent."""
    base = shared_dir()
    if base is None:
        return None
    fname = name if name.endswith((".pbf", ".osm", ".bz2", ".gz")) else f"{name}.osm.pbf"
    p = base / "data" / "osm" / fname
    return p if p.is_file() else None


def resolve_map(spec: str | os.PathLike[str]) -> Path:
    """A map argument as users write it: a path, ``demo``, or a shared map's stem."""
    s = str(spec)
    if s in ("demo", "helsinki", "helsinki_centre"):
        return demo_map()
    p = Path(s).expanduser()
    if p.exists():
        return p
    shared = shared_map(s)
    return shared if shared is not None else p


def cache_dir() -> Path:
    """Prior-layer cache ($WORLDS_CACHE, else ~/.cache/worlds-flow)."""
    env = os.environ.get("WORLDS_CACHE")
    if env:
        p = Path(env)
    else:
        p = Path(os.environ.get("XDG_CACHE_HOME", Path.home() / ".cache")) / "worlds-flow"
    p.mkdir(parents=True, exist_ok=True)
    return p


def runs_dir() -> Path:
    """Run folders and the checkpoint database ($WORLDS_RUNS, else ./runs)."""
    p = Path(os.environ.get("WORLDS_RUNS", "runs"))
    p.mkdir(parents=True, exist_ok=True)
    return p
