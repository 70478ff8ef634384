"""Precomputed footprint relations over prior objects: contains / inside / overlaps / adjacent.

(Initial version; the foundation issue owns and documents the final rule and gap.)
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from shapely.strtree import STRtree

from worlds_flow.sws.model import WorldObject

ADJACENT_GAP_M = 3.0


def compute_relations(objects: Sequence[WorldObject]) -> dict[str, dict[str, tuple[str, ...]]]:
    geoms = [o.footprint for o in objects]
    ids = [o.id for o in objects]
    tree = STRtree(geoms)
    out: dict[str, dict[str, list[str]]] = {r: {} for r in ("contains", "inside", "overlaps", "adjacent")}
    if not geoms:
        return {r: {} for r in out}
    a, b = tree.query(geoms, predicate="contains_properly")
    for i, j in zip(a.tolist(), b.tolist(), strict=True):
        if i != j:
            out["contains"].setdefault(ids[i], []).append(ids[j])
            out["inside"].setdefault(ids[j], []).append(ids[i])
    a, b = tree.query(geoms, predicate="dwithin", distance=ADJACENT_GAP_M)
    for i, j in zip(a.tolist(), b.tolist(), strict=True):
        if i >= j:
            continue
        gi, gj = geoms[i], geoms[j]
        if ids[j] in out["contains"].get(ids[i], ()) or ids[i] in out["contains"].get(ids[j], ()):
            continue
        if gi.intersects(gj) and gi.intersection(gj).area > 0:
            out["overlaps"].setdefault(ids[i], []).append(ids[j])
            out["overlaps"].setdefault(ids[j], []).append(ids[i])
        else:
            out["adjacent"].setdefault(ids[i], []).append(ids[j])
            out["adjacent"].setdefault(ids[j], []).append(ids[i])
    _ = np  # vectorised refinements come with the foundation issue
    return {r: {k: tuple(v) for k, v in m.items()} for r, m in out.items()}
