"""The set-up cache (scene + renderer primitives, `sim.setup_cache`): what comes back from disk
equals what the generator and the renderer build, a tampered entry is a miss with a warning,
and a scene that did not come from the cache is never served one."""

from __future__ import annotations

import pytest
import shapely

from worlds_flow import paths
from worlds_flow.sim import setup_cache
from worlds_flow.sim.render import SceneRenderer
from worlds_flow.sim.scenegen.generate import generate_scene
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


def test_code_key_covers_every_file_the_generator_and_renderer_live_in() -> None:
    """The cache key hashes `CODE_FILES`; a generator module missing from it would serve scenes
    made by old code after an edit. Walk the imports of generate_scene and the renderer inside
    worlds_flow.sim (where they live) and require each such file, plus the lexicon, in the key."""
    import ast
    from pathlib import Path

    import worlds_flow

    root = Path(worlds_flow.__file__).resolve().parent
    covered = {Path(f).resolve() for f in setup_cache.CODE_FILES}
    assert all(f.is_file() for f in covered)

    def module_file(name: str) -> Path | None:
        rel = Path(*name.split(".")[1:])
        for cand in (root / rel.with_suffix(".py"), root / rel / "__init__.py"):
            if cand.is_file():
                return cand.resolve()
        return None

    todo = [root / "sim" / "scenegen" / "generate.py", root / "sim" / "render.py"]
    seen: set[Path] = set()
    while todo:
        f = todo.pop().resolve()
        if f in seen:
            continue
        seen.add(f)
        for node in ast.walk(ast.parse(f.read_text())):
            names: list[str] = []
            if isinstance(node, ast.ImportFrom) and node.module:
                names = [node.module] + [f"{node.module}.{a.name}" for a in node.names]
            elif isinstance(node, ast.Import):
                names = [a.name for a in node.names]
            for n in names:
                dep = module_file(n) if n.startswith("worlds_flow.sim.") else None
                if dep is not None and dep.name != "setup_cache.py":
                    todo.append(dep)
    generator_files = {f for f in seen if f.is_relative_to(root / "sim")}
    assert root / "sim" / "scenegen" / "vehicles.py" in generator_files  # the walk works
    assert generator_files <= covered, sorted(str(f) for f in generator_files - covered)
    assert (root / "perception" / "lexicon.py").resolve() in covered


def test_a_cache_hit_names_the_map_the_caller_loaded(tmp_path) -> None:  # type: ignore[no-untyped-def]
    """Entries are keyed by content: a hit must not hand back the path of the checkout (or the
    file location) that built the entry first, or a scene made from it points at a map that is
    gone ("map file not found" in `worlds observe`)."""
    import shutil

    first, moved = tmp_path / "a" / "demo.osm.pbf", tmp_path / "b" / "demo.osm.pbf"
    first.parent.mkdir()
    moved.parent.mkdir()
    shutil.copyfile(paths.demo_map(), first)
    built = load_prior(first)
    setup_cache.scene_for(built, 5)
    shutil.move(first, moved)
    hit = load_prior(moved)
    assert hit.stats["cache"] == "hit"
    assert hit.source == str(moved)
    assert setup_cache.scene_for(hit, 5).map_source == str(moved)
