"""Reading and grounding classes of issue 11 (blind helsinki-unseen-v2). Invented sentences."""

from __future__ import annotations

import pytest

from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize("text", [
    "The biggest pier on this stretch of shore, roughly 300 m2.",
    "A small jetty east of Birch Beach.",
    "The smaller of the two piers next to Alder Harbour.",
])
def test_a_pier_reads_as_the_map_tags_it(text: str) -> None:
    """Before: "pier" and "jetty" were no object nouns, so the target had no class and nothing
    was sought; the map tags both man_made=pier, a landuse area of the SWS."""
    interp, _ = interpret(text)
    assert (interp.target_class, interp.target_subtype) == ("landuse", "pier"), interp
