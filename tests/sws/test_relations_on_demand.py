"""Relations are computed where they are asked (`sws.relations.RelationIndex`): the build pays
for none, an object's first ask computes its row only, and every row equals the whole-map pass
(here on the hand-written small world and the bundled demo map; on every ../shared map in
test_loader_identity)."""

from __future__ import annotations

import numpy as np
import pytest
import shapely

from worlds_flow import paths
from worlds_flow.geo import LocalFrame
from worlds_flow.sws import PriorLayer, load_prior
from worlds_flow.sws.model import WorldObject
from worlds_flow.sws.relations import RELATIONS, RelationIndex, compute_relation_index


def _rows_equal_whole_map(prior: PriorLayer) -> None:
    rel = prior.relations
    assert isinstance(rel, RelationIndex) and not rel.complete
    bulk = compute_relation_index(prior.ids, prior.footprints, prior.half_widths)
    for name in RELATIONS:
        ptr, idx = bulk.csr[name]
        for i in range(len(prior)):
            got = rel.indices_of(name, i)
            assert np.array_equal(got, idx[ptr[i] : ptr[i + 1]]), (name, prior.ids[i])
    assert not rel.complete and rel.rows_computed == len(prior)


def test_the_build_computes_no_relation_and_an_ask_computes_one_row(
    small_prior: PriorLayer,
) -> None:
    prior = load_prior(small_prior.source, use_cache=False)
    rel = prior.relations
    assert isinstance(rel, RelationIndex)
    assert not rel.complete and rel.rows_computed == 0
    assert "relations" not in prior.stats["timings_s"] and "relations" not in prior.stats
    inside = prior.related("osm:way/5", "inside")
    assert rel.rows_computed == 1 and not rel.complete
    assert prior.related("osm:way/5", "adjacent") is not None and rel.rows_computed == 1
    # a whole-map figure forces the full set once; rows then come from it, equal to the row
    counts = prior.relation_counts()
    assert rel.complete and rel.force_s is not None
    assert prior.related("osm:way/5", "inside") == inside == ("osm:way/4",)
    assert counts["contains"] == counts["inside"] > 0


def test_a_row_reads_the_envelopes_of_its_own_pairs_only(monkeypatch) -> None:
    """A row's work follows the row, not the map: after the prior's envelopes are at hand, a
    row asks GEOS for no envelope of the whole map (on vancouver that was 2.5 ms of each row's
    ~3 ms)."""
    prior = load_prior(paths.demo_map(), use_cache=False)
    prior.related(prior.ids[0], "adjacent")  # the prior's envelopes and STRtree, once
    sizes: list[int] = []
    bounds = shapely.bounds

    def counted(geoms, **kw):  # type: ignore[no-untyped-def]
        sizes.append(int(np.size(geoms)))
        return bounds(geoms, **kw)

    monkeypatch.setattr(shapely, "bounds", counted)
    prior.related(prior.ids[1], "adjacent")
    assert sizes and max(sizes) < len(prior) // 2, (sizes, len(prior))


def test_rows_equal_the_whole_map_pass_on_the_small_world(small_prior: PriorLayer) -> None:
    _rows_equal_whole_map(load_prior(small_prior.source, use_cache=False))


def test_rows_equal_the_whole_map_pass_on_the_demo_map() -> None:
    _rows_equal_whole_map(load_prior(paths.demo_map(), use_cache=False))


def test_a_warm_prior_answers_the_same_rows(small_world_path, tmp_path, monkeypatch) -> None:
    """The cache stores no relations: a prior read back computes its rows like a fresh one."""
    monkeypatch.setenv("WORLDS_CACHE", str(tmp_path))
    cold = load_prior(small_world_path)
    warm = load_prior(small_world_path)
    assert warm.stats["cache"] == "hit"
    assert isinstance(warm.relations, RelationIndex) and not warm.relations.complete
    for o in cold:
        for name in RELATIONS:
            assert warm.related(o.id, name) == cold.related(o.id, name)


def test_hand_built_relations_stay_as_given() -> None:
    frame = LocalFrame(lat0=60.0, lon0=25.0)
    a = WorldObject(id="a", cls="park", subtype=None, footprint=shapely.box(0, 0, 10, 10))
    b = WorldObject(id="b", cls="tree", subtype=None, footprint=shapely.Point(50, 50))
    prior = PriorLayer(objects=(a, b), frame=frame, relations={"contains": {"a": ["b"]}})
    assert prior.related("a", "contains") == ("b",) and prior.related("b", "inside") == ()
    with pytest.raises(ValueError):
        RelationIndex(["a"])


def test_csr_orders_pairs_as_a_lexsort_does() -> None:
    """The CSR arrays come from one sort of a combined key: the same rows, each ascending, as
    the lexsort they replaced, repeated pairs and empty input included."""
    from worlds_flow.sws.relations import _csr

    rng = np.random.default_rng(7)
    for n, m in ((0, 0), (1, 3), (5, 40), (300, 5_000)):
        src = rng.integers(0, max(n, 1), m)
        dst = rng.integers(0, max(n, 1), m)
        order = np.lexsort((dst, src))
        want = np.zeros(n + 1, dtype=np.int64)
        np.cumsum(np.bincount(src, minlength=n), out=want[1:])
        ptr, idx = _csr(src, dst, n)
        assert np.array_equal(ptr, want) and idx.dtype == np.int32
        assert np.array_equal(idx, dst[order])
