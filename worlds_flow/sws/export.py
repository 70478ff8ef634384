"""GeoJSON export of the SWS (prior and runtime) in WGS84, loadable in QGIS or geojson.io.

Footprints are transformed back from the local ENU frame with `LocalFrame.to_wgs84`, all
coordinates at once. Each feature carries id, class, subtype, name, provenance, names, tags, area
and the evidence summary; the collection carries the frame, the prior's content hash and the ODbL
attribution that any output derived from OSM must keep.
"""

from __future__ import annotations

import json
from collections.abc import Iterator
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


def _render(sws: StructuredWorldState, include_runtime: bool, precision: int) -> Iterator[str]:
    """The FeatureCollection as JSON text chunks: geometry is transformed, rounded and serialised
    for all objects at once (vectorised shapely), only the properties go through ``json``."""
    objs: list[WorldObject] = list(sws.objects(None if include_runtime else Provenance.PRIOR))
    geoms = np.array([o.footprint for o in objs], dtype=object)
    if len(objs):
        wgs = shapely.set_precision(to_wgs84(sws, geoms), 10.0**-precision, mode="pointwise")
        gj = shapely.to_geojson(wgs)
    else:
        gj = np.zeros(0, dtype=object)
    meta = {
        "attribution": ATTRIBUTION,
        "content_hash": sws.prior.content_hash,
        "source": sws.prior.source,
        "frame": sws.frame.as_dict(),
        "bbox_wgs84": sws.prior.bbox_wgs84,
    }
    dumps = json.JSONEncoder(ensure_ascii=False, separators=(",", ":")).encode
    yield '{"type":"FeatureCollection","properties":' + dumps(meta) + ',"features":['
    for k, (o, g) in enumerate(zip(objs, gj, strict=True)):
        props = {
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
        }
        sep = "," if k else ""
        head = f'{sep}{{"type":"Feature","id":{dumps(o.id)},"geometry":{g}'
        yield f'{head},"properties":{dumps(props)}}}'
    yield "]}"


def to_geojson(
    sws: StructuredWorldState | PriorLayer, *, include_runtime: bool = True, precision: int = 7
) -> dict[str, Any]:
    """The SWS as a GeoJSON FeatureCollection dict."""
    if isinstance(sws, PriorLayer):
        sws = StructuredWorldState(sws)
    return json.loads("".join(_render(sws, include_runtime, precision)))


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
    if isinstance(sws, PriorLayer):
        sws = StructuredWorldState(sws)
    with p.open("w", encoding="utf-8") as f:
        f.writelines(_render(sws, include_runtime, precision=7))
    return len(sws)
