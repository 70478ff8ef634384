"""The loader's objects and relations on every ../shared map equal those recorded from the
previous build (tests/fixtures/sws_fingerprints.json): speed work must not change the output.
Both the cold build and the prior read back from the cache are checked."""

from __future__ import annotations

import json

import pytest
from fingerprints import FIXTURE, fingerprints

from worlds_flow import paths
from worlds_flow.sws.osm import LOADER_VERSION, build_prior, content_hash

RECORDED = json.loads(FIXTURE.read_text())


def _maps() -> list[str]:
    return sorted(RECORDED["maps"])


@pytest.mark.parametrize("stem", _maps())
def test_build_matches_recorded_output(stem: str, tmp_path, monkeypatch) -> None:
    m = paths.shared_map(stem)
    if m is None or not m.is_file():
        pytest.skip(f"../shared/data/osm/{stem}.osm.pbf is absent (CI has ../shared)")
    assert RECORDED["loader_version"] == LOADER_VERSION, (
        "LOADER_VERSION changed: the loader's output is meant to change, so re-record "
        "tests/fixtures/sws_fingerprints.json (python tests/sws/fingerprints.py)"
    )
    from worlds_flow.sws import cache

    monkeypatch.setenv("WORLDS_CACHE", str(tmp_path))
    prior = build_prior(m, None, content_hash=content_hash(m, None))
    want = RECORDED["maps"][stem]
    assert fingerprints(prior) == want
    cache.save(prior)
    back = cache.load(prior.content_hash)
    assert back is not None and fingerprints(back) == want
