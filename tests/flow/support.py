"""Constants and records shared by the flow tests."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from worlds_flow.paths import REPO_ROOT

MISSIONS_DIR = REPO_ROOT / "configs" / "missions"
MISSION = MISSIONS_DIR / "helsinki_cathedral_east.yaml"  # 2 stops, a few seconds


@dataclass
class Finished:
    runs: Path
    run_id: str
    result: object
FAST_MISSION = MISSIONS_DIR / "helsinki_station_parking.yaml"  # 1 stop: the quickest mission
