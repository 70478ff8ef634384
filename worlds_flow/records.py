"""Small typed records shared by the stages and stored in checkpointed state (ids, never maps or
images). Every record is a frozen pydantic model; the flow's state schema versions them as a whole.

Paper terms: a *request* is a yes/no question a Reasoner attaches to a graph object; a *view* is a
north-up orthographic observation geometry (centre, height above ground); a *stop* is a view in the
tour's order; a *pass* is one traversal of the tour; an *extension* appends centroid stops between
passes; a *commitment* is the Judge's selected target.
"""

from __future__ import annotations

from enum import StrEnum
from typing import Literal

from pydantic import BaseModel, ConfigDict, Field
from shapely.geometry import Polygon, box


class Record(BaseModel):
    model_config = ConfigDict(frozen=True, extra="forbid")


class Pose(Record):
    """A vehicle pose in the local ENU frame: metres, z = height above ground, yaw in degrees
    counter-clockwise from +x (east), as CityNav's trajectories use it."""

    x: float
    y: float
    z: float
    yaw_deg: float = 0.0


class View(Record):
    """A north-up orthographic view centred at (x, y), ``alt`` metres above ground.

    Its square footprint has width 2 × alt (nominal 90° field of view, per the contract)."""

    view_id: str
    x: float
    y: float
    alt: float = Field(gt=0)

    @property
    def width(self) -> float:
        return 2.0 * self.alt

    def footprint(self) -> Polygon:
        h = self.alt
        return box(self.x - h, self.y - h, self.x + h, self.y + h)


class Request(Record):
    """A Reasoner's yes/no question about one graph object (Ask)."""

    request_id: str  # e.g. "r2:q3"
    reasoner_id: str
    object_id: str
    question: str
    concept: str | None = None  # segmentation concept the answer depends on, if any
    kind: Literal["visual", "geometric"] = "visual"


class Stop(Record):
    """A view in the tour's order, with the requests it serves."""

    index: int
    view: View
    request_ids: tuple[str, ...] = ()
    pass_index: int = 0
    origin: Literal["cover", "extension"] = "cover"


class Observation(Record):
    """What the observer returned for a stop: an image file, its hash and georeference.

    Georeference is north-up: pixel (col, row) centre maps to
    x = x_min + (col + 0.5) * gsd_m,  y = y_max - (row + 0.5) * gsd_m."""

    ref: str  # e.g. "p0s3" (pass 0, stop 3)
    view: View
    image_path: str
    sha256: str
    width_px: int
    height_px: int
    x_min: float
    y_max: float
    gsd_m: float
    source: str = "synthetic"  # synthetic | geotiff | mavlink


class Candidate(Record):
    object_id: str
    score: float
    justification: str


# The relation vocabulary of `Anchor.relation` (how the target stands to the anchor). Viewer-frame
# relations (left_of, right_of, in_front_of, behind, facing) have no absolute frame from above:
# grounding reads them as "next to" unless a frame is stated. ``between`` and ``across_from`` may
# carry a second object (`Anchor.second`): between A and B; across the street B from A.
RELATIONS: tuple[str, ...] = (
    "near", "next_to", "next_door", "inside", "contains", "on_top_of", "on_side_of", "along",
    "at_end_of", "at_corner_of", "in_front_of", "behind", "facing", "across_from", "between",
    "left_of", "right_of", "under", "attached_to", "in_parking_of",
    "north_of", "south_of", "east_of", "west_of",
    "northeast_of", "northwest_of", "southeast_of", "southwest_of",
)
# Keys of `Interpretation.attributes` (values are strings; colours are lexicon palette or family
# names, several colours of one surface joined by " and ": "brown and gray"; ``area`` is "LO..HI"
# m², ``area_against`` "LO..HI x NAME", shares of the area of the object so named; ``access`` and
# ``surface`` the map's access=* / surface=* the words state; ``region`` a compass part of the
# searched area that places the target with no landmark: "up in the north-west" -> "northwest";
# ``address`` the street number the words give it, the map's addr:housenumber: "number 9 on X";
# ``address_street`` the street of its address, the map's addr:street: "with a X Street address";
# ``height`` "LO..HI" metres, the map's height / est_height: "a hundred-foot totem pole").
ATTRIBUTE_KEYS: tuple[str, ...] = (
    "colour", "roof_colour", "wall_colour", "roof_shape", "material", "levels", "size", "shape",
    "vehicle_type", "contains", "context", "area", "area_against", "access", "surface", "region",
    "address", "address_street", "height",
)
SUPERLATIVE_KINDS: tuple[str, ...] = (
    "closest_to", "farthest_from", "largest", "smallest", "tallest", "lowest", "longest",
    "shortest", "widest", "narrowest",
)


