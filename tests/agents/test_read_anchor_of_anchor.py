"""(issue 11) A phrase inside an apposition that restates an anchor, and a bare locative "on" /
"at" right after an anchor's noun phrase, locate that anchor, not the target: "closest to Y, the
small church at the corner of A and B" (the church stands at the corner), "at the west end of the
long park on X" (the park is on X). Stacked placing relations ("east of A beside B") stay the
target's. The target is read flat as near the anchor's anchor (the gold's convention for `of`
anchors), so the anchor's own relation is never checked on the target. The relation carries over
when the anchor holds the target, states containment, or names the street (kept as before)."""

from __future__ import annotations

import pytest

from tests.agents.reading_views import flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction


@pytest.mark.parametrize(("text", "anchor", "corner"), [
    ("The tree closest to St Olaf, the small chapel at the corner of Elm Road and Oak Lane.",
     "St Olaf", ("Elm Road", "Oak Lane")),
    ("The bench nearest to the Marienkapelle, the old church at the corner of Kirchgasse and "
     "Lindenweg.", "Marienkapelle", ("Kirchgasse", "Lindenweg")),
    ("A bench next to the town hall, a large building at the corner of King Street and "
     "Mill Lane.", "town hall", ("King Street", "Mill Lane")),
])
def test_a_corner_stated_in_an_anchors_apposition_locates_the_anchor(
        text: str, anchor: str, corner: tuple[str, str]) -> None:
    p = parse_instruction(text)
    rels = flat_anchors(text)
    assert not [a for a in p.anchors if a.relation == "at_corner_of"], p.anchors
    for street in corner:
        assert (street, "near") in rels, rels
    assert any(a.phrase == anchor for a in p.anchors), p.anchors


@pytest.mark.parametrize(("text", "located", "end"), [
    ("The fountain pool at the west end of the long park on Kingsway Square.", "Kingsway Square",
     "park"),
    ("The pond at the east end of the big lawn at Victoria Square.", "Victoria Square", "grass"),
])
def test_a_phrase_right_after_an_anchor_locates_that_anchor(text: str, located: str,
                                                            end: str) -> None:
    rels = dict(flat_anchors(text))
    assert rels.get(located) == "near", rels
    # the end of an area that holds the target is inside it, on its side (`compass_ends`)
    assert any(a.relation == "inside" and a.head_class == end
               for a in parse_instruction(text).anchors), rels


@pytest.mark.parametrize(("text", "anchor", "rel"), [
    # an apposition of the target's class restates the target: the corner is the target's
    ("The tree closest to St Olaf, a tall oak at the corner of Elm Road and Oak Lane.",
     "Elm Road", "at_corner_of"),
    # the anchor holds the target: where the lot is, the car is
    ("Find my red SUV in the parking lot next to Hotel Alpha", "Hotel Alpha", "next_to"),
    # containment carries over to a neighbour: beside the statue in the square is in the square
    ("A small red kiosk next to the statue in Place de la Concorde.", "Place de la Concorde",
     "inside"),
    # a street the anchor is on is the target's street
    ("The third house from the Grand Hotel on Elm Street.", "Elm Street", "along"),
    # stacked placing relations each place the target: "between" names its two sides
    # (heldout3 #23's gold), "beside" its street (london-unseen-v3 006's stated fact)
    ("The lawn in front of the library between the two footpaths.", "two footpaths", "between"),
    ("The garden west of the town hall beside Mill Street.", "Mill Street", "next_to"),
    ("The tree behind the church next to the school.", "school", "next_to"),
    # set off by a comma, a phrase after the anchor is the target's again
    ("The fountain at the end of the park, next to the museum.", "museum", "next_to"),
])
def test_a_relation_that_carries_over_stays_the_targets(text: str, anchor: str, rel: str) -> None:
    rels = dict(flat_anchors(text))
    assert rels.get(anchor) == rel, rels
