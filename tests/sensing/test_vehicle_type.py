"""Vehicle types from measured size are soft near a boundary: a body measured just past the
SUV/van boundary still answers an "suv" prompt (at a lower score) rather than vanishing."""

from __future__ import annotations

import pytest

from worlds_flow.perception.vehicle_size import (
    TYPE_MATCH_MIN,
    vehicle_type_from_size,
    vehicle_type_likelihoods,
)


@pytest.mark.parametrize(
    ("length", "width", "expected"),
    [(4.4, 1.75, "car"), (4.85, 1.97, "suv"), (5.6, 2.15, "van"), (8.0, 2.5, "truck"),
     (12.0, 2.5, "bus")],
)
def test_clear_sizes_have_one_type(length, width, expected):
    lik = vehicle_type_likelihoods(length, width)
    assert vehicle_type_from_size(length, width) == expected
    assert lik[expected] > 0.9
    assert sum(lik.values()) == pytest.approx(1.0)


def test_boundary_body_matches_both_neighbours_and_no_far_type():
    lik = vehicle_type_likelihoods(5.09, 2.14)  # girth 9.37, just past the SUV/van boundary 9.32
    assert lik["suv"] >= TYPE_MATCH_MIN and lik["van"] >= TYPE_MATCH_MIN
    assert lik["car"] < TYPE_MATCH_MIN and lik["truck"] < TYPE_MATCH_MIN
