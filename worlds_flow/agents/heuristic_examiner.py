"""Examiner (heuristic backend): grades, for one observed object, all its visual questions in one
round (paper §III-C), from the observation image and the perception detections of this stop.

Rules, per request (geometric requests are answered by `agents.geometry`, which the flow calls
alongside; the Examiner leaves them alone):

- Coverage: the fraction of the object's footprint inside the view. Below ``MIN_COVER`` the
  answer is UNKNOWN (the object was not really seen).
- Presence concepts (a vehicle, pool, tree, court: "is there a red SUV in the parking lot?"):
  PASS when a detection of the concept (class, subtype, colour per the lexicon) lies in or at the
  object (within ``AT_M`` of its footprint), with the detection's confidence and its runtime node as
  ``other_object_id`` (the thing that satisfies the question). Otherwise FAIL, with confidence
  growing with coverage; if a matching detection is elsewhere in the view, its node is named as
  ``other_object_id``.
- Colour ("is the roof red?"): perception's region description of the footprint
  (`perception.regions.describe_region`: palette labels of its pixels); PASS when the asked
  colour (family rules of `lexicon.colour_matches`) covers >= ``COLOUR_PASS`` of them, FAIL below
  ``COLOUR_FAIL``, UNKNOWN between.
- Roof shape: a roof detection with that subtype on the footprint passes, one with another subtype
  fails; without one, the region description's shading estimate decides (UNKNOWN if it cannot).
- Vehicles the region description finds in the footprint's pixels (no runtime node) also pass.
- Building type / use: only a detection of the class passes; otherwise UNKNOWN (top-down views
  rarely settle facades or uses).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import shapely
from shapely.geometry.base import BaseGeometry

from worlds_flow.agents.base import Usage, timed_role
from worlds_flow.perception import lexicon, regions
from worlds_flow.records import Observation, Outcome, Request, Verdict
from worlds_flow.sws.relations import HALF_WIDTH_M
from worlds_flow.sws.runtime import Detection
from worlds_flow.sws.state import StructuredWorldState

MIN_COVER = 0.3
AT_M = 4.0
COLOUR_PASS = 0.35
COLOUR_FAIL = 0.12
_PRESENCE_KINDS = ("vehicle", "pool", "tree", "court", "parking")


def area_geometry(obj_cls: str, subtype: str | None, geom: BaseGeometry) -> BaseGeometry:
    """A footprint with area: road/rail/water lines buffered by their half-width, points by 3 m."""
    if geom.geom_type in ("LineString", "MultiLineString"):
        return geom.buffer(HALF_WIDTH_M.get((obj_cls, subtype), 3.0))
    if geom.geom_type in ("Point", "MultiPoint"):
        return geom.buffer(3.0)
    return geom


def full_mask(geom: BaseGeometry, obs: Observation, shape: tuple[int, int]) -> np.ndarray:
    """Bool HxW mask of a map-frame geometry in the image (perception's rasteriser, placed)."""
    crop, (c0, r0, c1, r1) = regions.footprint_mask(obs, geom, shape)
    out = np.zeros(shape, dtype=bool)
    if crop.size:
        out[r0:r1, c0:c1] = crop
    return out


def view_box(obs: Observation) -> BaseGeometry:
    return shapely.box(obs.x_min, obs.y_max - obs.height_px * obs.gsd_m,
                       obs.x_min + obs.width_px * obs.gsd_m, obs.y_max)


def coverage(geom: BaseGeometry, obs: Observation) -> float:
    if geom.area <= 0:
        return 1.0 if view_box(obs).covers(geom) else 0.0
    return float(geom.intersection(view_box(obs)).area / geom.area)


def _verdict(req: Request, obs: Observation, outcome: Outcome, conf: float, why: str,
             other: str | None = None) -> Verdict:
    return Verdict(request_id=req.request_id, object_id=req.object_id,
                   observation_ref=obs.ref, outcome=outcome,
                   confidence=round(float(np.clip(conf, 0.0, 1.0)), 3),
                   other_object_id=other, source="visual", rationale=why)


def _matches(spec: lexicon.ConceptSpec, det: Detection) -> bool:
    if det.cls != spec.cls:
        return False
    if spec.subtype and det.subtype and det.subtype != spec.subtype:
        return False
    if spec.subtype and det.subtype is None and spec.kind == "vehicle":
        return False
    return spec.accepts_colour(det.attributes.get("colour"))


class HeuristicExaminer:
    """Deterministic Examiner from perception instances and image statistics."""

    def __init__(self, usage: Usage | None = None) -> None:
        self.usage = usage or Usage()

    @timed_role("examiner")
    def grade(
        self,
        *,
        instruction: str,
        object_id: str,
        requests: Sequence[Request],
        sws: StructuredWorldState,
        observation: Observation,
        image: np.ndarray,
        detections: Sequence[tuple[str, Detection]],
        memory: Sequence[Verdict],
    ) -> list[Verdict]:
        obj = sws.get(object_id)
        geom = area_geometry(obj.cls, obj.subtype, obj.footprint)
        cover = coverage(geom, observation)
        out: list[Verdict] = []
        region: regions.RegionDescription | None = None
        for req in requests:
            if req.kind != "visual" or req.object_id != object_id:
                continue
            if cover < MIN_COVER:
                out.append(_verdict(req, observation, Outcome.UNKNOWN, 0.1,
                                    f"only {100 * cover:.0f} % of the object is in view"))
                continue
            spec = lexicon.parse_concept(req.concept) if req.concept else None
            presence = spec is not None and spec.kind in _PRESENCE_KINDS and not (
                spec.kind == "parking" and obj.cls == "parking")
            if region is None and (presence or spec is not None):
                region = regions.describe_region(image, observation, geom,
                                                 with_vehicles=presence)
            if presence:
                out.append(self._presence(req, spec, geom, cover, observation, detections,
                                          region))
            elif spec is not None and spec.colour is not None:
                out.append(self._colour(req, spec.colour, region, observation))
            elif spec is not None and spec.kind == "roof" and spec.subtype:
                out.append(self._roof_shape(req, spec.subtype, geom, observation, detections,
                                            region))
            else:
                out.append(self._type(req, obj.cls, geom, observation, detections))
        return out

    # --- rules ---------------------------------------------------------------------------------
    def _presence(self, req, spec, geom, cover, obs, detections, region) -> Verdict:
        at = geom.buffer(AT_M)
        inside: list[tuple[float, str, Detection]] = []
        elsewhere: list[tuple[float, str, Detection]] = []
        for node_id, det in detections:
            if not _matches(spec, det):
                continue
            fp = det.footprint
            if at.intersects(fp):
                inside.append((det.score, node_id, det))
            else:
                elsewhere.append((float(fp.distance(geom)), node_id, det))
        if inside:
            score, node_id, det = max(inside, key=lambda t: (t[0], t[1]))
            return _verdict(req, obs, Outcome.PASS, 0.5 + 0.5 * score,
                            f"{det.concept} detected at the object (score {score:.2f})",
                            other=node_id)
        if region is not None and spec.kind == "vehicle":
            seen = region.vehicles_matching(spec.subtype, spec.colour)
            if seen:  # the region's own vehicle rules see it, perception wrote no node for it
                best = max(seen, key=lambda v: v.score)
                return _verdict(req, obs, Outcome.PASS, 0.4 + 0.4 * best.score,
                                f"a {best.colour} {best.subtype} in the footprint's pixels "
                                f"at ({best.x:.0f}, {best.y:.0f})")
        conf = 0.4 + 0.5 * min(1.0, cover)
        if elsewhere:
            d, node_id, det = min(elsewhere, key=lambda t: (t[0], t[1]))
            return _verdict(req, obs, Outcome.FAIL, conf,
                            f"no {spec.canonical} at the object; one {d:.0f} m away", other=node_id)
        return _verdict(req, obs, Outcome.FAIL, conf,
                        f"no {spec.canonical} detected; {100 * cover:.0f} % of the object in view")

    def _colour(self, req, colour: str, region: regions.RegionDescription | None,
                obs) -> Verdict:
        if region is None or region.pixel_count == 0:
            return _verdict(req, obs, Outcome.UNKNOWN, 0.1, "no pixels of the footprint in view")
        frac = region.colour_share(colour)
        why = f"{100 * frac:.0f} % of the footprint is {colour}; dominant {region.dominant_colour}"
        if frac >= COLOUR_PASS:
            return _verdict(req, obs, Outcome.PASS, 0.55 + 0.45 * min(1.0, frac / 0.8), why)
        if frac <= COLOUR_FAIL:
            return _verdict(req, obs, Outcome.FAIL, 0.9 - 2.0 * frac, why)
        return _verdict(req, obs, Outcome.UNKNOWN, 0.4, why)

    def _roof_shape(self, req, shape: str, geom, obs, detections, region) -> Verdict:
        seen = [(det.score, det.subtype, nid) for nid, det in detections
                if det.cls == "building" and det.subtype and det.footprint.intersects(geom)]
        if not seen:
            if region is not None and region.roof_shape != "unknown":
                c = region.roof_shape_confidence
                ok = region.roof_shape == shape
                return _verdict(req, obs, Outcome.PASS if ok else Outcome.FAIL,
                                0.3 + 0.5 * c, f"roof shading reads {region.roof_shape} ({c:.2f})")
            return _verdict(req, obs, Outcome.UNKNOWN, 0.2, "no roof shape detected on it")
        score, sub, _nid = max(seen, key=lambda t: (t[0], str(t[1])))
        if sub == shape:
            return _verdict(req, obs, Outcome.PASS, 0.5 + 0.5 * score, f"{sub} roof detected")
        return _verdict(req, obs, Outcome.FAIL, 0.4 + 0.5 * score, f"a {sub} roof, not {shape}")

    def _type(self, req, cls: str, geom, obs, detections) -> Verdict:
        seen = [(det.score, det.cls, nid) for nid, det in detections
                if det.footprint.intersects(geom)]
        same = [s for s in seen if s[1] == cls]
        if same:
            score = max(s[0] for s in same)
            return _verdict(req, obs, Outcome.PASS, 0.4 + 0.4 * score,
                            f"perception sees a {cls} there")
        return _verdict(req, obs, Outcome.UNKNOWN, 0.2,
                        "a top-down view does not settle this from the image alone")
