"""The reliability suites share one prior cache (the demo map is parsed once per session, not
once per test: the cases here are about what happens after set-up); runs stay per test."""

from __future__ import annotations

from pathlib import Path

import pytest


@pytest.fixture(scope="session")
def shared_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("reliab-cache")


@pytest.fixture(autouse=True)
def _isolated_dirs(
    tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch, shared_cache: Path
) -> None:
    base = tmp_path_factory.mktemp("worlds")
    monkeypatch.setenv("WORLDS_CACHE", str(shared_cache))
    monkeypatch.setenv("WORLDS_RUNS", str(base / "runs"))
