"""The offline segmenter: colour and shape rules over the concept lexicon, on pixels only.

Every pixel gets a palette colour name (`lexicon.label_colours`, a Lab nearest-prototype lookup
table). Per object kind:

- vehicles: connected regions of one colour group (thin lines removed by an opening, holes such as
  windows filled) whose minimum rotated rectangle has a vehicle's size (1.3-3 m wide, 2.8-13.5 m
  long), is filled to >= 72 % and (unless the body is black) shows dark glass inside; the size is
  that of the rectangle with the body's area and second moments (`body_edge`: the same at every
  heading and altitude, the blended rim of a low view does not count), the
  type comes from it (length + 2 x width, then length), the colour from the majority of body
  pixels;
- pools: compact cyan / light-blue regions of 6-2500 m2;
- trees: dark-green canopies of 3-2000 m2;
- courts: rectangular regions of a court colour (green, blue, terracotta, orange) of 150-3500 m2
  with white line markings inside;
- parking lots: areas covered by thin white stall lines (closed into one region);
- roofs: compact regions (>= 15 m2) of one colour group, at least 40 % of whose outline is a thin
  dark eaves line; the roof shape is estimated from the shading of the planes inside
  (`regions.roof_shape_from_pixels`). This is the weakest rule (shaded planes of one roof can fall
  in different colour groups): to grade a mapped building, use `regions.describe_region` on its
  prior footprint instead.

Sizes need the image scale: pass ``gsd_m`` (metres per pixel); without it the contract's source
GSD (0.1 m) is assumed. Work happens at about 0.1 m per pixel (0.2 m for pools, trees and roofs;
finer images are reduced first), so a 2016 px view costs about the same at every altitude.
The segmenter never sees the scene truth.
"""

from __future__ import annotations

import logging
from collections.abc import Sequence
from typing import Any

import numpy as np

from worlds_flow.perception.colour_regions import WORK_GSD_M, ColourRegions
from worlds_flow.perception.lexicon import ConceptSpec, parse_concept
from worlds_flow.perception.types import Instance, SegmentResult, check_inputs
from worlds_flow.perception.vehicle_size import TYPE_MATCH_MIN, vehicle_type_likelihoods
from worlds_flow.planning.contract import ObservationGeometry

log = logging.getLogger(__name__)
COARSE_GSD_M = 0.2  # pools, trees and roofs: objects of several m2 need no finer pixels


class OpenCVSegmenter:
    """Colour/shape rules with the lexicon; see the module doc. Stateless and thread-safe."""

    name = "opencv"

    def __init__(self, default_gsd_m: float | None = None, router: Any = None) -> None:
        """``router``: an optional `embed.ConceptRouter` for concepts outside the lexicon."""
        self.default_gsd_m = default_gsd_m or ObservationGeometry().gsd_m
        self.router = router
        # Concepts already reported as outside the lexicon: each result lists them as
        # unsupported, so the log says it once per segmenter, not once per view of a benchmark.
        self._warned: set[str] = set()

    # --- public ----------------------------------------------------------------------------
    def segment(self, image: np.ndarray, concepts: Sequence[str], *,
                gsd_m: float | None = None) -> SegmentResult:
        check_inputs(image, concepts)
        self._routed: dict[str, tuple[str, float]] = {}
        gsd = float(gsd_m or self.default_gsd_m)
        specs: list[ConceptSpec] = []
        unsupported: list[str] = []
        for c in concepts:
            spec = parse_concept(str(c))
            routed_sim = None
            if spec is None and self.router is not None:
                hit = self.router.route(str(c))
                if hit is not None:
                    spec, routed_sim = hit
            if spec is None:
                unsupported.append(str(c))
                if str(c) not in self._warned:
                    self._warned.add(str(c))
                    log.warning("concept %r is not in the lexicon: reported as unsupported "
                                "(said once)", c)
                continue
            if spec.ignored:
                log.info("concept %r: words %s are not used by the opencv segmenter", c,
                         list(spec.ignored))
            specs.append(spec)
            if routed_sim is not None:
                self._routed[spec.text] = (spec.canonical, routed_sim)
        if not specs:
            return SegmentResult([], unsupported)
        fine = ColourRegions(image, gsd, WORK_GSD_M)
        coarse: ColourRegions | None = None
        instances: list[Instance] = []
        for spec in specs:
            ctx = fine
            if spec.kind in ("pool", "tree", "roof"):
                coarse = coarse or ColourRegions(image, gsd, COARSE_GSD_M)
                ctx = coarse
            found = self._segment_spec(ctx, spec)
            if spec.text in self._routed:
                to, sim = self._routed[spec.text]
                for inst in found:
                    inst.attributes.update({"routed_to": to, "routed_cosine": f"{sim:.2f}"})
            instances += found
        return SegmentResult(instances, unsupported)

    # --- per kind --------------------------------------------------------------------------
    def _segment_spec(self, ctx: ColourRegions, spec: ConceptSpec) -> list[Instance]:
        out: list[Instance] = []
        if spec.kind == "vehicle":
            for b in ctx.vehicles():
                lik = vehicle_type_likelihoods(b.length_m, b.width_m)
                vtype = max(lik, key=lik.__getitem__)
                type_match = 1.0
                if spec.subtype and spec.subtype != vtype:
                    # A body near a size boundary still answers the other type's prompt, weaker.
                    if lik.get(spec.subtype, 0.0) < TYPE_MATCH_MIN:
                        continue
                    type_match = lik[spec.subtype] / lik[vtype]
                    vtype = spec.subtype
                if not spec.accepts_colour(b.colour):
                    continue
                score = 0.55 + 0.25 * min(1.0, max(0.0, (b.fill - 0.72) / 0.2)) + (
                    0.15 if b.inner_dark >= 0.05 or b.colour == "black" else 0.0)
                score = min(score, 0.95) * type_match
                out.append(ctx.instance(spec, b, "vehicle", vtype, score, {
                    "colour": b.colour, "vehicle_type": vtype,
                    "type_likelihood": f"{lik[vtype]:.2f}",
                    "length_m": f"{b.length_m:.2f}", "width_m": f"{b.width_m:.2f}"}))
        elif spec.kind == "pool":
            for b in ctx.pools():
                if spec.accepts_colour(b.colour):
                    out.append(ctx.instance(spec, b, "swimming_pool", None,
                                            min(0.95, 0.5 + 0.45 * b.fill), {"colour": b.colour}))
        elif spec.kind == "tree":
            for b in ctx.trees():
                out.append(ctx.instance(spec, b, "tree", None, 0.7, {"colour": b.colour}))
        elif spec.kind == "court":
            for b in ctx.courts(spec.colour):
                if spec.accepts_colour(b.colour):
                    out.append(ctx.instance(spec, b, "pitch", spec.subtype,
                                            min(0.95, 0.5 + 0.4 * b.fill), {"colour": b.colour}))
        elif spec.kind == "parking":
            for b in ctx.parking():
                out.append(ctx.instance(spec, b, "parking", None, 0.6, {}))
        elif spec.kind == "roof":
            from worlds_flow.perception.regions import roof_shape_from_pixels

            for b in ctx.roofs(spec.colour):
                if not spec.accepts_colour(b.colour):
                    continue
                c0, r0, c1, r1 = b.bbox
                shape, conf = roof_shape_from_pixels(ctx.work[r0:r1, c0:c1], b.crop)
                if spec.subtype and shape != spec.subtype:
                    continue
                out.append(ctx.instance(spec, b, "building", shape, 0.5 + 0.3 * conf,
                                        {"colour": b.colour, "roof_shape": shape}))
        return out
