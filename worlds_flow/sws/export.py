"""GeoJSON export of the SWS (prior and runtime) in WGS84, loadable in QGIS or geojson.io.

Footprints are transformed back from the local ENU frame with `LocalFrame.to_wgs84`, all
coordinates at once. Each feature carries id, class, subtype, name, provenance, names, tags, area
and the evidence summary; the collection carries the frame, the prior's content hash and the ODbL
attribution that any output derived from OSM must keep.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import shapely

from worlds_flow.errors import MapError
from worlds_flow.sws.model import Provenance, WorldObject
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.state import StructuredWorldState

ATTRIBUTION = "© OpenStreetMap contributors, ODbL 1.0 (https://www.openstreetmap.org/copyright)"


def to_wgs84(sws: StructuredWorldState, geoms: np.ndarray) -> np.ndarray:
    """Local-frame geometries -> WGS84 (lon, lat) geometries, vectorised."""

    def fn(xy: np.ndarray) -> np.ndarray:
        lon, lat = sws.frame.to_wgs84(xy[:, 0], xy[:, 1])
        return np.column_stack([lon, lat])

    return shapely.transform(geoms, fn)


def to_geojson(
    sws: StructuredWorldState | PriorLayer, *, include_runtime: bool = True, precision: int = 7
) -> dict[str, Any]:
    """The SWS as a GeoJSON FeatureCollection dict."""
    if isinstance(sws, PriorLayer):
        sws = StructuredWorldState(sws)
    objs: list[WorldObject] = list(sws.objects(None if include_runtime else Provenance.PRIOR))
    geoms = np.array([o.footprint for o in objs], dtype=object)
    wgs = to_wgs84(sws, geoms) if len(objs) else geoms
    feats = []
    for o, g in zip(objs, wgs, strict=True):
        feats.append(
            {
                "type": "Feature",
                "id": o.id,
                "geometry": json.loads(
                    shapely.to_geojson(shapely.set_precision(g, 10.0**-precision))
                ),
                "properties": {
                    "id": o.id,
                    "class": o.cls,
                    "subtype": o.subtype,
                    "name": o.name,
                    "provenance": str(o.provenance),
                    "area_m2": round(o.area, 2),
                    "names": dict(o.names),
                    "tags": dict(o.tags),
                    "attributes": dict(o.attributes),
                    "observation_count": o.evidence.observation_count,
                    "confidence": o.evidence.confidence,
                    "observation_refs": list(o.evidence.observation_refs),
                },
            }
        )
    return {
        "type": "FeatureCollection",
        "features": feats,
        "properties": {
            "attribution": ATTRIBUTION,
            "content_hash": sws.prior.content_hash,
            "source": sws.prior.source,
            "frame": sws.frame.as_dict(),
            "bbox_wgs84": sws.prior.bbox_wgs84,
        },
    }


def export_geojson(
    sws: StructuredWorldState | PriorLayer, path: str | Path, *, include_runtime: bool = True
) -> int:
    """Write the SWS as GeoJSON to ``path``; returns the number of features."""
    p = Path(path)
    if p.exists() and p.is_dir():
        raise MapError(
            "export target is a folder", where=str(p), fix="pass a file name such as out.geojson"
        )
    if not p.parent.exists():
        raise MapError(
            "export folder does not exist",
            where=str(p.parent),
            fix="create it first or pick another path",
        )
    doc = to_geojson(sws, include_runtime=include_runtime)
    with p.open("w", encoding="utf-8") as f:
        json.dump(doc, f, ensure_ascii=False, separators=(",", ":"))
    return len(doc["features"])
