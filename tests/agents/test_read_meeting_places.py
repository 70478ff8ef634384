"""A meeting place and where a street ends (issue 11, held-out set 7): "Meet (me) at X" seeks X,
"..., where X ends" places the target at the end of X (and "ends" is no name word), and a
restatement after a dash ("the square - the small one, I mean, ...") describes the target.
Invented sentences, one failure class per test."""

from __future__ import annotations

from tests.agents.reading_views import anchors_of
from worlds_flow.agents.heuristic_interpret import parse_instruction


def test_a_meeting_place_is_sought() -> None:
    p = parse_instruction("Meet me by the fountain near the bank.")
    # the map classes a fountain as water (amenity=fountain, `sws.classify`)
    assert p.target_class == "water" and [a.phrase for a in p.anchors] == ["bank"], p.anchors
    p = parse_instruction("Meet at the car park behind the leisure centre.")
    assert p.target_class == "parking", p.target


def test_where_a_street_ends_places_the_target_at_its_end() -> None:
    anchors = anchors_of("The kiosk at the corner, where Elm Road ends.")
    assert ("Elm Road", "at_end_of", "road") in anchors, anchors
    anchors = anchors_of("a bench on the green where the Via Nova ends")
    assert any(p == "Via Nova" and r == "at_end_of" for p, r, _c in anchors), anchors


def test_a_restatement_after_a_dash_describes_the_target() -> None:
    p = parse_instruction("Find the pond - the big one, I mean - behind the school.")
    assert p.attributes.get("size") == "large", p.attributes
    assert [a.phrase for a in p.anchors] == ["school"], p.anchors
