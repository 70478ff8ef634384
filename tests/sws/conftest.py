"""Fixtures of the SWS tests: the hand-written small world (known metric geometry)."""

from __future__ import annotations

from pathlib import Path

import pytest

from worlds_flow.sws import PriorLayer, StructuredWorldState, load_prior

SMALL_WORLD = Path(__file__).resolve().parent.parent / "fixtures" / "small_world.osm"


@pytest.fixture(scope="session")
def small_world_path() -> Path:
    return SMALL_WORLD


@pytest.fixture(scope="module")
def small_prior() -> PriorLayer:
    return load_prior(SMALL_WORLD, use_cache=False)


@pytest.fixture
def small_sws(small_prior: PriorLayer) -> StructuredWorldState:
    return StructuredWorldState(small_prior)
