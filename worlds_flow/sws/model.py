"""Records of the Structured World State (paper §III-B).

A node of the SWS is a `WorldObject`: stable id, semantic class (and subtype), names and tags,
footprint in the local ENU frame, centroid, area, provenance and an evidence summary. Prior objects
come from OpenStreetMap and are immutable; runtime objects come from perception only.

Class names are shared by the loader, the planner, the renderer, the segmenter and the agents, so
they are listed here once. The OSM tag -> class mapping itself lives in `sws.classify`.
"""

from __future__ import annotations

import math
from collections import deque
from collections.abc import Iterable, Mapping, Sequence
from dataclasses import dataclass, field, fields
from enum import StrEnum
from itertools import repeat
from types import MappingProxyType

from pydantic import BaseModel, ConfigDict, Field
from shapely.geometry.base import BaseGeometry

from worlds_flow.geo import commitment_point

# Semantic classes of prior (OSM) objects.
PRIOR_CLASSES: tuple[str, ...] = (
    "building",  # subtype: building=* value (house, apartments, commercial, garage, ...)
    "parking",  # subtype: surface | multi-storey | underground | rooftop | ...
    "road",  # subtype: highway=* value (primary, residential, footway, ...)
    "railway",  # subtype: railway=* value
    "waterway",  # subtype: waterway=* value
    "water",  # natural=water, landuse=reservoir, ...
    "park",  # leisure=park | garden
    "grass",  # landuse=grass | meadow, leisure=common
    "forest",  # landuse=forest, natural=wood
    "pitch",  # leisure=pitch | sports_centre | track (subtype: sport=*)
    "swimming_pool",  # leisure=swimming_pool
    "place_of_worship",  # amenity=place_of_worship
    "school",  # amenity=school | college | university | kindergarten
    "shop",  # shop=*
    "amenity",  # other amenity=* (subtype: the value)
    "plaza",  # highway=pedestrian area, place=square
    "landuse",  # other landuse=* (subtype: the value)
    "tree",  # natural=tree (points)
    "poi",  # other named points (tourism, historic, office, ...)
)

# Semantic classes that perception writes as runtime nodes.
RUNTIME_CLASSES: tuple[str, ...] = (
    "vehicle",  # subtype: car | suv | van | truck | bus
    "building",  # a roof seen from above (subtype: flat | gable | hip)
    "swimming_pool",
    "tree",
    "pitch",
    "parking",
    "water",
    "grass",
    "road",
)


class Provenance(StrEnum):
    PRIOR = "prior"
    RUNTIME = "runtime"


class EvidenceSummary(BaseModel):
    """How much perception has seen of a node: count, confidence, and references to observations."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    observation_count: int = 0
    confidence: float = 0.0
    observation_refs: tuple[str, ...] = ()


NO_EVIDENCE = EvidenceSummary()


@dataclass(frozen=True, slots=True, eq=False)
class WorldObject:
    """One node of the SWS. Geometry is in the local ENU frame (metres)."""

    id: str
    cls: str
    subtype: str | None
    footprint: BaseGeometry
    names: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))
    tags: Mapping[str, str] = field(default_factory=lambda: MappingProxyType({}))
    provenance: Provenance = Provenance.PRIOR
    evidence: EvidenceSummary = NO_EVIDENCE
    attributes: Mapping[str, str | float] = field(default_factory=lambda: MappingProxyType({}))
    # Secondary classes: a church footprint is a place_of_worship that is also a building, so
    # find(cls="building") returns it (see sws.classify).
    also: tuple[str, ...] = ()
    # The loader computes centroids for all objects at once (vectorised) and stores them here;
    # None means "compute from the footprint on access".
    centroid_xy: tuple[float, float] | None = field(default=None, repr=False, compare=False)

    @property
    def name(self) -> str | None:
        return self.names.get("name")

    def is_a(self, cls: str) -> bool:
        """True when ``cls`` is this object's class or one of its secondary classes."""
        return self.cls == cls or cls in self.also

    @property
    def centroid(self) -> tuple[float, float]:
        """A point on the object: the centroid, or for a concave polygon a point inside it. The
        point views, bearings and relations are taken from; not where success is scored (that is
        `scoring_point`: for a concave footprint the two can be 10-25 m apart)."""
        if self.centroid_xy is not None:
            return self.centroid_xy
        c = self.footprint.centroid if not self.footprint.is_empty else None
        if c is None or c.is_empty:
            return (float("nan"), float("nan"))
        if self.footprint.geom_type in ("Polygon", "MultiPolygon") and not self.footprint.contains(
            c
        ):
            c = self.footprint.representative_point()
        return (float(c.x), float(c.y))

    @property
    def scoring_point(self) -> tuple[float, float] | None:
        """Where a commitment to this object aims and where success for it is measured (an
        episode's target_xy): `geo.commitment_point` of the footprint, CityNav's success point of
        an area. One definition for the Judge, finalize, the budget leg, the scorer and the
        mission writers. None for an empty footprint."""
        if self.footprint.is_empty:
            return None
        x, y = commitment_point(self.footprint)
        return (x, y) if math.isfinite(x) and math.isfinite(y) else None

    @property
    def area(self) -> float:
        return float(self.footprint.area)

    def label(self) -> str:
        """Short human label: 'building (church) "St Paul"'."""
        s = self.cls if not self.subtype else f"{self.cls} ({self.subtype})"
        return f'{s} "{self.name}"' if self.name else s


