"""Shared fixtures: the demo map, ../shared maps (skipped with a reason when absent), tmp dirs."""

from __future__ import annotations

from pathlib import Path

import pytest

from worlds_flow import paths

FIXTURES = Path(__file__).parent / "fixtures"


@pytest.fixture(autouse=True)
def _isolated_dirs(
    tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Every test gets its own cache and runs folder, so no test depends on another's leftovers."""
    base = tmp_path_factory.mktemp("worlds")
    monkeypatch.setenv("WORLDS_CACHE", str(base / "cache"))
    monkeypatch.setenv("WORLDS_RUNS", str(base / "runs"))


@pytest.fixture(scope="session")
def demo_map() -> Path:
    return paths.demo_map()


def shared_map_or_skip(name: str) -> Path:
    p = paths.shared_map(name)
    if p is None:
        pytest.skip(
            f"../shared/data/osm/{name}.osm.pbf is absent"
            " (a fresh clone has no ../shared; CI has it)"
        )
    return p


@pytest.fixture
def london_map() -> Path:
    return shared_map_or_skip("london_city")


@pytest.fixture
def shared_data_dir() -> Path:
    d = paths.shared_dir()
    if d is None:
        pytest.skip("../shared is absent (a fresh clone has no ../shared; CI has it)")
    return d / "data"
