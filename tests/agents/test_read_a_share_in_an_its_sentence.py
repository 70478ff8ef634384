"""A size against a named object said in a later sentence that opens "It's" ("The paved square by
X. It's about a quarter the size of Y.") is the target's, as one opening "It is" already was:
before, the contraction (one token, "it's") did not count as the target's pronoun, the share was
dropped and two squares of 380 and 540 m² by X tied. Issue 11 (london-unseen-v15 006). Invented
sentences on an invented map."""

from __future__ import annotations

import pytest
from shapely.geometry import box

from tests.agents.invented_maps import mapped, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret


@pytest.mark.parametrize(("said", "share"), [
    ("It's about a quarter the size of Lindenplatz.", "0.175..0.325 x Lindenplatz"),
    ("It's half the size of Lindenplatz.", "0.35..0.65 x Lindenplatz"),
    ("It is about half the size of Lindenplatz.", "0.35..0.65 x Lindenplatz"),  # (as before)
])
def test_a_share_in_an_its_sentence_is_the_targets(said: str, share: str) -> None:
    interp, _parse = interpret(f"The paved square by Quittengasse. {said}")
    assert interp.attributes.get("area_against") == share, interp.attributes


def test_the_square_a_quarter_the_size_leads() -> None:
    """Two squares by the street 'Quittengasse', 255 m² (24 m off it) and 540 m² (at it), and
    the square 'Lindenplatz' (2160 m²) off to the south: a quarter of it (378..702 m²) is the
    larger one's. Before: the share was dropped and the smaller one led."""
    objs = [mapped("w:street", box(0, 0, 200, 6), {"highway": "residential",
                                                    "name": "Quittengasse"}),
            mapped("w:small", box(20, 30, 35, 47), {"highway": "pedestrian", "area": "yes"}),
            mapped("w:big", box(120, 8, 147, 28), {"highway": "pedestrian", "area": "yes"}),
            mapped("w:linden", box(40, -150, 100, -114), {"highway": "pedestrian", "area": "yes",
                                                        "name": "Lindenplatz"})]
    town = world(objs, "itsshare01", origin=(48.1, 11.6))
    text = "The paved square by Quittengasse. It's about a quarter the size of Lindenplatz."
    interp, parse = interpret(text)
    leads = {ground(interp, parse, town, seed=s, instruction=text).candidates[0].object_id
             for s in range(3)}
    assert leads == {"w:big"}, leads
