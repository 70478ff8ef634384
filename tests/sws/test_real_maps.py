"""Loader and tools on real extracts: the bundled demo map, and ../shared maps (skipped when
absent)."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import shapely

from worlds_flow.sws import PriorLayer, StructuredWorldState, find, inspect, load_prior


@pytest.fixture(scope="module")
def demo_prior() -> PriorLayer:
    from worlds_flow import paths

    return load_prior(paths.demo_map(), use_cache=False)


def _inside_bbox(prior: PriorLayer) -> bool:
    w, s, e, n = prior.bbox_wgs84 or (0, 0, 0, 0)
    lon, lat = prior.frame.to_wgs84(*shapely.get_coordinates(prior.footprints).T)
    eps = 1e-6
    return bool(np.all((lon >= w - eps) & (lon <= e + eps) & (lat >= s - eps) & (lat <= n + eps)))


def test_demo_map(demo_prior: PriorLayer) -> None:
    st = demo_prior.stats
    assert (
        st["incomplete_ways"] == 238 and st["ways"] == 3037
    )  # clipped extract: line ways (highway/railway/waterway) read, incomplete ones skipped
    by_class = st["by_class"]
    assert by_class["building"] > 400 and by_class["road"] > 2000 and by_class["tree"] > 100
    assert len({o.id for o in demo_prior}) == len(demo_prior)  # ids are unique
    assert _inside_bbox(demo_prior)
    sws = StructuredWorldState(demo_prior)
    park = find(sws, name="Esplanadinpuisto", cls="park")
    assert park and park[0].score == 1.0
    inside = find(sws, relation="inside", anchors=[park[0].id], limit=500)
    assert inside and all(
        demo_prior.get(park[0].id).footprint.contains(  # type: ignore[union-attr]
            demo_prior.get(h.id).footprint
        )
        for h in inside
    )  # type: ignore[union-attr]
    r = inspect(sws, park[0].id)
    assert r.relation_counts["contains"] == len(inside) and len(r.neighbours) == 8


def test_london(london_map: Path) -> None:
    prior = load_prior(london_map, use_cache=False)
    assert prior.stats["incomplete_ways"] == 0 and prior.stats["dropped_outside_bbox"] > 0
    assert _inside_bbox(prior)  # objects spilling beyond the header bbox are clipped to it
    sws = StructuredWorldState(prior)
    cathedral = find(sws, name="st pauls cathedral")
    assert cathedral[0].cls == "place_of_worship" and cathedral[0].score == 1.0
    assert find(sws, cls="parking", subtype="multi-storey")
    assert prior.stats["by_class"]["building"] > 1500
    counts = prior.relation_counts()
    assert counts["contains"] == counts["inside"] > 0 and counts["adjacent"] % 2 == 0


def test_on_the_fly_rule_matches_precomputed(demo_prior: PriorLayer) -> None:
    """Runtime nodes get relations from `relation_holds`; it must agree with the bulk pass."""
    import random

    from worlds_flow.sws import RELATIONS
    from worlds_flow.sws.runtime_relations import relation_holds

    rng = random.Random(7)
    objs = demo_prior.objects
    checked = 0
    for i in rng.sample(range(len(objs)), 250):
        a = objs[i]
        near = demo_prior.tree.query(a.footprint, predicate="dwithin", distance=25.0)
        for j in near.tolist():
            if j == i:
                continue
            b = objs[j]
            for r in RELATIONS:
                assert relation_holds(r, a, b) == (b.id in demo_prior.related(a.id, r)), (
                    r,
                    a.id,
                    b.id,
                )
                checked += 1
    assert checked > 1000


def fingerprint(prior: PriorLayer) -> str:
    """Digest of what the loader produced: ids, classes, tags, rounded geometry, relations."""
    import hashlib

    h = hashlib.sha256()
    for o in sorted(prior, key=lambda o: o.id):
        cx, cy = o.centroid
        h.update(
            repr(
                (
                    o.id,
                    o.cls,
                    o.subtype,
                    o.also,
                    sorted(o.tags.items()),
                    o.footprint.geom_type,
                    round(o.area),
                    round(cx, 1),
                    round(cy, 1),
                )
            ).encode()
        )
        for r in ("contains", "inside", "overlaps", "adjacent"):
            h.update(repr((r, sorted(prior.related(o.id, r)))).encode())
    return h.hexdigest()[:16]


# Fingerprints of the loader output per LOADER_VERSION. When a change to the loader changes its
# output, this test fails: bump LOADER_VERSION (it is part of every content hash) and record the
# new fingerprints here.
FINGERPRINTS = {2: {"small_world": "821f027a83a06b3d", "demo": "68c93b5f7df1c6f9"},
                3: {"small_world": "821f027a83a06b3d", "demo": "35b95d0d154e5a53"},
                4: {"small_world": "821f027a83a06b3d", "demo": "35b95d0d154e5a53"},
                5: {"small_world": "821f027a83a06b3d", "demo": "35b95d0d154e5a53"},
                # unnamed tourism=artwork and landmark man_made nodes are loaded
                6: {"small_world": "821f027a83a06b3d", "demo": "0cf192f327158e00"},
                # reg_name kept as a name (names are not in the fingerprint: objects unchanged)
                7: {"small_world": "821f027a83a06b3d", "demo": "0cf192f327158e00"}}


def test_loader_output_pinned_to_version(demo_prior: PriorLayer, small_prior: PriorLayer) -> None:
    from worlds_flow.sws.osm import LOADER_VERSION

    got = {"small_world": fingerprint(small_prior), "demo": fingerprint(demo_prior)}
    assert FINGERPRINTS.get(LOADER_VERSION) == got, (
        f"loader output changed ({got}): bump LOADER_VERSION in worlds_flow/sws/osm.py and record "
        "the new fingerprints in FINGERPRINTS"
    )
