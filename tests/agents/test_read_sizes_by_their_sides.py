"""A size stated by its two sides (issue 11, blind london-unseen-v15 007 and 014), on invented
sentences: "roughly 10 by 9 metres", "15 m x 12 m", "50 by 30 feet" give the target's area as
their product (a band around it, as a stated figure in m² does), so neither figure is read as a
distance or a count, and the measure leaves the rest of the sentence as it was.
"""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret
from worlds_flow.agents.reading.measures import area_bounds


@pytest.mark.parametrize(("text", "area"), [
    ("There is a little garden beside Quillon Street, about 15 by 12 metres.", 180.0),
    ("The paved yard on Marrowby Lane, 20m x 10m, next to the chapel.", 200.0),
    ("A lawn of roughly 50 by 30 feet, near Quillon Street.", 50 * 30 * 0.3048 ** 2),
])
def test_two_sides_give_the_area(text: str, area: float) -> None:
    it, _parse = interpret(text)
    assert "area" in it.attributes
    lo, hi = area_bounds(it.attributes["area"])
    assert lo is not None and hi is not None and lo < area < hi
    assert hi - lo < area  # a band around the product, no open bound
    assert all(a.within_m is None for a in it.anchors)


def test_the_sentence_reads_on_past_the_sides() -> None:
    it, _parse = interpret("Near Quillon Street there's a small garden, roughly 10 by 9 metres, "
                           "right by Marrowby Lane.")
    assert (it.target_class, it.target_subtype) == ("park", "garden")
    assert {a.phrase for a in it.anchors} == {"Quillon Street", "Marrowby Lane"}
