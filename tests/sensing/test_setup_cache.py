"""The set-up cache (scene + renderer primitives, `sim.setup_cache`): what comes back from disk
equals what the generator and the renderer build, a tampered entry is a miss with a warning,
and a scene that did not come from the cache is never served one."""

from __future__ import annotations

import pytest
import shapely

from worlds_flow import paths
from worlds_flow.sim import setup_cache
from worlds_flow.sim.render import SceneRenderer
from worlds_flow.sim.scene import generate_scene
from worlds_flow.sws import load_prior
from worlds_flow.sws.cache import CacheWarning


def _same_scene(a, b) -> None:  # type: ignore[no-untyped-def]
    assert len(a.items) == len(b.items) and a.counts() == b.counts()
    for x, y in zip(a.items, b.items, strict=True):
        assert (x.id, x.kind, x.subtype, x.colour, x.heading_deg, x.on) == (
            y.id, y.kind, y.subtype, y.colour, y.heading_deg, y.on)
        assert dict(x.attributes) == dict(y.attributes)
        assert shapely.equals_exact(x.footprint, y.footprint, 0.0)
    assert dict(a.surfaces) == dict(b.surfaces) and dict(a.density) == dict(b.density)
    assert list(a.roofs) == list(b.roofs)
    for k, r in a.roofs.items():
        s = b.roofs[k]
        assert (r.colour, r.shape) == (s.colour, s.shape)
        assert (r.footprint is None) == (s.footprint is None)
        assert r.footprint is None or shapely.equals_exact(r.footprint, s.footprint, 0.0)
    assert list(a.markings) == list(b.markings)
    assert all(shapely.equals_exact(a.markings[k], b.markings[k], 0.0) for k in a.markings)
    assert (a.seed, a.map_hash, a.map_source, a.map_bbox) == (
        b.seed, b.map_hash, b.map_source, b.map_bbox)


def test_cached_scene_and_renderer_equal_fresh_ones() -> None:
    prior = load_prior(paths.demo_map())
    fresh = generate_scene(prior, 3)
    first = setup_cache.scene_for(prior, 3)  # miss: generated and stored
    again = setup_cache.scene_for(prior, 3)  # hit
    assert list(paths.cache_dir().glob("scene-*.wfs"))
    _same_scene(fresh, first)
    _same_scene(fresh, again)
    r_fresh = SceneRenderer(prior, fresh)  # not from the cache: builds, stores nothing
    assert not list(paths.cache_dir().glob("render-*.wfr"))
    SceneRenderer(prior, first)  # builds and stores
    r_hit = SceneRenderer(prior, again)  # from the cache
    assert len(list(paths.cache_dir().glob("render-*.wfr"))) == 1
    assert (r_fresh._z == r_hit._z).all() and (r_fresh._rgb == r_hit._rgb).all()  # noqa: SLF001
    c = prior.centroids[len(prior) // 2]
    for alt in (40.0, 80.0):
        assert (r_fresh.render(c[0], c[1], alt) == r_hit.render(c[0], c[1], alt)).all()
    # another seed or density is another entry
    other = setup_cache.scene_for(prior, 3, pool_prob=0.0)
    assert len(list(paths.cache_dir().glob("scene-*.wfs"))) == 2 and dict(other.density) != dict(
        first.density)


@pytest.mark.parametrize("kind", ["scene", "render"])
def test_tampered_setup_entry_is_a_miss(kind: str, tmp_path) -> None:  # type: ignore[no-untyped-def]
    import pickle

    prior = load_prior(paths.demo_map())
    scene = setup_cache.scene_for(prior, 5)
    SceneRenderer(prior, scene)
    (entry,) = paths.cache_dir().glob(f"{kind}-*.wf?")
    marker = tmp_path / "ran"
    entry.write_bytes(pickle.dumps(marker))  # a pickle where the data file belongs
    with pytest.warns(CacheWarning, match="not usable"):
        scene2 = setup_cache.scene_for(prior, 5)
        r = SceneRenderer(prior, scene2)
    _same_scene(scene, scene2)
    assert len(r._z) > 0 and not marker.exists()  # noqa: SLF001