class Anchor(Record):
    """A map object (or visual context) that locates the target, and how the target relates to it.

    ``named`` anchors carry a proper name to match against OSM names ("Priory Road", "St. John's
    Road"); generic ones a class ("the parking lot" -> parking). ``second`` is the other object of
    a two-place relation ("between A and B", "across B from A")."""

    phrase: str
    relation: str | None = None  # one of RELATIONS
    object_ids: tuple[str, ...] = ()
    named: bool = False
    cls: str | None = None  # SWS class of the anchor (road, building, ...), when the words say it
    subtype: str | None = None
    second: Anchor | None = None
    within_m: float | None = None  # "within 30 m of X", "off X Road": the reach of near/along, m


class Superlative(Record):
    """"the one closest to A", "the larger of the two", "the tallest": a predicate over the
    candidate set, not over one candidate. ``anchor`` indexes `Interpretation.anchors`;
    ``among`` is the size of the group it picks from when the words state it ("the larger of
    the two pools": 2), which no check of the map may shrink."""

    kind: str  # one of SUPERLATIVE_KINDS
    anchor: int | None = None
    among: int | None = Field(None, ge=2)


class Ordinal(Record):
    """"the third house from the left", "2 houses to the right of A", "the 8th row": the n-th
    ``unit`` counted from ``side`` (left | right | top | bottom | north | ... | anchor) or from
    the anchor ``anchor`` (an index into `Interpretation.anchors`)."""

    n: int = Field(ge=1)
    unit: str | None = None  # house | building | car | row | column | ...
    side: str | None = None
    anchor: int | None = None


class Interpretation(Record):
    """What is sought, where (anchors), how it differs (attributes), other readings, concepts."""

    target: str
    target_class: str | None = None
    target_subtype: str | None = None
    target_name: str | None = None  # the target's own name ("Lasipalatsi on Postikatu")
    attributes: dict[str, str] = Field(default_factory=dict)  # keys: ATTRIBUTE_KEYS
    anchors: tuple[Anchor, ...] = ()
    readings: tuple[str, ...] = ()
    concepts: tuple[str, ...] = ()
    in_prior: bool = True  # False when the target class is not in the map (e.g. a vehicle)
    superlative: Superlative | None = None
    ordinals: tuple[Ordinal, ...] = ()
    count: int = Field(1, ge=1)  # "two buildings", "the six houses": how many objects are sought


class EvidenceNote(Record):
    object_id: str
    note: str
    weight: float = 0.0
    source: str = ""  # verdict id, observation ref, ...


class ReasonerRecord(Record):
    """A Reasoner's own record: its reading, ranked candidates, requests and evidence."""

    reasoner_id: str
    seed: int
    interpretation: Interpretation
    candidates: tuple[Candidate, ...] = ()
    requests: tuple[Request, ...] = ()
    evidence: tuple[EvidenceNote, ...] = ()
    unresolved: tuple[str, ...] = ()
    context_ids: tuple[str, ...] = ()  # grounded context when the target is absent from the prior
    finished_order: int = 0  # completion order among the L launched

    @property
    def valid(self) -> bool:
        """A plan is valid when it has at least one request naming a graph object."""
        return len(self.requests) > 0

    @property
    def leading(self) -> Candidate | None:
        return self.candidates[0] if self.candidates else None


class Outcome(StrEnum):
    PASS = "PASS"
    FAIL = "FAIL"
    UNKNOWN = "UNKNOWN"


class Verdict(Record):
    """The Examiner's grade of one request at one stop (visual) or on the graph (geometric)."""

    request_id: str
    object_id: str
    observation_ref: str
    outcome: Outcome
    confidence: float = Field(ge=0.0, le=1.0)
    other_object_id: str | None = None  # a different object that satisfies the question
    source: Literal["visual", "geometric"] = "visual"
    rationale: str = ""


class JudgeDecision(Record):
    """After a pass: commit to a target, extend with more stops, or make no commitment."""

    pass_index: int
    action: Literal["commit", "extend", "none"]
    target_id: str | None = None
    target_xy: tuple[float, float] | None = None
    extension_object_ids: tuple[str, ...] = ()
    ranking: tuple[Candidate, ...] = ()
    rationale: str = ""
    via: str = "judge"  # judge | judge_tight | agreement | prior_rank | none (fallback chain)
