"""The loader's objects and relations on every ../shared map equal those recorded from the
previous build (tests/fixtures/sws_fingerprints.json): speed work must not change the output.
Both the cold build and the prior read back from the cache are checked, and the relations
computed object by object where they are asked equal the whole-map pass on every map."""

from __future__ import annotations

import json

import pytest
from fingerprints import FIXTURE, fingerprints, relation_triples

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
    # relations as a mission gets them: each object's row computed on first ask
    rows = relation_triples(prior)
    assert not prior.relations.complete  # type: ignore[attr-defined]
    assert fingerprints(prior) == want
    # the whole-map pass (counts, exports) gives the same set, pair for pair
    prior.relations.force()  # type: ignore[attr-defined]
    assert relation_triples(prior) == rows
    cache.save(prior)
    back = cache.load(prior.content_hash)
    assert back is not None
    back.relations.force()  # type: ignore[attr-defined]  # the rows were checked above
    assert fingerprints(back) == want
