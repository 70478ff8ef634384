"""The Structured World State (paper §III-B): a prior layer from OpenStreetMap, a runtime layer only
perception writes, retrieval tools (Find, Inspect), per-agent records and GeoJSON export.

    prior = load_prior("demo")          # or a path / a ../shared map stem, see worlds_flow.paths
    sws = StructuredWorldState(prior)
    parks = find(sws, cls="park", name="Esplanadi")
    info = inspect(sws, parks[0].id)
"""

from __future__ import annotations

from pathlib import Path

from worlds_flow.errors import MapError, QueryError, UnknownIdError
from worlds_flow.sws.classify import classify_area, classify_line, classify_point
from worlds_flow.sws.export import export_geojson, to_geojson
from worlds_flow.sws.inspection import InspectResult, Neighbour, inspect
from worlds_flow.sws.model import (
    PRIOR_CLASSES,
    RUNTIME_CLASSES,
    EvidenceSummary,
    ObjectSummary,
    Provenance,
    WorldObject,
)
from worlds_flow.sws.names import normalize_name
from worlds_flow.sws.osm import BBox, parse_bbox
from worlds_flow.sws.osm import load_prior as _load_prior_path
from worlds_flow.sws.prior import PriorLayer
from worlds_flow.sws.query import find
from worlds_flow.sws.records import AgentRecord, AgentRecordStore
from worlds_flow.sws.relations import ADJACENT_GAP_M, RELATIONS
from worlds_flow.sws.runtime_relations import FIND_RELATIONS
from worlds_flow.sws.state import StructuredWorldState


def load_prior(
    path: str | Path, bbox: BBox | str | None = None, *, use_cache: bool = True
) -> PriorLayer:
    """Load the prior layer of a map: a path, ``demo`` or a ../shared map stem (see
    `paths.resolve_map`).

    Cached on disk by content hash; MapError for a missing/corrupt file or an empty bbox."""
    from worlds_flow import paths

    return _load_prior_path(paths.resolve_map(path), bbox, use_cache=use_cache)


__all__ = [
    "ADJACENT_GAP_M",
    "FIND_RELATIONS",
    "PRIOR_CLASSES",
    "RELATIONS",
    "RUNTIME_CLASSES",
    "AgentRecord",
    "AgentRecordStore",
    "EvidenceSummary",
    "InspectResult",
    "MapError",
    "Neighbour",
    "ObjectSummary",
    "PriorLayer",
    "Provenance",
    "QueryError",
    "StructuredWorldState",
    "UnknownIdError",
    "WorldObject",
    "classify_area",
    "classify_line",
    "classify_point",
    "export_geojson",
    "find",
    "inspect",
    "load_prior",
    "normalize_name",
    "parse_bbox",
    "to_geojson",
]
