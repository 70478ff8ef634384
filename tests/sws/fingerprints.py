"""Fingerprints of the loader's output (object set and relation set), to pin them across changes.

``objects``: sha256 over the sorted per-object records (id, class, subtype, secondary classes, tags,
geometry type, area rounded to m², centroid rounded to 0.1 m). ``relations``: sha256 over the
sorted (relation, subject id, object id) triples. Recorded from the build of the previous loader
into ``tests/fixtures/sws_fingerprints.json`` (``python -m tests.sws.fingerprints`` rewrites it) so
a faster build can be checked to produce the same objects and relations on every ../shared map.
"""

from __future__ import annotations

import hashlib
import json
import sys
from pathlib import Path

from worlds_flow.sws import PriorLayer

FIXTURE = Path(__file__).resolve().parent.parent / "fixtures" / "sws_fingerprints.json"
RELATION_NAMES = ("contains", "inside", "overlaps", "adjacent")


def object_records(prior: PriorLayer) -> list[tuple]:
    out = []
    for o in prior:
        cx, cy = o.centroid
        out.append(
            (
                o.id,
                o.cls,
                o.subtype or "",
                tuple(o.also),
                tuple(sorted(o.tags.items())),
                o.footprint.geom_type,
                round(o.area),
                round(cx, 1),
                round(cy, 1),
            )
        )
    return sorted(out)


def relation_triples(prior: PriorLayer) -> list[tuple[str, str, str]]:
    ids = prior.ids
    out = []
    for r in RELATION_NAMES:
        for i in range(len(prior)):
            for j in prior.related_indices(i, r).tolist():
                out.append((r, ids[i], ids[j]))
    return sorted(out)


def _digest(rows: list[tuple]) -> str:
    h = hashlib.sha256()
    for r in rows:
        h.update(repr(r).encode())
        h.update(b"\n")
    return h.hexdigest()[:20]


def fingerprints(prior: PriorLayer) -> dict[str, object]:
    rels = relation_triples(prior)
    return {
        "n_objects": len(prior),
        "n_relation_pairs": len(rels),
        "objects": _digest(object_records(prior)),
        "relations": _digest(rels),
    }


if __name__ == "__main__":  # record the fixture from the current loader
    from worlds_flow import paths
    from worlds_flow.sws.osm import LOADER_VERSION, build_prior

    shared = paths.shared_dir()
    if shared is None:
        sys.exit("../shared is absent")
    maps = sorted((shared / "data" / "osm").glob("*.osm.pbf"))
    rec: dict[str, object] = {"loader_version": LOADER_VERSION, "maps": {}}
    for m in maps:
        prior = build_prior(m, None)
        rec["maps"][m.name.removesuffix(".osm.pbf")] = fingerprints(prior)  # type: ignore[index]
        print(m.name, rec["maps"][m.name.removesuffix(".osm.pbf")], flush=True)  # type: ignore[index]
    FIXTURE.write_text(json.dumps(rec, indent=1, sort_keys=True) + "\n")
