"""Constants and records shared by the flow tests."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import pytest
import yaml

from worlds_flow.paths import REPO_ROOT, shared_map

MISSIONS_DIR = REPO_ROOT / "configs" / "missions"
MISSION = MISSIONS_DIR / "helsinki_cathedral_east.yaml"  # 2 stops, a few seconds


@dataclass
class Finished:
    runs: Path
    run_id: str
    result: object
FAST_MISSION = MISSIONS_DIR / "helsinki_station_parking.yaml"  # 1 stop: the quickest mission


def skip_without_its_map(mission_yaml: Path) -> None:
    """Skip (with the reason) a shipped mission whose map is a ../shared map that is absent: the
    vancouver example needs ../shared/data/osm, the demo missions do not."""
    name = yaml.safe_load(mission_yaml.read_text(encoding="utf-8"))["mission"]["map"]
    if name != "demo" and not Path(name).suffix and shared_map(name) is None:
        pytest.skip(f"{mission_yaml.name}: map {name} needs ../shared/data/osm (absent)")
