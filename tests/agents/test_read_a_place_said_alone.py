"""A place said alone before the object ("Right in the middle of X. It's the one fountain
there.", "Halfway down the Y steps. It's a tiny chapel."): the verbless first sentence names no
object of its own, so it says where the next sentence's object is; "halfway down / up / along
X" is along X (issue 11, porto_centre-unseen-v7 003 and 007: the square and the steps were
dropped, and "Halfway" read as a name that held the whole text as the target). Invented map."""

from __future__ import annotations

from shapely.geometry import LineString, box

from tests.agents.invented_maps import tagged, world
from worlds_flow.agents.heuristic_ground import ground
from worlds_flow.agents.heuristic_interpret import interpret, parse_instruction
from worlds_flow.sws.classify import classify_line


def _anchors(text: str) -> list[tuple[str, str]]:
    return [(a.phrase, a.relation) for a in parse_instruction(text).anchors]


def test_the_place_said_alone_places_the_object_after_it() -> None:
    """Before: no anchor at all; the fountain was sought anywhere."""
    p = parse_instruction("Right in the middle of Largo das Flores. It's the one fountain there.")
    assert p.target_subtype == "fountain"
    assert _anchors("Right in the middle of Largo das Flores. It's the one fountain there.") == [
        ("Largo das Flores", "inside")]
    assert _anchors("Just by the Ponte Velha. It's a small bench.") == [("Ponte Velha", "near")]


def test_halfway_down_a_way_is_along_it() -> None:
    """Before: "Halfway" was a name and the whole text the target, of no class."""
    p = parse_instruction("Halfway down the Calçada Alta. It's a tiny chapel.")
    assert p.target_class == "place_of_worship"
    assert [a.phrase for a in p.anchors] == ["Calçada Alta"]
    assert [(a.phrase, a.relation) for a in parse_instruction(
        "There's a bench halfway up Rua Nova.").anchors] == [("Rua Nova", "along")]


def test_a_clause_after_the_place_is_no_place_alone() -> None:
    """"By the bridge is a bench." states its own object: read as before."""
    p = parse_instruction("By the Ponte Velha is a small bench. It's green.")
    assert p.target_subtype == "bench"


def test_the_fountain_in_the_square_said_alone_leads() -> None:
    """Before: the fountain nearer the asked size, far from the square, led."""
    sws = world([
        tagged("w:square", box(0, 0, 60, 40), highway="pedestrian", area="yes",
               name="Largo das Flores"),
        tagged("w:in", box(25, 15, 33, 23), amenity="fountain"),
        tagged("w:far", box(300, 0, 307, 7), amenity="fountain"),
        tagged("w:steps", LineString([(0, 200), (80, 200)]), classify_line, highway="steps",
               name="Calçada Alta"),
        tagged("w:chapel", box(30, 202, 37, 210), amenity="place_of_worship",
               building="chapel", religion="christian"),
        tagged("w:other", box(400, 300, 408, 307), amenity="place_of_worship",
               building="chapel", religion="christian"),
    ], "placealone01")
    for text, want in (
            ("Right in the middle of Largo das Flores. It's the one fountain there, about 50 m2.",
             "w:in"),
            ("Halfway down the Calçada Alta. It's a tiny chapel, about 56 m2.", "w:chapel")):
        interp, parse = interpret(text)
        for seed in range(2):
            g = ground(interp, parse, sws, seed=seed, instruction=text)
            assert g.candidates[0].object_id == want, (text, g.candidates)
