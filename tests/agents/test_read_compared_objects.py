"""What the target is compared with ("far smaller than St. Agnes", "so much bigger than the
little Heron lawn right beside it") is a look-alike set against it: neither a place the target
stands near nor, after "- that's the one I mean", the target itself. Blind munich-unseen-v2
(issue 11): 008 read "near St. Michael further" and the Judge committed to St. Michael, which
passed it; 006 took the little compared courtyard as the target. Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "target", "compared"), [
    ("A chapel on Mill Lane, about 400 m2 - far smaller than St. Agnes further along the lane.",
     "chapel", "St. Agnes"),
    ("The office block on Quay Road that is taller than Granary Tower.", "block",
     "Granary Tower"),
    ("A hotel with 6 storeys, a lot smaller than the grand Ritz Hotel on the corner.", "hotel",
     "Ritz Hotel"),
])
def test_a_named_object_compared_with_the_target_is_no_anchor(
        text: str, target: str, compared: str) -> None:
    p = parse_instruction(text)
    assert p.target == target, p
    assert all(compared not in a.phrase for a in p.anchors), p.anchors


@pytest.mark.parametrize(("text", "target", "compared"), [
    ("Inside Alder Park there's a big lawn with a statue on it. It's about 900 m2, so much "
     "bigger than the little Heron lawn right beside it - that's the one I mean.", "big lawn",
     "Heron"),
    ("Behind the museum there's a large courtyard. It is much larger than the little Kitchen "
     "courtyard beside it - that's the one I mean.", "large courtyard", "Kitchen"),
])
def test_that_is_the_one_i_mean_after_a_comparison_points_at_the_target_not_the_compared(
        text: str, target: str, compared: str) -> None:
    p = parse_instruction(text)
    assert p.target == target, p
    assert all(a.phrase != target for a in p.anchors), p.anchors
    assert all(compared not in a.phrase for a in p.anchors), p.anchors
