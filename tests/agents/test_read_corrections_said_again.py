"""Corrections said again (issue 11, held-out set 29): a value taken back between dashes
("the white van -- sorry, the black one -- waiting ...": the sentence goes on after the closing
dash) and a place taken back with its relation said again ("outside the florist, no, outside
the launderette beside it": the new place is the target's, the withdrawn one, pointed back at
by "it", still places the new). Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of, flat_anchors
from worlds_flow.agents.heuristic_interpret import parse_instruction
from worlds_flow.agents.reading.tokens import normalise


def test_a_value_taken_back_between_dashes_keeps_the_rest_of_the_sentence() -> None:
    text = ("The white van -- sorry, the black one -- waiting beside the skips behind "
            "Penhallow Garage on Tresco Lane")
    assert normalise(text).startswith("The black van waiting beside the skips behind")
    p = parse_instruction(text)
    assert p.attributes.get("colour") == "black", p.attributes
    assert ("Penhallow Garage", "behind") in flat_anchors(text), p.anchors
    assert "Tresco Lane" in [a for a, _ in flat_anchors(text)], p.anchors


def test_a_place_taken_back_with_its_relation_said_again() -> None:
    text = "Blue van parked outside the florist, no, outside the launderette beside it"
    assert normalise(text) == "Blue van parked outside the launderette beside the florist"
    anchors = flat_anchors(text)
    assert ("launderette", "in_front_of") in anchors, anchors
    assert ("florist", "in_front_of") not in anchors, anchors
    # the relation need not be said again: "behind the bank, sorry, the post office"
    assert normalise("the bike behind the bank, sorry, the post office") == \
        "the bike behind the post office"
    # Guard: a "no" that takes nothing back stays ("no parking")
    assert normalise("the car next to the van, no parking here") == \
        "the car next to the van, no parking here"


def test_the_dry_cleaners_is_a_shop() -> None:
    assert anchors_of("a grey car outside the dry cleaners") == \
        [("dry cleaners", "in_front_of", "shop")]
