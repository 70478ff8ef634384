"""A vehicle's type from its measured body size (metres), soft near the boundaries between
neighbouring types: the segmenter measures a body to a few pixels, and real bodies vary, so a body
just past the SUV/van boundary still answers an "suv" prompt at a lower score instead of vanishing.
"""

from __future__ import annotations

import math

# Size boundaries between neighbouring vehicle types: (type below, type above, measure, boundary).
# The measure "girth" is length + 2 × width (metres); "length" is the body length.
_TYPE_BOUNDARIES = (
    ("car", "suv", "girth", 8.35),
    ("suv", "van", "girth", 9.32),
    ("van", "truck", "length", 6.5),
    ("truck", "bus", "length", 10.0),
)
# How soft a boundary is (metres): a body measured within about this much of a boundary could be
# either type (measurement noise of a few pixels, real bodies vary), so a prompt for the other type
# still matches it, at a lower score, instead of the instance vanishing.
TYPE_SOFTNESS_M = 0.12
TYPE_MATCH_MIN = 0.3


def vehicle_type_from_size(length_m: float, width_m: float) -> str:
    """Vehicle type from its measured body size (metres): the most likely one."""
    lik = vehicle_type_likelihoods(length_m, width_m)
    return max(lik, key=lik.__getitem__)


def vehicle_type_likelihoods(length_m: float, width_m: float) -> dict[str, float]:
    """Soft type assignment along the ordered size boundaries (sums to 1)."""
    measures = {"girth": length_m + 2.0 * width_m, "length": length_m}
    above = [
        1.0 / (1.0 + math.exp(-(measures[m] - b) / TYPE_SOFTNESS_M))
        for _lo, _hi, m, b in _TYPE_BOUNDARIES
    ]
    types = [lo for lo, _hi, _m, _b in _TYPE_BOUNDARIES] + [_TYPE_BOUNDARIES[-1][1]]
    probs: dict[str, float] = {}
    reach = 1.0  # probability of being at least this big
    for t, p_above in zip(types, [*above, 0.0], strict=True):
        probs[t] = reach * (1.0 - p_above)
        reach *= p_above
    total = sum(probs.values()) or 1.0
    return {t: v / total for t, v in probs.items()}