class ObjectSummary(BaseModel):
    """A serialisable, agent-facing summary of a node (what Find returns per hit)."""

    model_config = ConfigDict(frozen=True, extra="forbid")

    id: str
    cls: str
    subtype: str | None = None
    name: str | None = None
    provenance: Provenance = Provenance.PRIOR
    centroid: tuple[float, float]
    area_m2: float = 0.0
    distance_m: float | None = Field(default=None, description="to the query's anchor, if any")
    bearing: str | None = Field(default=None, description="compass bearing from the anchor, if any")
    score: float | None = Field(default=None, description="name match score, if a name was queried")

    @classmethod
    def of(cls, obj: WorldObject, **extra: object) -> ObjectSummary:
        return cls(
            id=obj.id,
            cls=obj.cls,
            subtype=obj.subtype,
            name=obj.name,
            provenance=obj.provenance,
            centroid=tuple(round(v, 2) for v in obj.centroid),  # type: ignore[arg-type]
            area_m2=round(obj.area, 1),
            **extra,  # type: ignore[arg-type]
        )


_EMPTY_ATTRIBUTES: Mapping[str, str | float] = MappingProxyType({})
_EMPTY_MAP: Mapping[str, str] = MappingProxyType({})
_FIELDS = tuple(f.name for f in fields(WorldObject))
assert _FIELDS == (
    "id", "cls", "subtype", "footprint", "names", "tags", "provenance", "evidence", "attributes",
    "also", "centroid_xy",
), "WorldObject fields changed: update prior_objects"  # fmt: skip


def read_only(m: Mapping[str, str]) -> Mapping[str, str]:
    """A read-only view of the map (what `prior_objects` stores); the empty ones share one view:
    most objects of a city have no name fields, and each view is one more object for the
    cyclic GC to scan."""
    return m and MappingProxyType(m) or _EMPTY_MAP


def read_only_maps(maps: Iterable[Mapping[str, str]]) -> list[Mapping[str, str]]:
    """`read_only` of each map."""
    return list(map(read_only, maps))


def prior_objects(
    ids: Sequence[str],
    classes: Sequence[str],
    subtypes: Sequence[str | None],
    footprints: Sequence[BaseGeometry],
    names: Sequence[Mapping[str, str]],
    tags: Sequence[Mapping[str, str]],
    also: Sequence[tuple[str, ...]],
    centroids: Sequence[Sequence[float]],
) -> tuple[WorldObject, ...]:
    """Prior objects from aligned columns, equal to ``WorldObject(...)`` field by field but
    several times faster: each slot is filled for all objects by one ``map`` over its
    descriptor's ``__set__`` (a loop in C), skipping the frozen dataclass's per-field
    ``object.__setattr__`` and default factories (a city has 10^4-10^5 objects, and this is most
    of a warm cache load). ``names`` and ``tags`` are stored as read-only views
    (`read_only_maps`; views passed in are kept, so equal maps may share one)."""
    n = len(ids)
    d = WorldObject.__dict__
    out = list(map(object.__new__, repeat(WorldObject, n)))

    def fill(name: str, values: Iterable[object]) -> None:
        deque(map(d[name].__set__, out, values), maxlen=0)

    fill("id", ids)
    fill("cls", classes)
    fill("subtype", subtypes)
    fill("footprint", footprints)
    for name, maps in (("names", names), ("tags", tags)):
        fill(name, maps if set(map(type, maps)) <= {MappingProxyType} else read_only_maps(maps))
    fill("provenance", repeat(Provenance.PRIOR, n))
    fill("evidence", repeat(NO_EVIDENCE, n))
    fill("attributes", repeat(_EMPTY_ATTRIBUTES, n))
    fill("also", also)
    fill("centroid_xy", map(tuple, centroids))
    return tuple(out)


def building_levels(o: WorldObject) -> float | None:
    """OSM ``building:levels`` as a number (None when untagged or unreadable): the storey count
    that grounding scores and the mission checker verifies, read one way."""
    raw = o.tags.get("building:levels")
    if raw is None:
        return None
    try:
        v = float(str(raw).split(";")[0].strip())
    except ValueError:
        return None
    return v if math.isfinite(v) else None
